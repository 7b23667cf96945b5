/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs the reduced model twice through liblp and compares the runs:
 *   cc lp_example.c $(pkg-config --cflags --libs looping-pendulum) */
#include <lp/lp.h>
#include <stdio.h>

static lp_result *run(const char *preset, const char *set, lp_status *st) {
  lp_config *cfg = lp_config_build("reduced", NULL, preset, &set, 1, st);
  if (!cfg)
    return NULL;
  lp_result *r = lp_run(cfg, LP_RUN_TRAJECTORY, st);
  lp_config_free(cfg);
  return r;
}

int main(void) {
  lp_status st;
  lp_result *a = run("corrected", "bobs.M=0.05", &st);
  lp_result *b = a && st.code == LP_STATUS_OK ? run("paper", "bobs.M=0.05", &st) : NULL;
  if (!b || st.code != LP_STATUS_OK) {
    fprintf(stderr, "lp: error: %s\n", st.message);
    return st.code;
  }
  const lp_table *t = lp_result_trajectory(a);
  size_t last = lp_table_rows(t) - 1, ncols = lp_table_columns(t);
  long y = lp_table_column_index(t, "heavy_y");
  printf("liblp %s: %zu rows; heavy_y = %.9f m at t = %.3f s\n", lp_version(), last + 1,
         lp_table_data(t)[last * ncols + y], lp_table_data(t)[last * ncols]);
  fputs(lp_result_summary_text(a), stdout);
  char *report = lp_compare_json(t, lp_result_trajectory(b), "corrected", "paper", NULL, 0, &st);
  if (report)
    printf("%s\n", report);
  lp_free(report);
  lp_result_free(a);
  lp_result_free(b);
  return report ? 0 : st.code;
}
