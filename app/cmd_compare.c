/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp compare A.csv B.csv: the divergence between any two runs. */
#include <cjson/cJSON.h>
#include <stdio.h>

#include "atomic_file.h"
#include "commands.h"
#include "compare.h"
#include "summary.h"

int lp_cli_cmd_compare(void *opts, lp_error *err) {
  compare_opts *o = opts;
  if ((o->json && lp_output_probe(o->json, err)) || (o->plot && lp_output_probe(o->plot, err)))
    return err->code;
  lp_traj a = {0}, b = {0};
  lp_compare_report rep;
  int rc = lp_traj_read_csv(&a, o->files[0], err);
  if (rc == LP_OK)
    rc = lp_traj_read_csv(&b, o->files[1], err);
  if (rc == LP_OK)
    rc = lp_compare_trajectories(&a, &b, &o->tol, &rep, err);
  if (rc == LP_OK)
    lp_compare_report_print(&rep, o->files[0], o->files[1], stdout);
  if (rc == LP_OK && o->json) {
    cJSON *doc = cJSON_CreateObject();
    lp_compare_report_to_json(&rep, o->files[0], o->files[1], doc);
    rc = lp_json_write_file(doc, o->json, err);
    cJSON_Delete(doc);
  }
  if (rc == LP_OK && o->plot)
    rc = lp_compare_plot(&a, &b, &rep, "A", "B", o->plot, err);
  lp_traj_free(&a);
  lp_traj_free(&b);
  if (rc == LP_OK && rep.exceeded_any)
    rc = lp_fail(err, LP_EXCEEDED, "a channel exceeded its --tol tolerance");
  return rc;
}
