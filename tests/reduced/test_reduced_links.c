/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checks of the links preset (reduced_model/reduced_links.c,
 * docs/reduced_links.md), each expected value from mechanics or from another
 * model, none from the preset's own output:
 * - massive_at_one_link: K = 1 is the massive preset's straight free string,
 *   so both give the same heavy_y at every row (1e-6 m) on the experiment;
 * - energy: at mu = 0 the string's and the bobs' T + V is constant over a
 *   looping run with a string 2.6 times the light bob, K = 8 (the nodes'
 *   flow-turning term included: without it the energy drifts); with
 *   friction it never rises;
 * - rope: a uniform rope over a frictionless rod, no bobs, hanging straight
 *   down on both sides (every link vertical): y - y0 = x0 (cosh(k t) - 1),
 *   k = sqrt(2 g / S) (tests/rope_exact.h), and the links stay vertical;
 * - static_capstan: the heavy string at rest holds up to the static limit
 *   of a heavy string, T_l e^{mu_s pi} + 2 mu_s lambda r g (e^{mu_s pi} + 1)
 *   / (1 + mu_s^2), and down to the lower one, and slips just beyond;
 * - convergence: the drop at Ms/m = 3.16, M/m = 5 at K = 4, 8, 16, 32: each
 *   doubling of K moves it less, by a factor near 4 (second order);
 * - sensitivities_refused: asking CVODES' sensitivities of a links run is bad
 *   input (exit 2), not a silent wrong answer;
 * - tolerance: the default integration (the links' angles and rates at
 *   reduced.links_atol = 1e-3, the heavy bob at rtol = atol = 1e-8) gives the
 *   drop of the same equations integrated at 1e-10 everywhere to 1e-5 m, at
 *   two heavy strings where the default K is 8 and with K forced to 8 on the
 *   report's light string (the stiffest case), with either method.
 * `test_reduced_links CASE [cvode|cvode-bdf|arkode-dp]`. */
#include <stdio.h>
#include <string.h>

#include "reduced_links.h"
#include "reduced_model.h"
#include "rope_exact.h"
#include "test_util.h"

static lp_reduced_workspace ws;
static lp_method method = LP_METHOD_ARKODE_DP;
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

static double drop_of(const lp_run_summary *s) {
  return s->arrested ? s->arrest_drop : s->final_drop;
}

static void massive_at_one_link(void) {
  const char *strings[2] = {"string.mass=0.0004", "string.mass=0.0123"};
  for (int k = 0; k < 2; k++) {
    lp_scenario a, b;
    test_scenario(&a, LP_BASE_EXPERIMENT, 2, "reduced.preset=massive", strings[k]);
    test_scenario(&b, LP_BASE_EXPERIMENT, 4, "reduced.preset=links", "reduced.links=1",
                  "reduced.links_atol=0", strings[k]);
    lp_traj ta, tb;
    lp_run_summary sa, sb;
    if (run(&a, &ta, &sa) || run(&b, &tb, &sb)) {
      EXPECT(0, "K = 1 or massive run failed");
      return;
    }
    double worst = 0;
    size_t n = ta.nrows < tb.nrows ? ta.nrows : tb.nrows;
    for (size_t r = 0; r < n; r++) {
      worst = fmax(worst,
                   fabs(lp_traj_at(&ta, r, LP_COL_HEAVY_Y) - lp_traj_at(&tb, r, LP_COL_HEAVY_Y)));
      worst = fmax(worst,
                   fabs(lp_traj_at(&ta, r, LP_COL_LIGHT_X) - lp_traj_at(&tb, r, LP_COL_LIGHT_X)));
    }
    char what[96];
    snprintf(what, sizeof what, "K = 1 against massive, %s: max |heavy_y, light_x diff| (m)",
             strings[k]);
    EXPECT(ta.nrows == tb.nrows, "row counts %zu and %zu", ta.nrows, tb.nrows);
    EXPECT_NEAR(worst, 0, 1e-6, what);
    EXPECT_NEAR(drop_of(&sb), drop_of(&sa), 1e-6, "K = 1 against massive: drop (m)");
    lp_traj_free(&ta);
    lp_traj_free(&tb);
  }
}

/* T + V at every row, from the whole state the run hands the row hook. */
typedef struct energy_watch {
  const lp_reduced_params *p;
  int rows;
  double e0, worst, rise, prev;
} energy_watch;

static void watch_energy(void *user, double t, const double *s, int n, lp_heavy_mode mode) {
  (void)t;
  (void)n;
  energy_watch *w = user;
  double e = lp_links_energy(w->p, mode, s);
  if (w->rows++ == 0)
    w->e0 = w->prev = e;
  w->worst = fmax(w->worst, fabs(e - w->e0));
  w->rise = fmax(w->rise, e - w->prev);
  w->prev = e;
}

static void energy(const char *mu, int conserved) {
  lp_scenario sc;
  char mus[64];
  snprintf(mus, sizeof mus, "rod.mu_static=%s", mu + 7);
  test_scenario(&sc, LP_BASE_EXPERIMENT, 10, "reduced.preset=links", "reduced.links=8",
                "bobs.M=0.02", "string.mass=0.01", mu, mus, "run.t_end=0.3", "reduced.rtol=1e-10",
                "reduced.atol=1e-12", "reduced.links_atol=0");
  lp_reduced_params p;
  lp_links_params_from(&sc, &p);
  energy_watch w = {&p, 0, 0, 0, 0, 0};
  ws.on_row = watch_energy;
  ws.row_user = &w;
  lp_traj tr;
  lp_run_summary sum;
  int rc = run(&sc, &tr, &sum);
  ws.on_row = NULL;
  if (rc) {
    EXPECT(0, "energy run failed");
    return;
  }
  double scale = (sc.heavy_mass + sc.light_mass + sc.string_mass) * sc.g * sc.free_length;
  char what[128];
  EXPECT(w.rows == (int)tr.nrows, "the hook saw %d rows of %zu", w.rows, tr.nrows);
  EXPECT(sum.max_wrap - lp_release_wrap(&sc) > 1 && sum.max_drop > 0.05,
         "the string should wind on and the heavy bob fall (wrap +%.3g rad, drop %.3g m)",
         sum.max_wrap - lp_release_wrap(&sc), sum.max_drop);
  if (conserved) {
    snprintf(what, sizeof what, "K = 8, %s, %s: max |E - E0| / ((M + m + Ms) g L)", mu,
             lp_method_name(method));
    EXPECT_NEAR(w.worst / scale, 0, 1e-7, what);
  } else {
    snprintf(what, sizeof what, "K = 8, %s: energy lost / ((M + m + Ms) g L)", mu);
    EXPECT((w.e0 - w.prev) / scale > 1e-3, "%s should be > 1e-3: %.3g", what,
           (w.e0 - w.prev) / scale);
    snprintf(what, sizeof what, "K = 8, %s: largest rise of E between rows / scale", mu);
    EXPECT_NEAR(fmax(w.rise, 0) / scale, 0, 1e-7, what);
  }
  lp_traj_free(&tr);
}

static void rope(void) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 15, "reduced.preset=links", "reduced.links=4",
                "release.theta0=0", "release.free_length=0.4", "run.output_dt=0.002",
                "reduced.rtol=1e-10", "reduced.atol=1e-12", "reduced.links_atol=0", "bobs.m=0",
                "bobs.M=0", "rod.mu=0", "rod.mu_static=0", "string.mass=0.02", "run.t_end=0.3",
                "reduced.method=cvode");
  lp_traj tr;
  lp_run_summary sum;
  if (run(&sc, &tr, &sum)) {
    EXPECT(0, "rope run failed");
    return;
  }
  double S = sc.string_length, h0 = S - sc.free_length - sc.rod_radius * M_PI;
  double x0 = 0.5 * (sc.free_length - h0), k = sqrt(2 * g_std / S);
  double worst = 0, theta_max = 0;
  for (size_t r = 0; r < tr.nrows; r++) {
    double t = lp_traj_at(&tr, r, LP_COL_T), z = lp_traj_at(&tr, r, LP_COL_HEAVY_Y);
    worst = fmax(worst, fabs(z - x0 * (cosh(k * t) - 1)));
    theta_max = fmax(theta_max, fabs(lp_traj_at(&tr, r, LP_COL_THETA)));
    theta_max = fmax(theta_max, fabs(lp_traj_at(&tr, r, LP_COL_WRAP_ANGLE) - M_PI));
  }
  double z_end = lp_traj_at(&tr, tr.nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end > 0.1, "the longer light side pulls the rope over: heavy end rose %.4g m", z_end);
  EXPECT_NEAR(worst / z_end, 0, 1e-7, "rope, K = 4: max |y - x0 (cosh kt - 1)| / y(end)");
  EXPECT_NEAR(theta_max, 0, 1e-12, "rope, K = 4: the links stay vertical");
  lp_traj_free(&tr);
}

static void static_capstan(void) {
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
      test_scenario(&sc, LP_BASE_EXPERIMENT, 10, "reduced.preset=links", "reduced.links=4",
                    "bobs.m=0", mset, "string.mass=0.02", "release.theta0=0",
                    "release.free_length=0.5", "rod.mu=0.257", "rod.mu_static=0.3",
                    "run.t_end=0.3");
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
      printf("%s K = 4, %s static limit x (1 %s 1e-6), M = %.9g kg: must %s; drop %.6g m\n",
             ok ? "ok  " : "FAIL", which ? "lower" : "upper", side < 0 ? "-" : "+", M,
             inside       ? "hold"
             : which == 0 ? "slip down"
                          : "be pulled up",
             sum.final_drop);
    }
  }
}

static void convergence(void) {
  const int ks[4] = {4, 8, 16, 32};
  double d[4];
  for (int i = 0; i < 4; i++) {
    char kset[32];
    snprintf(kset, sizeof kset, "reduced.links=%d", ks[i]);
    lp_scenario sc;
    lp_run_summary sum;
    /* Ms/m = 3.16, M/m = 5 on the experiment (lambda = Ms / S, as lp sweep's
     * string.mass_ratio sets it) */
    test_scenario(&sc, LP_BASE_EXPERIMENT, 7, "reduced.preset=links", kset, "bobs.M=0.0195",
                  "string.mass=0.012332869", "string.linear_density=0.018407267",
                  "reduced.rtol=1e-7", "reduced.atol=1e-9");
    if (run(&sc, NULL, &sum)) {
      EXPECT(0, "convergence run at K = %d failed", ks[i]);
      return;
    }
    d[i] = drop_of(&sum);
    printf("     K = %2d: drop %.6f m (%ld steps)\n", ks[i], d[i], sum.steps);
  }
  double step[3] = {fabs(d[1] - d[0]), fabs(d[2] - d[1]), fabs(d[3] - d[2])};
  for (int i = 0; i < 3; i++)
    EXPECT_NEAR(fabs(d[i] - d[3]), 0, 0.06 * d[3], "drop at K against K = 32, |diff| (m)");
  EXPECT(step[1] < step[0] / 2.5 && step[2] < step[1] / 2.5,
         "each doubling of K should move the drop at least 2.5 times less (second order: 4): "
         "%.3g, %.3g, %.3g m",
         step[0], step[1], step[2]);
  printf("%s convergence in K: |d(2K) - d(K)| = %.3g, %.3g, %.3g m (ratios %.2f, %.2f)\n",
         step[1] < step[0] / 2.5 && step[2] < step[1] / 2.5 ? "ok  " : "FAIL", step[0], step[1],
         step[2], step[0] / step[1], step[1] / step[2]);
}

static void tolerance(void) {
  static const char *const points[3][4] = {
      {"bobs.M=0.0195", "string.mass=0.012332869", "string.linear_density=0.018407267", "8"},
      {"bobs.M=0.0390", "string.mass=0.0039", "string.linear_density=0.0058208955", "8"},
      {"bobs.M=0.030732", "string.mass=0.0004", "string.linear_density=0.00059", "8"}};
  for (int k = 0; k < 3; k++) {
    char kset[32];
    snprintf(kset, sizeof kset, "reduced.links=%s", k == 2 ? points[k][3] : "0");
    lp_scenario def, tight;
    test_scenario(&def, LP_BASE_EXPERIMENT, 5, "reduced.preset=links", kset, points[k][0],
                  points[k][1], points[k][2]);
    test_scenario(&tight, LP_BASE_EXPERIMENT, 8, "reduced.preset=links", kset, points[k][0],
                  points[k][1], points[k][2], "reduced.rtol=1e-10", "reduced.atol=1e-10",
                  "reduced.links_atol=0");
    lp_reduced_params p;
    lp_links_params_from(&def, &p);
    EXPECT(p.links == 8, "%s: K %d, expected 8 (Ms/M >= 0.04, or forced)", points[k][1], p.links);
    lp_run_summary a, b;
    if (run(&def, NULL, &a) || run(&tight, NULL, &b)) {
      EXPECT(0, "tolerance run failed");
      continue;
    }
    char what[128];
    snprintf(what, sizeof what, "%s, K = 8, %s: drop at the defaults against 1e-10 (m)",
             points[k][1], lp_method_name(method));
    EXPECT_NEAR(drop_of(&a), drop_of(&b), 1e-5, what);
  }
}

static void sensitivities_refused(void) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 1, "reduced.preset=links");
  static lp_reduced_sens sens;
  memset(&sens, 0, sizeof sens);
  sens.ns = 1;
  sens.p[0] = sc.mu;
  sens.pbar[0] = sc.mu;
  lp_run_summary sum;
  lp_error err;
  lp_error_clear(&err);
  int rc = lp_reduced_run_sens(&ws, &sc, NULL, &sens, &sum, &err);
  EXPECT(rc == LP_BAD_INPUT, "a links run with sensitivities must be bad input (2), got %d", rc);
  EXPECT(strstr(err.msg, "links preset has none") != NULL, "message: %s", err.msg);
  printf("%s links with sensitivities: exit %d, \"%s\"\n", rc == LP_BAD_INPUT ? "ok  " : "FAIL", rc,
         err.msg);
}

int main(int argc, char **argv) {
  lp_error err;
  lp_error_clear(&err);
  if (argc < 2) {
    fprintf(stderr, "usage: test_reduced_links CASE [method]\n");
    return 2;
  }
  if (argc > 2) {
    int known = 0;
    for (lp_method m = LP_METHOD_CVODE; m <= LP_METHOD_ARKODE_DP; m++)
      if (strcmp(argv[2], lp_method_name(m)) == 0) {
        method = m;
        known = 1;
      }
    if (!known) {
      fprintf(stderr, "test_reduced_links: unknown method %s\n", argv[2]);
      return 2;
    }
  }
  if (lp_reduced_workspace_init(&ws, &err))
    return 1;
  const char *c = argv[1];
  if (strcmp(c, "massive_at_one_link") == 0)
    massive_at_one_link();
  else if (strcmp(c, "energy") == 0) {
    energy("rod.mu=0", 1);
    energy("rod.mu=0.257", 0);
  } else if (strcmp(c, "rope") == 0)
    rope();
  else if (strcmp(c, "static_capstan") == 0)
    static_capstan();
  else if (strcmp(c, "convergence") == 0)
    convergence();
  else if (strcmp(c, "sensitivities_refused") == 0)
    sensitivities_refused();
  else if (strcmp(c, "tolerance") == 0)
    tolerance();
  else {
    fprintf(stderr, "test_reduced_links: unknown case %s\n", c);
    return 2;
  }
  lp_reduced_workspace_free(&ws);
  return test_finish("test_reduced_links");
}
