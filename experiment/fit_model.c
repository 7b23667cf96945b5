/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fit_model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

int lp_fit_param_parse(const char *spec, lp_fit_param *out, lp_error *err) {
  memset(out, 0, sizeof *out);
  const char *eq = strchr(spec, '=');
  const char *dot = strchr(spec, '.');
  if (!eq || !dot || dot > eq || dot == spec || eq == dot + 1)
    return lp_fail(err, LP_BAD_INPUT, "--free '%s': expected section.key=lo:hi", spec);
  snprintf(out->name, sizeof out->name, "%.*s", (int)(eq - spec), spec);
  char section[32], name[64];
  snprintf(section, sizeof section, "%.*s", (int)(dot - spec), spec);
  snprintf(name, sizeof name, "%.*s", (int)(eq - dot - 1), dot + 1);
  if (strcmp(out->name, "data.t0") == 0) {
    out->key = NULL;
  } else {
    out->key = lp_key_find(section, name, NULL);
    if (!out->key)
      return lp_fail(err, LP_BAD_INPUT, "--free %s: unknown key", out->name);
    if (out->key->type != LP_KEY_DOUBLE)
      return lp_fail(err, LP_BAD_INPUT, "--free %s: only real-valued keys can be fitted",
                     out->name);
  }
  const char *colon = strchr(eq + 1, ':');
  char *end;
  if (!colon)
    return lp_fail(err, LP_BAD_INPUT, "--free %s: unbounded: give its bounds as %s=lo:hi (lo < hi)",
                   out->name, out->name);
  out->lo = strtod(eq + 1, &end);
  if (end != colon || !isfinite(out->lo))
    return lp_fail(err, LP_BAD_INPUT, "--free %s: lower bound '%.*s' is not a finite number",
                   out->name, (int)(colon - eq - 1), eq + 1);
  out->hi = strtod(colon + 1, &end);
  if (end == colon + 1 || *end != '\0' || !isfinite(out->hi))
    return lp_fail(err, LP_BAD_INPUT, "--free %s: upper bound '%s' is not a finite number",
                   out->name, colon + 1);
  if (!(out->lo < out->hi))
    return lp_fail(err, LP_BAD_INPUT, "--free %s: lo %g is not below hi %g", out->name, out->lo,
                   out->hi);
  return LP_OK;
}

static int is_series(const lp_datum *d) {
  return d->kind == LP_MEASURE_COLUMN || d->kind == LP_MEASURE_HEAVY_Y_ROD;
}

/* The parameters that are scenario keys (not data.t0), in order. */
static int key_params(const lp_fit_model *fm, int *idx) {
  int n = 0;
  for (int j = 0; j < fm->np; j++)
    if (fm->par[j].key)
      idx[n++] = j;
  return n;
}

static int t0_param(const lp_fit_model *fm) {
  for (int j = 0; j < fm->np; j++)
    if (!fm->par[j].key)
      return j;
  return -1;
}

int lp_fit_model_prepare(lp_fit_model *fm, lp_error *err) {
  const lp_dataset *ds = fm->data;
  if (fm->np < 1 || fm->np > LP_FIT_MAX_PARAMS)
    return lp_fail(err, LP_BAD_INPUT, "give 1 to %d --free parameters", LP_FIT_MAX_PARAMS);
  fm->need_base = 0;
  for (size_t k = 0; k < ds->n; k++)
    fm->need_base |= is_series(&ds->d[k]);
  for (int j = 0; j < fm->np; j++) {
    for (int i = 0; i < j; i++)
      if (strcmp(fm->par[i].name, fm->par[j].name) == 0)
        return lp_fail(err, LP_BAD_INPUT, "--free %s: given twice", fm->par[j].name);
    if (!fm->par[j].key && !fm->need_base)
      return lp_fail(err, LP_BAD_INPUT,
                     "--free data.t0: the release time needs time series (a trajectory or "
                     "Tracker file), and the data hold none");
    if (fm->par[j].key && ds->ngroups > 0 && strcmp(fm->par[j].name, "bobs.M") == 0)
      return lp_fail(err, LP_BAD_INPUT,
                     "--free bobs.M: a drop table sets M = mass_ratio x m for each of its rows "
                     "(%s:%d); free bobs.m instead",
                     ds->files[ds->groups[0].file], ds->groups[0].line);
  }
  /* The model's columns, by name. */
  lp_traj probe = {0};
  int rc = fm->model == LP_MODEL_REDUCED ? lp_reduced_traj_init(&probe, err)
                                         : lp_multibody_traj_init(&probe, err);
  if (rc != LP_OK)
    return rc;
  free(fm->column_of);
  fm->column_of = malloc((ds->n ? ds->n : 1) * sizeof *fm->column_of);
  if (!fm->column_of) {
    lp_traj_free(&probe);
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  }
  for (size_t k = 0; k < ds->n; k++) {
    const lp_datum *d = &ds->d[k];
    fm->column_of[k] = d->kind == LP_MEASURE_COLUMN        ? lp_traj_column(&probe, d->column)
                       : d->kind == LP_MEASURE_HEAVY_Y_ROD ? LP_COL_HEAVY_Y
                                                           : -1;
    if (d->kind == LP_MEASURE_COLUMN && (fm->column_of[k] <= 0)) {
      lp_traj_free(&probe);
      return lp_fail(err, LP_BAD_INPUT, "%s:%d: column '%s': the %s model writes no such column",
                     ds->files[d->file], d->line, d->column, lp_model_name(fm->model));
    }
  }
  lp_traj_free(&probe);
  if (fm->need_base) {
    /* The run must cover the latest datum at the earliest release time. */
    int jt = t0_param(fm);
    double t0_lo = jt >= 0 ? fm->par[jt].lo : 0;
    double need = ds->t_max - t0_lo + 2 * fm->base.output_dt;
    if (need > fm->base.t_end)
      fm->base.t_end = need;
  }
  if (fm->fd_step <= 0)
    fm->fd_step = fm->model == LP_MODEL_MULTIBODY ? 1e-2 : 1e-4;
  int threads = fm->threads;
#ifdef _OPENMP
  if (threads <= 0)
    threads = omp_get_max_threads();
#endif
  if (threads < 1)
    threads = 1;
  fm->ws = calloc((size_t)threads, sizeof *fm->ws);
  if (!fm->ws)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  for (fm->nws = 0; fm->nws < threads; fm->nws++)
    if (lp_reduced_workspace_init(&fm->ws[fm->nws], err) != LP_OK)
      return err->code;
  return LP_OK;
}

void lp_fit_model_free(lp_fit_model *fm) {
  free(fm->column_of);
  fm->column_of = NULL;
  for (int i = 0; i < fm->nws; i++)
    lp_reduced_workspace_free(&fm->ws[i]);
  free(fm->ws);
  fm->ws = NULL;
  fm->nws = 0;
}

typedef struct apply_ctx {
  const lp_fit_model *fm;
  int group;
  int nk;
  int idx[LP_FIT_MAX_PARAMS];
} apply_ctx;

/* Sets the key parameters p (in key order) into a scenario, then the row's
 * rule: a drop-table row's heavy bob is mass_ratio x m. */
static void apply_keys(lp_scenario *sc, const double *p, void *user) {
  const apply_ctx *a = user;
  for (int i = 0; i < a->nk; i++)
    lp_key_set_number(sc, a->fm->par[a->idx[i]].key, p[i]);
  if (a->group >= 0)
    sc->heavy_mass = a->fm->data->groups[a->group].mass_ratio * sc->light_mass;
}

void lp_fit_model_scenario(const lp_fit_model *fm, const double *theta, int group,
                           lp_scenario *sc) {
  apply_ctx a = {fm, group, 0, {0}};
  a.nk = key_params(fm, a.idx);
  double p[LP_FIT_MAX_PARAMS];
  for (int i = 0; i < a.nk; i++)
    p[i] = theta[a.idx[i]];
  *sc = fm->base;
  apply_keys(sc, p, &a);
  if (group >= 0)
    sc->stop_at_arrest = 1; /* a drop row needs nothing after the arrest */
}

/* One model run's outcome. */
typedef struct run_out {
  lp_traj traj;
  lp_run_summary sum;
  double heavy_y_release; /* m, the heavy bob's y in the rod frame at release */
  lp_reduced_sens sens;   /* when run with sensitivities */
  double d_release[LP_FIT_MAX_PARAMS];
  int rc;
  lp_error err;
} run_out;

static int heavy_y_release_of(lp_model_kind model, const lp_scenario *sc, double *y,
                              lp_error *err) {
  if (model == LP_MODEL_MULTIBODY)
    return lp_multibody_release_heavy_y(sc, y, err);
  *y = -lp_release_heavy_length(sc);
  return LP_OK;
}

static void run_one(const lp_fit_model *fm, const double *theta, int group, int with_sens,
                    lp_reduced_workspace *ws, run_out *o) {
  lp_error_clear(&o->err);
  lp_scenario sc;
  lp_fit_model_scenario(fm, theta, group, &sc);
  int series = group < 0;
  o->rc = heavy_y_release_of(fm->model, &sc, &o->heavy_y_release, &o->err);
  if (o->rc != LP_OK)
    return;
  if (!with_sens) {
    o->rc = lp_run_model(fm->model, ws, &sc, series ? &o->traj : NULL, &o->sum, &o->err);
    return;
  }
  apply_ctx a = {fm, group, 0, {0}};
  a.nk = key_params(fm, a.idx);
  memset(&o->sens, 0, sizeof o->sens);
  o->sens.ns = a.nk;
  o->sens.apply = apply_keys;
  o->sens.user = &a;
  for (int i = 0; i < a.nk; i++) {
    const lp_fit_param *fp = &fm->par[a.idx[i]];
    o->sens.p[i] = theta[a.idx[i]];
    o->sens.pbar[i] = fabs(o->sens.p[i]) > 0 ? fabs(o->sens.p[i]) : 0.5 * (fp->hi - fp->lo);
    /* The release height's derivative: it is linear in the keys. */
    double h = 1e-6 * o->sens.pbar[i], pp[LP_FIT_MAX_PARAMS], pm[LP_FIT_MAX_PARAMS];
    memcpy(pp, o->sens.p, sizeof pp);
    memcpy(pm, o->sens.p, sizeof pm);
    pp[i] += h;
    pm[i] -= h;
    lp_scenario sp = fm->base, sm = fm->base;
    apply_keys(&sp, pp, &a);
    apply_keys(&sm, pm, &a);
    o->d_release[i] = -(lp_release_heavy_length(&sp) - lp_release_heavy_length(&sm)) / (2 * h);
  }
  if (series && (o->rc = lp_reduced_traj_init(&o->traj, &o->err)) != LP_OK)
    return;
  o->rc = lp_reduced_run_sens(ws, &sc, series ? &o->traj : NULL, &o->sens, &o->sum, &o->err);
  o->sens.user = NULL; /* a points into this frame */
}

int lp_fit_model_run(const lp_fit_model *fm, const double *theta, int group, lp_traj *traj,
                     lp_run_summary *sum, double *heavy_y_release, lp_error *err) {
  lp_scenario sc;
  lp_fit_model_scenario(fm, theta, group, &sc);
  if (heavy_y_release_of(fm->model, &sc, heavy_y_release, err) != LP_OK)
    return err->code;
  lp_reduced_workspace ws = {0};
  int rc = fm->model == LP_MODEL_REDUCED ? lp_reduced_workspace_init(&ws, err) : LP_OK;
  if (rc == LP_OK)
    rc = lp_run_model(fm->model, &ws, &sc, traj, sum, err);
  if (fm->model == LP_MODEL_REDUCED)
    lp_reduced_workspace_free(&ws);
  return rc;
}

static void run_free(run_out *o) {
  lp_traj_free(&o->traj);
  lp_reduced_sens_free(&o->sens);
}

/* Linear interpolation of a column at model time tm, with its slope; and the
 * bracketing rows and weight (for interpolating sensitivities alike). */
static double interp(const lp_traj *tr, int col, double tm, double *slope, size_t *row, double *w) {
  size_t n = tr->nrows;
  if (tm <= lp_traj_at(tr, 0, LP_COL_T)) {
    *slope = 0; /* at rest before release */
    *row = 0;
    *w = 0;
    return lp_traj_at(tr, 0, (size_t)col);
  }
  size_t lo = 0, hi = n - 1;
  if (tm >= lp_traj_at(tr, hi, LP_COL_T))
    lo = hi - 1;
  else
    while (hi - lo > 1) {
      size_t mid = (lo + hi) / 2;
      if (lp_traj_at(tr, mid, LP_COL_T) <= tm)
        lo = mid;
      else
        hi = mid;
    }
  double t0 = lp_traj_at(tr, lo, LP_COL_T), t1 = lp_traj_at(tr, lo + 1, LP_COL_T);
  double v0 = lp_traj_at(tr, lo, (size_t)col), v1 = lp_traj_at(tr, lo + 1, (size_t)col);
  *w = (tm - t0) / (t1 - t0);
  *row = lo;
  *slope = (v1 - v0) / (t1 - t0);
  return v0 + *w * (v1 - v0);
}

/* The model value of datum k from its run (the base run for time series,
 * its row's run for drops), and its slope in model time (time series). */
static double datum_value(const lp_fit_model *fm, size_t k, const run_out *r, double t0,
                          double *slope) {
  const lp_datum *d = &fm->data->d[k];
  *slope = 0;
  if (is_series(d)) {
    size_t row;
    double w;
    double v = interp(&r->traj, fm->column_of[k], d->t - t0, slope, &row, &w);
    return d->kind == LP_MEASURE_HEAVY_Y_ROD ? r->heavy_y_release + v : v;
  }
  double drop = r->sum.arrested ? r->sum.arrest_drop : r->sum.final_drop;
  return d->kind == LP_MEASURE_DEPTH ? drop - r->heavy_y_release : drop;
}

/* d value_k / d key parameter i, from its sensitivity run. */
static double datum_sens(const lp_fit_model *fm, size_t k, const run_out *r, double t0, int i) {
  const lp_datum *d = &fm->data->d[k];
  if (is_series(d)) {
    double slope, w;
    size_t row;
    interp(&r->traj, fm->column_of[k], d->t - t0, &slope, &row, &w);
    const lp_reduced_sens *s = &r->sens;
    size_t nc = s->ncols, ns = (size_t)s->ns, col = (size_t)fm->column_of[k];
    double a = s->d_rows[(row * nc + col) * ns + (size_t)i];
    double b = row + 1 < s->nrows ? s->d_rows[((row + 1) * nc + col) * ns + (size_t)i] : a;
    double v = a + w * (b - a);
    return d->kind == LP_MEASURE_HEAVY_Y_ROD ? r->d_release[i] + v : v;
  }
  double dd = r->sum.arrested ? r->sens.d_arrest_drop[i] : r->sens.d_final_drop[i];
  return d->kind == LP_MEASURE_DEPTH ? dd - r->d_release[i] : dd;
}

static int report_failure(const lp_fit_model *fm, const double *theta, int group, const run_out *o,
                          lp_error *err) {
  char where[700] = "";
  if (group >= 0)
    snprintf(where, sizeof where, " (%s:%d, M/m %g)", fm->data->files[fm->data->groups[group].file],
             fm->data->groups[group].line, fm->data->groups[group].mass_ratio);
  char at[512] = "";
  for (int j = 0; j < fm->np; j++) {
    size_t len = strlen(at);
    snprintf(at + len, sizeof at - len, "%s%s = %.8g", j ? ", " : "", fm->par[j].name, theta[j]);
  }
  return lp_fail(err, o->rc == LP_BAD_INPUT ? LP_BAD_INPUT : LP_SIM_FAILED,
                 "the %s model failed at %s%s: %s", lp_model_name(fm->model), at, where,
                 o->err.msg);
}

int lp_fit_model_eval(lp_fit_model *fm, const double *theta, double *values, double *J,
                      lp_error *err) {
  const lp_dataset *ds = fm->data;
  const int G = (int)ds->ngroups, R = G + (fm->need_base ? 1 : 0);
  const int np = fm->np;
  int kidx[LP_FIT_MAX_PARAMS];
  const int nk = key_params(fm, kidx);
  const int jt = t0_param(fm);
  const double t0 = jt >= 0 ? theta[jt] : 0;
  const int sens = J && fm->jac == LP_JAC_SENSITIVITIES && fm->model == LP_MODEL_REDUCED && nk > 0;
  const int fd = J && !sens && nk > 0;
  /* Differences without the values need no run at theta itself, unless
   * data.t0's derivative (the base run's slope) does. */
  const int skip_center = fd && !values && jt < 0;
  /* Runs: for each scenario r (the base as -1, then the rows), at theta, and
   * for differences at theta +- h_i along each key parameter. */
  const int per = fd ? 1 + 2 * nk : 1;
  const int ntask = R * per;
  run_out *out = calloc((size_t)ntask, sizeof *out);
  double h[LP_FIT_MAX_PARAMS], sign_step[LP_FIT_MAX_PARAMS][2];
  if (!out)
    return lp_fail(err, LP_SIM_FAILED, "out of memory");
  for (int i = 0; i < nk; i++) {
    const lp_fit_param *fp = &fm->par[kidx[i]];
    h[i] = fm->fd_step * (fp->hi - fp->lo);
    /* one-sided at a bound: the runs stay inside the parameter's range */
    double x = theta[kidx[i]];
    sign_step[i][0] = x + h[i] <= fp->hi ? h[i] : 0;
    sign_step[i][1] = x - h[i] >= fp->lo ? -h[i] : 0;
  }
  /* One run per evaluation (a reduced fit of a trajectory) stays on this
   * thread; more spread over the threads, each with its own workspace. */
  int nthreads = ntask < fm->nws ? ntask : fm->nws;
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads) if (nthreads > 1)
  for (int task = 0; task < ntask; task++) {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    int r = task / per, q = task % per;
    int group = fm->need_base ? r - 1 : r;
    if (q == 0 && skip_center) {
      out[task].rc = LP_OK;
      continue;
    }
    double th[LP_FIT_MAX_PARAMS];
    memcpy(th, theta, sizeof(double) * (size_t)np);
    if (q > 0) {
      int i = (q - 1) / 2;
      th[kidx[i]] += sign_step[i][(q - 1) % 2];
    }
    run_one(fm, th, group, sens && q == 0, &fm->ws[tid], &out[task]);
  }
  int rc = LP_OK;
  for (int task = 0; task < ntask && rc == LP_OK; task++)
    if (out[task].rc != LP_OK) {
      int r = task / per;
      rc = report_failure(fm, theta, fm->need_base ? r - 1 : r, &out[task], err);
    }
  fm->runs += ntask - (skip_center ? R : 0);
  if (rc == LP_OK) {
    /* out[r * per + q]: scenario r (the base first, when there is one), at
     * theta (q = 0), or moved along key parameter i (q = 1 + 2i: up, 2 + 2i: down) */
    for (size_t k = 0; k < ds->n; k++) {
      const lp_datum *d = &ds->d[k];
      int r = is_series(d) ? 0 : d->group + (fm->need_base ? 1 : 0);
      const run_out *at = &out[r * per];
      double slope = 0;
      if (!skip_center) {
        double v = datum_value(fm, k, at, t0, &slope);
        if (values)
          values[k] = v;
        if (values && !is_series(d) && !at->sum.arrested)
          fm->not_arrested++;
      }
      if (!J)
        continue;
      for (int j = 0; j < np; j++)
        J[k * (size_t)np + (size_t)j] = 0;
      if (jt >= 0)
        J[k * (size_t)np + (size_t)jt] = -slope; /* the model's time is t - t0 */
      for (int i = 0; i < nk; i++) {
        double dv;
        if (sens) {
          dv = datum_sens(fm, k, at, t0, i);
        } else {
          double s_, span = sign_step[i][0] - sign_step[i][1];
          double vp = datum_value(fm, k, &out[r * per + 1 + 2 * i], t0, &s_);
          double vm = datum_value(fm, k, &out[r * per + 2 + 2 * i], t0, &s_);
          dv = span > 0 ? (vp - vm) / span : 0;
        }
        J[k * (size_t)np + (size_t)kidx[i]] = dv;
      }
    }
  }
  for (int task = 0; task < ntask; task++)
    run_free(&out[task]);
  free(out);
  return rc;
}
