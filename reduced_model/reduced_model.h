/* Runs the reduced model of a scenario: integrates eqs. (6), (21), (22) with
 * SUNDIALS, switches the heavy bob between sliding down, sliding up and
 * sticking at the roots SUNDIALS finds, and reports the events. */
#ifndef LP_REDUCED_MODEL_H
#define LP_REDUCED_MODEL_H

#include "integrator.h"
#include "reduced_physics.h"
#include "summary.h"
#include "traj.h"

/* Reusable solver memory: one per thread in sweeps. */
typedef struct lp_reduced_workspace {
  lp_integrator ig;
} lp_reduced_workspace;

int lp_reduced_workspace_init(lp_reduced_workspace *ws, lp_error *err);
void lp_reduced_workspace_free(lp_reduced_workspace *ws);

/* Extra trajectory columns after DESIGN.md's required ones. */
#define LP_REDUCED_NEXTRA 3
extern const char *const lp_reduced_extra_columns[LP_REDUCED_NEXTRA];

/* The mutable state of a run (the scenario stays fixed). */
typedef struct lp_reduced_state {
  double t;
  double s[LP_REDUCED_NSTATE];
  lp_heavy_mode mode;
} lp_reduced_state;

/* traj may be NULL: then only the summary is produced, with no output grid
 * (sweeps, benchmarks). traj must come from lp_traj_init with the extra
 * columns above. Returns 0, or 3 with err set when the simulation fails; the
 * summary then says what happened and when. */
int lp_reduced_run(lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                   lp_run_summary *sum, lp_error *err);

/* Convenience for callers that want the columns set up. */
int lp_reduced_traj_init(lp_traj *traj, lp_error *err);

#endif
