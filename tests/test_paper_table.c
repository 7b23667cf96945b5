/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The published simulation column against the printed script. Expected values:
 * the report's table (reference/paper_table.csv) and GNU Octave's ode45 on our
 * transcription of the script (tests/fixtures/paper_table_octave.csv).
 * Finding pinned here: the script reproduces the 12.92 and 29.03 rows to
 * 0.5%, not the 7.88 (-5.9%) and 18.16 (+18%) rows; an independent solver
 * agrees with us on all four, so the mismatch is in the report. */
#include <string.h>

#include "reduced_model.h"
#include "test_util.h"

static lp_reduced_workspace ws;
static const char *method = "arkode-dp"; /* argv[3]: the integrator, the default if absent */

static double col(const lp_traj *t, size_t r, const char *name) {
  return lp_traj_at(t, r, (size_t)lp_traj_column(t, name));
}

static void script_run(double ratio, double t_end, lp_run_summary *sum) {
  char m[64], t[64], how[64];
  snprintf(m, sizeof m, "bobs.M=%.12g", ratio * 0.0039);
  snprintf(t, sizeof t, "run.t_end=%.12g", t_end);
  snprintf(how, sizeof how, "reduced.method=%s", method);
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_SCRIPT, 3, m, t, how);
  lp_error err;
  lp_error_clear(&err);
  if (lp_reduced_run(&ws, &sc, NULL, sum, &err))
    EXPECT(0, "M/m %g: %s", ratio, err.msg);
}

int main(int argc, char **argv) {
  if (argc < 3)
    return 2;
  if (argc > 3)
    method = argv[3];
  printf("method %s\n", method);
  lp_error err;
  lp_error_clear(&err);
  const char *tcols[] = {"mass_ratio", "published_simulation", "published_time_span"};
  const char *ocols[] = {"mass_ratio", "t_end", "heavy_y_end", "min_free_length"};
  lp_traj table, octave;
  if (lp_table_read_csv(&table, argv[1], tcols, 3, NULL, &err) ||
      lp_table_read_csv(&octave, argv[2], ocols, 4, NULL, &err) ||
      lp_reduced_workspace_init(&ws, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  const double reproduced[] = {12.92, 29.03}, not_reproduced[] = {7.88, 18.16};
  const double pinned_deviation[] = {-5.93, +18.04}; /* percent, see results/paper/ */
  for (size_t r = 0; r < table.nrows; r++) {
    double ratio = col(&table, r, "mass_ratio"), pub = col(&table, r, "published_simulation");
    double span = col(&table, r, "published_time_span");
    lp_run_summary sum;
    script_run(ratio, span, &sum);
    for (size_t o = 0; o < octave.nrows; o++) {
      if (col(&octave, o, "mass_ratio") == ratio && col(&octave, o, "t_end") == span) {
        char what[96];
        snprintf(what, sizeof what, "M/m %.2f drop at %.2f s vs Octave ode45 [m]", ratio, span);
        EXPECT_NEAR(sum.final_drop, -col(&octave, o, "heavy_y_end"), 1e-5, what);
        if (ratio > 18) {
          /* Exact minimum (root) below ode45's sampled one, both within 9.5 mm. */
          EXPECT(sum.min_free_length <= col(&octave, o, "min_free_length") + 1e-7 &&
                     sum.min_free_length > 0.009 && sum.min_free_length < 0.0095,
                 "M/m %.2f min free length %.9f m (Octave sampled %.9f)", ratio,
                 sum.min_free_length, col(&octave, o, "min_free_length"));
        }
      }
    }
    double dev = 100 * (sum.final_drop / pub - 1);
    for (int k = 0; k < 2; k++) {
      char what[96];
      if (ratio == reproduced[k]) {
        snprintf(what, sizeof what, "M/m %.2f reproduces the published %.3f m", ratio, pub);
        EXPECT_REL(sum.final_drop, pub, 0.005, what);
      }
      if (ratio == not_reproduced[k]) {
        snprintf(what, sizeof what, "M/m %.2f deviates from the published %.3f m [%%]", ratio, pub);
        EXPECT_NEAR(dev, pinned_deviation[k], 0.05, what);
        EXPECT(fabs(dev) > 0.5, "M/m %.2f should not reproduce (%.2f%%)", ratio, dev);
      }
    }
  }
  /* The published 7.88 value is the script's drop at 0.31 s, not 0.30 s. */
  lp_run_summary sum;
  script_run(7.88, 0.31, &sum);
  EXPECT_REL(sum.final_drop, 0.297, 0.005, "M/m 7.88 at 0.31 s vs the published 0.297 m");
  lp_traj_free(&table);
  lp_traj_free(&octave);
  lp_reduced_workspace_free(&ws);
  return test_finish("test_paper_table");
}
