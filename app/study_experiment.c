/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp study experiment: what the report's own experiment (its 24 trials,
 * reference/paper_table.csv) supports. Every hypothesis, alone and in pairs,
 * in each model that has it, is fitted to the 24 trials by weighted least
 * squares (each trial's sigma its row's sample standard deviation), under
 * both readings of the measurement (the drop; the depth below the rod axis);
 * the table gives the fitted values with their errors, chi2/dof and p, and
 * the model's four rows with their bands (the fit's covariance through the
 * Jacobian), and the figure draws them against the trials.
 *   lp study experiment [--out-dir DIR] [--models reduced|multibody|both]
 *                       [--segments N] [--data FILE] */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "commands.h"
#include "data_dir.h"
#include "fit_report.h"
#include "plot.h"
#include "sensitivity.h"
#include "summary.h"

#define MAX_SETS 8
#define MAX_FREE 3

typedef struct hypothesis {
  const char *id;
  lp_model_kind model;
  const char *label;
  lp_measure_kind reading;
  const char *sets[MAX_SETS];
  const char *free[MAX_FREE];
} hypothesis;

/* mu is the report's measured 0.257 (its ref. 11) but free where a fit can
 * afford it; the chain's pairs hold it there (two free keys at ~50 chain
 * runs an iteration). Bounds: the physically plausible range and beyond,
 * so that a fit at its bound says the data want more than physics allows. */
static const hypothesis hypotheses[] = {
    {"R0",
     LP_MODEL_REDUCED,
     "the report's model (corrected), mu free",
     LP_MEASURE_DROP,
     {NULL},
     {"rod.mu=0.02:1.2"}},
    {"R1",
     LP_MODEL_REDUCED,
     "free length L free (0.50 m may be the calibration distance)",
     LP_MEASURE_DROP,
     {NULL},
     {"rod.mu=0.02:1.2", "release.free_length=0.2:0.66"}},
    {"R2",
     LP_MODEL_REDUCED,
     "reading B: the value is the depth below the rod axis, L free",
     LP_MEASURE_DEPTH,
     {NULL},
     {"rod.mu=0.02:1.2", "release.free_length=0.2:0.66"}},
    {"R3",
     LP_MODEL_REDUCED,
     "air drag on the bobs, Cd free",
     LP_MEASURE_DROP,
     {"air.drag=true"},
     {"rod.mu=0.02:1.2", "air.bob_cd=0:20"}},
    {"R4",
     LP_MODEL_REDUCED,
     "the wound string's thickness, string radius free",
     LP_MEASURE_DROP,
     {"string.thick_wrap=true"},
     {"rod.mu=0.02:1.2", "string.radius=0.0001:0.003"}},
    {"R5",
     LP_MODEL_REDUCED,
     "drag and thickness together",
     LP_MEASURE_DROP,
     {"air.drag=true", "string.thick_wrap=true"},
     {"rod.mu=0.02:1.2", "air.bob_cd=0:20"}},
    {"R6",
     LP_MODEL_REDUCED,
     "the string's own mass carried (preset massive)",
     LP_MEASURE_DROP,
     {"reduced.preset=massive"},
     {"rod.mu=0.02:1.2"}},
    {"R7",
     LP_MODEL_REDUCED,
     "reading B with drag, L free",
     LP_MEASURE_DEPTH,
     {"air.drag=true"},
     {"rod.mu=0.02:1.2", "release.free_length=0.2:0.66"}},
    {"C0",
     LP_MODEL_MULTIBODY,
     "the ODE chain, mu free",
     LP_MEASURE_DROP,
     {NULL},
     {"rod.mu=0.02:1.2"}},
    {"C1",
     LP_MODEL_MULTIBODY,
     "air drag on the bobs and the string, bob Cd free",
     LP_MEASURE_DROP,
     {"air.drag=true"},
     {"rod.mu=0.02:1.2", "air.bob_cd=0:20"}},
    {"C2",
     LP_MODEL_MULTIBODY,
     "elastic string, EA free",
     LP_MEASURE_DROP,
     {"string.elastic=true", "multibody.max_stretch=0.05"},
     {"rod.mu=0.02:1.2", "string.axial_stiffness=30:5000"}},
    {"C3",
     LP_MODEL_MULTIBODY,
     "bent release, bow free",
     LP_MEASURE_DROP,
     {NULL},
     {"rod.mu=0.02:1.2", "release.bend=0:0.08"}},
    {"C4",
     LP_MODEL_MULTIBODY,
     "the wound string's thickness",
     LP_MEASURE_DROP,
     {"string.thick_wrap=true"},
     {"rod.mu=0.02:1.2"}},
    {"C5",
     LP_MODEL_MULTIBODY,
     "elastic string and bent release (mu 0.257)",
     LP_MEASURE_DROP,
     {"string.elastic=true", "multibody.max_stretch=0.05"},
     {"string.axial_stiffness=30:5000", "release.bend=0:0.08"}},
    {"C6",
     LP_MODEL_MULTIBODY,
     "drag and elastic string (mu 0.257)",
     LP_MEASURE_DROP,
     {"air.drag=true", "string.elastic=true", "multibody.max_stretch=0.05"},
     {"air.bob_cd=0:20", "string.axial_stiffness=30:5000"}},
};
#define NHYP (sizeof hypotheses / sizeof hypotheses[0])

typedef struct outcome {
  int rc;
  char message[1024];
  lp_fit_result res;
  double row_model[8], row_band[8];
  long runs;
} outcome;

static int build_scenario(const hypothesis *h, int segments, lp_scenario *sc, lp_error *err) {
  static lp_scenario_builder b;
  lp_builder_init(&b, LP_BASE_EXPERIMENT);
  b.for_multibody = h->model == LP_MODEL_MULTIBODY;
  int pos = 1;
  char seg[64];
  snprintf(seg, sizeof seg, "multibody.segments=%d", segments);
  if (lp_builder_set(&b, seg, pos++, err) != LP_OK)
    return err->code;
  for (int k = 0; k < MAX_SETS && h->sets[k]; k++)
    if (lp_builder_set(&b, h->sets[k], pos++, err) != LP_OK)
      return err->code;
  return lp_builder_finish(&b, sc, err);
}

/* The model's drop (or depth) at each row and its band sqrt(g C g^T). */
static int row_bands(lp_fit_model *fm, const lp_fit_result *res, lp_measure_kind reading,
                     double *model, double *band, lp_error *err) {
  const lp_dataset *ds = fm->data;
  lp_dataset rows = *ds;
  rows.n = rows.cap = ds->ngroups;
  rows.d = calloc(ds->ngroups, sizeof *rows.d);
  for (size_t g = 0; g < ds->ngroups; g++) {
    rows.d[g] =
        (lp_datum){reading, "", 0, (int)g, 0, 1, ds->groups[g].file, ds->groups[g].line, "row"};
  }
  lp_fit_model rm = *fm;
  rm.data = &rows;
  rm.column_of = NULL;
  rm.ws = NULL;
  rm.nws = 0;
  int rc = lp_fit_model_prepare(&rm, err);
  double *J = malloc(rows.n * (size_t)fm->np * sizeof *J);
  if (rc == LP_OK)
    rc = lp_fit_model_eval(&rm, res->value, model, J, err);
  for (size_t g = 0; rc == LP_OK && g < rows.n; g++) {
    double v = 0;
    for (int a = 0; a < fm->np; a++)
      for (int b = 0; b < fm->np; b++) {
        double ca = res->error[a], cb = res->error[b], r = res->corr[a][b];
        if (isfinite(ca) && isfinite(cb) && isfinite(r))
          v += J[g * (size_t)fm->np + (size_t)a] * J[g * (size_t)fm->np + (size_t)b] * r * ca * cb;
      }
    band[g] = sqrt(v);
  }
  fm->runs += rm.runs;
  free(J);
  free(rows.d);
  lp_fit_model_free(&rm);
  return rc;
}

static void md_params(FILE *md, const hypothesis *h, const outcome *o, const lp_fit_model *fm) {
  for (int j = 0; j < fm->np; j++)
    fprintf(md, "%s%s = %.4g +- %.2g%s", j ? "; " : "", fm->par[j].name, o->res.value[j],
            o->res.error[j], o->res.at_bound[j] ? " (at its bound)" : "");
  (void)h;
}

/* One run of the study: its data (both readings) and every hypothesis' fit. */
typedef struct study_run {
  const char *out_dir, *data_name, *models;
  int segments;
  lp_dataset data[2]; /* the drop reading, the depth reading */
  outcome out[NHYP];
  lp_fit_model fm[NHYP];
  int run[NHYP];
} study_run;

/* Fits every hypothesis of the models asked for; each fit's JSON goes to fits/. */
static void fit_hypotheses(study_run *c) {
  char path[4200];
  for (size_t h = 0; h < NHYP; h++) {
    const hypothesis *hy = &hypotheses[h];
    c->run[h] = strcmp(c->models, "both") == 0 ||
                (strcmp(c->models, "reduced") == 0) == (hy->model == LP_MODEL_REDUCED);
    if (!c->run[h])
      continue;
    lp_error e;
    lp_error_clear(&e);
    memset(&c->fm[h], 0, sizeof c->fm[h]);
    c->fm[h].model = hy->model;
    c->fm[h].jac = LP_JAC_SENSITIVITIES;
    c->fm[h].data = &c->data[hy->reading == LP_MEASURE_DEPTH];
    int rc = build_scenario(hy, c->segments, &c->fm[h].base, &e);
    for (int k = 0; rc == LP_OK && k < MAX_FREE && hy->free[k]; k++)
      rc = lp_fit_param_parse(hy->free[k], &c->fm[h].par[c->fm[h].np++], &e);
    if (rc == LP_OK)
      rc = lp_fit_model_prepare(&c->fm[h], &e);
    lp_fit_options fo;
    lp_fit_options_default(&fo, hy->model);
    double theta0[LP_FIT_MAX_PARAMS];
    for (int j = 0; j < c->fm[h].np; j++)
      theta0[j] = lp_key_get_number(&c->fm[h].base, c->fm[h].par[j].key);
    fprintf(stderr, "lp study experiment: %s (%s), %s ...\n", hy->id, lp_model_name(hy->model),
            hy->label);
    if (rc == LP_OK)
      rc = lp_fit_run(&c->fm[h], theta0, &fo, &c->out[h].res, &e);
    if (rc == LP_OK)
      rc = row_bands(&c->fm[h], &c->out[h].res, hy->reading, c->out[h].row_model,
                     c->out[h].row_band, &e);
    c->out[h].rc = rc;
    c->out[h].runs = c->fm[h].runs;
    snprintf(c->out[h].message, sizeof c->out[h].message, "%s", rc ? e.msg : "");
    if (rc == LP_OK) {
      char variant[256];
      snprintf(variant, sizeof variant, "%s: %s", hy->id, hy->label);
      cJSON *doc = lp_fit_json(&c->fm[h], &c->out[h].res, variant);
      char name[64];
      snprintf(name, sizeof name, "fits/%s.json", hy->id);
      lp_json_write_file(doc, lp_path_join(path, sizeof path, c->out_dir, name), &e);
      cJSON_Delete(doc);
      fprintf(stderr, "  chi2/dof %.3g, %ld runs, %.1f s\n", c->out[h].res.chi2 / c->out[h].res.dof,
              c->fm[h].runs, c->out[h].res.wall_seconds);
    } else {
      fprintf(stderr, "  failed: %s\n", e.msg);
    }
  }
}

/* hypotheses.md's table and hypotheses.csv. */
static void write_tables(study_run *c, FILE *md, FILE *csv) {
  const lp_dataset *ds = &c->data[0];
  fprintf(md,
          "# Fits to the report's 24 trials\n\nRegenerate with `lp study experiment` "
          "(`--out-dir results/experiment`; the chain's fits take about half an hour on 2 "
          "cores). Data: %s (4 mass ratios x 6 trials; each trial's sigma is its row's "
          "sample standard deviation, 4.5-7.5 mm). The reduced model is `corrected` unless "
          "said, its Jacobian from CVODES' sensitivities; the chain has N = %d segments "
          "(its drop within 0.6%% of N = 250), its Jacobian from central differences. "
          "Each fit is weighted least squares (GSL Levenberg-Marquardt); errors are the "
          "linearised standard errors. Every fit's JSON (values, errors, correlations, each "
          "trial's residual) is in `fits/`.\n\n",
          c->data_name, c->segments);
  fprintf(md, "| id | model | hypothesis | fitted (value +- standard error) | chi2/dof | p | "
              "model at M/m");
  for (size_t g = 0; g < ds->ngroups; g++)
    fprintf(md, " %g%s", ds->groups[g].mass_ratio, g + 1 < ds->ngroups ? "," : "");
  fprintf(md, " (m, +- band) |\n|---|---|---|---|---|---|---|\n");
  fprintf(md, "| | experiment | the trials' means (+- their standard error) | | | |");
  for (size_t g = 0; g < ds->ngroups; g++) {
    double mean = 0, n = 0, sd = 0;
    for (size_t k = 0; k < ds->n; k++)
      if (ds->d[k].group == (int)g)
        mean += ds->d[k].value, n++, sd = ds->d[k].sigma;
    fprintf(md, " %.4f +- %.4f", mean / n, sd / sqrt(n));
  }
  fprintf(md, " |\n");
  fprintf(csv, "id,model,hypothesis,reading,parameters,chi2,dof,p_value,converged");
  for (size_t g = 0; g < ds->ngroups; g++)
    fprintf(csv, ",model_%g,band_%g", ds->groups[g].mass_ratio, ds->groups[g].mass_ratio);
  fprintf(csv, "\n");
  for (size_t h = 0; h < NHYP; h++) {
    if (!c->run[h])
      continue;
    const hypothesis *hy = &hypotheses[h];
    const outcome *o = &c->out[h];
    fprintf(md, "| %s | %s | %s%s | ", hy->id, lp_model_name(hy->model), hy->label,
            hy->reading == LP_MEASURE_DEPTH ? " (depth)" : "");
    if (o->rc) {
      fprintf(md, "failed: %s | | | |\n", o->message);
      continue;
    }
    md_params(md, hy, o, &c->fm[h]);
    fprintf(md, "%s | %.3g | %.2g |", o->res.converged ? "" : " (NOT converged)",
            o->res.chi2 / o->res.dof, o->res.p_value);
    for (size_t g = 0; g < ds->ngroups; g++)
      fprintf(md, " %.4f +- %.4f", o->row_model[g], o->row_band[g]);
    fprintf(md, " |\n");
    fprintf(csv, "%s,%s,\"%s\",%s,\"", hy->id, lp_model_name(hy->model), hy->label,
            hy->reading == LP_MEASURE_DEPTH ? "depth" : "drop");
    for (int j = 0; j < c->fm[h].np; j++)
      fprintf(csv, "%s%s=%.6g+-%.3g", j ? "; " : "", c->fm[h].par[j].name, o->res.value[j],
              o->res.error[j]);
    fprintf(csv, "\",%.6g,%d,%.4g,%d", o->res.chi2, o->res.dof, o->res.p_value, o->res.converged);
    for (size_t g = 0; g < ds->ngroups; g++)
      fprintf(csv, ",%.6g,%.4g", o->row_model[g], o->row_band[g]);
    fprintf(csv, "\n");
  }
  fprintf(md, "\nThe depth rows (reading B) compare the model's depth below the rod axis at "
              "arrest, 0.67 m - L - r sigma0 + drop, with the table's values.\n");
}

/* The figure: the trials and each fit's rows with their bands, one panel per
 * model. */
static void write_figure(study_run *c, lp_error *err) {
  const lp_dataset *ds = &c->data[0];
  char path[4200];
  lp_panel panels[2];
  static lp_series se[2][NHYP + 2];
  static double xs[2][NHYP + 2][8], ys[2][NHYP + 2][8], es[2][NHYP + 2][8];
  static double tx[64], ty[64];
  size_t ntr = 0;
  for (size_t k = 0; k < ds->n && ntr < 64; k++) {
    tx[ntr] = ds->groups[ds->d[k].group].mass_ratio;
    ty[ntr++] = ds->d[k].value;
  }
  int npanels = 0;
  static char titles[2][96];
  for (int m = 0; m < 2; m++) {
    int ns = 0;
    se[m][ns++] =
        (lp_series){tx, ty, NULL, ntr, "trials (the table's values)", LP_SERIES_POINTS, 7};
    int colour = 1, nh = 0;
    for (size_t h = 0; h < NHYP; h++) {
      if (!c->run[h] || c->out[h].rc || (int)hypotheses[h].model != m)
        continue;
      double off = 0.25 * (nh++ - 3);
      int q = ns++;
      for (size_t g = 0; g < ds->ngroups && g < 8; g++) {
        xs[m][q][g] = ds->groups[g].mass_ratio + off;
        ys[m][q][g] = c->out[h].row_model[g];
        es[m][q][g] = c->out[h].row_band[g];
      }
      se[m][q] = (lp_series){
          xs[m][q], ys[m][q], es[m][q], ds->ngroups, hypotheses[h].id, LP_SERIES_ERRORBARS, colour};
      colour = colour == 6 ? 8 : colour == 9 ? 1 : colour + 1; /* 7 (black) is the trials' */
    }
    if (ns == 1)
      continue;
    snprintf(titles[m], sizeof titles[m], "%s model fitted to the 24 trials",
             m ? "multibody" : "reduced");
    /* The legend bottom right, and small: the rows rise with M/m, so that
     * corner is the one no row or trial reaches, up to 0.35 m at 18.16. */
    panels[npanels++] = (lp_panel){
        titles[m], "M/m", "drop (or depth) at arrest (m)", se[m], (size_t)ns, 0, 0, 1, 0.65};
  }
  if (npanels)
    lp_plot_write(lp_path_join(path, sizeof path, c->out_dir, "experiment_rows.png"), panels,
                  (size_t)npanels, npanels, 900 * npanels, 1200, err);
}

/* The mu each row wants on its own (the reduced model, corrected): a
 * friction that depended on the load would show as a trend here. */
static void row_frictions(study_run *c, FILE *md) {
  const lp_dataset *ds = &c->data[0];
  if (strcmp(c->models, "multibody") != 0) {
    fprintf(md, "\n## The friction each row wants on its own\n\nThe reduced model (`corrected`) "
                "fitted to one row's six trials at a time, rod.mu free; T is the heavy bob's "
                "weight M g, the tension the wrap holds at the catch.\n\n| M/m | T = M g (N) | "
                "rod.mu +- error | chi2/dof |\n|---|---|---|---|\n");
    for (size_t g = 0; g < ds->ngroups; g++) {
      lp_dataset row = *ds;
      row.d = malloc(ds->n * sizeof *row.d);
      row.n = row.cap = 0;
      for (size_t k = 0; k < ds->n; k++)
        if (ds->d[k].group == (int)g)
          row.d[row.n++] = ds->d[k];
      static lp_fit_model rm;
      memset(&rm, 0, sizeof rm);
      rm.model = LP_MODEL_REDUCED;
      rm.jac = LP_JAC_SENSITIVITIES;
      rm.data = &row;
      lp_error e;
      lp_error_clear(&e);
      int rc = build_scenario(&hypotheses[0], c->segments, &rm.base, &e);
      if (rc == LP_OK)
        rc = lp_fit_param_parse("rod.mu=0.001:3", &rm.par[rm.np++], &e);
      if (rc == LP_OK)
        rc = lp_fit_model_prepare(&rm, &e);
      lp_fit_options fo;
      lp_fit_options_default(&fo, LP_MODEL_REDUCED);
      double theta0 = 0.257;
      static lp_fit_result rr;
      if (rc == LP_OK)
        rc = lp_fit_run(&rm, &theta0, &fo, &rr, &e);
      double M = ds->groups[g].mass_ratio * rm.base.light_mass;
      if (rc == LP_OK)
        fprintf(md, "| %g | %.3f | %.3f +- %.3f%s | %.2f |\n", ds->groups[g].mass_ratio,
                M * rm.base.g, rr.value[0], rr.error[0], rr.at_bound[0] ? " (at its bound)" : "",
                rr.chi2 / rr.dof);
      else
        fprintf(md, "| %g | %.3f | failed: %s | |\n", ds->groups[g].mass_ratio, M * rm.base.g,
                e.msg);
      lp_fit_result_free(&rr);
      lp_fit_model_free(&rm);
      free(row.d);
    }
  }
}

/* Which measurement tells the hypotheses apart: the reduced model's
 * elasticities at each row, from CVODES. */
static void write_sensitivities(study_run *c) {
  const lp_dataset *ds = &c->data[0];
  char path[4200];
  FILE *sm = fopen(lp_path_join(path, sizeof path, c->out_dir, "sensitivities.md"), "w");
  if (sm) {
    fprintf(sm, "# Elasticities of the drop at arrest, (key / drop) d drop / d key\n\n"
                "The reduced model (`corrected`) at the experiment's setup, from CVODES' "
                "forward sensitivities (`lp sensitivity --set bobs.mass_ratio...`): a key with "
                "a large elasticity is one the drop measures well.\n\n| key |");
    for (size_t g = 0; g < ds->ngroups; g++)
      fprintf(sm, " M/m %g |", ds->groups[g].mass_ratio);
    fprintf(sm, "\n|---|");
    for (size_t g = 0; g < ds->ngroups; g++)
      fprintf(sm, "---|");
    fprintf(sm, "\n");
    static lp_sensitivity s[8];
    for (size_t g = 0; g < ds->ngroups && g < 8; g++) {
      lp_scenario sc;
      lp_scenario_default_experiment(&sc);
      lp_reduced_resolve(&sc.reduced);
      sc.heavy_mass = ds->groups[g].mass_ratio * sc.light_mass;
      sc.air_drag = 1; /* the drag keys' elasticities too */
      memset(&s[g], 0, sizeof s[g]);
      s[g].nk = lp_sensitivity_physical_keys(LP_MODEL_REDUCED, s[g].key, LP_SENSITIVITY_MAX_KEYS);
      lp_error e;
      lp_error_clear(&e);
      if (lp_sensitivity_run(LP_MODEL_REDUCED, &sc, &s[g], 0, 1e-4, 1, &e) != LP_OK)
        fprintf(stderr, "lp study experiment: sensitivities at M/m %g: %s\n",
                ds->groups[g].mass_ratio, e.msg);
    }
    for (int k = 0; k < s[0].nk; k++) {
      fprintf(sm, "| %s.%s |", s[0].key[k]->section, s[0].key[k]->name);
      for (size_t g = 0; g < ds->ngroups && g < 8; g++)
        fprintf(sm, " %+.4f |", s[g].elasticity[k] + 0.0);
      fprintf(sm, "\n");
    }
    fprintf(sm,
            "\n(with air drag on at its plausible default: Cd 0.47, clay bobs, 1.204 kg/m^3)\n");
    fclose(sm);
  }
}

static int read_data(study_run *c, const char *path, lp_error *err) {
  for (int r = 0; r < 2; r++) {
    lp_data_options dopt;
    memset(&dopt, 0, sizeof dopt);
    dopt.reading = r ? LP_MEASURE_DEPTH : LP_MEASURE_DROP;
    if (lp_data_read(&c->data[r], path, &dopt, err) != LP_OK)
      return err->code;
  }
  return LP_OK;
}

int lp_cli_cmd_study_experiment(void *opts, lp_error *err) {
  const experiment_opts *o = opts;
  study_run *c = calloc(1, sizeof *c);
  if (!c)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  c->out_dir = o->out_dir;
  c->models = lp_cli_model_sets[o->models];
  c->segments = (int)o->segments;
  char table[4200], path[4200], fits[4200];
  const char *data_path = o->data_path;
  c->data_name = data_path; /* as the table names it */
  int rc = LP_OK;
  if (!data_path) {
    rc = lp_data_path(table, sizeof table, "reference/paper_table.csv", err);
    data_path = table;
    c->data_name = "reference/paper_table.csv";
  }
  if (rc == LP_OK)
    rc = lp_make_dirs(lp_path_join(fits, sizeof fits, c->out_dir, "fits"), err);
  const char *outs[] = {"hypotheses.md", "hypotheses.csv", "experiment_rows.png",
                        "sensitivities.md"};
  for (size_t k = 0; rc == LP_OK && k < sizeof outs / sizeof *outs; k++)
    rc = lp_output_probe(lp_path_join(path, sizeof path, c->out_dir, outs[k]), err);
  if (rc == LP_OK)
    rc = read_data(c, data_path, err);
  FILE *md = NULL, *csv = NULL;
  if (rc == LP_OK) {
    fit_hypotheses(c);
    md = fopen(lp_path_join(path, sizeof path, c->out_dir, "hypotheses.md"), "w");
    csv = fopen(lp_path_join(path, sizeof path, c->out_dir, "hypotheses.csv"), "w");
    if (!md || !csv)
      rc = lp_fail(err, LP_BAD_INPUT, "%s: cannot write the tables", c->out_dir);
  }
  if (rc == LP_OK) {
    write_tables(c, md, csv);
    fclose(csv);
    csv = NULL;
    write_figure(c, err);
    row_frictions(c, md);
    write_sensitivities(c);
  }
  if (md)
    fclose(md);
  if (csv)
    fclose(csv);
  for (size_t h = 0; h < NHYP; h++) {
    if (!c->run[h])
      continue;
    lp_fit_result_free(&c->out[h].res);
    lp_fit_model_free(&c->fm[h]);
  }
  lp_dataset_free(&c->data[0]);
  lp_dataset_free(&c->data[1]);
  free(c);
  if (rc == LP_OK && err->code == LP_OK)
    printf("wrote %s/: hypotheses.md, hypotheses.csv, experiment_rows.png, sensitivities.md, "
           "fits/\n",
           o->out_dir);
  return err->code;
}
