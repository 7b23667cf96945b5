/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced model's forward sensitivities (CVODES, with the jump
 * conditions at the heavy bob's stop and stick-slip events) against central
 * finite differences of the same model at tight tolerances: the arrest drop,
 * the arrest time and trajectory columns, for every physical key, in the
 * report's experiment (corrected: slide, arrest, stick) and in a case that
 * sticks at release and then breaks free (an event inside the run). */
#include <string.h>

#include "reduced_model.h"
#include "test_util.h"

typedef struct keyset {
  int n;
  const lp_key_def *k[LP_SENS_MAX];
} keyset;

static void apply_keys(lp_scenario *sc, const double *p, void *user) {
  const keyset *ks = user;
  for (int i = 0; i < ks->n; i++)
    lp_key_set_number(sc, ks->k[i], p[i]);
}

typedef struct figures {
  double arrest_drop, arrest_time, final_drop;
  double heavy_y, theta, light_x, tension_heavy; /* at the probe row */
} figures;

static lp_reduced_workspace ws;

static int run(const lp_scenario *sc, size_t probe_row, figures *f) {
  lp_error err;
  lp_error_clear(&err);
  lp_traj tr = {0};
  lp_run_summary sum;
  if (lp_reduced_traj_init(&tr, &err) || lp_reduced_run(&ws, sc, &tr, &sum, &err)) {
    fprintf(stderr, "run failed: %s\n", err.msg);
    exit(2);
  }
  if (probe_row >= tr.nrows) {
    fprintf(stderr, "probe row %zu past the run's %zu rows\n", probe_row, tr.nrows);
    exit(2);
  }
  f->arrest_drop = sum.arrested ? sum.arrest_drop : NAN;
  f->arrest_time = sum.arrested ? sum.arrest_time : NAN;
  f->final_drop = sum.final_drop;
  f->heavy_y = lp_traj_at(&tr, probe_row, LP_COL_HEAVY_Y);
  f->theta = lp_traj_at(&tr, probe_row, LP_COL_THETA);
  f->light_x = lp_traj_at(&tr, probe_row, LP_COL_LIGHT_X);
  f->tension_heavy = lp_traj_at(&tr, probe_row, LP_COL_TENSION_HEAVY);
  lp_traj_free(&tr);
  return 0;
}

/* |a - b| <= rel |b| + floor: the floor is 1e-8 of a unit (m, s, rad, N)
 * per relative change of the parameter, below which a derivative is zero
 * for every purpose (and below the reference's own noise). */
static void expect_close(double got, double want, double rel, double floor, const char *what) {
  double tol = rel * fabs(want) + floor;
  EXPECT_NEAR(got, want, tol, what);
}

/* Richardson-extrapolated central difference from steps h and 2h: O(h^4). */
static double richardson(double fp1, double fm1, double fp2, double fm2, double h) {
  double d1 = (fp1 - fm1) / (2 * h), d2 = (fp2 - fm2) / (4 * h);
  return (4 * d1 - d2) / 3;
}

static void check_case(const char *name, const lp_scenario *base, const char *const *names, int n,
                       size_t probe_row, double rel_h) {
  keyset ks = {n, {0}};
  lp_reduced_sens sens;
  memset(&sens, 0, sizeof sens);
  sens.ns = n;
  sens.apply = apply_keys;
  sens.user = &ks;
  for (int i = 0; i < n; i++) {
    char sec[32], key[64];
    sscanf(names[i], "%31[^.].%63s", sec, key);
    ks.k[i] = lp_key_find(sec, key, NULL);
    if (!ks.k[i]) {
      fprintf(stderr, "no key %s\n", names[i]);
      exit(2);
    }
    sens.p[i] = lp_key_get_number(base, ks.k[i]);
    sens.pbar[i] = fabs(sens.p[i]) > 0 ? fabs(sens.p[i]) : 1e-2;
  }
  lp_scenario sc = *base;
  sc.reduced.rtol = 1e-10;
  sc.reduced.atol = 1e-12;
  lp_error err;
  lp_error_clear(&err);
  lp_traj tr = {0};
  lp_run_summary sum;
  if (lp_reduced_traj_init(&tr, &err) || lp_reduced_run_sens(&ws, &sc, &tr, &sens, &sum, &err)) {
    fprintf(stderr, "%s: sensitivity run failed: %s\n", name, err.msg);
    exit(2);
  }
  printf("== %s: %s, arrest at %.6f s after %.6f m, %zu rows\n", name, sum.variant, sum.arrest_time,
         sum.arrest_drop, sens.nrows);
  EXPECT(sum.arrested, "%s: the heavy bob must arrest", name);
  if (probe_row >= sens.nrows) {
    fprintf(stderr, "%s: probe row %zu past the run's %zu rows\n", name, probe_row, sens.nrows);
    exit(2);
  }
  /* The reference: Richardson-extrapolated central differences of plain runs
   * at tighter tolerances, with steps of 1% of the parameter's scale (the
   * runs' own event-location noise, ~1e-12, must stay far below the
   * differences of weak parameters such as lambda), or 0.1% where the run
   * is strongly nonlinear in them (a light bob wound three turns). */
  lp_scenario fd = *base;
  fd.reduced.rtol = 1e-13;
  fd.reduced.atol = 1e-15;
  fd.reduced.method = LP_METHOD_CVODE;
  for (int i = 0; i < n; i++) {
    double h = rel_h * sens.pbar[i];
    figures f[4];
    const double steps[4] = {h, -h, 2 * h, -2 * h};
    for (int k = 0; k < 4; k++) {
      lp_scenario a = fd;
      lp_key_set_number(&a, ks.k[i], sens.p[i] + steps[k]);
      run(&a, probe_row, &f[k]);
    }
    char what[160];
    const double *d = sens.d_rows + probe_row * sens.ncols * (size_t)n;
    const double floor = 1e-8 / sens.pbar[i];
#define CHECK_FIG(label, got, field)                                                               \
  snprintf(what, sizeof what, "%s d(%s)/d(%s)", name, label, names[i]);                            \
  expect_close(got, richardson(f[0].field, f[1].field, f[2].field, f[3].field, h), 1e-4, floor,    \
               what)
    CHECK_FIG("arrest drop", sens.d_arrest_drop[i], arrest_drop);
    CHECK_FIG("arrest time", sens.d_arrest_time[i], arrest_time);
    CHECK_FIG("heavy_y(row)", d[LP_COL_HEAVY_Y * (size_t)n + (size_t)i], heavy_y);
    CHECK_FIG("theta(row)", d[LP_COL_THETA * (size_t)n + (size_t)i], theta);
    CHECK_FIG("light_x(row)", d[LP_COL_LIGHT_X * (size_t)n + (size_t)i], light_x);
    CHECK_FIG("tension_heavy(row)", d[LP_COL_TENSION_HEAVY * (size_t)n + (size_t)i], tension_heavy);
#undef CHECK_FIG
  }
  lp_reduced_sens_free(&sens);
  lp_traj_free(&tr);
}

int main(void) {
  lp_error err;
  lp_error_clear(&err);
  if (lp_reduced_workspace_init(&ws, &err) != 0) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  static const char *const physical[] = {
      "rod.mu",     "release.free_length", "bobs.M",
      "bobs.m",     "string.mass",         "string.linear_density",
      "rod.radius", "release.theta0",      "release.theta_dot0",
      "run.g"};
  lp_scenario sc;
  /* The report's experiment, corrected: slides, arrests at 0.33 s, sticks. */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 0);
  check_case("experiment", &sc, physical, 10, 300, 1e-2);
  /* A heavier bob at M/m 18.16 and the mu_static above mu: longer fall. */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 2, "bobs.M=0.070824", "rod.mu_static=0.3");
  static const char *const with_static[] = {"rod.mu", "rod.mu_static", "release.free_length",
                                            "bobs.M"};
  check_case("M/m 18.16", &sc, with_static, 4, 350, 1e-2);
  /* Held at release by static friction (wrap 3 pi, mu_static 0.35 above
   * mu), set free when the light bob's swing lowers its tension (0.22 s),
   * then arrested (0.69 s): the sensitivities cross three switches of
   * equations, one of them with a jump of the heavy bob's acceleration. */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 5, "release.theta0=6.283185307179586", "bobs.M=0.06",
                "release.theta_dot0=6", "rod.mu_static=0.35", "run.t_end=1");
  check_case("stick, slip, arrest", &sc, with_static, 4, 900, 1e-2);
  /* Air drag on the bobs and the thick wrap at M/m 29.03: the light bob
   * winds past 2 pi and 4 pi (0.316 and 0.360 s), where the free side moves
   * to the next layer (a jump of the rhs inside the run, with its own event),
   * then is pulled up at 0.378 s and wound at 0.379 s: probe at 0.37 s. */
  test_scenario(&sc, LP_BASE_EXPERIMENT, 4, "bobs.M=0.113217", "air.drag=true",
                "string.thick_wrap=true", "run.t_end=0.4");
  static const char *const hypotheses[] = {
      "rod.mu", "release.free_length", "air.density", "string.radius", "bobs.M", "air.bob_cd"};
  check_case("drag and thick wrap", &sc, hypotheses, 6, 370, 1e-3);
  lp_reduced_workspace_free(&ws);
  return test_finish("reduced.sensitivity_vs_finite_differences");
}
