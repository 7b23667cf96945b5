/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp fit: measured data in (trajectory CSVs, Tracker exports, drop tables),
 * any bounded set of scenario keys fitted by weighted least squares, for
 * either model (experiment/fit_task.c); the values with their standard
 * errors and correlations, chi2, dof and p, every residual, and the figure
 * of the data against the fitted model. */
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>

#include "atomic_file.h"
#include "commands.h"
#include "fit_report.h"
#include "summary.h"

/* Every output is checked before the fit runs. */
static int probe_outputs(const fit_opts *o, char *png, char *json_in_dir, lp_error *err) {
  if (o->out_dir) {
    if (lp_make_dirs(o->out_dir, err) != LP_OK)
      return err->code;
    lp_path_join(png, 4200, o->out_dir, "fit.png");
    lp_path_join(json_in_dir, 4200, o->out_dir, "fit.json");
  }
  const char *outputs[3] = {o->json, o->out_dir ? png : NULL, o->out_dir ? json_in_dir : NULL};
  for (int k = 0; k < 3; k++)
    if (outputs[k] && lp_output_probe(outputs[k], err) != LP_OK)
      return err->code;
  return LP_OK;
}

static int write_outputs(const fit_opts *o, const lp_fit_task *t, const char *png,
                         const char *json_in_dir, lp_error *err) {
  cJSON *doc = lp_fit_json(&t->fm, &t->res, t->variant);
  int rc = o->json ? lp_json_write_file(doc, o->json, err) : LP_OK;
  if (rc == LP_OK && o->out_dir)
    rc = lp_json_write_file(doc, json_in_dir, err);
  cJSON_Delete(doc);
  if (rc == LP_OK && o->out_dir && (rc = lp_fit_plot(png, &t->fm, &t->res, err)) == LP_OK)
    printf("wrote            %s/: fit.json, fit.png\n", o->out_dir);
  return rc;
}

int lp_cli_cmd_fit(void *opts, lp_error *err) {
  fit_opts *o = opts;
  lp_fit_task_request *rq = &o->rq;
  rq->model = o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED;
  rq->data.reading = o->reading ? LP_MEASURE_DEPTH : LP_MEASURE_DROP;
  rq->jacobian = o->jacobian ? LP_JAC_FINITE_DIFFERENCES : LP_JAC_SENSITIVITIES;
  rq->starts = (int)o->starts;
  rq->threads = (int)o->threads;
  lp_cli_progress progress;
  lp_fit_task *t = calloc(1, sizeof *t);
  char png[4200] = "", json_in_dir[4200] = "";
  int rc = t ? lp_fit_task_prepare(rq, t, err) : lp_fail(err, LP_BAD_INPUT, "out of memory");
  if (rc == LP_OK)
    rc = probe_outputs(o, png, json_in_dir, err);
  if (rc == LP_OK) {
    rq->progress = lp_cli_progress_start(&progress, "lp fit", "starts", o->quiet);
    rc = lp_fit_task_run(rq, t, err);
    lp_cli_progress_end(&progress);
  }
  if (rc == LP_OK) {
    lp_fit_print(&t->fm, &t->res, t->variant, stdout);
    rc = write_outputs(o, t, png, json_in_dir, err);
  }
  if (t)
    lp_fit_task_free(t);
  free(t);
  return rc;
}
