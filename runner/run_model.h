/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One call runs either model on a scenario: what validate, paper, sweep and
 * bench share. */
#ifndef LP_RUN_MODEL_H
#define LP_RUN_MODEL_H

#include "multibody_model.h"
#include "reduced_model.h"

typedef enum { LP_MODEL_REDUCED, LP_MODEL_MULTIBODY } lp_model_kind;

const char *lp_model_name(lp_model_kind kind);
/* ws is used by the reduced model (may be NULL for multibody). traj may be
 * NULL; when given it is initialised here with the model's columns. */
int lp_run_model(lp_model_kind kind, lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                 lp_run_summary *sum, lp_error *err);

#endif
