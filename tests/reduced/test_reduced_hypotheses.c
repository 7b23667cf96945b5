/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced model's counterparts of the chain's hypothesis switches, against
 * analytic cases:
 *   air.drag, heavy side: the Atwood drape at mu = 0 with a massless string
 *     and quadratic drag on both bobs falls as y(t) = -(v_t^2 / g') ln cosh(g' t
 *     / v_t), g' = (M - m) g / (M + m), v_t = sqrt((M - m) g / k), k the sum of
 *     the bobs' (1/2) rho Cd pi r^2 (the light bob's drag acts along the string);
 *   air.drag, light side: the pendulum (heavy bob held, a rod too thin to wind
 *     on) loses exactly the drag's work, the integral of k_L |v|^3;
 *   string.thick_wrap: the free side leaves the wrap at r + r_s (2k + 1) on turn
 *     k, so the light bob stands sqrt(l^2 + r_k^2) from the rod's axis, and the
 *     free length shortens at that radius times theta_dot;
 *   both switches off: the corrected run is unchanged (cmp in the CLI suite).
 * Usage: test_reduced_hypotheses cvode|arkode-dp */
#include <string.h>

#include "drag.h"
#include "reduced_model.h"
#include "test_util.h"
#include "thick_wrap.h"

static lp_reduced_workspace ws;
static const char *method;  /* the integrator's name, argv[1] or cvode */
static char method_set[64]; /* "reduced.method=<method>" */

static void run(lp_scenario *sc, lp_traj *tr, lp_run_summary *sum) {
  lp_error err;
  lp_error_clear(&err);
  if (lp_reduced_traj_init(tr, &err) || lp_reduced_run(&ws, sc, tr, sum, &err)) {
    fprintf(stderr, "run failed: %s\n", err.msg);
    exit(2);
  }
}

static void drag_atwood(void) {
  lp_scenario sc;
  /* air 200 kg/m^3 so that the drag matters within 0.3 s (v_t = 2.3 m/s) */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 10, method_set, "release.theta0=0", "rod.mu=0",
                "rod.mu_static=0", "string.mass=0", "string.linear_density=0", "air.drag=true",
                "air.density=200", "run.t_end=0.3", "reduced.rtol=1e-10");
  sc.reduced.atol = 1e-12;
  double rl = lp_bob_radius(sc.light_mass, sc.light_radius, sc.bob_density);
  double rh = lp_bob_radius(sc.heavy_mass, sc.heavy_radius, sc.bob_density);
  double k = lp_drag_sphere_k(sc.air_density, sc.bob_cd, rl) +
             lp_drag_sphere_k(sc.air_density, sc.bob_cd, rh);
  double M = sc.heavy_mass, mm = sc.light_mass, g = sc.g;
  double gp = (M - mm) * g / (M + mm), vt = sqrt((M - mm) * g / k);
  lp_traj tr = {0};
  lp_run_summary sum;
  run(&sc, &tr, &sum);
  printf("drag Atwood (%s): v_t = %.4f m/s, g' = %.4f m/s^2\n", method, vt, gp);
  for (double t = 0.05; t < 0.301; t += 0.05) {
    size_t r = (size_t)lround(t / sc.output_dt);
    double tt = lp_traj_at(&tr, r, LP_COL_T);
    double want = -(vt * vt / gp) * log(cosh(gp * tt / vt));
    char what[96];
    snprintf(what, sizeof what, "heavy_y at t = %.2f s (ln cosh law)", tt);
    EXPECT_REL(lp_traj_at(&tr, r, LP_COL_HEAVY_Y), want, 1e-6, what);
    snprintf(what, sizeof what, "heavy_vy at t = %.2f s (tanh law)", tt);
    EXPECT_REL(lp_traj_at(&tr, r, LP_COL_HEAVY_VY), -vt * tanh(gp * tt / vt), 1e-6, what);
  }
  /* the same run without drag misses the law by far: the test sees the drag */
  double with = lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y);
  lp_traj_free(&tr);
  sc.air_drag = 0;
  run(&sc, &tr, &sum);
  EXPECT(fabs(lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y) / with - 1) > 0.05,
         "drag off must differ from drag on by more than 5%%");
  lp_traj_free(&tr);
}

static void drag_pendulum(void) {
  lp_scenario sc;
  /* heavy bob held, a 1 um rod (the free length stays 0.5 m to 1e-5), a
   * massless string: the light bob swings from the horizontal */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 10, method_set, "reduced.heavy_fixed=true",
                "rod.radius=1e-6", "string.mass=0", "string.linear_density=0", "air.drag=true",
                "air.density=20", "run.t_end=0.6", "run.output_dt=1e-4", "reduced.rtol=1e-11");
  sc.reduced.atol = 1e-13;
  double kl = lp_drag_sphere_k(sc.air_density, sc.bob_cd,
                               lp_bob_radius(sc.light_mass, sc.light_radius, sc.bob_density));
  lp_traj tr = {0};
  lp_run_summary sum;
  run(&sc, &tr, &sum);
  double mm = sc.light_mass, g = sc.g, work = 0, e0 = 0, e1 = 0, prev_p = 0;
  for (size_t r = 0; r < tr.nrows; r++) {
    double l = lp_traj_at(&tr, r, LP_COL_FREE_LENGTH), w = lp_traj_at(&tr, r, LP_COL_THETA_DOT);
    double th = lp_traj_at(&tr, r, LP_COL_THETA), v = l * w;
    double e = 0.5 * mm * v * v - mm * g * l * cos(th);
    double power = kl * fabs(v) * v * v;
    if (r == 0)
      e0 = e;
    else /* Simpson would be better; trapezoid at 0.1 ms is 1e-7 here */
      work += 0.5 * (power + prev_p) *
              (lp_traj_at(&tr, r, LP_COL_T) - lp_traj_at(&tr, r - 1, LP_COL_T));
    prev_p = power;
    e1 = e;
  }
  printf("drag pendulum (%s): energy lost %.6g J, drag work %.6g J\n", method, e0 - e1, work);
  EXPECT_REL(e0 - e1, work, 1e-4, "energy lost = integral of k_L |v|^3");
  EXPECT(work > 0.05 * fabs(e0), "the drag must matter (%.3g J of %.3g)", work, fabs(e0));
  lp_traj_free(&tr);
}

static void thick_wrap(void) {
  lp_scenario sc;
  /* heavy bob held, no gravity, the light bob thrown round the rod: it winds
   * more than three turns (wrap pi/2 to beyond 7 pi) */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 9, method_set, "reduced.heavy_fixed=true", "run.g=0",
                "string.thick_wrap=true", "string.radius=0.0005", "release.theta_dot0=20",
                "run.t_end=1.2", "run.output_dt=2e-4", "reduced.rtol=1e-10");
  sc.reduced.atol = 1e-12;
  const double r = sc.rod_radius, rs = sc.string_radius;
  for (int k = 0; k < 4; k++) {
    char what[96];
    snprintf(what, sizeof what, "layer of turn %d (phi = %d pi + pi/2)", k, 2 * k);
    EXPECT(lp_wrap_layer(2 * M_PI * k + M_PI / 2) == k, "%s", what);
    snprintf(what, sizeof what, "wound radius of turn %d: r + r_s (2k + 1)", k);
    EXPECT_REL(lp_wrap_layer_radius(r, rs, k), r + rs * (2 * k + 1), 1e-15, what);
  }
  lp_traj tr = {0};
  lp_run_summary sum;
  run(&sc, &tr, &sum);
  printf("thick wrap (%s): wound to %.3f rad (%.2f turns), free length %.4f m\n", method,
         sum.max_wrap, sum.max_wrap / (2 * M_PI), sum.min_free_length);
  EXPECT(sum.max_wrap > 7 * M_PI, "the run must wind past turn 3 (got %.3f rad)", sum.max_wrap);
  double worst_dist = 0, worst_rate = 0;
  int checked[4] = {0};
  for (size_t i = 1; i + 1 < tr.nrows; i++) {
    double sigma = lp_traj_at(&tr, i, LP_COL_WRAP_ANGLE),
           l = lp_traj_at(&tr, i, LP_COL_FREE_LENGTH);
    int k = (int)floor(sigma / (2 * M_PI));
    double frac = sigma / (2 * M_PI) - k;
    if (k > 3 || frac < 0.05 || frac > 0.95)
      continue; /* away from a layer's edge */
    checked[k]++;
    double rk = r + rs * (2 * k + 1);
    double x = lp_traj_at(&tr, i, LP_COL_LIGHT_X), y = lp_traj_at(&tr, i, LP_COL_LIGHT_Y);
    worst_dist = fmax(worst_dist, fabs(hypot(x, y) - hypot(l, rk)));
    double dl =
        (lp_traj_at(&tr, i + 1, LP_COL_FREE_LENGTH) - lp_traj_at(&tr, i - 1, LP_COL_FREE_LENGTH)) /
        (lp_traj_at(&tr, i + 1, LP_COL_T) - lp_traj_at(&tr, i - 1, LP_COL_T));
    double rate = -rk * lp_traj_at(&tr, i, LP_COL_THETA_DOT);
    worst_rate = fmax(worst_rate, fabs(dl - rate) / fabs(rate));
  }
  EXPECT(checked[0] && checked[1] && checked[2] && checked[3], "rows on every layer 0-3");
  EXPECT_NEAR(worst_dist, 0, 1e-12, "light bob's distance from the axis - sqrt(l^2 + r_k^2), m");
  EXPECT_NEAR(worst_rate, 0, 1e-5, "relative dl/dt - (-r_k theta_dot)");
  lp_traj_free(&tr);
}

int main(int argc, char **argv) {
  method = argc > 1 ? argv[1] : "cvode";
  snprintf(method_set, sizeof method_set, "reduced.method=%s", method);
  lp_error err;
  lp_error_clear(&err);
  if (lp_reduced_workspace_init(&ws, &err) != 0)
    return 2;
  drag_atwood();
  drag_pendulum();
  thick_wrap();
  lp_reduced_workspace_free(&ws);
  return test_finish("reduced.hypotheses");
}
