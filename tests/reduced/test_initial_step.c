/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Dormand-Prince integrator's starting step (lp_rk_initial_step) against
 * SciPy's implementation of the same algorithm (Hairer, Norsett & Wanner,
 * Solving ODEs I, II.4): tests/fixtures/initial_step_scipy.py ->
 * initial_step_scipy.csv, on problems defined here exactly as there. The
 * published script's equations come from our paper-code right-hand side,
 * so a difference in either shows up as a different step. */
#include <stdio.h>
#include <string.h>

#include "integrator.h"
#include "reduced_check.h"
#include "reduced_eq21.h"
#include "traj.h"

static int decay(double t, const double *y, double *dy, void *u) {
  (void)t, (void)u;
  dy[0] = -y[0];
  return 0;
}

static int oscillator(double t, const double *y, double *dy, void *u) {
  (void)t, (void)u;
  double w = 2 * M_PI;
  dy[0] = y[1];
  dy[1] = -w * w * y[0];
  return 0;
}

static int published(double t, const double *y, double *dy, void *u) {
  (void)t;
  return lp_reduced_rhs(u, LP_HEAVY_SLIP_DOWN, y, dy);
}

static int at_rest(double t, const double *y, double *dy, void *u) {
  (void)t, (void)y, (void)u;
  dy[0] = dy[1] = 0;
  return 0;
}

static int cosine(double t, const double *y, double *dy, void *u) {
  (void)y, (void)u;
  dy[0] = cos(t);
  return 0;
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : "tests/fixtures/initial_step_scipy.csv";
  const char *cols[] = {"problem", "rtol", "atol", "order", "h"};
  lp_traj fx;
  if (rc_read_fixture(&fx, path, cols, 5))
    return 1;
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_SCRIPT, 0);
  lp_reduced_params script;
  lp_reduced_params_from(&sc, &script);
  struct {
    lp_ode_rhs rhs;
    void *user;
    int n;
    double y0[4];
  } problems[] = {
      {decay, NULL, 1, {1.0}},
      {oscillator, NULL, 2, {1.0, 0.0}},
      {published, &script, 4, {M_PI / 2, 0.0, 0.0, 0.0}},
      {at_rest, NULL, 2, {0.5, -2.0}},
      {cosine, NULL, 1, {0.0}},
  };
  EXPECT(fx.nrows == 15, "fixture has %zu rows, want 15", fx.nrows);
  for (size_t r = 0; r < fx.nrows; r++) {
    int k = (int)lp_traj_at(&fx, r, 0);
    if (k < 1 || k > 5) {
      EXPECT(0, "row %zu: unknown problem %d", r + 1, k);
      continue;
    }
    double f0[4], h = -1;
    int rc = problems[k - 1].rhs(0, problems[k - 1].y0, f0, problems[k - 1].user);
    rc = rc ? rc
            : lp_rk_initial_step(problems[k - 1].rhs, problems[k - 1].user, problems[k - 1].n, 0,
                                 problems[k - 1].y0, f0, lp_traj_at(&fx, r, 1),
                                 lp_traj_at(&fx, r, 2), NULL, (int)lp_traj_at(&fx, r, 3), &h);
    EXPECT(rc == 0, "row %zu: rhs failed", r + 1);
    char what[96];
    snprintf(what, sizeof what, "problem %d rtol %g atol %g: h0 [s]", k, lp_traj_at(&fx, r, 1),
             lp_traj_at(&fx, r, 2));
    EXPECT_REL(h, lp_traj_at(&fx, r, 4), 1e-9, what);
  }
  lp_traj_free(&fx);
  return test_finish("test_initial_step");
}
