/* lp uncertainty: stated input uncertainties propagated by Monte Carlo
 * through the sweep engine (each sample a sweep point: its draws depend only
 * on the seed and its index, so any thread count gives the same numbers):
 * the mean, standard deviation and 5-95% band of the drop at arrest, the
 * linear propagation from CVODES sensitivities beside it (reduced model),
 * and heavy_y(t) with its band against any data given. */
#include <cjson/cJSON.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "atomic_file.h"
#include "cli_common.h"
#include "csv_out.h"
#include "data.h"
#include "plot.h"
#include "sensitivity.h"
#include "summary.h"
#include "sweep.h"

typedef struct sample_out {
  int rc;
  double drop, arrest_time;
  int arrested;
  size_t nrows;
  char message[1024];
} sample_out;

/* Quantile q of n sorted values (GSL's interpolated definition). */
static double quantile(const double *sorted, size_t n, double q) {
  return n ? gsl_stats_quantile_from_sorted_data(sorted, 1, n, q) : NAN;
}

int lp_cmd_uncertainty(int argc, char **argv) {
  lp_error err;
  lp_error_clear(&err);
  static lp_cli_scenario opts;
  static lp_sweep sw;
  static lp_dataset data;
  static lp_data_options dopt;
  memset(&opts, 0, sizeof opts);
  memset(&sw, 0, sizeof sw);
  memset(&data, 0, sizeof data);
  memset(&dopt, 0, sizeof dopt);
  dopt.reading = LP_MEASURE_DROP;
  lp_model_kind model = LP_MODEL_REDUCED;
  const char *out_dir = NULL, *json = NULL, *files[LP_DATA_MAX_FILES];
  int nfiles = 0;
  long threads = 0;
  long samples = -1;
  sw.seed = 1;
  for (int i = 1; i < argc; i++) {
    int used = lp_cli_scenario_option(&opts, argc, argv, &i, &err);
    if (used < 0)
      return lp_cli_report(&err);
    if (used)
      continue;
    const char *a = argv[i], *v = NULL;
    if (!(v = lp_cli_value(argc, argv, &i, &err)))
      return lp_cli_report(&err);
    char *end = NULL;
    if (strcmp(a, "--uncertain") == 0) {
      if (lp_sweep_add_random(&sw, v, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--samples") == 0) {
      if (lp_cli_count(a, v, 2, 10000000, &samples, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--seed") == 0) {
      unsigned long long s = strtoull(v, &end, 10);
      if (*end || v[0] == '-') {
        lp_fail(&err, LP_BAD_INPUT, "--seed '%s': expected a non-negative integer", v);
        return lp_cli_report(&err);
      }
      sw.seed = (unsigned long)s;
    } else if (strcmp(a, "--model") == 0) {
      if (lp_cli_model(v, &model, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--threads") == 0) {
      if (lp_cli_count(a, v, 1, 1024, &threads, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--data") == 0) {
      if (nfiles == LP_DATA_MAX_FILES) {
        lp_fail(&err, LP_BAD_INPUT, "--data: at most %d files", LP_DATA_MAX_FILES);
        return lp_cli_report(&err);
      }
      files[nfiles++] = v;
    } else if (strcmp(a, "--track") == 0) {
      if (lp_data_track_option(&dopt, v, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--out-dir") == 0) {
      out_dir = v;
    } else if (strcmp(a, "--json") == 0) {
      json = v;
    } else {
      lp_fail(&err, LP_BAD_INPUT, "lp uncertainty: unknown option '%s'", a);
      return lp_cli_report(&err);
    }
  }
  if (sw.nrandom == 0) {
    lp_fail(&err, LP_BAD_INPUT, "lp uncertainty: give at least one --uncertain section.key=SIGMA");
    return lp_cli_report(&err);
  }
  sw.samples = (size_t)(samples > 0 ? samples : model == LP_MODEL_REDUCED ? 1000 : 40);
  sw.models = model == LP_MODEL_REDUCED ? LP_SWEEP_REDUCED : LP_SWEEP_MULTIBODY;
  for (int f = 0; f < nfiles; f++)
    if (lp_data_read(&data, files[f], &dopt, &err) != LP_OK)
      goto done;
  if (lp_data_check_tracks(&dopt, &err) != LP_OK)
    goto done;
  opts.runs_multibody = model == LP_MODEL_MULTIBODY;
  lp_scenario base;
  char desc[512];
  if (lp_cli_build_scenario(&opts, LP_BASE_EXPERIMENT, &base, desc, sizeof desc, &err) != LP_OK)
    goto done;
  lp_builder_init(&sw.base, LP_BASE_SCRIPT);
  sw.base.sc = base;
  sw.base.for_multibody = opts.runs_multibody;
  if (lp_sweep_prepare(&sw, &err) != LP_OK)
    goto done;
  char p_json[4200], p_png[4200], p_csv[4200];
  if (out_dir) {
    if (lp_make_dirs(out_dir, &err) != LP_OK)
      goto done;
    lp_path_join(p_json, sizeof p_json, out_dir, "uncertainty.json");
    lp_path_join(p_png, sizeof p_png, out_dir, "uncertainty.png");
    lp_path_join(p_csv, sizeof p_csv, out_dir, "samples.csv");
    const char *outs[3] = {p_json, p_png, p_csv};
    for (int k = 0; k < 3; k++)
      if (lp_output_probe(outs[k], &err) != LP_OK)
        goto done;
  }
  if (json && lp_output_probe(json, &err) != LP_OK)
    goto done;

  /* Every sample on the base run's output grid. */
  const size_t N = sw.samples;
  const size_t T = (size_t)floor(base.t_end / base.output_dt * (1 + 1e-12)) + 2;
  sample_out *so = calloc(N, sizeof *so);
  double *hy = malloc(N * T * sizeof *hy), *draws = malloc(N * sw.nrandom * sizeof *draws);
  double *tgrid = calloc(T, sizeof *tgrid);
  if (!so || !hy || !draws || !tgrid) {
    lp_fail(&err, LP_SIM_FAILED, "out of memory for %zu samples", N);
    free(so), free(hy), free(draws), free(tgrid);
    goto done;
  }
  for (size_t k = 0; k < N * T; k++)
    hy[k] = NAN;
  for (size_t r = 0; r < T; r++) /* the models' output rows: k output_dt, the last at t_end */
    tgrid[r] = fmin((double)r * base.output_dt, base.t_end);
#ifdef _OPENMP
  if (threads > 0)
    omp_set_num_threads((int)threads);
#endif
#pragma omp parallel
  {
    lp_reduced_workspace ws;
    lp_error werr;
    lp_error_clear(&werr);
    int ws_ok = lp_reduced_workspace_init(&ws, &werr) == LP_OK;
#pragma omp for schedule(dynamic, 1)
    for (size_t i = 0; i < N; i++) {
      lp_scenario sc;
      lp_error e;
      lp_error_clear(&e);
      lp_sweep_draws(&sw, i, draws + i * sw.nrandom);
      int rc = ws_ok ? lp_sweep_scenario(&sw, i, &sc, &e) : werr.code;
      lp_traj tr = {0};
      lp_run_summary sum;
      if (rc == LP_OK)
        rc = lp_run_model(model, &ws, &sc, &tr, &sum, &e);
      so[i].rc = rc;
      snprintf(so[i].message, sizeof so[i].message, "%s", rc ? (ws_ok ? e.msg : werr.msg) : "");
      if (rc == LP_OK) {
        so[i].arrested = sum.arrested;
        so[i].drop = sum.arrested ? sum.arrest_drop : sum.final_drop;
        so[i].arrest_time = sum.arrested ? sum.arrest_time : NAN;
        so[i].nrows = tr.nrows < T ? tr.nrows : T;
        for (size_t r = 0; r < so[i].nrows; r++)
          hy[i * T + r] = lp_traj_at(&tr, r, LP_COL_HEAVY_Y);
      }
      lp_traj_free(&tr);
    }
    if (ws_ok)
      lp_reduced_workspace_free(&ws);
  }
  /* Statistics over the samples that ran, in sample order. */
  size_t nok = 0, nbad = 0, nfail = 0, narr = 0;
  double *drops = malloc(N * sizeof *drops);
  for (size_t i = 0; i < N; i++) {
    if (so[i].rc == LP_OK) {
      drops[nok++] = so[i].drop;
      narr += so[i].arrested;
    } else if (so[i].rc == LP_BAD_INPUT)
      nbad++;
    else
      nfail++;
  }
  double mean = nok ? gsl_stats_mean(drops, 1, nok) : NAN;
  double sd = nok > 1 ? gsl_stats_sd_m(drops, 1, nok, mean) : NAN;
  gsl_sort(drops, 1, nok);
  double p05 = quantile(drops, nok, 0.05), p50 = quantile(drops, nok, 0.5),
         p95 = quantile(drops, nok, 0.95);
  /* Linear propagation, sum (d drop / d key  sigma)^2, for the reduced model. */
  double lin_sd = NAN;
  if (model == LP_MODEL_REDUCED) {
    static lp_sensitivity s;
    memset(&s, 0, sizeof s);
    for (size_t r = 0; r < sw.nrandom; r++)
      s.key[s.nk++] = lp_key_find(sw.random[r].section, sw.random[r].name, NULL);
    lp_error e;
    lp_error_clear(&e);
    if (lp_sensitivity_run(model, &base, &s, 0, 1e-4, 1, &e) == LP_OK) {
      double v = 0;
      for (int k = 0; k < s.nk; k++)
        v += pow(s.d_drop[k] * sw.random[k].sigma, 2);
      lin_sd = sqrt(v);
    }
  }
  printf("uncertainty      %s model (%s), scenario %s\n", lp_model_name(model),
         model == LP_MODEL_REDUCED ? lp_preset_name(base.reduced.preset) : "ODE chain", desc);
  for (size_t r = 0; r < sw.nrandom; r++) {
    const lp_key_def *k = lp_key_find(sw.random[r].section, sw.random[r].name, NULL);
    printf("input            %s.%s = %.6g, sigma %.4g (%s)\n", k->section, k->name,
           lp_key_get_number(&base, k), sw.random[r].sigma,
           sw.random[r].dist == LP_DRAW_NORMAL ? "normal" : "uniform");
  }
  printf("samples          %zu, seed %lu: %zu ran (%zu arrested), %zu rejected by the scenario's "
         "rules, %zu failed\n",
         N, sw.seed, nok, narr, nbad, nfail);
  printf("drop at arrest   mean %.6f m, std %.4g m, median %.6f m, 5-95%% [%.6f, %.6f] m\n", mean,
         sd, p50, p05, p95);
  if (isfinite(lin_sd))
    printf("linear           std %.4g m from CVODES sensitivities (MC/linear %.4f)\n", lin_sd,
           sd / lin_sd);
  int rc = LP_OK;
  if (nok < 2)
    rc = lp_fail(&err, LP_SIM_FAILED, "fewer than 2 of %zu samples ran; the first: %s", N,
                 so[0].message);
  cJSON *doc = cJSON_CreateObject();
  cJSON_AddStringToObject(doc, "model", lp_model_name(model));
  cJSON_AddNumberToObject(doc, "samples", (double)N);
  cJSON_AddNumberToObject(doc, "seed", (double)sw.seed);
  cJSON_AddNumberToObject(doc, "ran", (double)nok);
  cJSON_AddNumberToObject(doc, "rejected", (double)nbad);
  cJSON_AddNumberToObject(doc, "failed", (double)nfail);
  lp_json_number(doc, "drop_mean", mean);
  lp_json_number(doc, "drop_std", sd);
  lp_json_number(doc, "drop_median", p50);
  lp_json_number(doc, "drop_p05", p05);
  lp_json_number(doc, "drop_p95", p95);
  lp_json_number(doc, "drop_std_linear", lin_sd);
  cJSON *inputs = cJSON_AddArrayToObject(doc, "uncertain");
  for (size_t r = 0; r < sw.nrandom; r++) {
    cJSON *o = cJSON_CreateObject();
    char name[100];
    snprintf(name, sizeof name, "%s.%s", sw.random[r].section, sw.random[r].name);
    cJSON_AddStringToObject(o, "key", name);
    lp_json_number(
        o, "value",
        lp_key_get_number(&base, lp_key_find(sw.random[r].section, sw.random[r].name, NULL)));
    lp_json_number(o, "sigma", sw.random[r].sigma);
    cJSON_AddStringToObject(o, "distribution",
                            sw.random[r].dist == LP_DRAW_NORMAL ? "normal" : "uniform");
    cJSON_AddItemToArray(inputs, o);
  }
  if (rc == LP_OK && json)
    rc = lp_json_write_file(doc, json, &err);
  if (rc == LP_OK && out_dir)
    rc = lp_json_write_file(doc, p_json, &err);
  cJSON_Delete(doc);
  if (rc == LP_OK && out_dir) {
    /* samples.csv: every sample's draws and outcome */
    lp_csv_out c;
    if ((rc = lp_csv_out_open(&c, p_csv, &err)) == LP_OK) {
      lp_csv_out_cell(&c, "sample");
      for (size_t r = 0; r < sw.nrandom; r++) {
        char name[100];
        snprintf(name, sizeof name, "%s.%s", sw.random[r].section, sw.random[r].name);
        lp_csv_out_cell(&c, name);
      }
      lp_csv_out_cell(&c, "status");
      lp_csv_out_cell(&c, "drop");
      lp_csv_out_cell(&c, "arrest_time");
      lp_csv_out_cell(&c, "message");
      lp_csv_out_end_row(&c);
      for (size_t i = 0; i < N; i++) {
        char cell[64];
        snprintf(cell, sizeof cell, "%zu", i);
        lp_csv_out_cell(&c, cell);
        for (size_t r = 0; r < sw.nrandom; r++) {
          const lp_key_def *k = lp_key_find(sw.random[r].section, sw.random[r].name, NULL);
          lp_csv_out_number(&c, lp_key_get_number(&base, k) + draws[i * sw.nrandom + r]);
        }
        lp_csv_out_cell(&c, so[i].rc == LP_OK ? (so[i].arrested ? "arrested" : "not-arrested")
                            : so[i].rc == LP_BAD_INPUT ? "bad-input"
                                                       : "failed");
        lp_csv_out_number(&c, so[i].rc == LP_OK ? so[i].drop : NAN);
        lp_csv_out_number(&c, so[i].rc == LP_OK ? so[i].arrest_time : NAN);
        lp_csv_out_cell(&c, so[i].message);
        lp_csv_out_end_row(&c);
      }
      rc = lp_csv_out_close(&c, &err);
    }
  }
  if (rc == LP_OK && out_dir) {
    /* heavy_y(t): the 5, 50 and 95% of the samples at each output time */
    size_t nt = 0;
    for (size_t i = 0; i < N; i++)
      if (so[i].rc == LP_OK && so[i].nrows > nt)
        nt = so[i].nrows;
    double *q[3], *col = malloc(N * sizeof *col);
    for (int k = 0; k < 3; k++)
      q[k] = malloc((nt + 1) * sizeof *q[k]);
    for (size_t r = 0; r < nt; r++) {
      size_t m = 0;
      for (size_t i = 0; i < N; i++)
        if (so[i].rc == LP_OK && isfinite(hy[i * T + r]))
          col[m++] = hy[i * T + r];
      gsl_sort(col, 1, m);
      q[0][r] = quantile(col, m, 0.05);
      q[1][r] = quantile(col, m, 0.5);
      q[2][r] = quantile(col, m, 0.95);
    }
    /* measured heavy bob positions, as heavy_y */
    double *dx = malloc((data.n + 1) * sizeof *dx), *dy = malloc((data.n + 1) * sizeof *dy),
           *de = malloc((data.n + 1) * sizeof *de);
    size_t nd = 0;
    double y_release = -lp_release_heavy_length(&base);
    for (size_t k = 0; k < data.n; k++) {
      const lp_datum *d = &data.d[k];
      double ratio = base.heavy_mass / base.light_mass;
      if (d->kind == LP_MEASURE_COLUMN && strcmp(d->column, "heavy_y") == 0)
        dx[nd] = d->t, dy[nd] = d->value;
      else if (d->kind == LP_MEASURE_HEAVY_Y_ROD)
        dx[nd] = d->t, dy[nd] = d->value - y_release;
      else if ((d->kind == LP_MEASURE_DROP || d->kind == LP_MEASURE_DEPTH) &&
               fabs(data.groups[d->group].mass_ratio / ratio - 1) < 1e-3)
        dx[nd] = isfinite(so[0].arrest_time) ? so[0].arrest_time : base.t_end,
        dy[nd] = d->kind == LP_MEASURE_DROP ? -d->value : -(d->value + y_release);
      else
        continue;
      de[nd++] = d->sigma;
    }
    lp_series se[4] = {
        {tgrid, q[1], NULL, nt, "median of the samples", LP_SERIES_LINE, 1},
        {tgrid, q[0], NULL, nt, "5% and 95%", LP_SERIES_DASHED, 1},
        {tgrid, q[2], NULL, nt, NULL, LP_SERIES_DASHED, 1},
        {dx, dy, de, nd, "measured", LP_SERIES_ERRORBARS, 2},
    };
    char title[128];
    snprintf(title, sizeof title, "heavy_y(t), %zu samples (%s model)", nok, lp_model_name(model));
    lp_panel p = {title, "t (s)", "heavy_y (m)", se, nd ? 4 : 3, 0, 0, 0, 0};
    rc = lp_plot_write(p_png, &p, 1, 1, 900, 600, &err);
    for (int k = 0; k < 3; k++)
      free(q[k]);
    free(col), free(dx), free(dy), free(de);
    if (rc == LP_OK)
      printf("wrote            %s/: uncertainty.json, uncertainty.png, samples.csv\n", out_dir);
  }
  free(so), free(hy), free(draws), free(tgrid), free(drops);
done:
  lp_sweep_free(&sw);
  lp_dataset_free(&data);
  return lp_cli_report(&err);
}
