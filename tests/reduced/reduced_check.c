/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced model's shared test code (reduced_check.h says what each piece
 * is): the failure count, the runs, the closed forms and the checks more than
 * one preset makes. */
#include "reduced_check.h"

#include <stdio.h>
#include <string.h>

int test_failures;
lp_reduced_workspace rc_ws;
lp_method rc_method = LP_METHOD_CVODE;

int rc_start(const char *prog, const char *method, lp_method fallback) {
  rc_method = fallback;
  if (method) {
    int known = 0;
    for (lp_method m = LP_METHOD_CVODE; m <= LP_METHOD_ARKODE_DP; m++)
      if (strcmp(method, lp_method_name(m)) == 0) {
        rc_method = m;
        known = 1;
      }
    if (!known) {
      fprintf(stderr, "%s: unknown method %s\n", prog, method);
      return 2;
    }
  }
  lp_error err;
  lp_error_clear(&err);
  return lp_reduced_workspace_init(&rc_ws, &err) ? 1 : 0;
}

int rc_finish(const char *name) {
  lp_reduced_workspace_free(&rc_ws);
  return test_finish(name);
}

int rc_run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum) {
  lp_error err;
  lp_error_clear(&err);
  if (tr && lp_reduced_traj_init(tr, &err))
    return -1;
  lp_scenario with_method = *sc;
  with_method.reduced.method = rc_method;
  int rc = lp_reduced_run(&rc_ws, &with_method, tr, sum, &err);
  if (rc)
    fprintf(stderr, "run failed: %s\n", err.msg);
  return rc;
}

int rc_run_or_fail(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum, const char *what) {
  int rc = rc_run(sc, tr, sum);
  if (rc)
    EXPECT(0, "%s", what);
  return rc;
}

double rc_mean_accel(const lp_scenario *sc, lp_run_summary *sum) {
  if (rc_run(sc, NULL, sum))
    return NAN;
  return -2 * sum->final_drop / (sc->t_end * sc->t_end);
}

double rc_measured_period(const lp_traj *tr, int *crossings) {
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
  if (crossings)
    *crossings = n;
  return n > 1 ? (last - first) / (n - 1) : NAN;
}

int rc_read_fixture(lp_traj *fx, const char *path, const char *const *cols, size_t n) {
  lp_error err;
  lp_error_clear(&err);
  if (lp_table_read_csv(fx, path, cols, n, NULL, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  return 0;
}

/* "rod.mu_static=V" for mu = "rod.mu=V": the static coefficient equal to the kinetic one. */
static void mu_static_of(char *buf, size_t size, const char *mu) {
  snprintf(buf, size, "rod.mu_static=%s", mu + strlen("rod.mu="));
}

double capstan_accel(double g, double M, double m, double e) {
  return -g * (M - m * e) / (M + m * e);
}

double heavy_capstan_upper(double t_l, double lam, double r, double g, double mu_s) {
  const double e = exp(mu_s * M_PI);
  return t_l * e + 2 * mu_s * lam * r * g * (e + 1) / (1 + mu_s * mu_s);
}

double heavy_capstan_lower(double t_l, double lam, double r, double g, double mu_s) {
  const double e = exp(mu_s * M_PI);
  return t_l / e - 2 * mu_s * lam * r * g * (1 / e + 1) / (1 + mu_s * mu_s);
}

double rope_cosh_x0(double S, double l0, double r) {
  double h0 = S - l0 - r * M_PI;
  return 0.5 * (l0 - h0);
}

double rope_cosh_k(double g, double S) { return sqrt(2 * g / S); }

double rope_cosh_rise(double x0, double k, double t) { return x0 * (cosh(k * t) - 1); }

/* The scenario of the preset's own settings, then the case's (the
 * experiment's base). */
#define RC_MAX_SETS 32
static void scenario_of(lp_scenario *sc, const char *const *own, int n, const char *const *cas,
                        int ncas) {
  const char *sets[RC_MAX_SETS];
  if (n + ncas > RC_MAX_SETS) {
    fprintf(stderr, "reduced_check: %d settings, at most %d\n", n + ncas, RC_MAX_SETS);
    exit(2);
  }
  for (int i = 0; i < n; i++)
    sets[i] = own[i];
  for (int i = 0; i < ncas; i++)
    sets[n + i] = cas[i];
  test_scenario_list(sc, LP_BASE_EXPERIMENT, n + ncas, sets);
}

#define RC_COUNT(a) ((int)(sizeof(a) / sizeof(a)[0]))

void rc_static_capstan(const char *const *own, int n, const char *label) {
  const double mu_s = 0.3, ms = 0.02, S = 0.67, L = 0.5, r = 0.003, g = RC_G_STD;
  const double lam = ms / S, h0 = S - L - r * M_PI;
  const double t_l = lam * L * g;
  const double hi = heavy_capstan_upper(t_l, lam, r, g, mu_s);
  const double lo = heavy_capstan_lower(t_l, lam, r, g, mu_s);
  /* the heavy bob at each: its side's tension (M + lam h0) g */
  const double limits[2] = {hi / g - lam * h0, lo / g - lam * h0};
  for (int which = 0; which < 2; which++) {
    for (int side = -1; side <= 1; side += 2) {
      double M = limits[which] * (1 + side * 1e-6);
      char mset[64];
      snprintf(mset, sizeof mset, "bobs.M=%.17g", M);
      const char *const cas[] = {"bobs.m=0",
                                 mset,
                                 "string.mass=0.02",
                                 "release.theta0=0",
                                 "release.free_length=0.5",
                                 "rod.mu=0.257",
                                 "rod.mu_static=0.3",
                                 "run.t_end=0.3"};
      lp_scenario sc;
      lp_run_summary sum;
      scenario_of(&sc, own, n, cas, RC_COUNT(cas));
      if (rc_run_or_fail(&sc, NULL, &sum, "static-limit run failed"))
        continue;
      int inside = which == 0 ? side < 0 : side > 0;
      int ok = inside       ? sum.final_drop == 0 && sum.max_drop == 0
               : which == 0 ? sum.final_drop > 0.01
                            : sum.final_drop < -0.01;
      if (!ok)
        test_failures++;
      printf("%s %s%s static limit x (1 %s 1e-6), M = %.9g kg: must %s; drop %.6g m\n",
             ok ? "ok  " : "FAIL", label, which ? "lower" : "upper", side < 0 ? "-" : "+", M,
             inside       ? "hold"
             : which == 0 ? "slip down"
                          : "be pulled up",
             sum.final_drop);
    }
  }
}

void rc_drape_scenario(lp_scenario *sc, const char *const *own, int n, const char *heavy,
                       const char *mu) {
  char mus[64];
  mu_static_of(mus, sizeof mus, mu);
  const char *const cas[] = {"release.theta0=0",
                             "release.free_length=0.4",
                             "run.output_dt=0.002",
                             "reduced.rtol=1e-10",
                             "reduced.atol=1e-12",
                             "bobs.m=0",
                             heavy,
                             mu,
                             mus,
                             "string.mass=0.02",
                             "run.t_end=0.3"};
  scenario_of(sc, own, n, cas, RC_COUNT(cas));
}

void rc_rope_cosh(const lp_scenario *sc, const lp_traj *tr, const char *label, const char *vertical,
                  int links) {
  double S = sc->string_length, x0 = rope_cosh_x0(S, sc->free_length, sc->rod_radius);
  double k = rope_cosh_k(RC_G_STD, S);
  double worst = 0, theta_max = 0;
  for (size_t r = 0; r < tr->nrows; r++) {
    double t = lp_traj_at(tr, r, LP_COL_T), z = lp_traj_at(tr, r, LP_COL_HEAVY_Y);
    worst = fmax(worst, fabs(z - rope_cosh_rise(x0, k, t)));
    theta_max = fmax(theta_max, fabs(lp_traj_at(tr, r, LP_COL_THETA)));
    if (links)
      theta_max = fmax(theta_max, fabs(lp_traj_at(tr, r, LP_COL_WRAP_ANGLE) - M_PI));
  }
  double z_end = lp_traj_at(tr, tr->nrows - 1, LP_COL_HEAVY_Y);
  EXPECT(z_end > 0.1, "the longer light side pulls the rope over: heavy end rose %.4g m", z_end);
  char what[128];
  snprintf(what, sizeof what, "rope, %s: max |y - x0 (cosh kt - 1)| / y(end)", label);
  EXPECT_NEAR(worst / z_end, 0, 1e-7, what);
  snprintf(what, sizeof what, "rope, %s: %s", label, vertical);
  EXPECT_NEAR(theta_max, 0, 1e-12, what);
}

void rc_energy_scenario(lp_scenario *sc, const char *const *own, int n, const char *mu) {
  char mus[64];
  mu_static_of(mus, sizeof mus, mu);
  const char *const cas[] = {"bobs.M=0.02",        "string.mass=0.01",  mu, mus, "run.t_end=0.3",
                             "reduced.rtol=1e-10", "reduced.atol=1e-12"};
  scenario_of(sc, own, n, cas, RC_COUNT(cas));
}

void rc_energy_row(rc_energy *w, double e) {
  if (w->rows++ == 0)
    w->e0 = w->prev = e;
  w->worst = fmax(w->worst, fabs(e - w->e0));
  w->rise = fmax(w->rise, e - w->prev);
  w->prev = e;
}

void rc_energy_verdict(const lp_scenario *sc, const lp_run_summary *sum, const rc_energy *w,
                       int conserved, const char *label) {
  double scale = (sc->heavy_mass + sc->light_mass + sc->string_mass) * sc->g * sc->free_length;
  char what[128];
  EXPECT(sum->max_wrap - lp_release_wrap(sc) > 1 && sum->max_drop > 0.05,
         "the string should wind on and the heavy bob fall (wrap +%.3g rad, drop %.3g m)",
         sum->max_wrap - lp_release_wrap(sc), sum->max_drop);
  if (conserved) {
    snprintf(what, sizeof what, "%s: max |E - E0| / ((M + m + Ms) g L)", label);
    EXPECT_NEAR(w->worst / scale, 0, 1e-7, what);
  } else {
    snprintf(what, sizeof what, "%s: energy lost / ((M + m + Ms) g L)", label);
    EXPECT((w->e0 - w->prev) / scale > 1e-3, "%s should be > 1e-3: %.3g", what,
           (w->e0 - w->prev) / scale);
    snprintf(what, sizeof what, "%s: largest rise of E between rows / scale", label);
    EXPECT_NEAR(fmax(w->rise, 0) / scale, 0, 1e-7, what);
  }
}
