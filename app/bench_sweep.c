/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp bench sweep: sweep throughput on 1 and 2 threads with each reduced
 * method, and the peak memory of whole sweeps against their size. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "atomic_file.h"
#include "bench.h"
#include "cli_common.h"

/* Seconds for every point of the sweep on `threads` threads (no files). */
static double time_sweep(const lp_sweep *sw, int threads) {
  double t0 = lp_bench_now();
#pragma omp parallel num_threads(threads)
  {
    lp_reduced_workspace ws;
    lp_error e;
    lp_error_clear(&e);
    lp_reduced_workspace_init(&ws, &e);
    char **cells = calloc(sw->ncols, sizeof *cells);
#pragma omp for schedule(dynamic, 1)
    for (size_t i = 0; i < sw->npoints; i++) {
      lp_sweep_point(sw, i, &ws, cells);
      for (size_t c = 0; c < sw->ncols; c++)
        free(cells[c]);
    }
    free(cells);
    lp_reduced_workspace_free(&ws);
  }
  return lp_bench_now() - t0;
}

/* One `lp sweep` in a child process (this executable), so that its peak
 * resident memory is its own: wait4's ru_maxrss. */
typedef struct sweep_child {
  int ok;
  double seconds, peak_mb;
  long long bytes;
} sweep_child;

static sweep_child run_sweep_child(const char *grid_a, const char *grid_b, int threads,
                                   const char *out) {
  sweep_child r = {0, NAN, NAN, 0};
  char nthreads[16];
  snprintf(nthreads, sizeof nthreads, "%d", threads);
  char *argv[] = {"lp",        "sweep",
                  "--preset",  "corrected",
                  "--set",     "reduced.method=arkode-dp",
                  "--vary",    (char *)grid_a,
                  "--vary",    (char *)grid_b,
                  "--threads", nthreads,
                  "--quiet",   "--out",
                  (char *)out, NULL};
  fflush(stdout);
  double t0 = lp_bench_now();
  pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout))
      _exit(127);
    execv("/proc/self/exe", argv);
    _exit(127);
  }
  int status;
  struct rusage ru;
  if (pid > 0 && wait4(pid, &status, 0, &ru) == pid) {
    r.seconds = lp_bench_now() - t0;
    r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    r.peak_mb = (double)ru.ru_maxrss / 1024.0; /* Linux gives kilobytes */
    struct stat st;
    if (stat(out, &st) == 0)
      r.bytes = (long long)st.st_size;
  }
  return r;
}

static int same_file(const char *a, const char *b) {
  FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
  int same = fa && fb;
  static char ba[65536], bb[65536];
  while (same) {
    size_t na = fread(ba, 1, sizeof ba, fa), nb = fread(bb, 1, sizeof bb, fb);
    same = na == nb && memcmp(ba, bb, na) == 0;
    if (na == 0)
      break;
  }
  if (fa)
    fclose(fa);
  if (fb)
    fclose(fb);
  return same;
}

/* Peak memory of whole sweeps (output and journal written) against their
 * size, and their files on 1 and 2 threads compared byte for byte. */
static int bench_sweep_memory(FILE *o, int quick, lp_error *err) {
  static const int sizes[][2] = {{100, 100}, {100, 1000}, {1000, 1000}};
  static const int quick_sizes[][2] = {{10, 100}, {100, 100}};
  int nsizes = quick ? 2 : 3;
  const char *tmp = getenv("TMPDIR");
  char dir[4096];
  snprintf(dir, sizeof dir, "%s/lp-bench-sweep-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  if (!mkdtemp(dir))
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot create a directory for the sweeps", dir);
  struct rusage self;
  getrusage(RUSAGE_SELF, &self);
  fprintf(o,
          "\n## Memory\n\nPeak resident memory of whole `lp sweep` runs against their size: "
          "the same grid (M/m 4..40 x mu 0.1..0.4, corrected, ARKODE Dormand-Prince), its "
          "output and journal written as usual, each run in a child process (wait4's "
          "ru_maxrss). Rows leave a reorder buffer of 256 rows per thread in point order, so "
          "the peak should not grow with the points. The files of the 1- and 2-thread runs "
          "are compared byte for byte. A child's figure is an upper bound: it includes the pages "
          "it shared with this process when forked (this process peaked at %.1f MB).\n\n| points | "
          "threads | peak RSS (MB) | seconds | "
          "output bytes | same file on 1 and 2 threads |\n|---|---|---|---|---|---|\n",
          (double)self.ru_maxrss / 1024.0);
  double largest_peak = 0;
  int all_same = 1, all_ok = 1;
  long long largest = 0;
  for (int k = 0; k < nsizes; k++) {
    const int *sz = quick ? quick_sizes[k] : sizes[k];
    char a[64], b[64], out1[4200], out2[4200];
    snprintf(a, sizeof a, "bobs.mass_ratio=4:40:%d", sz[0]);
    snprintf(b, sizeof b, "rod.mu=0.1:0.4:%d", sz[1]);
    snprintf(out1, sizeof out1, "%s/sweep1.csv", dir);
    snprintf(out2, sizeof out2, "%s/sweep2.csv", dir);
    sweep_child r[2] = {run_sweep_child(a, b, 1, out1), run_sweep_child(a, b, 2, out2)};
    int same = r[0].ok && r[1].ok && same_file(out1, out2);
    long long points = (long long)sz[0] * sz[1];
    for (int t = 0; t < 2; t++) {
      const char *verdict = !r[t].ok ? "run failed" : same ? "yes" : "NO";
      fprintf(o, "| %lld | %d | %.1f | %.1f | %lld | %s |\n", points, t + 1, r[t].peak_mb,
              r[t].seconds, r[t].bytes, verdict);
      all_ok &= r[t].ok;
      if (points >= largest) {
        largest = points;
        largest_peak = r[t].peak_mb > largest_peak ? r[t].peak_mb : largest_peak;
      }
    }
    all_same &= same;
    unlink(out1);
    unlink(out2);
  }
  rmdir(dir);
  const char *target = !all_ok || largest < 1000000 ? "not measured"
                       : largest_peak < 100         ? "met"
                                                    : "missed";
  fprintf(o,
          "\nLargest sweep, %lld points: peak %.1f MB (target: below 100 MB at 10^6 points: %s); "
          "files identical across thread counts: %s.\n",
          largest, largest_peak, target, all_same ? "yes" : "NO");
  return LP_OK;
}

/* The same grid with each reduced method (ARKODE's Dormand-Prince, the
 * default, and CVODE Adams), 1 and 2 threads alternating. */

int lp_bench_sweep(const char *out_dir, int quick, lp_error *err) {
  static const char *const methods[][2] = {{"arkode-dp", "ARKODE Dormand-Prince 5(4)"},
                                           {"cvode", "CVODE Adams"}};
  enum { NMETHODS = 2 };
  static lp_sweep sw[NMETHODS];
  lp_bench_stats s1[NMETHODS], s2[NMETHODS];
  const char *n = quick ? "20" : "100";
  int repeats = quick ? 1 : 5;
  for (int m = 0; m < NMETHODS; m++) {
    sw[m].models = LP_SWEEP_REDUCED;
    lp_tolerances_default(&sw[m].tol);
    lp_builder_init(&sw[m].base, LP_BASE_EXPERIMENT);
    char a[96], b[96], method[64];
    snprintf(a, sizeof a, "bobs.mass_ratio=4:40:%s", n);
    snprintf(b, sizeof b, "rod.mu=0.1:0.4:%s", n);
    snprintf(method, sizeof method, "reduced.method=%s", methods[m][0]);
    if (lp_builder_set(&sw[m].base, method, 0, err) || lp_sweep_add_axis(&sw[m], a, err) ||
        lp_sweep_add_axis(&sw[m], b, err) || lp_sweep_prepare(&sw[m], err))
      return err->code;
    double t1[8], t2[8];
    for (int r = 0; r < repeats; r++) {
      t1[r] = time_sweep(&sw[m], 1);
      t2[r] = time_sweep(&sw[m], 2);
    }
    s1[m] = lp_bench_summarize(t1, repeats);
    s2[m] = lp_bench_summarize(t2, repeats);
  }
  char mach[512];
  lp_bench_machine(mach, sizeof mach);
  lp_atomic_file f;
  if (lp_bench_report_open(&f, out_dir, "sweep.md", err) != LP_OK)
    return err->code;
  fprintf(f.fp,
          "# Sweep throughput\n\nRegenerate with `lp bench sweep` (Release build). "
          "Machine: %s. A %zu-point reduced sweep (M/m 4..40 x mu 0.1..0.4, the experiment, "
          "corrected preset, rtol = atol = 1e-8, summary rows, no files; Dormand-Prince is the "
          "default method), %d repeats alternating 1 and 2 threads; median [min, max].\n\n"
          "| method | threads | seconds | points per second | speed-up |\n|---|---|---|---|---|\n",
          mach, sw[0].npoints, repeats);
  for (int m = 0; m < NMETHODS; m++)
    fprintf(f.fp,
            "| %s | 1 | %.3f [%.3f, %.3f] | %.0f | 1 |\n| %s | 2 | %.3f [%.3f, %.3f] | %.0f | "
            "%.2fx |\n",
            methods[m][1], s1[m].median, s1[m].lo, s1[m].hi, (double)sw[m].npoints / s1[m].median,
            methods[m][1], s2[m].median, s2[m].lo, s2[m].hi, (double)sw[m].npoints / s2[m].median,
            s1[m].median / s2[m].median);
  if (bench_sweep_memory(f.fp, quick, err) != LP_OK) {
    lp_atomic_abort(&f);
    return err->code;
  }
  if (lp_atomic_commit(&f, err) != LP_OK)
    return err->code;
  lp_cli_print_file(f.path);
  for (int m = 0; m < NMETHODS; m++)
    lp_sweep_free(&sw[m]);
  return LP_OK;
}
