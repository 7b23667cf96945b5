/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The links preset's cost against corrected's, in one process (not a test:
 * nothing is asserted of a time). Runs the experiment (or the setup the
 * "section.key=value" arguments make) with corrected and with links at its
 * default K, alternating, REPEATS times each, without a trajectory (as lp
 * sweep runs them), and prints each one's mean wall time per run and the
 * ratio. `links_bench [REPEATS] [section.key=value]...`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "reduced_model.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
  int repeats = argc > 1 ? atoi(argv[1]) : 20;
  const char *presets[2] = {"corrected", "links"};
  lp_scenario sc[2];
  lp_error err;
  lp_error_clear(&err);
  for (int p = 0; p < 2; p++) {
    static lp_scenario_builder b;
    lp_builder_init(&b, LP_BASE_EXPERIMENT);
    lp_key_origin o = {NULL, 0, 1};
    lp_builder_set_value(&b, "reduced", "preset", presets[p], o, &err);
    for (int i = 2; i < argc && err.code == LP_OK; i++)
      lp_builder_set(&b, argv[i], i, &err);
    if (err.code == LP_OK)
      lp_builder_finish(&b, &sc[p], &err);
    if (err.code != LP_OK) {
      fprintf(stderr, "links_bench: %s\n", err.msg);
      return 2;
    }
  }
  lp_reduced_workspace ws[2];
  for (int p = 0; p < 2; p++)
    if (lp_reduced_workspace_init(&ws[p], &err))
      return 3;
  double total[2] = {0, 0};
  lp_run_summary sum[2];
  for (int k = 0; k < repeats; k++)
    for (int p = 0; p < 2; p++) {
      double t0 = now();
      if (lp_reduced_run(&ws[p], &sc[p], NULL, &sum[p], &err) != LP_OK) {
        fprintf(stderr, "links_bench: %s\n", err.msg);
        return 3;
      }
      total[p] += now() - t0;
    }
  for (int p = 0; p < 2; p++)
    printf("%-9s %10.1f us per run (%ld steps, %ld rhs), drop %.5f m\n", presets[p],
           1e6 * total[p] / repeats, sum[p].steps, sum[p].rhs_evals,
           sum[p].arrested ? sum[p].arrest_drop : sum[p].final_drop);
  printf("links / corrected: %.0f (%d repeats each, alternating)\n", total[1] / total[0], repeats);
  for (int p = 0; p < 2; p++)
    lp_reduced_workspace_free(&ws[p]);
  return 0;
}
