/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fit_report.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "summary.h"

const char *lp_measure_name(const lp_datum *d) {
  switch (d->kind) {
  case LP_MEASURE_COLUMN:
    return d->column;
  case LP_MEASURE_HEAVY_Y_ROD:
    return "heavy bob y (rod frame)";
  case LP_MEASURE_DROP:
    return "drop at arrest";
  default:
    return "depth at arrest";
  }
}

static int is_series(const lp_datum *d) {
  return d->kind == LP_MEASURE_COLUMN || d->kind == LP_MEASURE_HEAVY_Y_ROD;
}

/* Where a datum stands: its time, or its row's mass ratio. */
static double datum_x(const lp_fit_model *fm, const lp_datum *d) {
  return is_series(d) ? d->t : fm->data->groups[d->group].mass_ratio;
}

void lp_fit_print(const lp_fit_model *fm, const lp_fit_result *res, const char *variant,
                  FILE *out) {
  const lp_dataset *ds = fm->data;
  fprintf(out, "fit              %s (%s), weighted least squares (GSL Levenberg-Marquardt)\n",
          lp_model_name(fm->model), variant);
  for (int f = 0; f < ds->nfiles; f++) {
    size_t nv = 0;
    for (size_t k = 0; k < ds->n; k++)
      nv += ds->d[k].file == f;
    static const char *const kinds[] = {"trajectory CSV", "Tracker export", "drop table"};
    fprintf(out, "data             %s (%s, %zu values; sigma: %s)\n", ds->files[f],
            kinds[ds->kind[f]], nv, ds->sigma_note[f]);
  }
  fprintf(out, "%-22s %14s %14s   %s\n", "parameter", "value", "std. error", "range");
  for (int j = 0; j < res->np; j++)
    fprintf(out, "%-22s %14.8g %14.4g   [%g, %g]%s\n", fm->par[j].name, res->value[j],
            res->error[j], fm->par[j].lo, fm->par[j].hi,
            res->at_bound[j]       ? "  AT BOUND"
            : isinf(res->error[j]) ? "  not determined"
                                   : "");
  if (res->np > 1) {
    fprintf(out, "correlations    ");
    for (int j = 0; j < res->np; j++)
      fprintf(out, " %9.9s", fm->par[j].name);
    fputc('\n', out);
    for (int a = 0; a < res->np; a++) {
      fprintf(out, "  %-14.14s", fm->par[a].name);
      for (int b = 0; b < res->np; b++)
        fprintf(out, " %+9.4f", res->corr[a][b]);
      fputc('\n', out);
    }
  }
  if (res->sigma_estimated)
    fprintf(out,
            "residuals        rms %.6g (no sigma given: taken as every value's sigma; errors "
            "scaled by it; no p-value)\n",
            res->sigma_scale);
  else
    fprintf(out, "chi2             %.6g for %d dof (chi2/dof %.4g), p = %.4g\n", res->chi2,
            res->dof, res->chi2 / res->dof, res->p_value);
  size_t worst = 0;
  for (size_t k = 0; k < res->n; k++)
    if (fabs(res->residual[k]) > fabs(res->residual[worst]))
      worst = k;
  const lp_datum *w = &ds->d[worst];
  fprintf(out, "largest residual %+.4g%s at %s:%d (%s, %s %g)\n", res->residual[worst],
          res->sigma_estimated ? " (data units)" : " sigma", ds->files[w->file], w->line, w->label,
          is_series(w) ? "t =" : "M/m", datum_x(fm, w));
  int nconv = 0;
  for (int s = 0; s < res->nstarts; s++)
    nconv += res->starts[s].converged;
  fprintf(out, "converged        %s: %s, %d iterations; %d of %d starts converged\n",
          res->converged ? "yes" : "NO", res->stop_reason, res->iterations, nconv, res->nstarts);
  if (res->failed_steps)
    fprintf(out, "note             %ld trial steps failed in the model and were rejected\n",
            res->failed_steps);
  if (fm->not_arrested)
    fprintf(out,
            "note             %ld drop-row runs did not arrest within t_end (compared at "
            "t_end)\n",
            fm->not_arrested);
  fprintf(out, "cost             %ld model runs, %.3g s\n", fm->runs, res->wall_seconds);
}

cJSON *lp_fit_json(const lp_fit_model *fm, const lp_fit_result *res, const char *variant) {
  const lp_dataset *ds = fm->data;
  cJSON *doc = cJSON_CreateObject();
  cJSON_AddStringToObject(doc, "model", lp_model_name(fm->model));
  cJSON_AddStringToObject(doc, "variant", variant);
  cJSON *files = cJSON_AddArrayToObject(doc, "data");
  static const char *const kinds[] = {"trajectory", "tracker", "drop_table"};
  for (int f = 0; f < ds->nfiles; f++) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", ds->files[f]);
    cJSON_AddStringToObject(o, "kind", kinds[ds->kind[f]]);
    cJSON_AddStringToObject(o, "sigma", ds->sigma_note[f]);
    cJSON_AddItemToArray(files, o);
  }
  cJSON *pars = cJSON_AddArrayToObject(doc, "parameters");
  for (int j = 0; j < res->np; j++) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "key", fm->par[j].name);
    lp_json_number(o, "value", res->value[j]);
    lp_json_number(o, "stderr", res->error[j]);
    lp_json_number(o, "lo", fm->par[j].lo);
    lp_json_number(o, "hi", fm->par[j].hi);
    cJSON_AddBoolToObject(o, "at_bound", res->at_bound[j]);
    cJSON_AddItemToArray(pars, o);
  }
  cJSON *corr = cJSON_AddArrayToObject(doc, "correlation");
  for (int a = 0; a < res->np; a++) {
    cJSON *row = cJSON_CreateArray();
    for (int b = 0; b < res->np; b++)
      cJSON_AddItemToArray(row, isfinite(res->corr[a][b]) ? cJSON_CreateNumber(res->corr[a][b])
                                                          : cJSON_CreateNull());
    cJSON_AddItemToArray(corr, row);
  }
  lp_json_number(doc, "chi2", res->chi2);
  cJSON_AddNumberToObject(doc, "dof", res->dof);
  lp_json_number(doc, "chi2_per_dof", res->chi2 / res->dof);
  lp_json_number(doc, "p_value", res->p_value);
  cJSON_AddBoolToObject(doc, "sigma_estimated", res->sigma_estimated);
  lp_json_number(doc, "residual_rms", res->sigma_scale);
  cJSON_AddBoolToObject(doc, "converged", res->converged);
  cJSON_AddStringToObject(doc, "stop_reason", res->stop_reason);
  cJSON_AddNumberToObject(doc, "iterations", res->iterations);
  cJSON_AddNumberToObject(doc, "jacobian_rank", res->rank);
  cJSON_AddStringToObject(doc, "jacobian",
                          fm->model == LP_MODEL_REDUCED && fm->jac == LP_JAC_SENSITIVITIES
                              ? "CVODES forward sensitivities"
                              : "central differences");
  cJSON *starts = cJSON_AddArrayToObject(doc, "starts");
  for (int s = 0; s < res->nstarts; s++) {
    const lp_fit_start *st = &res->starts[s];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddItemToObject(o, "from", cJSON_CreateDoubleArray(st->theta0, res->np));
    cJSON_AddItemToObject(o, "to", cJSON_CreateDoubleArray(st->theta, res->np));
    lp_json_number(o, "chi2", st->chi2);
    cJSON_AddBoolToObject(o, "converged", st->converged);
    cJSON_AddNumberToObject(o, "iterations", st->iterations);
    cJSON_AddItemToArray(starts, o);
  }
  cJSON *resid = cJSON_AddArrayToObject(doc, "residuals");
  for (size_t k = 0; k < res->n; k++) {
    const lp_datum *d = &ds->d[k];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "file", ds->files[d->file]);
    cJSON_AddNumberToObject(o, "line", d->line);
    cJSON_AddStringToObject(o, "quantity", lp_measure_name(d));
    cJSON_AddStringToObject(o, "label", d->label);
    if (is_series(d))
      lp_json_number(o, "t", d->t);
    else
      lp_json_number(o, "mass_ratio", ds->groups[d->group].mass_ratio);
    lp_json_number(o, "measured", d->value);
    lp_json_number(o, "sigma", res->sigma_estimated ? res->sigma_scale : d->sigma);
    lp_json_number(o, "model", res->model[k]);
    lp_json_number(o, "residual", res->residual[k]);
    cJSON_AddItemToArray(resid, o);
  }
  cJSON_AddNumberToObject(doc, "model_runs", (double)fm->runs);
  cJSON_AddNumberToObject(doc, "failed_steps", (double)res->failed_steps);
  lp_json_number(doc, "wall_seconds", res->wall_seconds);
  return doc;
}

/* The distinct measured quantities, in order of appearance. */
typedef struct quantity {
  lp_measure_kind kind;
  char column[32];
} quantity;

/* The legend's corner (plot.h: 0 top right, 1 bottom right, 2 top left, 3
 * bottom left): the quarter of the panel that the series cross least. */
static int emptiest_corner(const lp_series *se, int ns) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int s = 0; s < ns; s++)
    for (size_t i = 0; i < se[s].n; i++) {
      x0 = fmin(x0, se[s].x[i]), x1 = fmax(x1, se[s].x[i]);
      y0 = fmin(y0, se[s].y[i]), y1 = fmax(y1, se[s].y[i]);
    }
  size_t count[4] = {0};
  for (int s = 0; s < ns; s++)
    for (size_t i = 0; i < se[s].n; i++) {
      int right = se[s].x[i] > 0.5 * (x0 + x1), top = se[s].y[i] > 0.5 * (y0 + y1);
      count[right ? (top ? 0 : 1) : (top ? 2 : 3)]++;
    }
  int best = 0;
  for (int c = 1; c < 4; c++)
    if (count[c] < count[best])
      best = c;
  return best;
}

static int same_quantity(const quantity *q, const lp_datum *d) {
  return q->kind == d->kind && (d->kind != LP_MEASURE_COLUMN || strcmp(q->column, d->column) == 0);
}

/* The distinct quantities of the data, in order of appearance: a panel each
 * (16 at most, beside the residuals' panel). */
static int distinct_quantities(const lp_dataset *ds, quantity q[16]) {
  int nq = 0;
  for (size_t k = 0; k < ds->n && nq < 16; k++) {
    int found = 0;
    for (int i = 0; i < nq; i++)
      found |= same_quantity(&q[i], &ds->d[k]);
    if (!found) {
      q[nq].kind = ds->d[k].kind;
      snprintf(q[nq].column, sizeof q[nq].column, "%s", ds->d[k].column);
      nq++;
    }
  }
  return nq;
}

enum { CURVE = 41 }; /* points of the drops' model curve over the mass ratios */

/* The page: the model at the fitted values, the points drawn and the panels. */
typedef struct fit_plot {
  const lp_fit_model *fm;
  const lp_fit_result *res;
  lp_traj traj; /* the base run, for time series */
  double y_release;
  double cx[CURVE], cy[2][CURVE]; /* drop and depth against M/m */
  int ncurve;
  double *x, *y, *e, *mx, *my, *rx, *ry; /* measured, model at the data, residuals */
  double *tx, *ty;                       /* one model curve per time-series quantity */
  size_t used;                           /* data placed in x, y, e, mx, my */
  lp_panel panels[17];
  lp_series series[17][2];
  char titles[17][96];
  int npanels;
} fit_plot;

/* The reduced model's drops over the data's range of mass ratios: it is
 * cheap enough to draw as a curve. A run that fails leaves a gap. */
static void drop_curve(fit_plot *p) {
  const lp_dataset *ds = p->fm->data;
  double rmin = INFINITY, rmax = -INFINITY;
  for (size_t g = 0; g < ds->ngroups; g++) {
    rmin = fmin(rmin, ds->groups[g].mass_ratio);
    rmax = fmax(rmax, ds->groups[g].mass_ratio);
  }
  lp_fit_model curve = *p->fm;
  lp_data_group one;
  lp_dataset one_ds = *ds;
  one_ds.groups = &one;
  one_ds.ngroups = 1;
  curve.data = &one_ds;
  for (int i = 0; i < CURVE; i++) {
    one.mass_ratio = rmin + (rmax - rmin) * i / (CURVE - 1.0);
    lp_run_summary s;
    double yr;
    lp_error e;
    lp_error_clear(&e);
    if (lp_fit_model_run(&curve, p->res->value, 0, NULL, &s, &yr, &e) != LP_OK)
      continue;
    double drop = s.arrested ? s.arrest_drop : s.final_drop;
    p->cx[p->ncurve] = one.mass_ratio;
    p->cy[0][p->ncurve] = drop;
    p->cy[1][p->ncurve] = drop - yr;
    p->ncurve++;
  }
}

/* The fitted model against quantity i: the base run's trajectory for a time
 * series, the drop curve where there is one, else the model at the data. */
static lp_series fitted_series(const fit_plot *p, const quantity *q, int i, int series_kind,
                               size_t first, size_t cnt) {
  if (series_kind) {
    size_t nt = p->traj.nrows;
    int col = q->kind == LP_MEASURE_COLUMN ? lp_traj_column(&p->traj, q->column) : LP_COL_HEAVY_Y;
    double *cyi = p->ty + (size_t)i * (nt + 1);
    double off = q->kind == LP_MEASURE_HEAVY_Y_ROD ? p->y_release : 0;
    for (size_t r = 0; r < nt; r++)
      cyi[r] = lp_traj_at(&p->traj, r, (size_t)col) + off;
    return (lp_series){p->tx, cyi, NULL, nt, "model, fitted", LP_SERIES_LINE, 1};
  }
  if (p->ncurve > 0)
    return (lp_series){p->cx,
                       p->cy[q->kind == LP_MEASURE_DEPTH],
                       NULL,
                       (size_t)p->ncurve,
                       "model, fitted",
                       LP_SERIES_LINE,
                       1};
  return (lp_series){p->mx + first, p->my + first, NULL, cnt, "model, fitted", LP_SERIES_POINTS, 1};
}

/* Quantity i's panel: its measured values with their sigmas, and the model. */
static void add_quantity_panel(fit_plot *p, const quantity *q, int i) {
  const lp_dataset *ds = p->fm->data;
  const lp_fit_result *res = p->res;
  size_t first = p->used;
  for (size_t k = 0; k < ds->n; k++) {
    const lp_datum *d = &ds->d[k];
    if (!same_quantity(q, d))
      continue;
    p->x[p->used] = datum_x(p->fm, d);
    p->y[p->used] = d->value;
    p->e[p->used] = res->sigma_estimated ? res->sigma_scale : d->sigma;
    p->mx[p->used] = p->x[p->used];
    p->my[p->used] = res->model[k];
    p->used++;
  }
  size_t cnt = p->used - first;
  const lp_datum probe = {q->kind, "", 0, 0, 0, 0, 0, 0, ""};
  int series_kind = is_series(&probe);
  const int panel = p->npanels;
  lp_series *se = p->series[panel];
  se[0] = (lp_series){
      p->x + first, p->y + first, p->e + first, cnt, "measured", LP_SERIES_ERRORBARS, 2};
  se[1] = fitted_series(p, q, i, series_kind, first, cnt);
  const char *what = q->kind == LP_MEASURE_COLUMN ? q->column : lp_measure_name(&probe);
  snprintf(p->titles[panel], sizeof p->titles[panel], "%s against %s", what,
           series_kind ? "time" : "M/m");
  p->panels[panel] = (lp_panel){p->titles[panel],
                                series_kind ? "t (s)" : "M/m",
                                q->kind == LP_MEASURE_COLUMN ? q->column : "m",
                                se,
                                2,
                                0,
                                0,
                                emptiest_corner(se, 2),
                                0};
  p->npanels++;
}

/* Every datum's normalised residual in file order: where the model misses. */
static void add_residual_panel(fit_plot *p) {
  const size_t n = p->fm->data->n;
  const int panel = p->npanels;
  for (size_t k = 0; k < n; k++) {
    p->rx[k] = (double)k;
    p->ry[k] = p->res->residual[k];
  }
  p->series[panel][0] =
      (lp_series){p->rx, p->ry, NULL, n, "(model - measured) / sigma", LP_SERIES_POINTS, 2};
  p->panels[panel] = (lp_panel){"normalised residuals",
                                "datum (file order)",
                                "residual",
                                p->series[panel],
                                1,
                                0,
                                0,
                                emptiest_corner(p->series[panel], 1),
                                0};
  p->npanels++;
}

int lp_fit_plot(const char *path, const lp_fit_model *fm, const lp_fit_result *res, lp_error *err) {
  const lp_dataset *ds = fm->data;
  quantity q[16];
  int nq = distinct_quantities(ds, q);
  /* The model at the fitted values: the base run's trajectory for time
   * series; for drops, a curve over the mass ratios (reduced), or its values
   * at the rows (multibody: its runs are dear). */
  fit_plot p = {.fm = fm, .res = res};
  lp_run_summary sum;
  double t0 = 0;
  for (int j = 0; j < fm->np; j++)
    if (!fm->par[j].key)
      t0 = res->value[j];
  if (fm->need_base &&
      lp_fit_model_run(fm, res->value, -1, &p.traj, &sum, &p.y_release, err) != LP_OK) {
    lp_traj_free(&p.traj);
    return err->code;
  }
  if (ds->ngroups > 0 && fm->model == LP_MODEL_REDUCED)
    drop_curve(&p);
  size_t n = ds->n, nt = p.traj.nrows;
  p.x = malloc(n * sizeof *p.x), p.y = malloc(n * sizeof *p.y), p.e = malloc(n * sizeof *p.e);
  p.mx = malloc(n * sizeof *p.mx), p.my = malloc(n * sizeof *p.my);
  p.rx = malloc(n * sizeof *p.rx), p.ry = malloc(n * sizeof *p.ry);
  p.tx = malloc((nt + 1) * sizeof *p.tx), p.ty = malloc((size_t)nq * (nt + 1) * sizeof *p.ty);
  int rc = p.x && p.y && p.e && p.mx && p.my && p.rx && p.ry && p.tx && p.ty
               ? LP_OK
               : lp_fail(err, LP_SIM_FAILED, "%s: out of memory for the fit's plot", path);
  if (rc == LP_OK) {
    for (size_t r = 0; r < nt; r++)
      p.tx[r] = lp_traj_at(&p.traj, r, LP_COL_T) + t0; /* the data's clock */
    for (int i = 0; i < nq; i++)
      add_quantity_panel(&p, &q[i], i);
    add_residual_panel(&p);
    int cols = p.npanels <= 2 ? p.npanels : 2;
    int rows = (p.npanels + cols - 1) / cols;
    rc = lp_plot_write(path, p.panels, (size_t)p.npanels, cols, 640 * cols, 460 * rows, err);
  }
  free(p.x), free(p.y), free(p.e), free(p.mx), free(p.my);
  free(p.rx), free(p.ry), free(p.tx), free(p.ty);
  lp_traj_free(&p.traj);
  return rc;
}
