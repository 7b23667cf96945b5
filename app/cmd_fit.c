/* lp fit: measured data in (trajectory CSVs, Tracker exports, drop tables),
 * any bounded set of scenario keys fitted by weighted least squares, for
 * either model; the values with their standard errors and correlations,
 * chi2, dof and p, every residual, and the figure of the data against the
 * fitted model. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "commands.h"
#include "fit_report.h"
#include "summary.h"

/* Reads the data, builds the scenario and checks every output: everything
 * that can be wrong with the input is found before any run. */
static int prepare(fit_opts *o, lp_dataset *data, char *desc, size_t ndesc, char *png,
                   char *json_in_dir, lp_error *err) {
  lp_fit_model *fm = &o->fm;
  if (o->nfiles == 0 || fm->np == 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "lp fit: give --data FILE and at least one --free section.key=lo:hi");
  o->data_opts.reading = o->reading ? LP_MEASURE_DEPTH : LP_MEASURE_DROP;
  o->data_opts.sigma = o->sigma;
  for (int f = 0; f < o->nfiles; f++)
    if (lp_data_read(data, o->files[f], &o->data_opts, err) != LP_OK)
      return err->code;
  if (lp_data_check_tracks(&o->data_opts, err) != LP_OK)
    return err->code;
  fm->model = o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED;
  fm->jac = o->jacobian ? LP_JAC_FINITE_DIFFERENCES : LP_JAC_SENSITIVITIES;
  fm->fd_step = o->fd_step;
  o->req.runs_multibody = fm->model == LP_MODEL_MULTIBODY;
  if (lp_scenario_build(&o->req, LP_BASE_EXPERIMENT, &fm->base, desc, ndesc, err) != LP_OK)
    return err->code;
  fm->data = data;
  fm->threads = (int)o->threads;
  if (lp_fit_model_prepare(fm, err) != LP_OK)
    return err->code;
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

int lp_cli_cmd_fit(void *opts, lp_error *err) {
  fit_opts *o = opts;
  lp_fit_model *fm = &o->fm;
  lp_dataset *data = calloc(1, sizeof *data);
  lp_fit_result *res = calloc(1, sizeof *res);
  char desc[512], png[4200] = "", json_in_dir[4200] = "";
  int rc = data && res ? prepare(o, data, desc, sizeof desc, png, json_in_dir, err)
                       : lp_fail(err, LP_BAD_INPUT, "out of memory");
  lp_fit_options fo;
  lp_fit_options_default(&fo, fm->model);
  if (o->starts > 0)
    fo.starts = (int)o->starts;
  lp_cli_progress progress;
  fo.progress = lp_cli_progress_start(&progress, "lp fit", "starts", o->quiet);
  double theta0[LP_FIT_MAX_PARAMS];
  for (int j = 0; rc == LP_OK && j < fm->np; j++)
    theta0[j] = fm->par[j].key ? lp_key_get_number(&fm->base, fm->par[j].key) : 0.0;
  int fitted = rc == LP_OK && lp_fit_run(fm, theta0, &fo, res, err) == LP_OK;
  lp_cli_progress_end(&progress);
  if (fitted) {
    char variant[700];
    snprintf(variant, sizeof variant, "%s, scenario %s",
             fm->model == LP_MODEL_REDUCED ? lp_preset_name(fm->base.reduced.preset) : "ODE chain",
             desc);
    lp_fit_print(fm, res, variant, stdout);
    cJSON *doc = lp_fit_json(fm, res, variant);
    if (o->json)
      lp_json_write_file(doc, o->json, err);
    if (err->code == LP_OK && o->out_dir)
      lp_json_write_file(doc, json_in_dir, err);
    cJSON_Delete(doc);
    if (err->code == LP_OK && o->out_dir && lp_fit_plot(png, fm, res, err) == LP_OK)
      printf("wrote            %s/: fit.json, fit.png\n", o->out_dir);
  }
  if (res)
    lp_fit_result_free(res);
  lp_fit_model_free(fm);
  if (data)
    lp_dataset_free(data);
  free(res);
  free(data);
  return err->code;
}
