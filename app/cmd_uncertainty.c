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

static void print_report(const lp_uncertainty *u, const char *desc) {
  const lp_sweep *sw = u->sw;
  const lp_scenario *base = &sw->base.sc;
  printf("uncertainty      %s model (%s), scenario %s\n", lp_model_name(u->model),
         u->model == LP_MODEL_REDUCED ? lp_preset_name(base->reduced.preset) : "ODE chain", desc);
  for (size_t r = 0; r < sw->nrandom; r++) {
    const lp_key_def *k = lp_key_find(sw->random[r].section, sw->random[r].name, NULL);
    printf("input            %s.%s = %.6g, sigma %.4g (%s)\n", k->section, k->name,
           lp_key_get_number(base, k), sw->random[r].sigma,
           sw->random[r].dist == LP_DRAW_NORMAL ? "normal" : "uniform");
  }
  printf("samples          %zu, seed %lu: %zu ran (%zu arrested), %zu rejected by the scenario's "
         "rules, %zu failed\n",
         u->nsamples, sw->seed, u->ran, u->arrested, u->rejected, u->failed);
  printf("drop at arrest   mean %.6f m, std %.4g m, median %.6f m, 5-95%% [%.6f, %.6f] m\n",
         u->drop_mean, u->drop_std, u->drop_median, u->drop_p05, u->drop_p95);
  if (isfinite(u->drop_std_linear))
    printf("linear           std %.4g m from CVODES sensitivities (MC/linear %.4f)\n",
           u->drop_std_linear, u->drop_std / u->drop_std_linear);
}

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
  lp_sweep *sw = &o->sw;
  lp_model_kind model = o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED;
  if (sw->nrandom == 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "lp uncertainty: give at least one --uncertain section.key=SIGMA");
  sw->samples = (size_t)(o->samples > 0 ? o->samples : model == LP_MODEL_REDUCED ? 1000 : 40);
  sw->models = model == LP_MODEL_REDUCED ? LP_SWEEP_REDUCED : LP_SWEEP_MULTIBODY;
  sw->seed = (unsigned long)o->seed;
  for (int f = 0; f < o->nfiles; f++)
    if (lp_data_read(data, o->files[f], &o->data_opts, err) != LP_OK)
      return err->code;
  if (lp_data_check_tracks(&o->data_opts, err) != LP_OK)
    return err->code;
  o->req.runs_multibody = model == LP_MODEL_MULTIBODY;
  lp_scenario base;
  if (lp_scenario_build(&o->req, LP_BASE_EXPERIMENT, &base, desc, ndesc, err) != LP_OK)
    return err->code;
  lp_builder_init(&sw->base, LP_BASE_SCRIPT);
  sw->base.sc = base;
  sw->base.for_multibody = o->req.runs_multibody;
  if (lp_sweep_prepare(sw, err) != LP_OK)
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
      print_report(&u, desc);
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
