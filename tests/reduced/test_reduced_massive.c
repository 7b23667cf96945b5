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
 * Run once per integrator: `test_reduced_massive [cvode|cvode-bdf|arkode-dp]`. */
#include <stdio.h>
#include <string.h>

#include "reduced_massive.h"
#include "reduced_model.h"
#include "rope_exact.h"
#include "test_util.h"

static lp_reduced_workspace ws;
static lp_method method = LP_METHOD_CVODE;
static const double g_std = 9.80665;

static int run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum) {
  lp_error err;
  lp_error_clear(&err);
  if (tr && lp_reduced_traj_init(tr, &err))
    return -1;
  lp_scenario with_method = *sc;
  with_method.reduced.method = method;
  int rc = lp_reduced_run(&ws, &with_method, tr, sum, &err);
  if (rc)
    fprintf(stderr, "run failed: %s\n", err.msg);
  return rc;
}

/* The Atwood drape of a 0.67 m rope: the light side 0.4 m, the heavy side
 * the rest past a half-turn on the 3 mm rod. */
#define ROPE_SETS                                                                                  \
  "reduced.preset=massive", "release.theta0=0", "release.free_length=0.4", "run.output_dt=0.002",  \
      "reduced.rtol=1e-10", "reduced.atol=1e-12"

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

static void rope_no_bobs(void) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 12, ROPE_SETS, "bobs.m=0", "bobs.M=0", "rod.mu=0",
                "rod.mu_static=0", "string.mass=0.02", "run.t_end=0.3");
  lp_traj tr;
  lp_run_summary sum;
  if (run(&sc, &tr, &sum)) {
    EXPECT(0, "rope run failed");
    return;
  }
  rope_exact p = rope_of(&sc, 0);
  double S = sc.string_length, x0 = 0.5 * (p.l0 - p.h0), k = sqrt(2 * g_std / S);
  EXPECT_REL(p.alpha / p.D0, g_std * (p.l0 - p.h0) / S, 1e-12,
             "rope: a = g (h1 - h2) / l_total at release");
  double worst = 0, theta_max = 0;
  for (size_t r = 0; r < tr.nrows; r++) {
    double t = lp_traj_at(&tr, r, LP_COL_T), z = lp_traj_at(&tr, r, LP_COL_HEAVY_Y);
    worst = fmax(worst, fabs(z - x0 * (cosh(k * t) - 1)));
    theta_max = fmax(theta_max, fabs(lp_traj_at(&tr, r, LP_COL_THETA)));
  }
  double z_end = lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end > 0.1, "the longer light side pulls the rope over: heavy end rose %.4g m", z_end);
  EXPECT_NEAR(worst / z_end, 0, 1e-7, "rope, no bobs: max |y - x0 (cosh kt - 1)| / y(end)");
  EXPECT_NEAR(theta_max, 0, 1e-12, "rope, no bobs: the light side stays vertical");
  lp_traj_free(&tr);
}

static void rope_with_heavy_bob(void) {
  /* mu = 0: the cosh law with the bob's mass in it. */
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 12, ROPE_SETS, "bobs.m=0", "bobs.M=0.01", "rod.mu=0",
                "rod.mu_static=0", "string.mass=0.02", "run.t_end=0.3");
  lp_traj tr;
  lp_run_summary sum;
  if (run(&sc, &tr, &sum)) {
    EXPECT(0, "rope and heavy bob, mu = 0: run failed");
    return;
  }
  rope_exact p = rope_of(&sc, 0);
  double k = sqrt(p.beta / p.D0), c = p.alpha / p.beta, worst = 0;
  for (size_t r = 0; r < tr.nrows; r++) {
    double t = lp_traj_at(&tr, r, LP_COL_T), z = lp_traj_at(&tr, r, LP_COL_HEAVY_Y);
    worst = fmax(worst, fabs(z - c * (cosh(k * t) - 1)));
  }
  double z_end = lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end < -0.05, "the heavy bob falls: %.4g m", z_end);
  EXPECT_NEAR(worst / fabs(z_end), 0, 1e-7,
              "rope + heavy bob, mu = 0: max |y - (alpha/beta)(cosh kt - 1)| / |y(end)|");
  lp_traj_free(&tr);

  /* mu = 0.257: the moving heavy string's capstan, y'^2 = w(y) exactly. */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 12, ROPE_SETS, "bobs.m=0", "bobs.M=0.05", "rod.mu=0.257",
                "rod.mu_static=0.257", "string.mass=0.02", "run.t_end=0.3");
  if (run(&sc, &tr, &sum)) {
    EXPECT(0, "rope and heavy bob, mu = 0.257: run failed");
    return;
  }
  p = rope_of(&sc, 0.257);
  double wmax = 0;
  worst = 0;
  for (size_t r = 0; r < tr.nrows; r++) {
    double z = lp_traj_at(&tr, r, LP_COL_HEAVY_Y), v = lp_traj_at(&tr, r, LP_COL_HEAVY_VY);
    worst = fmax(worst, fabs(v * v - rope_speed2(&p, z)));
    wmax = fmax(wmax, v * v);
  }
  z_end = lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end < -0.05 && p.delta * z_end < -0.05 * p.D0,
         "the string's centripetal load matters here: delta z / D0 = %.3g", p.delta * z_end / p.D0);
  EXPECT_NEAR(worst / wmax, 0, 1e-7, "rope + heavy bob, mu = 0.257: max |y'^2 - w(y)| / max y'^2");
  EXPECT_REL(rope_time(&p, z_end), sc.t_end, 1e-6, "rope + heavy bob, mu = 0.257: t(y(end))");
  lp_traj_free(&tr);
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

/* The looping release with a string 2.6 times the light bob (and without the
 * bob): energy over the run. */
static void energy(const char *light, const char *mu, int conserved) {
  lp_scenario sc;
  char mus[64];
  snprintf(mus, sizeof mus, "rod.mu_static=%s", mu + 7);
  test_scenario(&sc, LP_BASE_EXPERIMENT, 9, "reduced.preset=massive", light, "bobs.M=0.02",
                "string.mass=0.01", mu, mus, "run.t_end=0.3", "reduced.rtol=1e-10",
                "reduced.atol=1e-12");
  lp_traj tr;
  lp_run_summary sum;
  if (run(&sc, &tr, &sum)) {
    EXPECT(0, "energy run failed");
    return;
  }
  lp_reduced_params p;
  lp_massive_params_from(&sc, &p);
  double e0 = energy_at(&p, &tr, 0, sc.y0), worst = 0, rise = 0, prev = e0;
  double scale = (sc.heavy_mass + sc.light_mass + sc.string_mass) * sc.g * sc.free_length;
  for (size_t r = 1; r < tr.nrows; r++) {
    double e = energy_at(&p, &tr, r, sc.y0);
    worst = fmax(worst, fabs(e - e0));
    rise = fmax(rise, e - prev);
    prev = e;
  }
  char what[128];
  EXPECT(sum.max_wrap - lp_release_wrap(&sc) > 1 && sum.max_drop > 0.05,
         "the string should wind on and the heavy bob fall (wrap +%.3g rad, drop %.3g m)",
         sum.max_wrap - lp_release_wrap(&sc), sum.max_drop);
  if (conserved) {
    snprintf(what, sizeof what, "%s, %s: max |E - E0| / ((M + m + Ms) g L)", light, mu);
    EXPECT_NEAR(worst / scale, 0, 1e-7, what);
  } else {
    snprintf(what, sizeof what, "%s, %s: energy lost / ((M + m + Ms) g L)", light, mu);
    EXPECT((e0 - prev) / scale > 1e-3, "%s should be > 1e-3: %.3g", what, (e0 - prev) / scale);
    snprintf(what, sizeof what, "%s, %s: largest rise of E between rows / scale", light, mu);
    EXPECT_NEAR(fmax(rise, 0) / scale, 0, 1e-7, what);
  }
  lp_traj_free(&tr);
}

/* The static capstan of a heavy string over a half-turn, the light side a
 * hanging string alone (m = 0): the heavy side holds while its weight is
 * within [lo, hi] of the closed form, and slips just beyond. */
static void static_limit(void) {
  const double mu_s = 0.3, ms = 0.02, S = 0.67, L = 0.5, r = 0.003, g = g_std;
  const double lam = ms / S, h0 = S - L - r * M_PI, e = exp(mu_s * M_PI);
  const double t_l = lam * L * g;
  const double hi = t_l * e + 2 * mu_s * lam * r * g * (e + 1) / (1 + mu_s * mu_s);
  const double lo = t_l / e - 2 * mu_s * lam * r * g * (1 / e + 1) / (1 + mu_s * mu_s);
  const double limits[2] = {hi / g - lam * h0, lo / g - lam * h0};
  for (int which = 0; which < 2; which++) {
    for (int side = -1; side <= 1; side += 2) {
      double M = limits[which] * (1 + side * 1e-6);
      char mset[64];
      snprintf(mset, sizeof mset, "bobs.M=%.17g", M);
      lp_scenario sc;
      lp_run_summary sum;
      test_scenario(&sc, LP_BASE_EXPERIMENT, 9, "reduced.preset=massive", "bobs.m=0", mset,
                    "string.mass=0.02", "release.theta0=0", "release.free_length=0.5",
                    "rod.mu=0.257", "rod.mu_static=0.3", "run.t_end=0.3");
      if (run(&sc, NULL, &sum)) {
        EXPECT(0, "static-limit run failed");
        continue;
      }
      int inside = which == 0 ? side < 0 : side > 0;
      int ok = inside       ? sum.final_drop == 0 && sum.max_drop == 0
               : which == 0 ? sum.final_drop > 0.01
                            : sum.final_drop < -0.01;
      if (!ok)
        test_failures++;
      printf("%s %s static limit x (1 %s 1e-6), M = %.9g kg: must %s; drop %.6g m\n",
             ok ? "ok  " : "FAIL", which ? "lower" : "upper", side < 0 ? "-" : "+", M,
             inside       ? "hold"
             : which == 0 ? "slip down"
                          : "be pulled up",
             sum.final_drop);
    }
  }
}

static void massless_string(void) {
  const double m = 0.0039, M = 0.030732, g = g_std, e = exp(0.257 * M_PI);
  lp_scenario sc;
  lp_run_summary sum;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 5, "reduced.preset=massive", "release.theta0=0",
                "string.mass=0", "string.linear_density=0", "run.t_end=0.2");
  if (run(&sc, NULL, &sum) == 0)
    EXPECT_REL(-2 * sum.final_drop / (0.2 * 0.2), -g * (M - m * e) / (M + m * e), 1e-6,
               "massless string: capstan, mu = 0.257, wrap pi");
  test_scenario(&sc, LP_BASE_EXPERIMENT, 7, "reduced.preset=massive", "release.theta0=0",
                "string.mass=0", "string.linear_density=0", "rod.mu=0", "rod.mu_static=0",
                "run.t_end=0.2");
  if (run(&sc, NULL, &sum) == 0)
    EXPECT_REL(-2 * sum.final_drop / (0.2 * 0.2), -g * (M - m) / (M + m), 1e-6,
               "massless string: Atwood, mu = 0");
}

/* Period from the downward zero crossings of theta (linear interpolation). */
static double measured_period(const lp_traj *tr) {
  double first = -1, last = -1;
  int n = 0;
  for (size_t r = 1; r < tr->nrows; r++) {
    double a = lp_traj_at(tr, r - 1, LP_COL_THETA), b = lp_traj_at(tr, r, LP_COL_THETA);
    if (a > 0 && b <= 0) {
      double ta = lp_traj_at(tr, r - 1, LP_COL_T), tb = lp_traj_at(tr, r, LP_COL_T);
      double tc = ta + (tb - ta) * a / (a - b);
      if (first < 0)
        first = tc;
      last = tc;
      n++;
    }
  }
  return n > 1 ? (last - first) / (n - 1) : NAN;
}

static void pendulum(const char *light) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 10, "reduced.preset=massive", light, "string.mass=0.01",
                "reduced.heavy_fixed=true", "rod.radius=1e-12", "release.theta0=0.01",
                "run.t_end=4", "run.output_dt=0.0001", "reduced.rtol=1e-10", "reduced.atol=1e-12");
  lp_traj tr;
  lp_run_summary sum;
  if (run(&sc, &tr, &sum)) {
    EXPECT(0, "pendulum run failed");
    return;
  }
  double lam = sc.string_mass / sc.string_length, l = sc.free_length, m = sc.light_mass;
  double I = m * l * l + lam * l * l * l / 3, B = m * l + 0.5 * lam * l * l;
  char what[96];
  snprintf(what, sizeof what, "physical pendulum, %s: 2 pi sqrt(I / (g B))", light);
  EXPECT_REL(measured_period(&tr), 2 * M_PI * sqrt(I / (sc.g * B)), 1e-4, what);
  lp_traj_free(&tr);
}

int main(int argc, char **argv) {
  lp_error err;
  lp_error_clear(&err);
  if (argc > 1) {
    int known = 0;
    for (lp_method m = LP_METHOD_CVODE; m <= LP_METHOD_ARKODE_DP; m++)
      if (strcmp(argv[1], lp_method_name(m)) == 0) {
        method = m;
        known = 1;
      }
    if (!known) {
      fprintf(stderr, "test_reduced_massive: unknown method %s\n", argv[1]);
      return 2;
    }
  }
  if (lp_reduced_workspace_init(&ws, &err))
    return 1;
  rope_no_bobs();
  rope_with_heavy_bob();
  energy("bobs.m=0.0039", "rod.mu=0", 1);
  energy("bobs.m=0", "rod.mu=0", 1);
  energy("bobs.m=0.0039", "rod.mu=0.257", 0);
  static_limit();
  massless_string();
  pendulum("bobs.m=0.0039");
  pendulum("bobs.m=0");
  lp_reduced_workspace_free(&ws);
  return test_finish("test_reduced_massive");
}
