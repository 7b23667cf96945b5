/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp uncertainty: stated input uncertainties propagated by Monte Carlo
 * (experiment/uncertainty.c): the mean, standard deviation and 5-95% band of
 * the drop at arrest, the linear propagation from CVODES sensitivities
 * beside it (reduced model), and heavy_y(t) with its band against any data
 * given. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "atomic_file.h"
#include "commands.h"
#include "summary.h"
#include "uncertainty.h"

static int write_outputs(const uncertainty_opts *o, const lp_uncertainty *u, const lp_dataset *data,
                         lp_error *err) {
  cJSON *doc = lp_uncertainty_json(u);
  char path[4200];
  int rc = o->json ? lp_json_write_file(doc, o->json, err) : LP_OK;
  if (rc == LP_OK && o->out_dir)
    rc = lp_json_write_file(doc, lp_path_join(path, sizeof path, o->out_dir, "uncertainty.json"),
                            err);
  cJSON_Delete(doc);
  if (rc == LP_OK && o->out_dir)
    rc = lp_uncertainty_write_samples(u, lp_path_join(path, sizeof path, o->out_dir, "samples.csv"),
                                      err);
  if (rc == LP_OK && o->out_dir)
    rc = lp_uncertainty_plot(u, data,
                             lp_path_join(path, sizeof path, o->out_dir, "uncertainty.png"), err);
  if (rc == LP_OK && o->out_dir)
    printf("wrote            %s/: uncertainty.json, uncertainty.png, samples.csv\n", o->out_dir);
  return rc;
}

/* The data, the base scenario and the outputs, all checked before any run. */
static int prepare(uncertainty_opts *o, lp_dataset *data, char *desc, size_t ndesc, lp_error *err) {
  o->rq.model = o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED;
  o->rq.sweep = &o->sw;
  o->rq.seed = (unsigned long)o->seed;
  if (lp_uncertainty_prepare(&o->rq, data, desc, ndesc, err) != LP_OK)
    return err->code;
  if (o->out_dir) {
    if (lp_make_dirs(o->out_dir, err) != LP_OK)
      return err->code;
    const char *outs[3] = {"uncertainty.json", "uncertainty.png", "samples.csv"};
    for (int k = 0; k < 3; k++) {
      char path[4200];
      if (lp_output_probe(lp_path_join(path, sizeof path, o->out_dir, outs[k]), err) != LP_OK)
        return err->code;
    }
  }
  if (o->json && lp_output_probe(o->json, err) != LP_OK)
    return err->code;
  return LP_OK;
}

int lp_cli_cmd_uncertainty(void *opts, lp_error *err) {
  uncertainty_opts *o = opts;
  lp_dataset *data = calloc(1, sizeof *data);
  char desc[512];
  int rc =
      data ? prepare(o, data, desc, sizeof desc, err) : lp_fail(err, LP_BAD_INPUT, "out of memory");
  if (rc == LP_OK) {
    lp_uncertainty u;
    lp_cli_progress progress;
    const lp_progress *p = lp_cli_progress_start(&progress, "lp uncertainty", "samples", o->quiet);
    rc = lp_uncertainty_run(&u, &o->sw, o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED,
                            (int)o->threads, p, err);
    lp_cli_progress_end(&progress);
    if (u.samples)
      lp_uncertainty_print(&u, desc, stdout);
    if (rc == LP_OK)
      rc = write_outputs(o, &u, data, err);
    lp_uncertainty_free(&u);
  }
  lp_sweep_free(&o->sw);
  if (data)
    lp_dataset_free(data);
  free(data);
  return rc;
}
