/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp sensitivity: how the heavy bob's drop at arrest answers each input:
 * d(drop)/d(key), the elasticity (key / drop) d(drop)/d(key) and d(arrest
 * time)/d(key), for every physical key or those given; --check adds the
 * reduced model's central differences beside its CVODES sensitivities
 * (experiment/sensitivity.c). */
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>

#include "atomic_file.h"
#include "commands.h"
#include "sensitivity.h"
#include "summary.h"

int lp_cli_cmd_sensitivity(void *opts, lp_error *err) {
  sensitivity_opts *o = opts;
  lp_sensitivity_task_request rq = {o->req,  o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED,
                                    o->keys, o->check,
                                    o->step, (int)o->threads};
  if (o->json && lp_output_probe(o->json, err) != LP_OK)
    return err->code;
  lp_sensitivity_task *t = malloc(sizeof *t);
  if (!t)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  int rc = lp_sensitivity_task_run(&rq, t, err);
  const lp_sensitivity *check = t->checked ? &t->check : NULL;
  if (rc == LP_OK) {
    lp_sensitivity_print(&t->s, check, rq.model, &t->sc, t->description, stdout);
    printf("cost             %ld model runs\n", t->s.runs + (check ? check->runs : 0));
  }
  if (rc == LP_OK && o->json) {
    cJSON *doc = lp_sensitivity_json(&t->s, check, rq.model);
    rc = lp_json_write_file(doc, o->json, err);
    cJSON_Delete(doc);
  }
  free(t);
  return rc;
}
