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
 * The rope's cosh law, energy and the static capstan, closed forms and
 * checks, are shared with the massive preset's tests (reduced_check.c).
 * `test_reduced_links CASE [cvode|cvode-bdf|arkode-dp]`. */
#include <stdio.h>
#include <string.h>

#include "reduced_check.h"
#include "reduced_links.h"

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
    if (rc_run(&a, &ta, &sa) || rc_run(&b, &tb, &sb)) {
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
  rc_energy e;
} energy_watch;

static void watch_energy(void *user, double t, const double *s, int n, lp_heavy_mode mode) {
  (void)t;
  (void)n;
  energy_watch *w = user;
  rc_energy_row(&w->e, lp_links_energy(w->p, mode, s));
}

static void energy(const char *mu, int conserved) {
  lp_scenario sc;
  const char *const own[] = {"reduced.preset=links", "reduced.links=8", "reduced.links_atol=0"};
  rc_energy_scenario(&sc, own, 3, mu);
  lp_reduced_params p;
  lp_links_params_from(&sc, &p);
  energy_watch w = {&p, {0}};
  rc_ws.on_row = watch_energy;
  rc_ws.row_user = &w;
  lp_traj tr;
  lp_run_summary sum;
  int rc = rc_run(&sc, &tr, &sum);
  rc_ws.on_row = NULL;
  if (rc) {
    EXPECT(0, "energy run failed");
    return;
  }
  EXPECT(w.e.rows == (int)tr.nrows, "the hook saw %d rows of %zu", w.e.rows, tr.nrows);
  char label[96];
  if (conserved)
    snprintf(label, sizeof label, "K = 8, %s, %s", mu, lp_method_name(rc_method));
  else
    snprintf(label, sizeof label, "K = 8, %s", mu);
  rc_energy_verdict(&sc, &sum, &w.e, conserved, label);
  lp_traj_free(&tr);
}

static void rope(void) {
  lp_scenario sc;
  const char *const own[] = {"reduced.preset=links", "reduced.links=4", "reduced.links_atol=0",
                             "reduced.method=cvode"};
  rc_drape_scenario(&sc, own, 4, "bobs.M=0", "rod.mu=0");
  lp_traj tr;
  lp_run_summary sum;
  if (rc_run_or_fail(&sc, &tr, &sum, "rope run failed"))
    return;
  rc_rope_cosh(&sc, &tr, "K = 4", "the links stay vertical", 1);
  lp_traj_free(&tr);
}

static void static_capstan(void) {
  const char *const own[] = {"reduced.preset=links", "reduced.links=4"};
  rc_static_capstan(own, 2, "K = 4, ");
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
    if (rc_run(&sc, NULL, &sum)) {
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
    if (rc_run(&def, NULL, &a) || rc_run(&tight, NULL, &b)) {
      EXPECT(0, "tolerance run failed");
      continue;
    }
    char what[128];
    snprintf(what, sizeof what, "%s, K = 8, %s: drop at the defaults against 1e-10 (m)",
             points[k][1], lp_method_name(rc_method));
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
  int rc = lp_reduced_run_sens(&rc_ws, &sc, NULL, &sens, &sum, &err);
  EXPECT(rc == LP_BAD_INPUT, "a links run with sensitivities must be bad input (2), got %d", rc);
  EXPECT(strstr(err.msg, "links preset has none") != NULL, "message: %s", err.msg);
  printf("%s links with sensitivities: exit %d, \"%s\"\n", rc == LP_BAD_INPUT ? "ok  " : "FAIL", rc,
         err.msg);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_reduced_links CASE [method]\n");
    return 2;
  }
  int rc = rc_start("test_reduced_links", argc > 2 ? argv[2] : NULL, LP_METHOD_ARKODE_DP);
  if (rc)
    return rc;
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
  return rc_finish("test_reduced_links");
}
