/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Analytic checks of the massive preset (reduced_model/reduced_massive.c),
 * each expected value from mechanics, none from the model's output:
 * - a uniform rope over a frictionless rod, no bobs: x'' = (2 g / S) x, so
 *   from rest y - y0 = x0 (cosh(k t) - 1), k = sqrt(2 g / S) (rope_exact.h);
 * - the same rope with a heavy bob on one end, mu = 0: the cosh law with the
 *   bob's mass; mu = 0.257: the capstan of the heavy, moving rope integrated
 *   exactly, y'^2 = w(y - y0) at every row (rope_exact.h);
 * - mu = 0: the string's and the bobs' energy is constant, with and without a
 *   light bob; with friction it never rises;
 * - a massive string at rest in the capstan holds up to exactly the static
 *   limit of a heavy string, T_l e^{mu_s pi} + 2 mu_s lambda r g (e^{mu_s pi} + 1)
 *   / (1 + mu_s^2), and down to its lower one, and slips just beyond;
 * - a massless string: the Atwood and capstan accelerations;
 * - heavy bob held: the free side is a physical pendulum about its tangent
 *   point, period 2 pi sqrt(I / (g B)), I = m l^2 + lambda l^3 / 3, B = m l + lambda l^2 / 2.
 * The closed forms, the runs and the checks the links preset makes too (the
 * rope's cosh law, energy, the static capstan) are reduced_check.c's.
 * Run once per integrator: `test_reduced_massive [cvode|cvode-bdf|arkode-dp]`. */
#include <stdio.h>
#include <string.h>

#include "reduced_check.h"
#include "reduced_massive.h"
#include "rope_exact.h"

static const char *const massive[] = {"reduced.preset=massive"};

static rope_exact rope_of(const lp_scenario *sc, double mu_e) {
  double S = sc->string_length;
  rope_exact p = {sc->string_mass / S,
                  sc->rod_radius,
                  sc->light_mass,
                  sc->heavy_mass,
                  sc->free_length,
                  S - sc->free_length - sc->rod_radius * M_PI,
                  mu_e,
                  sc->g,
                  0,
                  0,
                  0,
                  0};
  rope_setup(&p);
  return p;
}

/* One run of the drape (rc_drape_scenario) with the heavy bob's and the
 * friction's settings: its scenario, trajectory (the caller's to free) and
 * exact rope, mu_e = mu (the heavy side falls, or mu = 0); nonzero, after a
 * failure that says what, when the run fails. */
typedef struct rope_case {
  lp_scenario sc;
  lp_traj tr;
  rope_exact p;
} rope_case;

static int rope_run(rope_case *c, const char *heavy, const char *mu, const char *what) {
  rc_drape_scenario(&c->sc, massive, 1, heavy, mu);
  lp_run_summary sum;
  if (rc_run_or_fail(&c->sc, &c->tr, &sum, what))
    return 1;
  c->p = rope_of(&c->sc, c->sc.mu);
  return 0;
}

static void rope_no_bobs(void) {
  rope_case c;
  if (rope_run(&c, "bobs.M=0", "rod.mu=0", "rope run failed"))
    return;
  EXPECT_REL(c.p.alpha / c.p.D0, RC_G_STD * (c.p.l0 - c.p.h0) / c.sc.string_length, 1e-12,
             "rope: a = g (h1 - h2) / l_total at release");
  rc_rope_cosh(&c.sc, &c.tr, "no bobs", "the light side stays vertical", 0);
  lp_traj_free(&c.tr);
}

static void rope_with_heavy_bob(void) {
  /* mu = 0: the cosh law with the bob's mass in it. */
  rope_case c;
  if (rope_run(&c, "bobs.M=0.01", "rod.mu=0", "rope and heavy bob, mu = 0: run failed"))
    return;
  double k = sqrt(c.p.beta / c.p.D0), a = c.p.alpha / c.p.beta, worst = 0;
  for (size_t r = 0; r < c.tr.nrows; r++) {
    double t = lp_traj_at(&c.tr, r, LP_COL_T), z = lp_traj_at(&c.tr, r, LP_COL_HEAVY_Y);
    worst = fmax(worst, fabs(z - rope_cosh_rise(a, k, t)));
  }
  double z_end = lp_traj_at(&c.tr, c.tr.nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end < -0.05, "the heavy bob falls: %.4g m", z_end);
  EXPECT_NEAR(worst / fabs(z_end), 0, 1e-7,
              "rope + heavy bob, mu = 0: max |y - (alpha/beta)(cosh kt - 1)| / |y(end)|");
  lp_traj_free(&c.tr);

  /* mu = 0.257: the moving heavy string's capstan, y'^2 = w(y) exactly. */
  if (rope_run(&c, "bobs.M=0.05", "rod.mu=0.257", "rope and heavy bob, mu = 0.257: run failed"))
    return;
  double wmax = 0;
  worst = 0;
  for (size_t r = 0; r < c.tr.nrows; r++) {
    double z = lp_traj_at(&c.tr, r, LP_COL_HEAVY_Y), v = lp_traj_at(&c.tr, r, LP_COL_HEAVY_VY);
    worst = fmax(worst, fabs(v * v - rope_speed2(&c.p, z)));
    wmax = fmax(wmax, v * v);
  }
  z_end = lp_traj_at(&c.tr, c.tr.nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end < -0.05 && c.p.delta * z_end < -0.05 * c.p.D0,
         "the string's centripetal load matters here: delta z / D0 = %.3g",
         c.p.delta * z_end / c.p.D0);
  EXPECT_NEAR(worst / wmax, 0, 1e-7, "rope + heavy bob, mu = 0.257: max |y'^2 - w(y)| / max y'^2");
  EXPECT_REL(rope_time(&c.p, z_end), c.sc.t_end, 1e-6, "rope + heavy bob, mu = 0.257: t(y(end))");
  lp_traj_free(&c.tr);
}

static double energy_at(const lp_reduced_params *p, const lp_traj *tr, size_t r, const double y0) {
  int stuck_col = lp_traj_column(tr, "stuck");
  double s[LP_REDUCED_NSTATE] = {
      lp_traj_at(tr, r, LP_COL_THETA), lp_traj_at(tr, r, LP_COL_THETA_DOT),
      lp_traj_at(tr, r, LP_COL_HEAVY_Y) + y0, lp_traj_at(tr, r, LP_COL_HEAVY_VY)};
  lp_heavy_mode mode =
      lp_traj_at(tr, r, (size_t)stuck_col) > 0.5 ? LP_HEAVY_STUCK : LP_HEAVY_SLIP_DOWN;
  return lp_massive_energy(p, mode, s);
}

/* The looping release (rc_energy_scenario), with and without the light bob:
 * energy over the run. */
static void energy(const char *light, const char *mu, int conserved) {
  lp_scenario sc;
  const char *const own[] = {"reduced.preset=massive", light};
  rc_energy_scenario(&sc, own, 2, mu);
  lp_traj tr;
  lp_run_summary sum;
  if (rc_run_or_fail(&sc, &tr, &sum, "energy run failed"))
    return;
  lp_reduced_params p;
  lp_massive_params_from(&sc, &p);
  rc_energy w = {0};
  for (size_t r = 0; r < tr.nrows; r++)
    rc_energy_row(&w, energy_at(&p, &tr, r, sc.y0));
  char label[96];
  snprintf(label, sizeof label, "%s, %s", light, mu);
  rc_energy_verdict(&sc, &sum, &w, conserved, label);
  lp_traj_free(&tr);
}

static void massless_string(void) {
  const double m = 0.0039, M = 0.030732, g = RC_G_STD, e = exp(0.257 * M_PI);
  lp_scenario sc;
  lp_run_summary sum;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 5, "reduced.preset=massive", "release.theta0=0",
                "string.mass=0", "string.linear_density=0", "run.t_end=0.2");
  EXPECT_REL(rc_mean_accel(&sc, &sum), capstan_accel(g, M, m, e), 1e-6,
             "massless string: capstan, mu = 0.257, wrap pi");
  test_scenario(&sc, LP_BASE_EXPERIMENT, 7, "reduced.preset=massive", "release.theta0=0",
                "string.mass=0", "string.linear_density=0", "rod.mu=0", "rod.mu_static=0",
                "run.t_end=0.2");
  EXPECT_REL(rc_mean_accel(&sc, &sum), capstan_accel(g, M, m, 1), 1e-6,
             "massless string: Atwood, mu = 0");
}

static void pendulum(const char *light) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 10, "reduced.preset=massive", light, "string.mass=0.01",
                "reduced.heavy_fixed=true", "rod.radius=1e-12", "release.theta0=0.01",
                "run.t_end=4", "run.output_dt=0.0001", "reduced.rtol=1e-10", "reduced.atol=1e-12");
  lp_traj tr;
  lp_run_summary sum;
  if (rc_run_or_fail(&sc, &tr, &sum, "pendulum run failed"))
    return;
  double lam = sc.string_mass / sc.string_length, l = sc.free_length, m = sc.light_mass;
  double I = m * l * l + lam * l * l * l / 3, B = m * l + 0.5 * lam * l * l;
  char what[96];
  snprintf(what, sizeof what, "physical pendulum, %s: 2 pi sqrt(I / (g B))", light);
  EXPECT_REL(rc_measured_period(&tr, NULL), 2 * M_PI * sqrt(I / (sc.g * B)), 1e-4, what);
  lp_traj_free(&tr);
}

int main(int argc, char **argv) {
  int rc = rc_start("test_reduced_massive", argc > 1 ? argv[1] : NULL, LP_METHOD_CVODE);
  if (rc)
    return rc;
  rope_no_bobs();
  rope_with_heavy_bob();
  energy("bobs.m=0.0039", "rod.mu=0", 1);
  energy("bobs.m=0", "rod.mu=0", 1);
  energy("bobs.m=0.0039", "rod.mu=0.257", 0);
  rc_static_capstan(massive, 1, "");
  massless_string();
  pendulum("bobs.m=0.0039");
  pendulum("bobs.m=0");
  return rc_finish("test_reduced_massive");
}
