/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multibody model's validation cases, shared by the ctest executables and
 * the study driver (mb_study). Each case builds its scenario from the report's
 * experiment (lp_scenario_default_experiment), the case's own geometry, then
 * the configuration under test ("section.key=value" strings, which may also
 * override the case's N and dt), runs lp_multibody_run and compares what it
 * measured with a value from mechanics. Expected values never come from the
 * model's output. */
#ifndef MB_CASES_H
#define MB_CASES_H

#include "multibody_model.h"

typedef struct mbc_result {
  char name[48];
  double expected; /* from mechanics */
  double measured;
  double error; /* relative |measured/expected - 1|, or absolute where noted */
  double tol;   /* the validation bound */
  int pass;
  int rc;      /* the run's exit code */
  double wall; /* s, all runs of the case */
  long steps;
  int segments;
  double dt;
  char note[1280];
} mbc_result;

/* The number of strings in an array of settings. */
#define MBC_COUNT(sets) ((int)(sizeof(sets) / sizeof((sets)[0])))

/* The energy case's pendulum (mbc_energy): the light bob swinging 0.5 rad on
 * 0.3 m of the real string, mu = 0, the heavy bob held, N = 60 at
 * dt = 2.5e-4 s for 1 s. The drag test swings the same pendulum through air. */
#define MBC_SWING_SETS                                                                             \
  "string.length=0.35", "release.free_length=0.3", "string.mass=2.09e-4", "release.theta0=0.5",    \
      "rod.mu=0", "rod.mu_static=0", "multibody.heavy_fixed=true", "multibody.segments=60",        \
      "multibody.dt=2.5e-4", "run.t_end=1.0"

/* A configuration: "section.key=value" strings applied last. */
typedef struct mbc_config {
  const char *const *sets;
  int n;
} mbc_config;

/* Builds a scenario: experiment base, then a (case), then b (configuration).
 * Returns 2 with err set on a rejected value. */
int mbc_scenario(lp_scenario *sc, const char *const *a, int na, const mbc_config *b, lp_error *err);

/* Runs a scenario with a trajectory (initialised here; the caller frees it):
 * lp_multibody_run's exit code, err saying why it failed. */
int mbc_run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum, lp_error *err);

/* Least-squares quadratic y = c0 + c1 t + c2 t^2 through the trajectory's
 * column over t in [t1, t2]; returns the number of points (0: too few). */
int mbc_fit_quadratic(const lp_traj *tr, const char *column, double t1, double t2, double c[3]);

/* Period of a column's oscillation about `level`: twice the mean interval
 * between its crossings of it (both ways, linear interpolation between
 * rows); 0 when fewer than two crossings. */
double mbc_period(const lp_traj *tr, const char *column, double level, int *crossings);

/* Small-amplitude angular frequency of a hanging uniform string (length L,
 * linear density lambda) with a point bob m at its free end, fixed at the
 * top: the lowest root of the Bessel-function frequency equation of the
 * continuous string (J0, Y0 of 2 omega sqrt(xi / g), xi = m / lambda + s). */
double mbc_hanging_string_omega(double L, double lambda, double m, double g);

/* Capstan: heavy bob acceleration g (M - m E) / (M + m E), E = e^{mu sigma}. */
double mbc_capstan_accel(double M, double m, double mu, double sigma, double g);

/* The cases. Each fills r and returns r->pass. */
int mbc_atwood(const mbc_config *cfg, mbc_result *r);
int mbc_capstan(const mbc_config *cfg, int turns_extra, mbc_result *r); /* wrap pi (+2 pi) */
/* The end tensions (impulse means over the window): Atwood's 2 m M g/(m + M)
 * at mu = 0, and the capstan ratio T_heavy / T_light = e^{mu pi} sliding. */
int mbc_atwood_tension(const mbc_config *cfg, mbc_result *r);
int mbc_capstan_tension_ratio(const mbc_config *cfg, mbc_result *r);
int mbc_hold(const mbc_config *cfg, mbc_result *r); /* M/m = 0.95 e^{mu_s pi}: holds */
int mbc_slip(const mbc_config *cfg, mbc_result *r); /* M/m = 1.1 e^{mu_s pi}: slips */
int mbc_pendulum(const mbc_config *cfg, mbc_result *r);
int mbc_energy(const mbc_config *cfg, mbc_result *r);
int mbc_energy_no_rod(const mbc_config *cfg, mbc_result *r);
/* The case named atwood, atwood_tension, capstan_tension_ratio, capstan_pi,
 * capstan_3pi, hold, slip, pendulum, energy or energy_no_rod: its r->pass,
 * or -1 (r untouched) for any other name. */
int mbc_run_named(const char *name, const mbc_config *cfg, mbc_result *r);
/* Final drop of a case run at (N, dt) against (2N, dt) or (N, dt/2):
 * which = 'N' or 't'. base: the run's scenario strings. */
int mbc_convergence(const mbc_config *cfg, const char *const *base, int nbase, char which,
                    double tol, mbc_result *r);

/* The looping run of the experiment at mass ratio M/m (default config plus
 * cfg); fills the summary. */
int mbc_looping(const mbc_config *cfg, double mass_ratio, lp_run_summary *sum, lp_traj *traj,
                lp_error *err);

#endif
