/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "uncertainty.h"

#include <cjson/cJSON.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "csv_out.h"
#include "plot.h"
#include "sensitivity.h"
#include "summary.h"

/* Quantile q of n sorted values (GSL's interpolated definition). */
static double quantile(const double *sorted, size_t n, double q) {
  return n ? gsl_stats_quantile_from_sorted_data(sorted, 1, n, q) : NAN;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const lp_key_def *random_key(const lp_sweep *sw, size_t r) {
  return lp_key_find(sw->random[r].section, sw->random[r].name, NULL);
}

/* One sample: its draws, its scenario and its run. */
static void run_sample(lp_uncertainty *u, size_t i, lp_reduced_workspace *ws, int ws_ok,
                       const lp_error *werr) {
  const lp_sweep *sw = u->sw;
  lp_uncertainty_sample *so = &u->samples[i];
  lp_scenario sc;
  lp_error e;
  lp_error_clear(&e);
  lp_sweep_draws(sw, i, u->draws + i * sw->nrandom);
  int rc = ws_ok ? lp_sweep_scenario(sw, i, &sc, &e) : werr->code;
  lp_traj tr = {0};
  lp_run_summary sum;
  if (rc == LP_OK)
    rc = lp_run_model(u->model, ws, &sc, &tr, &sum, &e);
  so->rc = rc;
  snprintf(so->message, sizeof so->message, "%s", rc ? (ws_ok ? e.msg : werr->msg) : "");
  if (rc == LP_OK) {
    so->arrested = sum.arrested;
    so->drop = sum.arrested ? sum.arrest_drop : sum.final_drop;
    so->arrest_time = sum.arrested ? sum.arrest_time : NAN;
    so->nrows = tr.nrows < u->ntimes ? tr.nrows : u->ntimes;
    for (size_t r = 0; r < so->nrows; r++)
      u->heavy_y[i * u->ntimes + r] = lp_traj_at(&tr, r, LP_COL_HEAVY_Y);
  }
  lp_traj_free(&tr);
}

static void run_all(lp_uncertainty *u, int threads, const lp_progress *progress) {
#ifdef _OPENMP
  if (threads > 0)
    omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  size_t done = 0, failed = 0;
  double t0 = now(), shown = 0;
#pragma omp parallel
  {
    lp_reduced_workspace ws;
    lp_error werr;
    lp_error_clear(&werr);
    int ws_ok = lp_reduced_workspace_init(&ws, &werr) == LP_OK;
#pragma omp for schedule(dynamic, 1)
    for (size_t i = 0; i < u->nsamples; i++) {
      run_sample(u, i, &ws, ws_ok, &werr);
#pragma omp critical
      {
        done++;
        failed += u->samples[i].rc != LP_OK;
        double t = now() - t0;
        if (progress && progress->report && (t - shown > 0.5 || done == u->nsamples)) {
          shown = t;
          progress->report(progress->user, done, u->nsamples, failed, t,
                           t / (double)done * (double)(u->nsamples - done), NULL);
        }
      }
    }
    if (ws_ok)
      lp_reduced_workspace_free(&ws);
  }
}

/* Statistics over the samples that ran, in sample order. */
static void drop_statistics(lp_uncertainty *u) {
  double *drops = malloc((u->nsamples + 1) * sizeof *drops);
  size_t nok = 0;
  for (size_t i = 0; i < u->nsamples; i++) {
    const lp_uncertainty_sample *so = &u->samples[i];
    if (so->rc == LP_OK) {
      drops[nok++] = so->drop;
      u->arrested += (size_t)so->arrested;
    } else if (so->rc == LP_BAD_INPUT) {
      u->rejected++;
    } else {
      u->failed++;
    }
  }
  u->ran = nok;
  u->drop_mean = nok ? gsl_stats_mean(drops, 1, nok) : NAN;
  u->drop_std = nok > 1 ? gsl_stats_sd_m(drops, 1, nok, u->drop_mean) : NAN;
  gsl_sort(drops, 1, nok);
  u->drop_p05 = quantile(drops, nok, 0.05);
  u->drop_median = quantile(drops, nok, 0.5);
  u->drop_p95 = quantile(drops, nok, 0.95);
  free(drops);
}

/* Linear propagation, sum (d drop / d key  sigma)^2, for the reduced model. */
static double linear_std(const lp_uncertainty *u) {
  if (u->model != LP_MODEL_REDUCED)
    return NAN;
  lp_sensitivity *s = calloc(1, sizeof *s);
  if (!s)
    return NAN;
  for (size_t r = 0; r < u->sw->nrandom; r++)
    s->key[s->nk++] = random_key(u->sw, r);
  lp_error e;
  lp_error_clear(&e);
  double v = NAN;
  if (lp_sensitivity_run(u->model, &u->sw->base.sc, s, 0, 1e-4, 1, &e) == LP_OK) {
    v = 0;
    for (int k = 0; k < s->nk; k++)
      v += pow(s->d_drop[k] * u->sw->random[k].sigma, 2);
    v = sqrt(v);
  }
  free(s);
  return v;
}

int lp_uncertainty_prepare(const lp_uncertainty_task_request *rq, lp_dataset *data, char *desc,
                           size_t ndesc, lp_error *err) {
  lp_sweep *sw = rq->sweep;
  if (sw->nrandom == 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "lp uncertainty: give at least one --uncertain section.key=SIGMA");
  sw->samples = (size_t)(rq->samples > 0 ? rq->samples : rq->model == LP_MODEL_REDUCED ? 1000 : 40);
  sw->models = rq->model == LP_MODEL_REDUCED ? LP_SWEEP_REDUCED : LP_SWEEP_MULTIBODY;
  sw->seed = rq->seed;
  lp_data_options dopt = rq->data;
  for (int f = 0; f < rq->nfiles; f++)
    if (lp_data_read(data, rq->files[f], &dopt, err) != LP_OK)
      return err->code;
  if (lp_data_check_tracks(&dopt, err) != LP_OK)
    return err->code;
  lp_scenario_request scenario = rq->scenario;
  scenario.runs_multibody = rq->model == LP_MODEL_MULTIBODY;
  lp_scenario base;
  if (lp_scenario_build(&scenario, LP_BASE_EXPERIMENT, &base, desc, ndesc, err) != LP_OK)
    return err->code;
  lp_builder_init(&sw->base, LP_BASE_SCRIPT);
  sw->base.sc = base;
  sw->base.for_multibody = scenario.runs_multibody;
  return lp_sweep_prepare(sw, err);
}

int lp_uncertainty_run(lp_uncertainty *u, const lp_sweep *sw, lp_model_kind model, int threads,
                       const lp_progress *progress, lp_error *err) {
  memset(u, 0, sizeof *u);
  u->sw = sw;
  u->model = model;
  const lp_scenario *base = &sw->base.sc;
  const size_t N = sw->samples, T = (size_t)floor(base->t_end / base->output_dt * (1 + 1e-12)) + 2;
  u->nsamples = N;
  u->ntimes = T;
  u->samples = calloc(N, sizeof *u->samples);
  u->heavy_y = malloc(N * T * sizeof *u->heavy_y);
  u->draws = malloc((N * sw->nrandom + 1) * sizeof *u->draws);
  u->t = calloc(T, sizeof *u->t);
  if (!u->samples || !u->heavy_y || !u->draws || !u->t)
    return lp_fail(err, LP_SIM_FAILED, "out of memory for %zu samples", N);
  for (size_t k = 0; k < N * T; k++)
    u->heavy_y[k] = NAN;
  for (size_t r = 0; r < T; r++) /* the models' output rows: k output_dt, the last at t_end */
    u->t[r] = fmin((double)r * base->output_dt, base->t_end);
  run_all(u, threads, progress);
  drop_statistics(u);
  u->drop_std_linear = linear_std(u);
  if (u->ran < 2)
    return lp_fail(err, LP_SIM_FAILED, "fewer than 2 of %zu samples ran; the first: %s", N,
                   u->samples[0].message);
  return LP_OK;
}

void lp_uncertainty_free(lp_uncertainty *u) {
  free(u->samples);
  free(u->heavy_y);
  free(u->draws);
  free(u->t);
  memset(u, 0, sizeof *u);
}

cJSON *lp_uncertainty_json(const lp_uncertainty *u) {
  const lp_sweep *sw = u->sw;
  cJSON *doc = cJSON_CreateObject();
  cJSON_AddStringToObject(doc, "model", lp_model_name(u->model));
  cJSON_AddNumberToObject(doc, "samples", (double)u->nsamples);
  cJSON_AddNumberToObject(doc, "seed", (double)sw->seed);
  cJSON_AddNumberToObject(doc, "ran", (double)u->ran);
  cJSON_AddNumberToObject(doc, "rejected", (double)u->rejected);
  cJSON_AddNumberToObject(doc, "failed", (double)u->failed);
  const struct {
    const char *name;
    double value;
  } stats[] = {{"drop_mean", u->drop_mean},     {"drop_std", u->drop_std},
               {"drop_median", u->drop_median}, {"drop_p05", u->drop_p05},
               {"drop_p95", u->drop_p95},       {"drop_std_linear", u->drop_std_linear}};
  for (size_t k = 0; k < sizeof stats / sizeof stats[0]; k++)
    lp_json_number(doc, stats[k].name, stats[k].value);
  cJSON *inputs = cJSON_AddArrayToObject(doc, "uncertain");
  for (size_t r = 0; r < sw->nrandom; r++) {
    cJSON *o = cJSON_CreateObject();
    char name[100];
    snprintf(name, sizeof name, "%s.%s", sw->random[r].section, sw->random[r].name);
    cJSON_AddStringToObject(o, "key", name);
    lp_json_number(o, "value", lp_key_get_number(&sw->base.sc, random_key(sw, r)));
    lp_json_number(o, "sigma", sw->random[r].sigma);
    cJSON_AddStringToObject(o, "distribution",
                            sw->random[r].dist == LP_DRAW_NORMAL ? "normal" : "uniform");
    cJSON_AddItemToArray(inputs, o);
  }
  return doc;
}

static const char *sample_status(const lp_uncertainty_sample *so) {
  return so->rc == LP_OK          ? (so->arrested ? "arrested" : "not-arrested")
         : so->rc == LP_BAD_INPUT ? "bad-input"
                                  : "failed";
}

int lp_uncertainty_write_samples(const lp_uncertainty *u, const char *path, lp_error *err) {
  const lp_sweep *sw = u->sw;
  lp_csv_out c;
  if (lp_csv_out_open(&c, path, err) != LP_OK)
    return err->code;
  lp_csv_out_cell(&c, "sample");
  for (size_t r = 0; r < sw->nrandom; r++) {
    char name[100];
    snprintf(name, sizeof name, "%s.%s", sw->random[r].section, sw->random[r].name);
    lp_csv_out_cell(&c, name);
  }
  const char *tail[] = {"status", "drop", "arrest_time", "message"};
  for (int k = 0; k < 4; k++)
    lp_csv_out_cell(&c, tail[k]);
  lp_csv_out_end_row(&c);
  for (size_t i = 0; i < u->nsamples; i++) {
    const lp_uncertainty_sample *so = &u->samples[i];
    char cell[64];
    snprintf(cell, sizeof cell, "%zu", i);
    lp_csv_out_cell(&c, cell);
    for (size_t r = 0; r < sw->nrandom; r++)
      lp_csv_out_number(&c, lp_key_get_number(&sw->base.sc, random_key(sw, r)) +
                                u->draws[i * sw->nrandom + r]);
    lp_csv_out_cell(&c, sample_status(so));
    lp_csv_out_number(&c, so->rc == LP_OK ? so->drop : NAN);
    lp_csv_out_number(&c, so->rc == LP_OK ? so->arrest_time : NAN);
    lp_csv_out_cell(&c, so->message);
    lp_csv_out_end_row(&c);
  }
  return lp_csv_out_close(&c, err);
}

/* The measured heavy-bob positions, as heavy_y; returns how many. */
static size_t measured_heavy_y(const lp_uncertainty *u, const lp_dataset *data, double *dx,
                               double *dy, double *de) {
  const lp_scenario *base = &u->sw->base.sc;
  double y_release = -lp_release_heavy_length(base), ratio = base->heavy_mass / base->light_mass;
  double first_arrest = u->nsamples ? u->samples[0].arrest_time : NAN;
  size_t nd = 0;
  for (size_t k = 0; data && k < data->n; k++) {
    const lp_datum *d = &data->d[k];
    if (d->kind == LP_MEASURE_COLUMN && strcmp(d->column, "heavy_y") == 0)
      dx[nd] = d->t, dy[nd] = d->value;
    else if (d->kind == LP_MEASURE_HEAVY_Y_ROD)
      dx[nd] = d->t, dy[nd] = d->value - y_release;
    else if ((d->kind == LP_MEASURE_DROP || d->kind == LP_MEASURE_DEPTH) &&
             fabs(data->groups[d->group].mass_ratio / ratio - 1) < 1e-3)
      dx[nd] = isfinite(first_arrest) ? first_arrest : base->t_end,
      dy[nd] = d->kind == LP_MEASURE_DROP ? -d->value : -(d->value + y_release);
    else
      continue;
    de[nd++] = d->sigma;
  }
  return nd;
}

size_t lp_uncertainty_band_rows(const lp_uncertainty *u) {
  size_t nt = 0;
  for (size_t i = 0; i < u->nsamples; i++)
    if (u->samples[i].rc == LP_OK && u->samples[i].nrows > nt)
      nt = u->samples[i].nrows;
  return nt;
}

void lp_uncertainty_band(const lp_uncertainty *u, double *band) {
  const size_t N = u->nsamples, T = u->ntimes, nt = lp_uncertainty_band_rows(u);
  double *col = malloc((N + 1) * sizeof *col);
  for (size_t r = 0; col && r < nt; r++) { /* the 5, 50 and 95% of the samples at each time */
    size_t m = 0;
    for (size_t i = 0; i < N; i++)
      if (u->samples[i].rc == LP_OK && isfinite(u->heavy_y[i * T + r]))
        col[m++] = u->heavy_y[i * T + r];
    gsl_sort(col, 1, m);
    double *row = band + 4 * r;
    row[0] = u->t[r];
    row[1] = quantile(col, m, 0.05);
    row[2] = quantile(col, m, 0.5);
    row[3] = quantile(col, m, 0.95);
  }
  free(col);
}

int lp_uncertainty_plot(const lp_uncertainty *u, const lp_dataset *data, const char *path,
                        lp_error *err) {
  const size_t nt = lp_uncertainty_band_rows(u);
  double *band = malloc((4 * nt + 1) * sizeof *band), *q[3];
  for (int k = 0; k < 3; k++)
    q[k] = malloc((nt + 1) * sizeof *q[k]);
  if (!band || !q[0] || !q[1] || !q[2]) {
    free(band), free(q[0]), free(q[1]), free(q[2]);
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  }
  lp_uncertainty_band(u, band);
  for (size_t r = 0; r < nt; r++)
    for (int k = 0; k < 3; k++)
      q[k][r] = band[4 * r + 1 + (size_t)k];
  free(band);
  size_t nmax = data ? data->n : 0;
  double *dx = malloc((nmax + 1) * sizeof *dx), *dy = malloc((nmax + 1) * sizeof *dy),
         *de = malloc((nmax + 1) * sizeof *de);
  size_t nd = measured_heavy_y(u, data, dx, dy, de);
  lp_series se[4] = {
      {u->t, q[1], NULL, nt, "median of the samples", LP_SERIES_LINE, 1},
      {u->t, q[0], NULL, nt, "5% and 95%", LP_SERIES_DASHED, 1},
      {u->t, q[2], NULL, nt, NULL, LP_SERIES_DASHED, 1},
      {dx, dy, de, nd, "measured", LP_SERIES_ERRORBARS, 2},
  };
  char title[128];
  snprintf(title, sizeof title, "heavy_y(t), %zu samples (%s model)", u->ran,
           lp_model_name(u->model));
  lp_panel p = {title, "t (s)", "heavy_y (m)", se, nd ? 4 : 3, 0, 0, 0, 0};
  int rc = lp_plot_write(path, &p, 1, 1, 900, 600, err);
  for (int k = 0; k < 3; k++)
    free(q[k]);
  free(dx), free(dy), free(de);
  return rc;
}

void lp_uncertainty_print(const lp_uncertainty *u, const char *desc, FILE *out) {
  const lp_sweep *sw = u->sw;
  const lp_scenario *base = &sw->base.sc;
  fprintf(out, "uncertainty      %s model (%s), scenario %s\n", lp_model_name(u->model),
          u->model == LP_MODEL_REDUCED ? lp_preset_name(base->reduced.preset) : "ODE chain", desc);
  for (size_t r = 0; r < sw->nrandom; r++) {
    const lp_key_def *k = lp_key_find(sw->random[r].section, sw->random[r].name, NULL);
    fprintf(out, "input            %s.%s = %.6g, sigma %.4g (%s)\n", k->section, k->name,
            lp_key_get_number(base, k), sw->random[r].sigma,
            sw->random[r].dist == LP_DRAW_NORMAL ? "normal" : "uniform");
  }
  fprintf(out,
          "samples          %zu, seed %lu: %zu ran (%zu arrested), %zu rejected by the scenario's "
          "rules, %zu failed\n",
          u->nsamples, sw->seed, u->ran, u->arrested, u->rejected, u->failed);
  fprintf(out, "drop at arrest   mean %.6f m, std %.4g m, median %.6f m, 5-95%% [%.6f, %.6f] m\n",
          u->drop_mean, u->drop_std, u->drop_median, u->drop_p05, u->drop_p95);
  if (isfinite(u->drop_std_linear))
    fprintf(out, "linear           std %.4g m from CVODES sensitivities (MC/linear %.4f)\n",
            u->drop_std_linear, u->drop_std / u->drop_std_linear);
}
