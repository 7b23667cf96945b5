/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fit_task.h"

#include <stdio.h>
#include <string.h>

int lp_fit_task_prepare(const lp_fit_task_request *rq, lp_fit_task *t, lp_error *err) {
  memset(t, 0, sizeof *t);
  lp_fit_model *fm = &t->fm;
  if (rq->nfiles + rq->ntables == 0 || rq->nfree == 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "lp fit: give --data FILE and at least one --free section.key=lo:hi");
  for (int k = 0; k < rq->nfree; k++) {
    if (fm->np == LP_FIT_MAX_PARAMS)
      return lp_fail(err, LP_BAD_INPUT, "--free: at most %d parameters", LP_FIT_MAX_PARAMS);
    if (lp_fit_param_parse(rq->free[k], &fm->par[fm->np++], err) != LP_OK)
      return err->code;
  }
  lp_data_options data = rq->data;
  for (int f = 0; f < rq->nfiles; f++)
    if (lp_data_read(&t->data, rq->files[f], &data, err) != LP_OK)
      return err->code;
  for (int k = 0; k < rq->ntables; k++)
    if (lp_data_read_table(&t->data, rq->table_names[k], rq->tables[k], &data, err) != LP_OK)
      return err->code;
  if (lp_data_check_tracks(&data, err) != LP_OK)
    return err->code;
  fm->model = rq->model;
  fm->jac = rq->jacobian;
  fm->fd_step = rq->fd_step;
  lp_scenario_request scenario = rq->scenario;
  scenario.runs_multibody = rq->model == LP_MODEL_MULTIBODY;
  if (lp_scenario_build(&scenario, LP_BASE_EXPERIMENT, &fm->base, t->description,
                        sizeof t->description, err) != LP_OK)
    return err->code;
  fm->data = &t->data;
  fm->threads = rq->threads;
  return lp_fit_model_prepare(fm, err);
}

int lp_fit_task_run(const lp_fit_task_request *rq, lp_fit_task *t, lp_error *err) {
  lp_fit_model *fm = &t->fm;
  lp_fit_options fo;
  lp_fit_options_default(&fo, fm->model);
  if (rq->starts > 0)
    fo.starts = rq->starts;
  fo.progress = rq->progress;
  double theta0[LP_FIT_MAX_PARAMS];
  for (int j = 0; j < fm->np; j++)
    theta0[j] = fm->par[j].key ? lp_key_get_number(&fm->base, fm->par[j].key) : 0.0;
  if (lp_fit_run(fm, theta0, &fo, &t->res, err) != LP_OK)
    return err->code;
  snprintf(t->variant, sizeof t->variant, "%s, scenario %s",
           fm->model == LP_MODEL_REDUCED ? lp_preset_name(fm->base.reduced.preset) : "ODE chain",
           t->description);
  return LP_OK;
}

void lp_fit_task_free(lp_fit_task *t) {
  lp_fit_result_free(&t->res);
  lp_fit_model_free(&t->fm);
  lp_dataset_free(&t->data);
}
