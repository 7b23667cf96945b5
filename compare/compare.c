/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "compare.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "summary.h"

const char *const lp_channel_names[LP_NCHANNELS] = {
    "heavy_y", "light_position", "theta", "free_length", "wrap_angle", "tension_heavy"};
const char *const lp_channel_units[LP_NCHANNELS] = {"m", "m", "rad", "m", "rad", "N"};
const double lp_channel_default_tol[LP_NCHANNELS] = {0.01, 0.02, 0.2, 0.01, 0.2, 0.05};

void lp_tolerances_default(lp_tolerances *tol) {
  for (int c = 0; c < LP_NCHANNELS; c++) {
    tol->value[c] = lp_channel_default_tol[c];
    tol->explicit_[c] = 0;
  }
}

int lp_tolerances_parse(lp_tolerances *tol, const char *text, lp_error *err) {
  const char *eq = strchr(text, '=');
  if (!eq)
    return lp_fail(err, LP_BAD_INPUT, "--tol '%s': expected channel=value", text);
  size_t len = (size_t)(eq - text);
  for (int c = 0; c < LP_NCHANNELS; c++) {
    if (strlen(lp_channel_names[c]) == len && strncmp(text, lp_channel_names[c], len) == 0) {
      char *end;
      double v = strtod(eq + 1, &end);
      if (end == eq + 1 || *end != '\0' || !isfinite(v) || v <= 0)
        return lp_fail(err, LP_BAD_INPUT, "--tol %s: '%s' is not a positive number",
                       lp_channel_names[c], eq + 1);
      tol->value[c] = v;
      tol->explicit_[c] = 1;
      return LP_OK;
    }
  }
  return lp_fail(err, LP_BAD_INPUT,
                 "--tol '%.*s': unknown channel (heavy_y, light_position, theta, free_length, "
                 "wrap_angle, tension_heavy)",
                 (int)len, text);
}

/* Linear interpolation in column col at time t; *cursor moves forward only. */
static double interp(const lp_traj *tr, size_t col, double t, size_t *cursor) {
  size_t i = *cursor;
  while (i + 1 < tr->nrows && lp_traj_at(tr, i + 1, LP_COL_T) < t)
    i++;
  *cursor = i;
  if (i + 1 >= tr->nrows)
    return lp_traj_at(tr, tr->nrows - 1, col);
  double ta = lp_traj_at(tr, i, LP_COL_T), tb = lp_traj_at(tr, i + 1, LP_COL_T);
  double a = lp_traj_at(tr, i, col), b = lp_traj_at(tr, i + 1, col);
  if (t <= ta)
    return a;
  return a + (b - a) * (t - ta) / (tb - ta);
}

static int cmp_double(const void *x, const void *y) {
  double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

static double median_step(const lp_traj *tr) {
  size_t n = tr->nrows - 1;
  double *d = malloc(n * sizeof *d);
  if (!d)
    return NAN;
  for (size_t i = 0; i < n; i++)
    d[i] = lp_traj_at(tr, i + 1, LP_COL_T) - lp_traj_at(tr, i, LP_COL_T);
  qsort(d, n, sizeof *d, cmp_double);
  double m = d[n / 2];
  free(d);
  return m;
}

void lp_trajectory_events(const lp_traj *tr, lp_events *ev) {
  ev->arrest_time = NAN;
  ev->arrest_drop = NAN;
  ev->final_drop = -lp_traj_at(tr, tr->nrows - 1, LP_COL_HEAVY_Y);
  ev->max_wrap = -INFINITY;
  int moved = 0;
  for (size_t r = 0; r < tr->nrows; r++) {
    ev->max_wrap = fmax(ev->max_wrap, lp_traj_at(tr, r, LP_COL_WRAP_ANGLE));
    double v = lp_traj_at(tr, r, LP_COL_HEAVY_VY);
    if (v < -0.05)
      moved = 1;
    if (moved && r > 0 && isnan(ev->arrest_time) && v >= 0) {
      double v0 = lp_traj_at(tr, r - 1, LP_COL_HEAVY_VY);
      double t0 = lp_traj_at(tr, r - 1, LP_COL_T), t1 = lp_traj_at(tr, r, LP_COL_T);
      double f = v0 < 0 ? -v0 / (v - v0) : 0;
      ev->arrest_time = t0 + f * (t1 - t0);
      double y0 = lp_traj_at(tr, r - 1, LP_COL_HEAVY_Y), y1 = lp_traj_at(tr, r, LP_COL_HEAVY_Y);
      ev->arrest_drop = -(y0 + f * (y1 - y0));
    }
  }
}

/* Value of a channel for one trajectory at grid time t (position: x and y). */
static const int channel_column[LP_NCHANNELS] = {
    LP_COL_HEAVY_Y, -1, LP_COL_THETA, LP_COL_FREE_LENGTH, LP_COL_WRAP_ANGLE, LP_COL_TENSION_HEAVY};

typedef struct cursors {
  size_t c[LP_NREQUIRED];
} cursors;

static double channel_diff(const lp_traj *a, const lp_traj *b, int ch, double t, cursors *ca,
                           cursors *cb) {
  if (ch == LP_CH_LIGHT_POSITION) {
    double dx = interp(b, LP_COL_LIGHT_X, t, &cb->c[LP_COL_LIGHT_X]) -
                interp(a, LP_COL_LIGHT_X, t, &ca->c[LP_COL_LIGHT_X]);
    double dy = interp(b, LP_COL_LIGHT_Y, t, &cb->c[LP_COL_LIGHT_Y]) -
                interp(a, LP_COL_LIGHT_Y, t, &ca->c[LP_COL_LIGHT_Y]);
    return hypot(dx, dy);
  }
  size_t col = (size_t)channel_column[ch];
  return interp(b, col, t, &cb->c[col]) - interp(a, col, t, &ca->c[col]);
}

static double grid_time(const lp_compare_report *rep, size_t i) {
  return i + 1 == rep->npoints ? rep->t1 : rep->t0 + (double)i * rep->dt;
}

/* Distance from p to the segment q0-q1. */
static double point_segment(double px, double py, double x0, double y0, double x1, double y1) {
  double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  double u = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0;
  u = u < 0 ? 0 : u > 1 ? 1 : u;
  return hypot(px - (x0 + u * dx), py - (y0 + u * dy));
}

/* One direction of the path distance: each point of P to the polyline Q. */
static void path_distance(const double *px, const double *py, size_t np, const double *qx,
                          const double *qy, size_t nq, double *max, double *sum2) {
  for (size_t i = 0; i < np; i++) {
    double best = INFINITY;
    for (size_t j = 0; j + 1 < nq; j++)
      best = fmin(best, point_segment(px[i], py[i], qx[j], qy[j], qx[j + 1], qy[j + 1]));
    if (nq == 1)
      best = hypot(px[i] - qx[0], py[i] - qy[0]);
    *max = fmax(*max, best);
    *sum2 += best * best;
  }
}

int lp_compare_trajectories(const lp_traj *a, const lp_traj *b, const lp_tolerances *tol,
                            lp_compare_report *rep, lp_error *err) {
  memset(rep, 0, sizeof *rep);
  if (a->nrows < 2 || b->nrows < 2)
    return lp_fail(err, LP_BAD_INPUT, "each trajectory needs at least two rows to compare");
  rep->t0 = fmax(lp_traj_at(a, 0, LP_COL_T), lp_traj_at(b, 0, LP_COL_T));
  rep->t1 = fmin(lp_traj_at(a, a->nrows - 1, LP_COL_T), lp_traj_at(b, b->nrows - 1, LP_COL_T));
  if (!(rep->t1 > rep->t0))
    return lp_fail(err, LP_BAD_INPUT, "the trajectories do not overlap in time ([%g, %g] s)",
                   rep->t0, rep->t1);
  rep->dt = fmin(median_step(a), median_step(b));
  double span = rep->t1 - rep->t0;
  if (!(rep->dt > 0) || span / rep->dt > 2e6)
    rep->dt = span / 2e6;
  rep->npoints = (size_t)floor(span / rep->dt * (1 + 1e-12)) + 1;
  if (grid_time(rep, rep->npoints - 1) < rep->t1 - 1e-12 * fmax(1, rep->t1))
    rep->npoints++;
  for (int ch = 0; ch < LP_NCHANNELS; ch++) {
    lp_channel_report *c = &rep->ch[ch];
    c->tol = tol->value[ch];
    c->tol_explicit = tol->explicit_[ch];
    c->divergence_time = NAN;
    cursors ca = {{0}}, cb = {{0}};
    double sum2 = 0;
    for (size_t i = 0; i < rep->npoints; i++) {
      double t = grid_time(rep, i);
      double d = channel_diff(a, b, ch, t, &ca, &cb);
      sum2 += d * d;
      if (fabs(d) > c->max_abs) {
        c->max_abs = fabs(d);
        c->t_max = t;
      }
      if (isnan(c->divergence_time) && fabs(d) > c->tol)
        c->divergence_time = t;
      if (i + 1 == rep->npoints)
        c->end_diff = d;
    }
    c->rms = sqrt(sum2 / (double)rep->npoints);
    c->exceeded = c->tol_explicit && c->max_abs > c->tol;
    if (c->exceeded)
      rep->exceeded_any = 1;
  }
  /* Light bob paths over the overlap, at most 2000 points each. */
  size_t stride = rep->npoints / 2000 + 1, m = (rep->npoints + stride - 1) / stride;
  double *ax = malloc(m * sizeof *ax), *ay = malloc(m * sizeof *ay), *bx = malloc(m * sizeof *bx),
         *by = malloc(m * sizeof *by);
  if (!ax || !ay || !bx || !by) {
    free(ax), free(ay), free(bx), free(by);
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  }
  cursors ca = {{0}}, cb = {{0}};
  size_t k = 0;
  for (size_t i = 0; i < rep->npoints && k < m; i += stride, k++) {
    double t = grid_time(rep, i);
    ax[k] = interp(a, LP_COL_LIGHT_X, t, &ca.c[LP_COL_LIGHT_X]);
    ay[k] = interp(a, LP_COL_LIGHT_Y, t, &ca.c[LP_COL_LIGHT_Y]);
    bx[k] = interp(b, LP_COL_LIGHT_X, t, &cb.c[LP_COL_LIGHT_X]);
    by[k] = interp(b, LP_COL_LIGHT_Y, t, &cb.c[LP_COL_LIGHT_Y]);
  }
  double sum2 = 0;
  rep->path_max = 0;
  path_distance(ax, ay, k, bx, by, k, &rep->path_max, &sum2);
  path_distance(bx, by, k, ax, ay, k, &rep->path_max, &sum2);
  rep->path_rms = sqrt(sum2 / (2.0 * (double)k));
  free(ax), free(ay), free(bx), free(by);
  lp_trajectory_events(a, &rep->ev_a);
  lp_trajectory_events(b, &rep->ev_b);
  return LP_OK;
}

int lp_compare_series_make(const lp_traj *a, const lp_traj *b, const lp_compare_report *rep,
                           lp_compare_series *s, lp_error *err) {
  memset(s, 0, sizeof *s);
  s->n = rep->npoints;
  s->t = malloc(s->n * sizeof *s->t);
  s->heavy_a = malloc(s->n * sizeof *s->heavy_a);
  s->heavy_b = malloc(s->n * sizeof *s->heavy_b);
  int ok = s->t && s->heavy_a && s->heavy_b;
  for (int ch = 0; ch < LP_NCHANNELS; ch++)
    ok = ok && (s->diff[ch] = malloc(s->n * sizeof(double))) != NULL;
  if (!ok) {
    lp_compare_series_free(s);
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  }
  cursors ca = {{0}}, cb = {{0}};
  for (size_t i = 0; i < s->n; i++) {
    double t = grid_time(rep, i);
    s->t[i] = t;
    s->heavy_a[i] = interp(a, LP_COL_HEAVY_Y, t, &ca.c[LP_COL_HEAVY_Y]);
    s->heavy_b[i] = interp(b, LP_COL_HEAVY_Y, t, &cb.c[LP_COL_HEAVY_Y]);
  }
  for (int ch = 0; ch < LP_NCHANNELS; ch++) {
    cursors ca2 = {{0}}, cb2 = {{0}};
    for (size_t i = 0; i < s->n; i++)
      s->diff[ch][i] = channel_diff(a, b, ch, s->t[i], &ca2, &cb2);
  }
  return LP_OK;
}

void lp_compare_series_free(lp_compare_series *s) {
  free(s->t);
  free(s->heavy_a);
  free(s->heavy_b);
  for (int ch = 0; ch < LP_NCHANNELS; ch++)
    free(s->diff[ch]);
  memset(s, 0, sizeof *s);
}

static void events_json(cJSON *o, const lp_events *e) {
  lp_json_number(o, "arrest_time", e->arrest_time);
  lp_json_number(o, "arrest_drop", e->arrest_drop);
  lp_json_number(o, "final_drop", e->final_drop);
  lp_json_number(o, "max_wrap", e->max_wrap);
}

void lp_compare_report_to_json(const lp_compare_report *rep, const char *name_a, const char *name_b,
                               cJSON *obj) {
  cJSON_AddStringToObject(obj, "a", name_a);
  cJSON_AddStringToObject(obj, "b", name_b);
  cJSON *grid = cJSON_AddObjectToObject(obj, "grid");
  cJSON_AddStringToObject(grid, "interpolation",
                          "linear, both trajectories onto one uniform grid over their overlap");
  lp_json_number(grid, "t0", rep->t0);
  lp_json_number(grid, "t1", rep->t1);
  lp_json_number(grid, "dt", rep->dt);
  cJSON_AddNumberToObject(grid, "points", (double)rep->npoints);
  cJSON *chs = cJSON_AddObjectToObject(obj, "channels");
  for (int ch = 0; ch < LP_NCHANNELS; ch++) {
    const lp_channel_report *c = &rep->ch[ch];
    cJSON *o = cJSON_AddObjectToObject(chs, lp_channel_names[ch]);
    cJSON_AddStringToObject(o, "unit", lp_channel_units[ch]);
    lp_json_number(o, "rms", c->rms);
    lp_json_number(o, "max_abs", c->max_abs);
    lp_json_number(o, "t_max", c->t_max);
    lp_json_number(o, "end_diff", c->end_diff);
    lp_json_number(o, "tolerance", c->tol);
    cJSON_AddBoolToObject(o, "tolerance_set", c->tol_explicit);
    lp_json_number(o, "divergence_time", c->divergence_time);
    cJSON_AddBoolToObject(o, "exceeded", c->exceeded);
  }
  cJSON *path = cJSON_AddObjectToObject(obj, "light_path");
  lp_json_number(path, "max_distance", rep->path_max);
  lp_json_number(path, "rms_distance", rep->path_rms);
  cJSON *ev = cJSON_AddObjectToObject(obj, "events");
  events_json(cJSON_AddObjectToObject(ev, "a"), &rep->ev_a);
  events_json(cJSON_AddObjectToObject(ev, "b"), &rep->ev_b);
  cJSON_AddBoolToObject(obj, "exceeded", rep->exceeded_any);
}

static void print_value(FILE *out, double v, const char *fmt) {
  if (isfinite(v))
    fprintf(out, fmt, v);
  else
    fprintf(out, "%12s", "-");
}

void lp_compare_report_print(const lp_compare_report *rep, const char *name_a, const char *name_b,
                             FILE *out) {
  fprintf(out, "compare   A = %s\n          B = %s\n", name_a, name_b);
  fprintf(
      out,
      "grid      linear interpolation of both onto %zu points, dt = %.4g s, t in [%.6g, %.6g] s\n",
      rep->npoints, rep->dt, rep->t0, rep->t1);
  fprintf(out, "%-18s %12s %12s %9s %12s %10s %12s\n", "channel (B - A)", "rms", "max |diff|",
          "at t", "at end", "tolerance", "diverges at");
  for (int ch = 0; ch < LP_NCHANNELS; ch++) {
    const lp_channel_report *c = &rep->ch[ch];
    char name[40];
    snprintf(name, sizeof name, "%s [%s]", lp_channel_names[ch], lp_channel_units[ch]);
    fprintf(out, "%-18s %12.5g %12.5g %9.4f %12.5g %9.3g%s ", name, c->rms, c->max_abs, c->t_max,
            c->end_diff, c->tol, c->tol_explicit ? "*" : " ");
    if (isnan(c->divergence_time))
      fprintf(out, "%12s", "never");
    else
      fprintf(out, "%10.4f s", c->divergence_time);
    fprintf(out, "%s\n", c->exceeded ? "  EXCEEDED" : "");
  }
  fprintf(out,
          "light path         max distance %.5g m, rms %.5g m (nearest point of the other path)\n",
          rep->path_max, rep->path_rms);
  fprintf(out, "%-18s %12s %12s %12s\n", "events", "A", "B", "B - A");
  struct {
    const char *name;
    double a, b;
  } ev[] = {{"arrest time [s]", rep->ev_a.arrest_time, rep->ev_b.arrest_time},
            {"arrest drop [m]", rep->ev_a.arrest_drop, rep->ev_b.arrest_drop},
            {"final drop [m]", rep->ev_a.final_drop, rep->ev_b.final_drop},
            {"max wrap [rad]", rep->ev_a.max_wrap, rep->ev_b.max_wrap}};
  for (size_t i = 0; i < sizeof ev / sizeof ev[0]; i++) {
    fprintf(out, "%-18s ", ev[i].name);
    print_value(out, ev[i].a, "%12.5g");
    fputc(' ', out);
    print_value(out, ev[i].b, "%12.5g");
    fputc(' ', out);
    print_value(out, ev[i].b - ev[i].a, "%12.5g");
    fputc('\n', out);
  }
  fprintf(out,
          "tolerances: * set with --tol (exceeding one exits 1); others are defaults that only "
          "date the divergence\n");
  fprintf(out, "verdict   %s\n",
          rep->exceeded_any ? "EXCEEDED a tolerance" : "within the tolerances set");
}

int lp_compare_plot(const lp_traj *a, const lp_traj *b, const lp_compare_report *rep,
                    const char *label_a, const char *label_b, const char *path, lp_error *err) {
  lp_compare_series s;
  if (lp_compare_series_make(a, b, rep, &s, err) != LP_OK)
    return err->code;
  double *ax = malloc(a->nrows * sizeof *ax), *ay = malloc(a->nrows * sizeof *ay);
  double *bx = malloc(b->nrows * sizeof *bx), *by = malloc(b->nrows * sizeof *by);
  if (!ax || !ay || !bx || !by) {
    free(ax), free(ay), free(bx), free(by);
    lp_compare_series_free(&s);
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  }
  for (size_t i = 0; i < a->nrows; i++) {
    ax[i] = lp_traj_at(a, i, LP_COL_LIGHT_X);
    ay[i] = lp_traj_at(a, i, LP_COL_LIGHT_Y);
  }
  for (size_t i = 0; i < b->nrows; i++) {
    bx[i] = lp_traj_at(b, i, LP_COL_LIGHT_X);
    by[i] = lp_traj_at(b, i, LP_COL_LIGHT_Y);
  }
  lp_series heavy[] = {{s.t, s.heavy_a, NULL, s.n, label_a, LP_SERIES_LINE, 1},
                       {s.t, s.heavy_b, NULL, s.n, label_b, LP_SERIES_DASHED, 2}};
  lp_series paths[] = {{ax, ay, NULL, a->nrows, label_a, LP_SERIES_LINE, 1},
                       {bx, by, NULL, b->nrows, label_b, LP_SERIES_DASHED, 2}};
  lp_series diffs[] = {
      {s.t, s.diff[LP_CH_HEAVY_Y], NULL, s.n, "heavy_y (B - A), m", LP_SERIES_LINE, 3},
      {s.t, s.diff[LP_CH_LIGHT_POSITION], NULL, s.n, "light bob |B - A|, m", LP_SERIES_LINE, 4},
      {s.t, s.diff[LP_CH_FREE_LENGTH], NULL, s.n, "free_length (B - A), m", LP_SERIES_DASHED, 5}};
  lp_panel panels[] = {
      {"Heavy bob", "t (s)", "heavy_y (m)", heavy, 2, 0, 0, 0, 0},
      {"Light bob path", "x (m)", "y (m)", paths, 2, 1, 0, 0, 0},
      {"Difference over time", "t (s)", "difference (m)", diffs, 3, 0, 0, 2, 0},
  };
  int rc = lp_plot_write(path, panels, 3, 3, 1800, 650, err);
  free(ax), free(ay), free(bx), free(by);
  lp_compare_series_free(&s);
  return rc;
}
