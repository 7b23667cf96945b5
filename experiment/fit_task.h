/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One fit as lp fit and liblp's lp_fit_job_run ask for it: the data (files,
 * or tables of columns), the scenario, the free keys and the fit's options
 * in; the fitted model, its result and the summary's description out. The
 * CLI and the library both run fits through here, so that they read the
 * same data, build the same scenario and report the same numbers. */
#ifndef LP_FIT_TASK_H
#define LP_FIT_TASK_H

#include "fit.h"
#include "scenario_request.h"

typedef struct lp_fit_task_request {
  lp_scenario_request scenario; /* the built-in base is the report's experiment */
  lp_model_kind model;
  const char *files[LP_DATA_MAX_FILES];
  int nfiles;
  /* Columns given as tables (a time column t and any of the model's), each
   * read as a trajectory CSV of that content would be; named for reports. */
  const lp_traj *tables[LP_DATA_MAX_FILES];
  const char *table_names[LP_DATA_MAX_FILES];
  int ntables;
  const char *free[LP_FIT_MAX_PARAMS]; /* "section.key=lo:hi" */
  int nfree;
  lp_data_options data; /* tracks, reading, sigma */
  int starts;           /* 0: lp_fit_options_default's */
  int threads;          /* 0: all cores */
  lp_jac_method jacobian;
  double fd_step; /* 0: the model's default */
  const lp_progress *progress;
} lp_fit_task_request;

typedef struct lp_fit_task {
  lp_dataset data;
  lp_fit_model fm;
  lp_fit_result res;
  char description[512]; /* where the scenario came from */
  char variant[700];     /* the model, preset and scenario, as the summary names them */
} lp_fit_task;

/* Reads the data, builds the scenario and the free parameters: everything
 * that can be wrong with the input is found here, before any run (code 2). */
int lp_fit_task_prepare(const lp_fit_task_request *rq, lp_fit_task *t, lp_error *err);
/* Fits from the scenario's values (code 3 when no start converged to a finite chi2). */
int lp_fit_task_run(const lp_fit_task_request *rq, lp_fit_task *t, lp_error *err);
void lp_fit_task_free(lp_fit_task *t);

#endif
