/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Analytic limits of the reduced model, each expected value from mechanics:
 * - g = 0: eq. 6 conserves l^2 theta_dot while l changes;
 * - heavy bob held, r -> 0: a physical pendulum (rod-like string Ms + point m),
 *   small-amplitude period 2 pi sqrt(I / (m_eff g l)) and the large-amplitude
 *   period from the complete elliptic integral;
 * - corrected from theta0 = 0 (wrap pi): Atwood g (M - m)/(M + m) at mu = 0 and
 *   the capstan g (M - m e^{mu pi})/(M + m e^{mu pi}) at mu > 0;
 * - the holding ratio e^{mu_static pi} is the exact boundary of stick and slip.
 * Run once per integrator: `test_reduced_analytic [cvode|cvode-bdf|arkode-dp]`. */
#include <stdio.h>
#include <string.h>

#include "reduced_check.h"
#include "reduced_eq21.h"

static void angular_momentum_at_zero_g(void) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_SCRIPT, 8, "reduced.preset=paper", "run.g=0", "rod.radius=0.003",
                "release.theta0=0.3", "release.theta_dot0=20", "release.y_dot0=-0.2",
                "run.t_end=0.5", "run.output_dt=0.001");
  lp_traj tr;
  lp_run_summary sum;
  if (rc_run_or_fail(&sc, &tr, &sum, "g = 0 run failed"))
    return;
  double h0 = 0, worst = 0, lmin = INFINITY, lmax = 0;
  for (size_t r = 0; r < tr.nrows; r++) {
    double l = lp_traj_at(&tr, r, LP_COL_FREE_LENGTH);
    double h = l * l * lp_traj_at(&tr, r, LP_COL_THETA_DOT);
    if (r == 0)
      h0 = h;
    worst = fmax(worst, fabs(h / h0 - 1));
    lmin = fmin(lmin, l);
    lmax = fmax(lmax, l);
  }
  EXPECT(lmax / lmin > 1.2, "free length should change by > 20%% (%.4g..%.4g m)", lmin, lmax);
  EXPECT_NEAR(worst, 0, 1e-6, "g = 0: max |l^2 theta_dot / h0 - 1|");
  lp_traj_free(&tr);
}

/* K(k) = pi / (2 AGM(1, sqrt(1 - k^2))). */
static double elliptic_k(double k) {
  double a = 1, b = sqrt(1 - k * k);
  for (int i = 0; i < 40; i++) {
    double an = 0.5 * (a + b);
    b = sqrt(a * b);
    a = an;
  }
  return M_PI / (2 * a);
}

static void pendulum(double theta0, int large) {
  const double m = 0.0039, Ms = 0.0004, l = 0.5, g = 9.80665;
  /* Physical pendulum: point bob m at l plus a uniform string of mass Ms. */
  double inertia = m * l * l + Ms * l * l / 3;
  double torque_per_sin = (m + Ms / 2) * g * l;
  double omega0 = sqrt(torque_per_sin / inertia);
  double period_small = 2 * M_PI / omega0;
  double period = large ? 4 * elliptic_k(sin(theta0 / 2)) / omega0 : period_small;
  char th[64], tend[64];
  snprintf(th, sizeof th, "release.theta0=%.12g", theta0);
  snprintf(tend, sizeof tend, "run.t_end=%.12g", 4.2 * period);
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 7, "reduced.heavy_fixed=true", "rod.radius=1e-12", th,
                tend, "run.output_dt=0.0001", "reduced.rtol=1e-10", "reduced.atol=1e-12");
  lp_traj tr;
  lp_run_summary sum;
  if (rc_run_or_fail(&sc, &tr, &sum, "pendulum run failed"))
    return;
  int n;
  double got = rc_measured_period(&tr, &n);
  EXPECT(n >= 4, "pendulum crossed zero %d times", n);
  EXPECT_REL(got, period, 1e-3,
             large ? "pendulum period, theta0 = 2 rad (elliptic K)" : "pendulum period, small");
  lp_traj_free(&tr);
}

static void atwood_and_capstan(void) {
  const double m = 0.0039, M = 0.030732, g = 9.80665;
  lp_scenario sc;
  lp_run_summary sum;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 6, "release.theta0=0", "rod.mu=0", "rod.mu_static=0",
                "string.mass=0", "string.linear_density=0", "run.t_end=0.2");
  EXPECT_REL(rc_mean_accel(&sc, &sum), capstan_accel(g, M, m, 1), 1e-6, "Atwood, mu = 0");

  const double mu = 0.257, e = exp(mu * M_PI);
  test_scenario(&sc, LP_BASE_EXPERIMENT, 4, "release.theta0=0", "string.mass=0",
                "string.linear_density=0", "run.t_end=0.2");
  EXPECT_REL(rc_mean_accel(&sc, &sum), capstan_accel(g, M, m, e), 1e-6,
             "capstan, mu = 0.257, wrap pi");
}

static void holding_boundary(void) {
  const double m = 0.0039, g = 9.80665, mu_s = 0.3, mu = 0.257;
  const double ratio = exp(mu_s * M_PI); /* the static capstan's holding ratio */
  for (int side = -1; side <= 1; side += 2) {
    double M = m * ratio * (1 + side * 1e-9);
    char mset[64];
    snprintf(mset, sizeof mset, "bobs.M=%.17g", M);
    lp_scenario sc;
    lp_run_summary sum;
    test_scenario(&sc, LP_BASE_EXPERIMENT, 6, "release.theta0=0", "string.mass=0",
                  "string.linear_density=0", "rod.mu_static=0.3", mset, "run.t_end=0.5");
    double a = rc_mean_accel(&sc, &sum);
    if (side < 0) {
      EXPECT(sum.final_drop == 0, "M/m = e^{mu_s pi}(1 - 1e-9) must hold: drop %.3g m",
             sum.final_drop);
      printf("ok   held just below the holding ratio: drop %g m\n", sum.final_drop);
    } else {
      double e = exp(mu * M_PI);
      EXPECT_REL(a, capstan_accel(g, M, m, e), 1e-6,
                 "just above the holding ratio: kinetic capstan");
    }
  }
  /* The printed model has no sticking: below the ratio it flings the heavy bob up. */
  lp_scenario sc;
  lp_run_summary sum;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 6, "reduced.preset=paper", "release.theta0=0",
                "string.mass=0", "string.linear_density=0", "bobs.M=0.005", "run.t_end=0.1");
  rc_run(&sc, NULL, &sum);
  EXPECT(sum.final_drop < 0, "paper preset below the holding ratio: the heavy bob rises (%.4g)",
         sum.final_drop);
}

/* Eq. 18 with eq. 21 in it, for a massless string: T_light = M (T_static + m g)
 * / (M + m e^{mu sigma}). At a wrap where m e^{mu sigma} is 1e17 times M the
 * difference T_static - m a cancels to rounding; the tension must keep the
 * closed form (an exact 0 there stalled SUNDIALS' rootfinding). */
static void light_tension_at_large_wrap(void) {
  const char *presets[] = {"reduced.preset=paper", "reduced.preset=corrected"};
  for (int k = 0; k < 2; k++) {
    lp_scenario sc;
    test_scenario(&sc, LP_BASE_EXPERIMENT, 4, presets[k], "string.mass=0",
                  "string.linear_density=0", "rod.mu=1");
    lp_reduced_params p;
    lp_reduced_params_from(&sc, &p);
    double sigma = 45, theta = sigma - M_PI;
    double state[LP_REDUCED_NSTATE] = {theta, 3.0, 0.0, 0.0};
    double t_static = lp_static_light_tension(&p, state), t_light;
    lp_heavy_accel(&p, LP_HEAVY_SLIP_DOWN, state, &t_light, NULL);
    double e = exp(p.mu * sigma);
    char what[96];
    snprintf(what, sizeof what, "%s: T_light at sigma = 45, m e^{mu sigma} / M = %.1e",
             presets[k] + 15, p.m * e / p.M);
    EXPECT_REL(t_light, p.M * (t_static + p.m * p.g) / (p.M + p.m * e), 1e-12, what);
  }
}

static void mu_zero_printed_is_an_error(void) {
  lp_scenario sc;
  lp_run_summary sum;
  test_scenario(&sc, LP_BASE_SCRIPT, 1, "rod.mu=0");
  lp_error err;
  lp_error_clear(&err);
  int rc = lp_reduced_run(&rc_ws, &sc, NULL, &sum, &err);
  EXPECT(rc == 3 && strstr(err.msg, "0/0"), "printed eq. 21 at mu = 0: rc %d, '%s'", rc, err.msg);
}

int main(int argc, char **argv) {
  int rc = rc_start("test_reduced_analytic", argc > 1 ? argv[1] : NULL, LP_METHOD_CVODE);
  if (rc)
    return rc;
  angular_momentum_at_zero_g();
  pendulum(0.01, 0);
  pendulum(2.0, 1);
  atwood_and_capstan();
  holding_boundary();
  light_tension_at_large_wrap();
  mu_zero_printed_is_an_error();
  return rc_finish("test_reduced_analytic");
}
