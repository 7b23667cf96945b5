/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "animate.h"

#include <gdfontmb.h>
#include <gdfonts.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"

#define HEADER_PX 24 /* time stamp and legend */
#define FOOTER_PX 18 /* scale bar and the slow-motion factor */
#define MARGIN_PX 6
#define MAX_STRING_POINTS 8192
/* Below this rod radius in the main view (px) an inset zooms on the rod. */
#define INSET_BELOW_PX 6.0

void lp_anim_options_default(lp_anim_options *o, const lp_scenario *sc) {
  o->width = 520;
  o->height = 520;
  o->fps = 25;
  o->slow = 10;
  o->t_start = NAN;
  o->t_end = NAN;
  o->rod_radius = sc->rod_radius;
  o->string_radius = sc->string_radius;
  o->heavy_length0 = lp_release_heavy_length(sc);
}

void lp_anim_to_pixel(const lp_anim_view *v, double x, double y, int *px, int *py) {
  *px = v->left + (int)lround((x - v->xmin) * v->scale);
  *py = v->top + (int)lround((v->ymax - y) * v->scale);
}

double lp_anim_frame_time(const lp_anim *a, size_t k) { return a->t0 + (double)k * a->frame_dt; }

/* Row i and fraction f with t between rows i and i + 1 (clamped to the table). */
static void locate(const lp_traj *tr, double t, size_t *i, double *f) {
  size_t lo = 0, hi = tr->nrows - 1;
  if (tr->nrows < 2 || t <= lp_traj_at(tr, 0, 0)) {
    *i = 0, *f = 0;
    return;
  }
  if (t >= lp_traj_at(tr, hi, 0)) {
    *i = hi, *f = 0;
    return;
  }
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (lp_traj_at(tr, mid, 0) <= t)
      lo = mid;
    else
      hi = mid;
  }
  double t0 = lp_traj_at(tr, lo, 0), t1 = lp_traj_at(tr, hi, 0);
  *i = lo;
  *f = (t - t0) / (t1 - t0);
}

static double value_at(const lp_traj *tr, size_t i, double f, size_t col) {
  double v = lp_traj_at(tr, i, col);
  return f > 0 ? v + f * (lp_traj_at(tr, i + 1, col) - v) : v;
}

/* Node k of a nodes table at time t. */
static void node_at(const lp_traj *nodes, double t, size_t k, double p[2]) {
  size_t i;
  double f;
  locate(nodes, t, &i, &f);
  p[0] = value_at(nodes, i, f, 1 + 2 * k);
  p[1] = value_at(nodes, i, f, 2 + 2 * k);
}

static size_t node_count(const lp_traj *nodes) { return (nodes->ncols - 1) / 2; }

void lp_anim_bobs(const lp_anim *a, size_t run, double t, double light[2], double heavy[2]) {
  const lp_anim_run *r = &a->runs[run];
  size_t i;
  double f;
  locate(r->traj, t, &i, &f);
  light[0] = value_at(r->traj, i, f, LP_COL_LIGHT_X);
  light[1] = value_at(r->traj, i, f, LP_COL_LIGHT_Y);
  if (r->nodes) {
    node_at(r->nodes, t, 0, heavy);
  } else {
    heavy[0] = -a->o.rod_radius;
    heavy[1] = -a->o.heavy_length0 + value_at(r->traj, i, f, LP_COL_HEAVY_Y);
  }
}

size_t lp_anim_reduced_string(double r, double sigma, const double light[2], const double heavy[2],
                              double (*pts)[2], size_t max) {
  size_t n = 0;
  if (max < 4)
    return 0;
  pts[n][0] = heavy[0], pts[n][1] = heavy[1], n++;
  /* The arc from the heavy side's tangent point (angle pi) clockwise through
   * sigma: it leaves the rod at angle pi - sigma, where the free part starts
   * (the light bob's string angle is theta = sigma - pi). */
  double wrap = sigma > 0 ? sigma : 0;
  size_t steps = (size_t)ceil(wrap / 0.05);
  if (steps > max - 2)
    steps = max - 2;
  for (size_t k = 0; k <= steps && n < max - 1; k++) {
    double phi = M_PI - (steps ? wrap * (double)k / (double)steps : 0);
    pts[n][0] = r * cos(phi), pts[n][1] = r * sin(phi), n++;
  }
  pts[n][0] = light[0], pts[n][1] = light[1], n++;
  return n;
}

/* The string of run `run` at time t, in world coordinates. */
static size_t string_at(const lp_anim *a, size_t run, double t, double (*pts)[2], size_t max) {
  const lp_anim_run *r = &a->runs[run];
  if (r->nodes) {
    size_t n = node_count(r->nodes);
    if (n > max)
      n = max;
    for (size_t k = 0; k < n; k++)
      node_at(r->nodes, t, k, pts[k]);
    return n;
  }
  double light[2], heavy[2];
  lp_anim_bobs(a, run, t, light, heavy);
  size_t i;
  double f;
  locate(r->traj, t, &i, &f);
  double sigma = value_at(r->traj, i, f, LP_COL_WRAP_ANGLE);
  return lp_anim_reduced_string(a->o.rod_radius, sigma, light, heavy, pts, max);
}

/* ---------- layout ---------- */

typedef struct bounds {
  double x0, x1, y0, y1;
} bounds;

static void grow(bounds *b, double x, double y) {
  if (x < b->x0)
    b->x0 = x;
  if (x > b->x1)
    b->x1 = x;
  if (y < b->y0)
    b->y0 = y;
  if (y > b->y1)
    b->y1 = y;
}

/* Calls fn on every point drawn in the window: the bobs at each output row,
 * and every node. */
static void each_point(const lp_anim *a, void (*fn)(void *, double, double), void *user) {
  for (size_t r = 0; r < a->nruns; r++) {
    const lp_traj *tr = a->runs[r].traj;
    double t_last = lp_anim_frame_time(a, a->nframes - 1);
    for (size_t i = 0; i < tr->nrows; i++) {
      double t = lp_traj_at(tr, i, 0);
      if (t < a->t0 - 1e-12 || t > t_last + 1e-12)
        continue;
      double light[2], heavy[2];
      lp_anim_bobs(a, r, t, light, heavy);
      fn(user, light[0], light[1]);
      fn(user, heavy[0], heavy[1]);
    }
    const lp_traj *nd = a->runs[r].nodes;
    for (size_t i = 0; nd && i < nd->nrows; i++) {
      double t = lp_traj_at(nd, i, 0);
      if (t < a->t0 - 1e-12 || t > t_last + 1e-12)
        continue;
      for (size_t k = 0; k < node_count(nd); k++)
        fn(user, lp_traj_at(nd, i, 1 + 2 * k), lp_traj_at(nd, i, 2 + 2 * k));
    }
  }
}

static void grow_fn(void *user, double x, double y) { grow(user, x, y); }

typedef struct corner_count {
  const lp_anim_view *main;
  int x0, y0, x1, y1; /* the candidate inset's pixels */
  long n;
} corner_count;

static void count_fn(void *user, double x, double y) {
  corner_count *c = user;
  int px, py;
  lp_anim_to_pixel(c->main, x, y, &px, &py);
  c->n += px >= c->x0 && px <= c->x1 && py >= c->y0 && py <= c->y1;
}

static int check_nodes(const lp_anim_run *r, lp_error *err) {
  const lp_traj *nd = r->nodes;
  int ok = nd->ncols >= 5 && nd->ncols % 2 == 1 && strcmp(nd->names[0], "t") == 0;
  for (size_t c = 1; ok && c < nd->ncols; c++) {
    char want[32];
    snprintf(want, sizeof want, "%c_%zu", c % 2 ? 'x' : 'y', (c - 1) / 2);
    ok = strcmp(nd->names[c], want) == 0;
  }
  if (!ok)
    return lp_fail(err, LP_BAD_INPUT,
                   "node positions of %s: expected the columns t, x_0, y_0, ..., x_N, y_N "
                   "(lp multibody --nodes)",
                   r->label);
  /* The last node is the light bob: it must be this trajectory's. */
  size_t row = nd->nrows / 2;
  double t = lp_traj_at(nd, row, 0),
         p[2] = {lp_traj_at(nd, row, nd->ncols - 2), lp_traj_at(nd, row, nd->ncols - 1)};
  size_t i;
  double f;
  locate(r->traj, t, &i, &f);
  double dx = p[0] - value_at(r->traj, i, f, LP_COL_LIGHT_X);
  double dy = p[1] - value_at(r->traj, i, f, LP_COL_LIGHT_Y);
  if (!(hypot(dx, dy) <= 1e-5))
    return lp_fail(err, LP_BAD_INPUT,
                   "node positions of %s: its light bob (node %zu) is %.3g m from the "
                   "trajectory's at t = %g s: the nodes of another run?",
                   r->label, node_count(nd) - 1, hypot(dx, dy), t);
  return LP_OK;
}

/* 1, 2 or 5 times a power of ten, at most x. */
static double nice_length(double x) {
  double p = pow(10, floor(log10(x)));
  return x >= 5 * p ? 5 * p : x >= 2 * p ? 2 * p : p;
}

int lp_anim_prepare(lp_anim *a, const lp_anim_run *runs, size_t nruns, const lp_anim_options *o,
                    lp_error *err) {
  memset(a, 0, sizeof *a);
  if (nruns < 1 || nruns > LP_ANIM_MAX_RUNS)
    return lp_fail(err, LP_BAD_INPUT, "lp animate: one or two trajectories, got %zu", nruns);
  if (o->width < 64 || o->height < 64 || o->width > 4096 || o->height > 4096)
    return lp_fail(err, LP_BAD_INPUT, "--size %dx%d: width and height must be in 64..4096",
                   o->width, o->height);
  if (!(o->fps >= 1 && o->fps <= 50))
    return lp_fail(err, LP_BAD_INPUT, "--fps %g: must be in 1..50 (GIF delays are 1/100 s)",
                   o->fps);
  if (!(o->slow > 0 && o->slow <= 1e4))
    return lp_fail(err, LP_BAD_INPUT, "--slow %g: must be in (0, 10000]", o->slow);
  if (!(o->rod_radius > 0))
    return lp_fail(err, LP_BAD_INPUT, "rod radius %g m: must be > 0", o->rod_radius);
  a->o = *o;
  a->nruns = nruns;
  double t0 = -INFINITY, t1 = INFINITY;
  for (size_t r = 0; r < nruns; r++) {
    a->runs[r] = runs[r];
    const lp_traj *tr = runs[r].traj;
    if (tr->nrows < 1)
      return lp_fail(err, LP_BAD_INPUT, "%s: no rows", runs[r].label);
    if (runs[r].nodes && check_nodes(&runs[r], err) != LP_OK)
      return err->code;
    t0 = fmax(t0, lp_traj_at(tr, 0, 0));
    t1 = fmin(t1, lp_traj_at(tr, tr->nrows - 1, 0));
  }
  if (isfinite(o->t_start))
    t0 = fmax(t0, o->t_start);
  if (isfinite(o->t_end))
    t1 = fmin(t1, o->t_end);
  if (!(t1 >= t0))
    return lp_fail(err, LP_BAD_INPUT,
                   "lp animate: the time window [%g, %g] s holds no common time of the runs", t0,
                   t1);
  a->t0 = t0;
  a->frame_dt = 1 / (o->fps * o->slow);
  double nf = floor((t1 - t0) / a->frame_dt + 1e-9) + 1;
  if (nf > 20000)
    return lp_fail(err, LP_BAD_INPUT,
                   "lp animate: %.0f frames (more than 20000); lower --fps or --slow, or shorten "
                   "the window",
                   nf);
  a->nframes = (size_t)nf;

  /* The main view: every bob position and node in the window, and the rod. */
  bounds b = {-o->rod_radius, o->rod_radius, -o->rod_radius, o->rod_radius};
  each_point(a, grow_fn, &b);
  double span = fmax(b.x1 - b.x0, b.y1 - b.y0);
  double pad = 0.04 * span + 1e-9;
  b.x0 -= pad, b.x1 += pad, b.y0 -= pad, b.y1 += pad;
  int aw = o->width - 2 * MARGIN_PX, ah = o->height - HEADER_PX - FOOTER_PX;
  double scale = fmin(aw / (b.x1 - b.x0), ah / (b.y1 - b.y0));
  lp_anim_view *m = &a->main;
  m->scale = scale;
  m->width = (int)lround((b.x1 - b.x0) * scale);
  m->height = (int)lround((b.y1 - b.y0) * scale);
  m->left = MARGIN_PX + (aw - m->width) / 2;
  m->top = HEADER_PX + (ah - m->height) / 2;
  m->xmin = b.x0;
  m->ymax = b.y1;

  /* The inset, in the corner of the view that the runs cross least, away from the rod. */
  a->has_inset = o->rod_radius * scale < INSET_BELOW_PX;
  if (a->has_inset) {
    int side = (int)lround(0.3 * fmin(aw, ah));
    double half = 2.2 * (o->rod_radius + 2 * o->string_radius); /* a turn or two */
    int best = -1;
    long best_n = 0;
    for (int c = 0; c < 4; c++) {
      int x0 = c % 2 == 0 ? o->width - MARGIN_PX - side : MARGIN_PX;
      int y0 = c < 2 ? HEADER_PX : o->height - FOOTER_PX - side;
      corner_count cc = {m, x0, y0, x0 + side, y0 + side, 0};
      each_point(a, count_fn, &cc);
      int rx, ry; /* never over the rod it zooms on */
      lp_anim_to_pixel(m, 0, 0, &rx, &ry);
      if (rx >= x0 - 12 && rx <= x0 + side + 12 && ry >= y0 - 12 && ry <= y0 + side + 12)
        cc.n += 1000000000L;
      if (best < 0 || cc.n < best_n) {
        best = c;
        best_n = cc.n;
      }
    }
    lp_anim_view *in = &a->inset;
    in->left = best % 2 == 0 ? o->width - MARGIN_PX - side : MARGIN_PX;
    in->top = best < 2 ? HEADER_PX : o->height - FOOTER_PX - side;
    in->width = in->height = side;
    in->scale = side / (2 * half);
    in->xmin = -half;
    in->ymax = half;
  }
  return LP_OK;
}

/* ---------- drawing ---------- */

static void allocate_palette(gdImagePtr im) {
  /* clang-format off */
  static const int rgb[LP_ANIM_NCOLORS][3] = {
      [LP_ANIM_BACKGROUND] = {255, 255, 255}, [LP_ANIM_TEXT] = {20, 20, 20},
      [LP_ANIM_ROD] = {150, 150, 150}, [LP_ANIM_ROD_EDGE] = {70, 70, 70},
      [LP_ANIM_INSET_BACKGROUND] = {244, 244, 240}, [LP_ANIM_FRAME] = {120, 120, 120},
      /* each run's string, trace and bob */
      [LP_ANIM_RUN0_STRING] = {31, 95, 191}, [LP_ANIM_RUN0_TRACE] = {165, 195, 238},
      [LP_ANIM_RUN0_BOB] = {15, 50, 130},
      [LP_ANIM_RUN1_STRING] = {208, 64, 32}, [LP_ANIM_RUN1_TRACE] = {242, 185, 165},
      [LP_ANIM_RUN1_BOB] = {140, 35, 15},
  };
  /* clang-format on */

  for (int c = 0; c < LP_ANIM_NCOLORS; c++)
    gdImageColorAllocate(im, rgb[c][0], rgb[c][1], rgb[c][2]);
}

static int run_color(size_t run, int which) {
  return (run == 0 ? LP_ANIM_RUN0_STRING : LP_ANIM_RUN1_STRING) + which;
}

static void polyline(gdImagePtr im, const lp_anim_view *v, double (*pts)[2], size_t n, int color) {
  if (n == 0)
    return;
  int px0, py0;
  lp_anim_to_pixel(v, pts[0][0], pts[0][1], &px0, &py0);
  for (size_t k = 1; k < n; k++) {
    int px, py;
    lp_anim_to_pixel(v, pts[k][0], pts[k][1], &px, &py);
    if (px == px0 && py == py0)
      continue;
    gdImageLine(im, px0, py0, px, py, color);
    px0 = px, py0 = py;
  }
}

static void disc(gdImagePtr im, const lp_anim_view *v, double x, double y, int diameter_px,
                 int color) {
  int px, py;
  lp_anim_to_pixel(v, x, y, &px, &py);
  gdImageFilledEllipse(im, px, py, diameter_px, diameter_px, color);
}

static void draw_rod(gdImagePtr im, const lp_anim_view *v, double r) {
  int d = (int)lround(2 * r * v->scale);
  int px, py;
  lp_anim_to_pixel(v, 0, 0, &px, &py);
  if (d < 1)
    d = 1;
  gdImageFilledEllipse(im, px, py, d, d, LP_ANIM_ROD);
  if (d >= 8)
    gdImageEllipse(im, px, py, d, d, LP_ANIM_ROD_EDGE);
}

/* Strings and bobs of every run at time t in view v. A chain's nodes are
 * drawn first, at the string's thickness; a string built from the reduced
 * model's columns (a line: the model has no thickness) on top of it. */
static void draw_runs(gdImagePtr im, const lp_anim *a, const lp_anim_view *v, double t,
                      int thickness, double (*pts)[2]) {
  for (int pass = 0; pass < 2; pass++)
    for (size_t r = 0; r < a->nruns; r++) {
      int chain = a->runs[r].nodes != NULL;
      if (chain != (pass == 0))
        continue;
      size_t n = string_at(a, r, t, pts, MAX_STRING_POINTS);
      gdImageSetThickness(im, chain || thickness < 2 ? thickness : 2);
      polyline(im, v, pts, n, run_color(r, 0));
      gdImageSetThickness(im, 1);
    }
  for (size_t r = 0; r < a->nruns; r++) {
    double light[2], heavy[2];
    lp_anim_bobs(a, r, t, light, heavy);
    disc(im, v, heavy[0], heavy[1], 13, run_color(r, 2));
    disc(im, v, light[0], light[1], 9, run_color(r, 2));
  }
}

static void draw_trace(gdImagePtr im, const lp_anim *a, size_t run, double t, double (*pts)[2]) {
  const lp_traj *tr = a->runs[run].traj;
  size_t n = 0;
  for (size_t i = 0; i < tr->nrows && n < MAX_STRING_POINTS - 1; i++) {
    double ti = lp_traj_at(tr, i, 0);
    if (ti < a->t0 - 1e-12)
      continue;
    if (ti > t)
      break;
    pts[n][0] = lp_traj_at(tr, i, LP_COL_LIGHT_X);
    pts[n][1] = lp_traj_at(tr, i, LP_COL_LIGHT_Y);
    n++;
  }
  double light[2], heavy[2];
  lp_anim_bobs(a, run, t, light, heavy);
  pts[n][0] = light[0], pts[n][1] = light[1], n++;
  polyline(im, &a->main, pts, n, run_color(run, 1));
}

static void scale_bar(gdImagePtr im, const lp_anim_view *v, int x, int y, double max_px) {
  double len = nice_length(max_px / v->scale);
  int px = (int)lround(len * v->scale);
  gdImageLine(im, x, y, x + px, y, LP_ANIM_TEXT);
  gdImageLine(im, x, y - 3, x, y + 3, LP_ANIM_TEXT);
  gdImageLine(im, x + px, y - 3, x + px, y + 3, LP_ANIM_TEXT);
  char text[32];
  if (len >= 0.01)
    snprintf(text, sizeof text, "%g cm", len * 100);
  else
    snprintf(text, sizeof text, "%g mm", len * 1000);
  gdImageString(im, gdFontGetSmall(), x + px + 4, y - 6, (unsigned char *)text, LP_ANIM_TEXT);
}

gdImagePtr lp_anim_render(const lp_anim *a, size_t k) {
  gdImagePtr im = gdImageCreate(a->o.width, a->o.height);
  double(*pts)[2] = malloc(MAX_STRING_POINTS * sizeof *pts);
  if (!im || !pts) {
    if (im)
      gdImageDestroy(im);
    free(pts);
    return NULL;
  }
  allocate_palette(im); /* index 0, the background, fills the image */
  double t = lp_anim_frame_time(a, k);
  const lp_anim_view *m = &a->main, *in = &a->inset;
  for (size_t r = 0; r < a->nruns; r++)
    draw_trace(im, a, r, t, pts);
  if (a->has_inset) { /* where the inset looks */
    int x0, y0, x1, y1;
    lp_anim_to_pixel(m, in->xmin, in->ymax, &x0, &y0);
    lp_anim_to_pixel(m, -in->xmin, -in->ymax, &x1, &y1);
    gdImageRectangle(im, x0 - 1, y0 - 1, x1 + 1, y1 + 1, LP_ANIM_FRAME);
  }
  draw_rod(im, m, a->o.rod_radius);
  draw_runs(im, a, m, t, 2, pts);
  if (a->has_inset) {
    int x0 = in->left, y0 = in->top, x1 = in->left + in->width, y1 = in->top + in->height;
    gdImageFilledRectangle(im, x0, y0, x1, y1, LP_ANIM_INSET_BACKGROUND);
    gdImageSetClip(im, x0, y0, x1, y1);
    draw_rod(im, in, a->o.rod_radius);
    int thick = (int)lround(2 * a->o.string_radius * in->scale);
    draw_runs(im, a, in, t, thick < 1 ? 1 : thick, pts);
    gdImageSetClip(im, 0, 0, a->o.width - 1, a->o.height - 1);
    gdImageRectangle(im, x0, y0, x1, y1, LP_ANIM_FRAME);
    char zoom[48];
    snprintf(zoom, sizeof zoom, "rod, x%.0f", in->scale / m->scale);
    gdImageString(im, gdFontGetSmall(), x0 + 4, y0 + 3, (unsigned char *)zoom, LP_ANIM_TEXT);
    scale_bar(im, in, x0 + 6, y1 - 9, 0.35 * in->width);
  }
  /* Header: the time and the runs' colours; footer: scale and slow motion. */
  char text[96];
  snprintf(text, sizeof text, "t = %.3f s", t);
  gdImageString(im, gdFontGetMediumBold(), MARGIN_PX, 5, (unsigned char *)text, LP_ANIM_TEXT);
  int x = MARGIN_PX + 110;
  for (size_t r = 0; r < a->nruns; r++) {
    gdImageFilledRectangle(im, x, 9, x + 14, 13, run_color(r, 0));
    gdImageString(im, gdFontGetSmall(), x + 18, 5, (unsigned char *)a->runs[r].label, LP_ANIM_TEXT);
    x += 18 + 6 * (int)strlen(a->runs[r].label) + 14;
  }
  scale_bar(im, m, MARGIN_PX + 4, a->o.height - FOOTER_PX / 2, 0.25 * m->width);
  snprintf(text, sizeof text, "%gx slow motion", a->o.slow);
  gdImageString(im, gdFontGetSmall(), a->o.width - MARGIN_PX - 6 * (int)strlen(text),
                a->o.height - FOOTER_PX + 3, (unsigned char *)text, LP_ANIM_TEXT);
  free(pts);
  return im;
}

int lp_anim_write_gif(const lp_anim *a, const char *path, lp_error *err) {
  lp_atomic_file f;
  if (lp_atomic_open(&f, path, err) != LP_OK)
    return err->code;
  int delay = (int)lround(100 / a->o.fps);
  gdImagePtr prev = NULL;
  for (size_t k = 0; k < a->nframes; k++) {
    gdImagePtr im = lp_anim_render(a, k);
    if (!im) {
      if (prev)
        gdImageDestroy(prev);
      lp_atomic_abort(&f);
      return lp_fail(err, LP_SIM_FAILED, "%s: out of memory drawing frame %zu", path, k);
    }
    if (k == 0)
      gdImageGifAnimBegin(im, f.fp, 1, 0); /* one colour map, loop forever */
    /* With the previous frame, libgd writes only the rectangle that changed. */
    gdImageGifAnimAdd(im, f.fp, 0, 0, 0, delay, gdDisposalNone, prev);
    if (prev)
      gdImageDestroy(prev);
    prev = im;
  }
  if (prev)
    gdImageDestroy(prev);
  gdImageGifAnimEnd(f.fp);
  return lp_atomic_commit(&f, err);
}

static void write_png(const void *im, FILE *fp) { gdImagePng((gdImagePtr)im, fp); }

int lp_anim_write_png(const lp_anim *a, double t, const char *path, lp_error *err) {
  double k = round((t - a->t0) / a->frame_dt);
  if (!(k >= 0))
    k = 0;
  if (k > (double)(a->nframes - 1))
    k = (double)(a->nframes - 1);
  gdImagePtr im = lp_anim_render(a, (size_t)k);
  if (!im)
    return lp_fail(err, LP_SIM_FAILED, "%s: out of memory drawing the frame", path);
  int rc = lp_atomic_write(path, write_png, im, err);
  gdImageDestroy(im);
  return rc;
}
