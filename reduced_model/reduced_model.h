/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs the reduced model of a scenario: integrates eqs. (6), (21), (22) with
 * SUNDIALS, switches the heavy bob between sliding down, sliding up and
 * sticking at the roots SUNDIALS finds, and reports the events. */
#ifndef LP_REDUCED_MODEL_H
#define LP_REDUCED_MODEL_H

#include "integrator.h"
#include "reduced_params.h"
#include "summary.h"
#include "traj.h"

/* Called at every trajectory row with the variant's whole state (n numbers:
 * preset links has its links' angles there, which the trajectory's columns
 * do not hold) and the heavy bob's mode; NULL: none. */
typedef void (*lp_reduced_row_hook)(void *user, double t, const double *state, int n,
                                    lp_heavy_mode mode);

/* Reusable solver memory: one per thread in sweeps. */
typedef struct lp_reduced_workspace {
  lp_integrator ig;
  lp_reduced_row_hook on_row; /* set after lp_reduced_workspace_init, or left NULL */
  void *row_user;
} lp_reduced_workspace;

int lp_reduced_workspace_init(lp_reduced_workspace *ws, lp_error *err);
void lp_reduced_workspace_free(lp_reduced_workspace *ws);

/* Extra trajectory columns after DESIGN.md's required ones. */
#define LP_REDUCED_NEXTRA 3
extern const char *const lp_reduced_extra_columns[LP_REDUCED_NEXTRA];

/* The mutable state of a run (the scenario stays fixed). */
typedef struct lp_reduced_state {
  double t;
  double s[LP_REDUCED_MAXSTATE]; /* the variant's state (reduced_variant.h) */
  lp_heavy_mode mode;
} lp_reduced_state;

/* traj may be NULL: then only the summary is produced, with no output grid
 * (sweeps, benchmarks). traj must come from lp_traj_init with the extra
 * columns above. Returns 0, or 3 with err set when the simulation fails; the
 * summary then says what happened and when. */
int lp_reduced_run(lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                   lp_run_summary *sum, lp_error *err);

/* Forward sensitivities of a run to ns parameters, from CVODES (the run uses
 * CVODE Adams, or BDF when asked, whatever reduced.method says). The caller
 * fills the request; the run fills the results.
 *
 * Across an event that changes the equations (the heavy bob stopping,
 * sticking or breaking free) the sensitivities jump: with the event time
 * t*(p) from the root g(y(t*), p) = 0, d(t*)/dp = -(dg/dp + dg/dy s) / (dg/dy f-),
 * and with the state reset y+ = h(y-) (the heavy bob's velocity set to 0),
 * s+ = H s- + (H f- - f+) d(t*)/dp, H = dh/dy (the classical jump condition of
 * sensitivity analysis for hybrid systems). The arrest drop's derivative
 * then needs no event term: the heavy bob's velocity is zero there. */
typedef struct lp_reduced_sens {
  /* request */
  int ns;
  double p[LP_SENS_MAX];    /* the parameters' values, as the scenario holds them */
  double pbar[LP_SENS_MAX]; /* their scales (|p|, or a typical size where p = 0) */
  /* Writes parameter values into a scenario: the keys' fields and whatever
   * follows from them (a drop-table row's M = ratio x m). */
  void (*apply)(lp_scenario *sc, const double *p, void *user);
  void *user;
  /* results, d(figure)/d(p_i) */
  double d_arrest_drop[LP_SENS_MAX], d_arrest_time[LP_SENS_MAX], d_final_drop[LP_SENS_MAX];
  /* With a trajectory: d(column)/d(p_i) at every row, rows x columns x ns
   * (malloc'd; free with lp_reduced_sens_free). */
  double *d_rows;
  size_t nrows, ncols;
} lp_reduced_sens;

/* lp_reduced_run with forward sensitivities (sens may be NULL: the plain run). */
int lp_reduced_run_sens(lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                        lp_reduced_sens *sens, lp_run_summary *sum, lp_error *err);
void lp_reduced_sens_free(lp_reduced_sens *sens);

/* Convenience for callers that want the columns set up. */
int lp_reduced_traj_init(lp_traj *traj, lp_error *err);

#endif
