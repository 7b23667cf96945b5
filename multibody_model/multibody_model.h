/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The looping pendulum as an Open Dynamics Engine chain of capsules over a
 * static rod with Coulomb friction contacts: none of the reduced model's
 * assumptions. Writes the same trajectory columns as the reduced model. */
#ifndef LP_MULTIBODY_MODEL_H
#define LP_MULTIBODY_MODEL_H

#include "scenario.h"
#include "summary.h"
#include "traj.h"

/* Sets up the trajectory's columns: docs/design.md's, then the multibody extras. */
int lp_multibody_traj_init(lp_traj *traj, lp_error *err);

/* Runs the scenario. traj may be NULL (summary only). Returns 0, 2 for a
 * scenario the chain cannot represent, or 3 when the simulation fails (the
 * message names what happened and the simulated time). */
int lp_multibody_run(const lp_scenario *sc, lp_traj *traj, lp_run_summary *sum, lp_error *err);

/* The heavy bob's y in the rod frame at release (m, negative: it hangs below
 * the rod), from the chain's own release drape: measured positions of the
 * heavy bob are compared with this plus heavy_y. Code 2 (err set) when the
 * chain cannot represent the scenario. */
int lp_multibody_release_heavy_y(const lp_scenario *sc, double *y, lp_error *err);

/* The same run, also recording the chain's node positions at every output
 * row into nodes (initialised here): t, then x_k, y_k for k = 0 (the heavy
 * bob) .. N (the light bob), in m. nodes may be NULL (then it is the run above). */
int lp_multibody_run_nodes(const lp_scenario *sc, lp_traj *traj, lp_traj *nodes,
                           lp_run_summary *sum, lp_error *err);

#endif
