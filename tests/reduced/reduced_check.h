/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the reduced model's test executables share (reduced_check.c, the
 * library lp_reduced_check): the failure count (test_util.h's, one for the
 * test and this file), one workspace and integrator for their runs with
 * main's method argument, the fixture tables, the closed forms they check
 * against (the capstan and Atwood accelerations, the static capstan limits of
 * a heavy string over a half-turn, the uniform rope's cosh solution), and the
 * cases and checks that more than one preset makes (the static capstan's four
 * runs, the rope's cosh law, T + V over a run), each taking the preset's own
 * settings. */
#ifndef LP_REDUCED_CHECK_H
#define LP_REDUCED_CHECK_H

#include "reduced_model.h"
#include "test_util.h"

/* Standard gravity (m/s^2), the experiment's g. */
#define RC_G_STD 9.80665

/* The workspace every run of the test uses, and the integrator they run with. */
extern lp_reduced_workspace rc_ws;
extern lp_method rc_method;

/* main's start: rc_method from its argument (NULL: fallback), then rc_ws.
 * 0, or main's exit code: 2 (prog's message) for an unknown method, 1 when
 * the workspace cannot be set up. */
int rc_start(const char *prog, const char *method, lp_method fallback);

/* main's end: frees rc_ws; test_finish(name). */
int rc_finish(const char *name);

/* Runs sc with rc_method in rc_ws (tr, unless NULL, initialised first: the
 * caller's to free); the run's code, its message on stderr when nonzero. */
int rc_run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum);

/* rc_run; when it fails, also a failure that says what. */
int rc_run_or_fail(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum, const char *what);

/* The heavy bob's mean acceleration of a run from rest, from heavy_y(t) =
 * a t^2 / 2 at t_end; NAN when the run fails. */
double rc_mean_accel(const lp_scenario *sc, lp_run_summary *sum);

/* Period of theta from its downward zero crossings (linear interpolation);
 * NAN with fewer than two. crossings, unless NULL: how many there were. */
double rc_measured_period(const lp_traj *tr, int *crossings);

/* Reads a fixture table with the n columns cols; nonzero (the message on
 * stderr) when it cannot. */
int rc_read_fixture(lp_traj *fx, const char *path, const char *const *cols, size_t n);

/* Closed forms. */

/* The heavy bob's acceleration (up positive) over a massless string wrapped
 * pi round the rod, sliding, e = e^{mu pi}: the capstan -g (M - m e) / (M + m e)
 * (Euler-Eytelwein, T_h = T_l e^{mu pi} as the heavy side falls, with Newton's
 * law for each bob); e = 1 is Atwood's machine. */
double capstan_accel(double g, double M, double m, double e);

/* The static capstan of a heavy string (density lam) at rest over a half-turn
 * of a rod of radius r, the light side's tension t_l at its tangent point:
 * the heavy side's tension holds the string up to the upper limit
 * t_l e^{mu_s pi} + 2 mu_s lam r g (e^{mu_s pi} + 1) / (1 + mu_s^2), and down
 * to the lower one, t_l e^{-mu_s pi} - 2 mu_s lam r g (e^{-mu_s pi} + 1) /
 * (1 + mu_s^2). Both from tests/rope_exact.h's tension over the half-turn at
 * rest (z' = z'' = 0), mu_e = +mu_s (about to slip down) and -mu_s (about to
 * be pulled up). */
double heavy_capstan_upper(double t_l, double lam, double r, double g, double mu_s);
double heavy_capstan_lower(double t_l, double lam, double r, double g, double mu_s);

/* The uniform rope of length S over a frictionless rod of radius r, no bobs,
 * from rest with the light side l0 long (tests/rope_exact.h at mu = 0): x =
 * (l - h) / 2 obeys x'' = (2 g / S) x, so the heavy end rises by
 * x0 (cosh(k t) - 1), x0 = (l0 - h0) / 2 (h0 the heavy side's length past the
 * half-turn), k = sqrt(2 g / S). */
double rope_cosh_x0(double S, double l0, double r);
double rope_cosh_k(double g, double S);
double rope_cosh_rise(double x0, double k, double t);

/* Cases and checks. Each takes the preset's own settings (own[0..n-1],
 * ahead of the case's) and names its lines with label. */

/* The static capstan of a heavy string over a half-turn, the light side a
 * hanging string alone (m = 0, 0.02 kg, 0.5 m of 0.67 m; mu_s = 0.3 on the
 * 3 mm rod): the heavy bob at each limit (heavy_capstan_upper/lower) times
 * 1 -+ 1e-6; inside, the string holds (drop 0), beyond it slips. One line each. */
void rc_static_capstan(const char *const *own, int n, const char *label);

/* The Atwood drape of a 0.67 m rope (0.02 kg): the light side 0.4 m, the
 * heavy side the rest past a half-turn on the 3 mm rod, no light bob, heavy
 * the heavy bob's setting ("bobs.M=..."), mu the kinetic friction's
 * ("rod.mu=...", the static the same), 0.3 s at 1e-10 / 1e-12. */
void rc_drape_scenario(lp_scenario *sc, const char *const *own, int n, const char *heavy,
                       const char *mu);

/* The drape with no bobs at mu = 0, run into tr: the heavy end follows
 * rope_cosh_rise to 1e-7 of its rise, rises more than 0.1 m, and the free
 * side stays vertical (theta, and with links the wrap at pi, to 1e-12):
 * "rope, <label>: ..." and "rope, <label>: <vertical>". */
void rc_rope_cosh(const lp_scenario *sc, const lp_traj *tr, const char *label, const char *vertical,
                  int links);

/* The looping release with a string 2.6 times the light bob (0.01 kg, M =
 * 0.02 kg), mu the friction's setting as in rc_drape_scenario, 0.3 s at
 * 1e-10 / 1e-12. */
void rc_energy_scenario(lp_scenario *sc, const char *const *own, int n, const char *mu);

/* T + V row by row: the first, the last, the largest |E - E0| and the largest
 * rise between rows. Zero it, then rc_energy_row each row's. */
typedef struct rc_energy {
  int rows;
  double e0, worst, rise, prev;
} rc_energy;
void rc_energy_row(rc_energy *w, double e);

/* The energy case's verdict: the string wound on (+1 rad) and the heavy bob
 * fell (0.05 m); conserved: |E - E0| within 1e-7 of (M + m + Ms) g L; else
 * more than 1e-3 of it lost and no rise beyond 1e-7. "<label>: ...". */
void rc_energy_verdict(const lp_scenario *sc, const lp_run_summary *sum, const rc_energy *w,
                       int conserved, const char *label);

#endif
