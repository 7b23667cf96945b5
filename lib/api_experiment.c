/* SPDX-License-Identifier: GPL-3.0-or-later */
/* liblp's experiment: fits, sensitivities, Monte Carlo uncertainty and the
 * animation, each through the same task the CLI runs (the experiment's tasks,
 * uncertainty.c, animate_request.c), so that the reports are the CLI's
 * --json files and the texts what it prints. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "animate.h"
#include "api_internal.h"
#include "fit_report.h"
#include "fit_task.h"
#include "paths.h"
#include "sensitivity.h"
#include "uncertainty.h"

/* ---------- shared ---------- */

int lp_api_model(const char *name, lp_model_kind *out, lp_error *err) {
  if (!name || strcmp(name, "reduced") == 0)
    *out = LP_MODEL_REDUCED;
  else if (strcmp(name, "multibody") == 0)
    *out = LP_MODEL_MULTIBODY;
  else
    return lp_fail(err, LP_BAD_INPUT, "--model '%s': expected reduced or multibody", name);
  return LP_OK;
}

int lp_api_request(const lp_scenario_args *a, int runs_multibody, lp_scenario_request *out,
                   lp_error *err) {
  memset(out, 0, sizeof *out);
  out->scenario_path = a->scenario_file;
  out->preset = a->preset;
  out->runs_multibody = runs_multibody;
  /* Positions on `lp CMD [--scenario F] [--preset P] --set s1 --set s2 ...`. */
  int pos = 3 + (a->scenario_file ? 2 : 0) + (a->preset ? 2 : 0);
  for (size_t k = 0; k < a->nsets; k++, pos += 2)
    if (lp_scenario_request_add_set(out, a->sets[k], pos, err) != LP_OK)
      return err->code;
  return LP_OK;
}

int lp_api_scenario(const lp_scenario_args *a, lp_scenario_request *out, lp_model_kind *model,
                    lp_error *err) {
  memset(out, 0, sizeof *out);
  if (lp_api_model(a->model, model, err) != LP_OK)
    return err->code;
  return lp_api_request(a, *model == LP_MODEL_MULTIBODY, out, err);
}

/* A job's report (doc, deleted here) and text (what print writes). */
int lp_api_job_texts(struct cJSON *doc, void (*print)(const void *job, FILE *out), const void *job,
                     char **report, char **text, lp_error *err) {
  *report = lp_api_json_text(doc);
  cJSON_Delete(doc);
  *text = lp_api_capture(print, job);
  return *report && *text ? LP_OK : lp_fail(err, LP_BAD_INPUT, "out of memory");
}

lp_table *lp_table_new(const char *const *names, size_t ncols, const double *data, size_t nrows,
                       lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_table *t = calloc(1, sizeof *t);
  if (!t || lp_traj_init_named(&t->tr, names, ncols, &err) != LP_OK) {
    if (t)
      lp_traj_free(&t->tr);
    free(t);
    return err.code ? (lp_api_report(st, &err), NULL)
                    : lp_api_fail_null(st, &err, LP_BAD_INPUT, "out of memory");
  }
  /* Not through lp_traj_append: a measured table may say "not measured" with NaN. */
  t->tr.data = malloc((nrows * ncols + 1) * sizeof *t->tr.data);
  if (!t->tr.data) {
    lp_table_free(t);
    return lp_api_fail_null(st, &err, LP_BAD_INPUT, "out of memory");
  }
  memcpy(t->tr.data, data, nrows * ncols * sizeof *data);
  t->tr.nrows = t->tr.cap = nrows;
  lp_api_report(st, &err);
  return t;
}

/* Tracker tracks ("NAME=heavy|light") into the data options. */
static int add_tracks(lp_data_options *o, const char *const *tracks, size_t n, lp_error *err) {
  for (size_t k = 0; k < n; k++)
    if (lp_data_track_option(o, tracks[k], err) != LP_OK)
      return err->code;
  return LP_OK;
}

static int take_files(const char **dst, int *n, const char *const *src, size_t count,
                      lp_error *err) {
  if (count > LP_DATA_MAX_FILES)
    return lp_fail(err, LP_BAD_INPUT, "--data: at most %d files", LP_DATA_MAX_FILES);
  for (size_t k = 0; k < count; k++)
    dst[(*n)++] = src[k];
  return LP_OK;
}

/* ---------- fits ---------- */

struct lp_fit_job {
  lp_fit_task task;
  char *report, *text;
  char table_names[LP_DATA_MAX_FILES][32];
};

static void print_fit(const void *job, FILE *out) {
  const lp_fit_task *t = &((const lp_fit_job *)job)->task;
  lp_fit_print(&t->fm, &t->res, t->variant, out);
}

static int fit_request(const lp_fit_request *req, lp_fit_job *job, lp_fit_task_request *rq,
                       lp_error *err) {
  memset(rq, 0, sizeof *rq);
  if (lp_api_scenario(&req->scenario, &rq->scenario, &rq->model, err) != LP_OK ||
      take_files(rq->files, &rq->nfiles, req->data_files, req->ndata_files, err) != LP_OK)
    return err->code;
  if (req->ndata_tables + req->ndata_files > LP_DATA_MAX_FILES)
    return lp_fail(err, LP_BAD_INPUT, "data: at most %d files and tables", LP_DATA_MAX_FILES);
  for (size_t k = 0; k < req->ndata_tables; k++) {
    const char *name = req->data_table_names ? req->data_table_names[k] : NULL;
    if (!name) {
      snprintf(job->table_names[k], sizeof job->table_names[k], "table %zu", k + 1);
      name = job->table_names[k];
    }
    rq->tables[rq->ntables] = &req->data_tables[k]->tr;
    rq->table_names[rq->ntables++] = name;
  }
  if (req->nfree > LP_FIT_MAX_PARAMS)
    return lp_fail(err, LP_BAD_INPUT, "--free: at most %d parameters", LP_FIT_MAX_PARAMS);
  for (size_t k = 0; k < req->nfree; k++)
    rq->free[rq->nfree++] = req->free[k];
  rq->data.reading = LP_MEASURE_DROP;
  if (req->reading && strcmp(req->reading, "depth") == 0)
    rq->data.reading = LP_MEASURE_DEPTH;
  else if (req->reading && strcmp(req->reading, "drop") != 0)
    return lp_fail(err, LP_BAD_INPUT, "--reading '%s': expected drop or depth", req->reading);
  if (req->sigma < 0 || !isfinite(req->sigma))
    return lp_fail(err, LP_BAD_INPUT, "--sigma '%g': expected a number > 0", req->sigma);
  rq->data.sigma = req->sigma;
  rq->jacobian = LP_JAC_SENSITIVITIES;
  if (req->jacobian && strcmp(req->jacobian, "differences") == 0)
    rq->jacobian = LP_JAC_FINITE_DIFFERENCES;
  else if (req->jacobian && strcmp(req->jacobian, "sensitivities") != 0)
    return lp_fail(err, LP_BAD_INPUT, "--jacobian '%s': expected sensitivities or differences",
                   req->jacobian);
  if (req->starts < 0 || req->starts > LP_FIT_MAX_STARTS)
    return lp_fail(err, LP_BAD_INPUT, "--starts '%d': expected an integer from 1 to %d",
                   req->starts, LP_FIT_MAX_STARTS);
  if (req->fd_step < 0 || req->fd_step >= 0.5)
    return lp_fail(err, LP_BAD_INPUT, "--fd-step '%g': expected a number in (0, 0.5)",
                   req->fd_step);
  rq->starts = req->starts;
  rq->threads = req->threads;
  rq->fd_step = req->fd_step;
  return add_tracks(&rq->data, req->tracks, req->ntracks, err);
}

lp_fit_job *lp_fit_job_run(const lp_fit_request *req, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_fit_job *job = calloc(1, sizeof *job);
  lp_fit_task_request *rq = malloc(sizeof *rq);
  int rc =
      job && rq ? fit_request(req, job, rq, &err) : lp_fail(&err, LP_BAD_INPUT, "out of memory");
  if (rc == LP_OK)
    rc = lp_fit_task_prepare(rq, &job->task, &err);
  if (rc == LP_OK)
    rc = lp_fit_task_run(rq, &job->task, &err);
  if (rc == LP_OK)
    rc = lp_api_job_texts(lp_fit_json(&job->task.fm, &job->task.res, job->task.variant), print_fit,
                          job, &job->report, &job->text, &err);
  free(rq);
  lp_api_report(st, &err);
  if (rc != LP_OK) {
    lp_fit_job_free(job);
    return NULL;
  }
  return job;
}

const char *lp_fit_job_report(const lp_fit_job *job) { return job->report; }
const char *lp_fit_job_text(const lp_fit_job *job) { return job->text; }

int lp_fit_job_plot(const lp_fit_job *job, const char *path, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_fit_plot(path, &job->task.fm, &job->task.res, &err);
  return lp_api_report(st, &err);
}

void lp_fit_job_free(lp_fit_job *job) {
  if (!job)
    return;
  lp_fit_task_free(&job->task);
  free(job->report);
  free(job->text);
  free(job);
}

/* ---------- sensitivities ---------- */

struct lp_sensitivity_job {
  lp_sensitivity_task task;
  lp_model_kind model;
  char *report, *text;
};

static void print_sensitivity(const void *job, FILE *out) {
  const lp_sensitivity_job *j = job;
  const lp_sensitivity_task *t = &j->task;
  const lp_sensitivity *check = t->checked ? &t->check : NULL;
  lp_sensitivity_print(&t->s, check, j->model, &t->sc, t->description, out);
  fprintf(out, "cost             %ld model runs\n", t->s.runs + (check ? check->runs : 0));
}

/* The keys as lp sensitivity's --keys list. */
static char *key_list(const char *const *keys, size_t n) {
  size_t len = 1;
  for (size_t k = 0; k < n; k++)
    len += strlen(keys[k]) + 1;
  char *list = calloc(len, 1);
  for (size_t k = 0; list && k < n; k++) {
    strcat(list, keys[k]);
    if (k + 1 < n)
      strcat(list, ",");
  }
  return list;
}

lp_sensitivity_job *lp_sensitivity_job_run(const lp_sensitivity_request *req, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_sensitivity_job *job = calloc(1, sizeof *job);
  lp_sensitivity_task_request rq;
  memset(&rq, 0, sizeof rq);
  char *keys = req->nkeys ? key_list(req->keys, req->nkeys) : NULL;
  int rc = !job || (req->nkeys && !keys)
               ? lp_fail(&err, LP_BAD_INPUT, "out of memory")
               : lp_api_scenario(&req->scenario, &rq.scenario, &rq.model, &err);
  if (rc == LP_OK && (req->step < 0 || req->step >= 0.5))
    rc = lp_fail(&err, LP_BAD_INPUT, "--step '%g': expected a number in (0, 0.5)", req->step);
  if (rc == LP_OK) {
    rq.keys = keys;
    rq.check = req->check;
    rq.step = req->step;
    rq.threads = req->threads;
    job->model = rq.model;
    rc = lp_sensitivity_task_run(&rq, &job->task, &err);
  }
  if (rc == LP_OK)
    rc = lp_api_job_texts(
        lp_sensitivity_json(&job->task.s, job->task.checked ? &job->task.check : NULL, job->model),
        print_sensitivity, job, &job->report, &job->text, &err);
  free(keys);
  lp_api_report(st, &err);
  if (rc != LP_OK) {
    lp_sensitivity_job_free(job);
    return NULL;
  }
  return job;
}

const char *lp_sensitivity_job_report(const lp_sensitivity_job *job) { return job->report; }
const char *lp_sensitivity_job_text(const lp_sensitivity_job *job) { return job->text; }

void lp_sensitivity_job_free(lp_sensitivity_job *job) {
  if (!job)
    return;
  free(job->report);
  free(job->text);
  free(job);
}

/* ---------- uncertainty ---------- */

struct lp_uncertainty_job {
  lp_sweep sw;
  lp_dataset data;
  lp_uncertainty u;
  char description[512];
  char *report, *text;
  lp_table samples, band;
};

void lp_uncertainty_request_init(lp_uncertainty_request *req) {
  memset(req, 0, sizeof *req);
  req->seed = 1;
}

static void print_uncertainty(const void *job, FILE *out) {
  const lp_uncertainty_job *j = job;
  lp_uncertainty_print(&j->u, j->description, out);
}

/* The samples as a table: sample, each key's drawn value, drop, arrest
 * time and status. */
static int samples_table(lp_uncertainty_job *j, lp_error *err) {
  const lp_sweep *sw = &j->sw;
  const size_t nk = sw->nrandom, ncols = nk + 4;
  char names[LP_SWEEP_MAX_RANDOM + 4][100];
  const char *pnames[LP_SWEEP_MAX_RANDOM + 4];
  snprintf(names[0], sizeof names[0], "sample");
  for (size_t r = 0; r < nk; r++)
    snprintf(names[1 + r], sizeof names[1 + r], "%s.%s", sw->random[r].section, sw->random[r].name);
  snprintf(names[nk + 1], sizeof names[0], "drop");
  snprintf(names[nk + 2], sizeof names[0], "arrest_time");
  snprintf(names[nk + 3], sizeof names[0], "status");
  for (size_t c = 0; c < ncols; c++)
    pnames[c] = names[c];
  if (lp_traj_init_named(&j->samples.tr, pnames, ncols, err) != LP_OK)
    return err->code;
  double *v = malloc((j->u.nsamples * ncols + 1) * sizeof *v);
  if (!v)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  for (size_t i = 0; i < j->u.nsamples; i++) {
    const lp_uncertainty_sample *so = &j->u.samples[i];
    double *row = v + i * ncols;
    row[0] = (double)i;
    for (size_t r = 0; r < nk; r++)
      row[1 + r] = lp_key_get_number(&sw->base.sc,
                                     lp_key_find(sw->random[r].section, sw->random[r].name, NULL)) +
                   j->u.draws[i * nk + r];
    row[nk + 1] = so->rc == LP_OK ? so->drop : NAN;
    row[nk + 2] = so->rc == LP_OK ? so->arrest_time : NAN;
    row[nk + 3] = so->rc == LP_OK ? (so->arrested ? 0 : 1) : so->rc == LP_BAD_INPUT ? 2 : 3;
  }
  j->samples.tr.data = v;
  j->samples.tr.nrows = j->samples.tr.cap = j->u.nsamples;
  return LP_OK;
}

static int band_table(lp_uncertainty_job *j, lp_error *err) {
  static const char *const names[] = {"t", "p05", "median", "p95"};
  if (lp_traj_init_named(&j->band.tr, names, 4, err) != LP_OK)
    return err->code;
  size_t nt = lp_uncertainty_band_rows(&j->u);
  double *v = malloc((4 * nt + 1) * sizeof *v);
  if (!v)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  lp_uncertainty_band(&j->u, v);
  j->band.tr.data = v;
  j->band.tr.nrows = j->band.tr.cap = nt;
  return LP_OK;
}

static int uncertainty_request(const lp_uncertainty_request *req, lp_uncertainty_job *job,
                               lp_uncertainty_task_request *rq, lp_error *err) {
  if (lp_api_scenario(&req->scenario, &rq->scenario, &rq->model, err) != LP_OK ||
      take_files(rq->files, &rq->nfiles, req->data_files, req->ndata_files, err) != LP_OK ||
      add_tracks(&rq->data, req->tracks, req->ntracks, err) != LP_OK)
    return err->code;
  lp_tolerances_default(&job->sw.tol);
  for (size_t k = 0; k < req->nuncertain; k++)
    if (lp_sweep_add_random(&job->sw, req->uncertain[k], err) != LP_OK)
      return err->code;
  if (req->samples == 1 || req->samples > 10000000)
    return lp_fail(err, LP_BAD_INPUT, "--samples '%zu': expected an integer from 2 to 10000000",
                   req->samples);
  rq->data.reading = LP_MEASURE_DROP;
  rq->sweep = &job->sw;
  rq->samples = (long)req->samples;
  rq->seed = req->seed;
  return LP_OK;
}

lp_uncertainty_job *lp_uncertainty_job_run(const lp_uncertainty_request *req, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_uncertainty_job *job = calloc(1, sizeof *job);
  lp_uncertainty_task_request *rq = calloc(1, sizeof *rq);
  int rc = job && rq ? uncertainty_request(req, job, rq, &err)
                     : lp_fail(&err, LP_BAD_INPUT, "out of memory");
  if (rc == LP_OK)
    rc = lp_uncertainty_prepare(rq, &job->data, job->description, sizeof job->description, &err);
  if (rc == LP_OK)
    rc = lp_uncertainty_run(&job->u, &job->sw, rq->model, req->threads, NULL, &err);
  if (rc == LP_OK)
    rc = lp_api_job_texts(lp_uncertainty_json(&job->u), print_uncertainty, job, &job->report,
                          &job->text, &err);
  if (rc == LP_OK)
    rc = samples_table(job, &err);
  if (rc == LP_OK)
    rc = band_table(job, &err);
  free(rq);
  lp_api_report(st, &err);
  if (rc != LP_OK) {
    lp_uncertainty_job_free(job);
    return NULL;
  }
  return job;
}

const char *lp_uncertainty_job_report(const lp_uncertainty_job *job) { return job->report; }
const char *lp_uncertainty_job_text(const lp_uncertainty_job *job) { return job->text; }
const lp_table *lp_uncertainty_job_samples(const lp_uncertainty_job *job) { return &job->samples; }
const lp_table *lp_uncertainty_job_band(const lp_uncertainty_job *job) { return &job->band; }

int lp_uncertainty_job_write(const lp_uncertainty_job *job, const char *dir, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  char path[4200];
  cJSON *doc = NULL;
  int rc = lp_make_dirs(dir, &err);
  if (rc == LP_OK && (doc = lp_uncertainty_json(&job->u)))
    rc = lp_json_write_file(doc, lp_path_join(path, sizeof path, dir, "uncertainty.json"), &err);
  cJSON_Delete(doc);
  if (rc == LP_OK)
    rc = lp_uncertainty_write_samples(&job->u, lp_path_join(path, sizeof path, dir, "samples.csv"),
                                      &err);
  if (rc == LP_OK)
    lp_uncertainty_plot(&job->u, &job->data,
                        lp_path_join(path, sizeof path, dir, "uncertainty.png"), &err);
  return lp_api_report(st, &err);
}

void lp_uncertainty_job_free(lp_uncertainty_job *job) {
  if (!job)
    return;
  lp_uncertainty_free(&job->u);
  lp_sweep_free(&job->sw);
  lp_dataset_free(&job->data);
  lp_traj_free(&job->samples.tr);
  lp_traj_free(&job->band.tr);
  free(job->report);
  free(job->text);
  free(job);
}

/* ---------- animation ---------- */

void lp_animate_request_init(lp_animate_request *req) {
  memset(req, 0, sizeof *req);
  req->fps = req->slow = req->t_start = req->t_end = req->still_time = NAN;
}

size_t lp_animate(const lp_animate_request *req, const char *out, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_anim_request rq;
  lp_anim_request_init(&rq);
  lp_model_kind model;
  lp_anim *anim = malloc(sizeof *anim);
  size_t frames = 0;
  if (!anim)
    lp_fail(&err, LP_BAD_INPUT, "out of memory");
  if (anim && lp_api_scenario(&req->scenario, &rq.scenario, &model, &err) == LP_OK) {
    if (req->ntrajectories < 1 || req->ntrajectories > LP_ANIM_MAX_RUNS) {
      lp_fail(&err, LP_BAD_INPUT, "lp animate: takes one or two trajectories, got %zu",
              req->ntrajectories);
    } else {
      for (size_t k = 0; k < req->ntrajectories; k++) {
        rq.traj[k] = &req->trajectories[k]->tr;
        rq.nodes[k] = req->nodes && req->nodes[k] ? &req->nodes[k]->tr : NULL;
        rq.labels[k] = req->labels ? req->labels[k] : NULL;
      }
      rq.nruns = (int)req->ntrajectories;
      rq.fps = req->fps, rq.slow = req->slow, rq.t_start = req->t_start, rq.t_end = req->t_end;
      rq.still_time = req->still_time, rq.width = req->width, rq.height = req->height;
      rq.out = out, rq.still = req->still;
      if (lp_anim_request_render(&rq, anim, &err) == LP_OK)
        frames = anim->nframes;
    }
  }
  free(anim);
  lp_api_report(st, &err);
  return frames;
}
