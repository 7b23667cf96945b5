/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A model's predictions of a dataset, and their derivatives with respect to
 * the free parameters: what a least-squares fit, a sensitivity and an
 * uncertainty run all need.
 *
 * A dataset asks for one run per scenario: the base scenario for time series
 * (trajectory CSVs, Tracker files), and one per drop-table row (the base
 * with M = mass_ratio x m). The reduced model's derivatives come from
 * CVODES' forward sensitivities (one run per scenario); the multibody
 * model's from central differences, every perturbed run in parallel. */
#ifndef LP_FIT_MODEL_H
#define LP_FIT_MODEL_H

#include "data.h"
#include "run_model.h"

enum { LP_FIT_MAX_PARAMS = LP_SENS_MAX };

/* A free parameter: a numeric scenario key, or data.t0 (the release time in
 * the data's clock: the model's time is t - t0). */
typedef struct lp_fit_param {
  char name[96];
  const lp_key_def *key; /* NULL: data.t0 */
  double lo, hi;
} lp_fit_param;

/* Parses "section.key=lo:hi" (bounded, lo < hi, finite). Code 2 naming it. */
int lp_fit_param_parse(const char *spec, lp_fit_param *out, lp_error *err);

typedef enum { LP_JAC_SENSITIVITIES, LP_JAC_FINITE_DIFFERENCES } lp_jac_method;

typedef struct lp_fit_model {
  lp_model_kind model;
  lp_scenario base; /* the scenario the parameters are set into */
  const lp_dataset *data;
  int np;
  lp_fit_param par[LP_FIT_MAX_PARAMS];
  lp_jac_method jac; /* reduced: sensitivities (default); multibody: differences */
  double fd_step;    /* central-difference step, as a fraction of each range */
  int threads;       /* parallel runs (0: all cores) */
  /* filled by lp_fit_model_prepare */
  int need_base;            /* time series present: run the base scenario */
  int *column_of;           /* per datum: the model's column (LP_MEASURE_COLUMN), or -1 */
  lp_reduced_workspace *ws; /* one per thread, reused by every evaluation */
  int nws;
  /* statistics */
  long runs;         /* model runs made */
  long not_arrested; /* drop rows whose model never arrested (compared at t_end) */
} lp_fit_model;

/* Checks the data against the model (every column exists, data.t0 only with
 * time series, bobs.M not free with a drop table) and sets t_end to cover
 * the latest datum. Code 2 naming the file, line and column or key. */
int lp_fit_model_prepare(lp_fit_model *fm, lp_error *err);
void lp_fit_model_free(lp_fit_model *fm);

/* The model's value of every datum at parameters theta (values may be NULL
 * when only J is wanted), and, where J is not NULL,
 * J[k * np + j] = d value_k / d theta_j. Code 3 (err set) when a run
 * fails: the message names the scenario and the parameters. */
int lp_fit_model_eval(lp_fit_model *fm, const double *theta, double *values, double *J,
                      lp_error *err);

/* One plain run at theta (group -1 the base, else a drop-table row): its
 * trajectory (traj may be NULL), summary and the heavy bob's y at release. */
int lp_fit_model_run(const lp_fit_model *fm, const double *theta, int group, lp_traj *traj,
                     lp_run_summary *sum, double *heavy_y_release, lp_error *err);

/* The scenario of a run at theta: group -1 the base, else a drop-table row. */
void lp_fit_model_scenario(const lp_fit_model *fm, const double *theta, int group, lp_scenario *sc);

#endif
