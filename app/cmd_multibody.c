/* lp multibody: the ODE capsule chain for one scenario. */
#include <stdio.h>
#include <string.h>

#include "cli_common.h"
#include "multibody_model.h"

int lp_cmd_multibody(int argc, char **argv) {
  lp_error err;
  lp_error_clear(&err);
  static lp_cli_scenario opts;
  const char *out = NULL, *json = NULL;
  for (int i = 1; i < argc; i++) {
    int used = lp_cli_scenario_option(&opts, argc, argv, &i, &err);
    if (used < 0)
      return lp_cli_report(&err);
    if (used)
      continue;
    if (strcmp(argv[i], "--out") == 0) {
      if (!(out = lp_cli_value(argc, argv, &i, &err)))
        return lp_cli_report(&err);
    } else if (strcmp(argv[i], "--json") == 0) {
      if (!(json = lp_cli_value(argc, argv, &i, &err)))
        return lp_cli_report(&err);
    } else {
      lp_fail(&err, LP_BAD_INPUT, "lp multibody: unknown option '%s'", argv[i]);
      return lp_cli_report(&err);
    }
  }
  lp_scenario sc;
  char desc[512];
  if (lp_cli_build_scenario(&opts, LP_BASE_EXPERIMENT, &sc, desc, sizeof desc, &err) != LP_OK)
    return lp_cli_report(&err);

  lp_traj traj = {0};
  lp_run_summary sum;
  int rc = LP_OK;
  if (out)
    rc = lp_multibody_traj_init(&traj, &err);
  if (rc == LP_OK) {
    rc = lp_multibody_run(&sc, out ? &traj : NULL, &sum, &err);
    snprintf(sum.scenario, sizeof sum.scenario, "%s", desc);
    lp_summary_print(&sum, stdout);
  }
  if (rc == LP_OK && out)
    rc = lp_traj_write_csv(&traj, out, &err);
  if (rc == LP_OK && json)
    rc = lp_summary_write_json(&sum, json, &err);
  lp_traj_free(&traj);
  return lp_cli_report(&err);
}
