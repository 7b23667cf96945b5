/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chain with a heavy string, against the same exact results as the
 * reduced massive preset (tests/rope_exact.h): the chain's handling of a
 * string whose own weight and inertia drive the motion.
 *   rope_cosh     a rope with no bobs over the frictionless rod, both sides
 *                 hanging: from rest z = x0 (cosh(k t) - 1), k = sqrt(2 g / S),
 *                 x0 = (l0 - h0) / 2 (a = g (h1 - h2) / S at release);
 *   rope_capstan  the rope with a heavy bob on one end and no light bob, mu =
 *                 0.257: the capstan of the heavy, moving rope integrated
 *                 exactly (t(z) = Int dz / sqrt(w(z)));
 *   rope_hold     the rope at rest with the heavy bob at 0.95 of the heavy
 *                 string's static capstan limit: holds (< 1 mm in 0.2 s);
 *   rope_slip     at 1.05 of it: slips (> 1 cm);
 *   energy        mu = 0, a string 1.5 times the light bob looping from the
 *                 horizontal release: bodies' energy constant within 1%.
 * l0 and h0 are the chain's own hanging lengths at release (its drape puts a
 * whole number of segments on each side) and r its wrap's centreline radius.
 * `test_mb_heavy CASE [section.key=value]...`. A 0.3 m string in 180 segments
 * (1.7 mm) keeps each case to a few seconds; at 90 segments the half-turn is
 * three chords of a radian each, and the rope's motion is 1.8% slow, its
 * energy 0.9% down after 0.25 s (the joints' impacts on the rod's corners). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mb_check.h"
#include "rope_exact.h"

#define G_STD 9.80665
#define ROPE_SETS                                                                                  \
  "reduced.preset=massive", "string.length=0.3", "release.free_length=0.2", "string.mass=0.006",   \
      "multibody.segments=180", "release.theta0=0", "bobs.m=0"

/* A relative check: |measured / expected - 1| <= tol. */
static void report(const char *name, double expected, double measured, double tol,
                   const char *note) {
  double error = fabs(measured / expected - 1);
  int pass = error <= tol;
  printf("%s %s: expected %.8g, measured %.8g, error %.4g (bound %.4g)\n  %s\n",
         pass ? "ok  " : "FAIL", name, expected, measured, error, tol, note);
  if (!pass)
    mbt_failures++;
}

/* The chain's drape at release: the hanging lengths of both sides and the
 * wrap's radius, as a rope for rope_exact.h. */
static int chain_rope(const lp_scenario *sc, double mu_e, rope_exact *p) {
  lp_error err;
  lp_mb_geometry geo;
  if (lp_mb_geometry_from(sc, &geo, &err) != LP_OK)
    return -1;
  double(*pts)[3] = malloc(sizeof(double[3]) * (size_t)(geo.n + 1));
  double h0;
  if (!pts || lp_mb_release_points(sc, &geo, pts, &h0, &err) != LP_OK) {
    free(pts);
    return -1;
  }
  int j = geo.n; /* up the light side's vertical line to where it leaves the rod */
  while (j > 0 && fabs(pts[j - 1][0] - pts[geo.n][0]) < 1e-9)
    j--;
  double l0 = pts[j][1] - pts[geo.n][1];
  free(pts);
  rope_exact r = {lp_mb_string_mass(sc) / sc->string_length,
                  geo.r_contact,
                  sc->light_mass,
                  sc->heavy_mass,
                  l0,
                  h0,
                  mu_e,
                  sc->g,
                  0,
                  0,
                  0,
                  0};
  rope_setup(&r);
  *p = r;
  return 0;
}

static double column_at(const lp_traj *tr, const char *column, double t) {
  int ct = lp_traj_column(tr, "t"), c = lp_traj_column(tr, column);
  for (size_t i = 0; i < tr->nrows; i++)
    if (fabs(lp_traj_at(tr, i, (size_t)ct) - t) < 1e-9)
      return lp_traj_at(tr, i, (size_t)c);
  return NAN;
}

/* A rope case's run: the scenario, the chain's drape as a rope, the
 * trajectory and the summary. */
typedef struct rope_run {
  lp_scenario sc;
  rope_exact p;
  lp_traj tr;
  lp_run_summary sum;
} rope_run;

/* Builds the scenario, takes the chain's drape as the rope (mu_e its
 * friction) and runs it; LP_OK when the run completed. c->tr is to be freed
 * either way. */
static int run_rope(rope_run *c, const char *const *sets, int n, double mu_e,
                    const mbc_config *cfg) {
  memset(&c->tr, 0, sizeof c->tr);
  if (mbt_scenario(&c->sc, sets, n, cfg) || chain_rope(&c->sc, mu_e, &c->p))
    return -1;
  return mbt_run(&c->sc, &c->tr, &c->sum);
}

static void rope_cosh(const mbc_config *cfg) {
  const char *sets[] = {ROPE_SETS, "bobs.M=0", "rod.mu=0", "rod.mu_static=0", "run.t_end=0.15"};
  rope_run c;
  if (run_rope(&c, sets, MBC_COUNT(sets), 0, cfg) == LP_OK) {
    const rope_exact *p = &c.p;
    double x0 = 0.5 * (p->l0 - p->h0), k = sqrt(2 * G_STD / c.sc.string_length);
    for (int i = 0; i < 2; i++) {
      double t = i ? 0.15 : 0.1, want = x0 * (cosh(k * t) - 1);
      char note[256];
      snprintf(note, sizeof note,
               "rope, no bobs, mu = 0: z = x0 (cosh kt - 1) at t = %.2f s, x0 = %.5g m "
               "(l0 %.5g m, h0 %.5g m), k = %.5g 1/s",
               t, x0, p->l0, p->h0, k);
      report("rope_cosh", want, column_at(&c.tr, "heavy_y", t), 0.01, note);
    }
  }
  lp_traj_free(&c.tr);
}

static void rope_capstan(const mbc_config *cfg) {
  const char *sets[] = {ROPE_SETS, "bobs.M=0.02", "rod.mu=0.257", "rod.mu_static=0.257",
                        "run.t_end=0.12"};
  rope_run c;
  if (run_rope(&c, sets, MBC_COUNT(sets), 0.257, cfg) == LP_OK) {
    const rope_exact *p = &c.p;
    for (int i = 0; i < 2; i++) {
      double t = i ? 0.12 : 0.08, want = rope_position(p, t, p->l0);
      char note[256];
      snprintf(note, sizeof note,
               "heavy rope (lambda %.3g kg/m) with M = %.3g kg and no light bob, mu = 0.257: "
               "z(t = %.2f s) of the exact capstan of the moving rope (centripetal load "
               "delta z / D0 = %.3f)",
               p->lambda, p->M, t, p->delta * want / p->D0);
      report("rope_capstan", want, column_at(&c.tr, "heavy_y", t), 0.02, note);
    }
  }
  lp_traj_free(&c.tr);
}

/* The heavy string's static limit: the hanging side's weight the rod holds
 * with mu_s, T_l e^{mu_s pi} + 2 mu_s lambda r g (e^{mu_s pi} + 1)/(1 + mu_s^2). */
static void rope_hold(const mbc_config *cfg, double factor) {
  lp_scenario sc;
  rope_exact p;
  const char *probe[] = {ROPE_SETS};
  if (mbt_scenario(&sc, probe, MBC_COUNT(probe), cfg) || chain_rope(&sc, 0.3, &p))
    return;
  const double mu_s = 0.3, e = exp(mu_s * M_PI), g = G_STD;
  double hi = p.lambda * p.l0 * g * e + 2 * mu_s * p.lambda * p.r * g * (e + 1) / (1 + mu_s * mu_s);
  double M = factor * (hi / g - p.lambda * p.h0);
  char mset[64];
  snprintf(mset, sizeof mset, "bobs.M=%.17g", M);
  const char *sets[] = {ROPE_SETS, mset, "rod.mu=0.257", "rod.mu_static=0.3", "run.t_end=0.2"};
  if (mbt_scenario(&sc, sets, MBC_COUNT(sets), cfg))
    return;
  lp_traj tr = {0};
  lp_run_summary sum;
  if (mbt_run(&sc, &tr, &sum) == LP_OK) {
    double drop = fmax(sum.max_drop, sum.final_drop);
    char note[256];
    snprintf(note, sizeof note,
             "M = %.3f x the heavy string's static limit (%.5g kg; mu_s = 0.3, mu = 0.257, no "
             "light bob): %s over 0.2 s",
             factor, M / factor, factor < 1 ? "holds, drop < 1 mm" : "slips, drop > 1 cm");
    int pass = factor < 1 ? drop < 1e-3 : drop > 1e-2;
    printf("%s %s: drop %.4g m\n  %s\n", pass ? "ok  " : "FAIL",
           factor < 1 ? "rope_hold" : "rope_slip", drop, note);
    mbt_failures += !pass;
  }
  lp_traj_free(&tr);
}

static void energy(const mbc_config *cfg) {
  const char *sets[] = {"reduced.preset=massive",
                        "string.length=0.3",
                        "release.free_length=0.2",
                        "string.mass=0.006",
                        "multibody.segments=180",
                        "bobs.M=0.0195",
                        "rod.mu=0",
                        "rod.mu_static=0",
                        "run.t_end=0.25"};
  lp_scenario sc;
  if (mbt_scenario(&sc, sets, MBC_COUNT(sets), cfg))
    return;
  lp_traj tr = {0};
  lp_run_summary sum;
  if (mbt_run(&sc, &tr, &sum) == LP_OK) {
    double scale = (sc.heavy_mass + sc.light_mass + lp_mb_string_mass(&sc)) * sc.g * sc.free_length;
    double change = lp_summary_get(&sum, "energy_change", NAN);
    char note[256];
    snprintf(note, sizeof note,
             "mu = 0, string 1.5 m, M = 5 m, horizontal release, 0.25 s (wrap to %.3g rad, drop "
             "%.3g m): energy change / ((M + m + Ms) g L)",
             sum.max_wrap, sum.final_drop);
    int pass = fabs(change / scale) <= 0.01 && sum.max_wrap > lp_release_wrap(&sc) + 1;
    printf("%s energy: change %.4g J, %.3g of the scale (bound 0.01)\n  %s\n",
           pass ? "ok  " : "FAIL", change, change / scale, note);
    mbt_failures += !pass;
  }
  lp_traj_free(&tr);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_mb_heavy rope_cosh|rope_capstan|rope_hold|rope_slip|energy "
                    "[section.key=value]...\n");
    return 2;
  }
  mbc_config cfg = {(const char *const *)argv + 2, argc - 2};
  const char *c = argv[1];
  if (strcmp(c, "rope_cosh") == 0)
    rope_cosh(&cfg);
  else if (strcmp(c, "rope_capstan") == 0)
    rope_capstan(&cfg);
  else if (strcmp(c, "rope_hold") == 0)
    rope_hold(&cfg, 0.95);
  else if (strcmp(c, "rope_slip") == 0)
    rope_hold(&cfg, 1.05);
  else if (strcmp(c, "energy") == 0)
    energy(&cfg);
  else {
    fprintf(stderr, "test_mb_heavy: unknown case %s\n", c);
    return 2;
  }
  return mbt_failures ? 1 : 0;
}
