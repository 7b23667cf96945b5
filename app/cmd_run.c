/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp reduced and lp multibody: one model on one scenario, the summary on
 * stdout, the trajectory, the JSON summary and (multibody) the chain's node
 * positions where asked. */
#include <stdio.h>

#include "atomic_file.h"
#include "commands.h"

static int run_one(run_opts *o, lp_model_kind kind, lp_error *err) {
  o->req.runs_multibody = kind == LP_MODEL_MULTIBODY;
  lp_scenario sc;
  char desc[512];
  lp_base base = kind == LP_MODEL_REDUCED ? LP_BASE_SCRIPT : LP_BASE_EXPERIMENT;
  if (lp_scenario_build(&o->req, base, &sc, desc, sizeof desc, err) != LP_OK)
    return err->code;
  if ((o->out && lp_output_probe(o->out, err)) || (o->json && lp_output_probe(o->json, err)))
    return err->code;
  lp_reduced_workspace ws = {0};
  lp_traj traj = {0}, nodes = {0};
  lp_run_summary sum;
  int rc = kind == LP_MODEL_REDUCED ? lp_reduced_workspace_init(&ws, err) : LP_OK;
  if (rc == LP_OK) {
    if (o->nodes) {
      rc = o->out ? lp_multibody_traj_init(&traj, err) : LP_OK;
      if (rc == LP_OK)
        rc = lp_multibody_run_nodes(&sc, o->out ? &traj : NULL, &nodes, &sum, err);
    } else {
      rc = lp_run_model(kind, &ws, &sc, o->out ? &traj : NULL, &sum, err);
    }
    snprintf(sum.scenario, sizeof sum.scenario, "%s", desc);
    lp_summary_print(&sum, stdout);
  }
  if (rc == LP_OK && o->out)
    rc = lp_traj_write_csv(&traj, o->out, err);
  if (rc == LP_OK && o->nodes)
    rc = lp_traj_write_csv(&nodes, o->nodes, err);
  if (rc == LP_OK && o->json)
    rc = lp_summary_write_json(&sum, o->json, err);
  lp_traj_free(&traj);
  lp_traj_free(&nodes);
  if (kind == LP_MODEL_REDUCED)
    lp_reduced_workspace_free(&ws);
  return rc;
}

int lp_cli_cmd_reduced(void *o, lp_error *err) { return run_one(o, LP_MODEL_REDUCED, err); }
int lp_cli_cmd_multibody(void *o, lp_error *err) { return run_one(o, LP_MODEL_MULTIBODY, err); }
