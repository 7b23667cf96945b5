/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "bench.h"

#include "atomic_file.h"
#include "paths.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

double lp_bench_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

lp_bench_stats lp_bench_summarize(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  lp_bench_stats s = {v[n / 2], v[0], v[n - 1]};
  return s;
}

void lp_bench_machine(char *buf, size_t n) {
  char model[256] = "unknown CPU";
  FILE *f = fopen("/proc/cpuinfo", "r");
  char line[512];
  while (f && fgets(line, sizeof line, f)) {
    if (strncmp(line, "model name", 10) == 0) {
      char *c = strchr(line, ':');
      if (c) {
        snprintf(model, sizeof model, "%s", c + 2);
        model[strcspn(model, "\n")] = '\0';
      }
      break;
    }
  }
  if (f)
    fclose(f);
  snprintf(buf, n, "%s, %ld cores online", model, sysconf(_SC_NPROCESSORS_ONLN));
}

int lp_bench_report_open(struct lp_atomic_file *f, const char *out_dir, const char *name,
                         lp_error *err) {
  char path[4200];
  if (lp_make_dirs(out_dir, err) != LP_OK)
    return err->code;
  return lp_atomic_open(f, lp_path_join(path, sizeof path, out_dir, name), err);
}
