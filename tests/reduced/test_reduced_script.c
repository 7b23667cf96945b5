/* SPDX-License-Identifier: GPL-3.0-or-later */
/* paper-code reproduces an independent integration of the published script:
 * GNU Octave's ode45 on our own transcription of its equations
 * (tests/fixtures/paper_code_octave.m -> paper_code_octave.csv), over eight
 * parameter sets varying mass ratio, mu, rod radius, theta0 and t_end. */
#include <stdio.h>
#include <string.h>

#include "reduced_check.h"
#include "reduced_model.h"

static void run_case(const lp_traj *fx, size_t row, const char *method) {
  char sets[6][96];
  int col_ratio = lp_traj_column(fx, "mass_ratio"), col_mu = lp_traj_column(fx, "mu"),
      col_r = lp_traj_column(fx, "rod_radius"), col_th = lp_traj_column(fx, "theta0"),
      col_t = lp_traj_column(fx, "t_end");
  snprintf(sets[0], sizeof sets[0], "bobs.M=%.12g",
           0.0039 * lp_traj_at(fx, row, (size_t)col_ratio));
  snprintf(sets[1], sizeof sets[1], "rod.mu=%.12g", lp_traj_at(fx, row, (size_t)col_mu));
  snprintf(sets[2], sizeof sets[2], "rod.radius=%.12g", lp_traj_at(fx, row, (size_t)col_r));
  snprintf(sets[3], sizeof sets[3], "release.theta0=%.12g", lp_traj_at(fx, row, (size_t)col_th));
  snprintf(sets[4], sizeof sets[4], "run.t_end=%.12g", lp_traj_at(fx, row, (size_t)col_t));
  snprintf(sets[5], sizeof sets[5], "reduced.method=%s", method);
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_SCRIPT, 6, sets[0], sets[1], sets[2], sets[3], sets[4], sets[5]);
  lp_error err;
  lp_error_clear(&err);
  lp_reduced_workspace ws;
  lp_traj tr;
  lp_run_summary sum;
  if (lp_reduced_workspace_init(&ws, &err) || lp_reduced_traj_init(&tr, &err) ||
      lp_reduced_run(&ws, &sc, &tr, &sum, &err)) {
    EXPECT(0, "case %zu (%s) failed: %s", row + 1, method, err.msg);
    return;
  }
  double t_end = lp_traj_at(&tr, tr.nrows - 1, LP_COL_T);
  EXPECT(fabs(t_end - sc.t_end) < 1e-12, "last row at t = %g, want %g", t_end, sc.t_end);
  char what[96];
  snprintf(what, sizeof what, "case %zu %s heavy_y(t_end) [m]", row + 1, method);
  EXPECT_NEAR(lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y),
              lp_traj_at(fx, row, (size_t)lp_traj_column(fx, "heavy_y_end")), 1e-5, what);
  snprintf(what, sizeof what, "case %zu %s theta(t_end) [rad]", row + 1, method);
  EXPECT_NEAR(lp_traj_at(&tr, tr.nrows - 1, LP_COL_THETA),
              lp_traj_at(fx, row, (size_t)lp_traj_column(fx, "theta_end")), 1e-4, what);
  lp_traj_free(&tr);
  lp_reduced_workspace_free(&ws);
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : "tests/fixtures/paper_code_octave.csv";
  const char *cols[] = {"mass_ratio", "mu",          "rod_radius", "theta0",
                        "t_end",      "heavy_y_end", "theta_end"};
  lp_traj fx;
  if (rc_read_fixture(&fx, path, cols, 7))
    return 1;
  EXPECT(fx.nrows >= 6, "fixture has %zu parameter sets, want at least 6", fx.nrows);
  for (size_t r = 0; r < fx.nrows; r++) {
    run_case(&fx, r, "cvode");
    run_case(&fx, r, "arkode-dp");
  }
  lp_traj_free(&fx);
  return test_finish("test_reduced_script");
}
