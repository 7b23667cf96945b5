/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "run_model.h"

const char *lp_model_name(lp_model_kind kind) {
  return kind == LP_MODEL_REDUCED ? "reduced" : "multibody";
}

int lp_run_model(lp_model_kind kind, lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                 lp_run_summary *sum, lp_error *err) {
  if (traj) {
    int rc = kind == LP_MODEL_REDUCED ? lp_reduced_traj_init(traj, err)
                                      : lp_multibody_traj_init(traj, err);
    if (rc != LP_OK)
      return rc;
  }
  if (kind == LP_MODEL_REDUCED)
    return lp_reduced_run(ws, sc, traj, sum, err);
  return lp_multibody_run(sc, traj, sum, err);
}
