/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "plot.h"

#include <errno.h>
#include <math.h>
#include <plplot/plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"

/* Colour-blind-safe palette (Okabe-Ito), index 1..8, and a grey (9) for a
 * panel with more series than Okabe-Ito has colours; 15 is the ink. */
static const int palette[10][3] = {{255, 255, 255}, {0, 114, 178},  {213, 94, 0},   {0, 158, 115},
                                   {204, 121, 167}, {230, 159, 0},  {86, 180, 233}, {0, 0, 0},
                                   {240, 228, 66},  {136, 136, 136}};

static void data_range(const lp_panel *p, double *x0, double *x1, double *y0, double *y1) {
  *x0 = *y0 = INFINITY;
  *x1 = *y1 = -INFINITY;
  for (size_t s = 0; s < p->nseries; s++) {
    const lp_series *se = &p->series[s];
    for (size_t i = 0; i < se->n; i++) {
      double e = se->yerr ? se->yerr[i] : 0;
      if (!isfinite(se->x[i]) || !isfinite(se->y[i]))
        continue;
      *x0 = fmin(*x0, se->x[i]);
      *x1 = fmax(*x1, se->x[i]);
      *y0 = fmin(*y0, se->y[i] - e);
      *y1 = fmax(*y1, se->y[i] + e);
    }
  }
  if (!isfinite(*x0)) {
    *x0 = 0;
    *x1 = 1;
    *y0 = 0;
    *y1 = 1;
  }
  if (*x1 - *x0 <= 0) {
    *x0 -= 0.5;
    *x1 += 0.5;
  }
  if (*y1 - *y0 <= 1e-300) {
    double c = *y0, h = fmax(fabs(c) * 0.1, 1e-9);
    *y0 = c - h;
    *y1 = c + h;
  }
  double dy = 0.06 * (*y1 - *y0), dx = 0.02 * (*x1 - *x0);
  *y0 -= dy;
  *y1 += dy;
  *x0 -= dx;
  *x1 += dx;
}

/* Point markers differ by colour slot, so series stay apart in grey print. */
static const char *marker(const lp_series *se) {
  static const char *const m[] = {"o",      "o",      "x", "+",      "#(841)",
                                  "#(842)", "#(843)", "*", "#(840)", "#(844)"};
  return m[se->color % 10];
}

static void draw_panel(const lp_panel *p, double chr) {
  double x0, x1, y0, y1;
  data_range(p, &x0, &x1, &y0, &y1);
  pladv(0);
  plcol0(15);
  plschr(0, chr);
  if (p->equal_aspect) {
    plvpor(0.17, 0.95, 0.17, 0.86);
    plwind(x0, x1, y0, y1);
    double xc = 0.5 * (x0 + x1), yc = 0.5 * (y0 + y1), h = 0.5 * fmax(x1 - x0, y1 - y0);
    plvasp(1.0);
    plwind(xc - h, xc + h, yc - h, yc + h);
  } else {
    plvpor(0.17, 0.95, 0.17, 0.86);
    plwind(x0, x1, y0, y1);
  }
  plwidth(1);
  plbox(p->log_x ? "bcnstl" : "bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(p->xlabel, p->ylabel, p->title);
  PLINT opts[16], colors[16], styles[16], symcolors[16], symnums[16];
  PLFLT widths[16], symscales[16];
  const char *texts[16], *symbols[16];
  int nleg = 0;
  for (size_t s = 0; s < p->nseries; s++) {
    const lp_series *se = &p->series[s];
    if (se->n == 0)
      continue;
    PLFLT *ax = malloc(se->n * sizeof *ax), *ay = malloc(se->n * sizeof *ay);
    PLFLT *lo = malloc(se->n * sizeof *lo), *hi = malloc(se->n * sizeof *hi);
    size_t m = 0;
    for (size_t i = 0; i < se->n; i++) {
      if (!isfinite(se->x[i]) || !isfinite(se->y[i]))
        continue;
      ax[m] = se->x[i];
      ay[m] = se->y[i];
      double e = se->yerr ? se->yerr[i] : 0;
      lo[m] = se->y[i] - e;
      hi[m] = se->y[i] + e;
      m++;
    }
    plcol0(se->color);
    plwidth(2);
    pllsty(se->kind == LP_SERIES_DASHED ? 2 : 1);
    if (se->kind == LP_SERIES_LINE || se->kind == LP_SERIES_DASHED)
      plline((PLINT)m, ax, ay);
    else {
      plschr(0, chr * 1.2);
      plstring((PLINT)m, ax, ay, se->kind == LP_SERIES_ERRORBARS ? "#(850)" : marker(se));
      plschr(0, chr);
      if (se->kind == LP_SERIES_ERRORBARS)
        plerry((PLINT)m, ax, lo, hi);
    }
    pllsty(1);
    free(ax);
    free(ay);
    free(lo);
    free(hi);
    if (se->label && nleg < 16) {
      int line = se->kind == LP_SERIES_LINE || se->kind == LP_SERIES_DASHED;
      opts[nleg] = line ? PL_LEGEND_LINE : PL_LEGEND_SYMBOL;
      colors[nleg] = se->color;
      styles[nleg] = se->kind == LP_SERIES_DASHED ? 2 : 1;
      widths[nleg] = 2;
      symcolors[nleg] = se->color;
      symscales[nleg] = 1;
      symnums[nleg] = 1;
      symbols[nleg] = se->kind == LP_SERIES_ERRORBARS ? "#(850)" : marker(se);
      texts[nleg] = se->label;
      nleg++;
    }
  }
  if (nleg > 0) {
    PLFLT lw, lh;
    PLINT tcol[16];
    for (int i = 0; i < nleg; i++)
      tcol[i] = 15;
    plschr(0, 0.8 * (p->legend_scale > 0 ? p->legend_scale : 1));
    static const PLINT where[4] = {
        PL_POSITION_TOP | PL_POSITION_RIGHT, PL_POSITION_BOTTOM | PL_POSITION_RIGHT,
        PL_POSITION_TOP | PL_POSITION_LEFT, PL_POSITION_BOTTOM | PL_POSITION_LEFT};
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_INSIDE | where[p->legend_corner & 3], 0.01, 0.01, 0.08, 0, 15, 1, 0, 0,
             nleg, opts, 1.0, 0.65, 2.0, 0.0, tcol, texts, NULL, NULL, NULL, NULL, colors, styles,
             widths, symcolors, symscales, symnums, symbols);
  }
}

/* PLplot exits the process when it cannot open its file: open it first. */
static int plot_begin(const char *path, char *tmp, size_t n, int width, int height, lp_error *err) {
  snprintf(tmp, n, "%s.tmpXXXXXX", path);
  int fd = mkstemp(tmp);
  if (fd < 0)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write plot: %s", path, strerror(errno));
  if (fchmod(fd, lp_output_mode()) != 0) { /* PLplot reopens it, keeping the mode */
    int e = errno;
    close(fd);
    unlink(tmp);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write plot: %s", path, strerror(e));
  }
  close(fd);
  plsdev("pngcairo");
  plsfnam(tmp);
  plspage(0, 0, width, height, 0, 0);
  for (int i = 0; i < 10; i++)
    plscol0(i, palette[i][0], palette[i][1], palette[i][2]);
  plscol0(15, 0, 0, 0);
  return LP_OK;
}

static int plot_end(const char *path, const char *tmp, lp_error *err) {
  plend();
  if (rename(tmp, path) != 0) {
    int e = errno;
    unlink(tmp);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write plot: %s", path, strerror(e));
  }
  return LP_OK;
}

static double cell_edge(const double *c, size_t n, size_t i) {
  if (n == 1)
    return i == 0 ? c[0] - 0.5 : c[0] + 0.5;
  if (i == 0)
    return c[0] - 0.5 * (c[1] - c[0]);
  if (i == n)
    return c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]);
  return 0.5 * (c[i - 1] + c[i]);
}

/* One map in the viewport's vertical band [y0v, y1v] of the page. */
static void draw_heatmap(const lp_heatmap *h, double y0v, double y1v) {
  plvpor(0.12, 0.95, y0v, y1v);
  double x0 = cell_edge(h->x, h->nx, 0), x1 = cell_edge(h->x, h->nx, h->nx);
  double y0 = cell_edge(h->y, h->ny, 0), y1 = cell_edge(h->y, h->ny, h->ny);
  plwind(x0, x1, y0, y1);
  double vmax = 0;
  for (size_t k = 0; k < h->nx * h->ny; k++)
    if (isfinite(h->v[k]))
      vmax = fmax(vmax, fabs(h->v[k]));
  if (h->saturate > 0)
    vmax = h->saturate;
  if (vmax == 0)
    vmax = 1;
  plschr(0, 0.8);
  for (size_t j = 0; j < h->ny; j++) {
    for (size_t i = 0; i < h->nx; i++) {
      double v = h->v[j * h->nx + i];
      PLFLT cx[4] = {cell_edge(h->x, h->nx, i), cell_edge(h->x, h->nx, i + 1),
                     cell_edge(h->x, h->nx, i + 1), cell_edge(h->x, h->nx, i)};
      PLFLT cy[4] = {cell_edge(h->y, h->ny, j), cell_edge(h->y, h->ny, j),
                     cell_edge(h->y, h->ny, j + 1), cell_edge(h->y, h->ny, j + 1)};
      if (isfinite(v)) {
        plcol1(0.5 + 0.5 * fmax(-1.0, fmin(1.0, v / vmax)));
      } else {
        plscol0(14, 190, 190, 190);
        plcol0(14);
      }
      plfill(4, cx, cy);
      char label[32];
      if (isfinite(v))
        snprintf(label, sizeof label, h->label_format, v);
      else
        snprintf(label, sizeof label, "failed");
      plcol0(15);
      plptex(h->x[i], h->y[j], 1, 0, 0.5, label);
    }
  }
  plcol0(15);
  plschr(0, 0.9);
  plbox(h->log_x ? "bcnstl" : "bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(h->xlabel, h->ylabel, h->title);
}

int lp_plot_heatmaps(const char *path, const lp_heatmap *maps, size_t n, int width, int height,
                     lp_error *err) {
  char tmp[4200];
  if (plot_begin(path, tmp, sizeof tmp, width, height, err) != LP_OK)
    return err->code;
  /* Diverging map: blue (negative), white (zero), vermillion (positive). */
  PLFLT pos[3] = {0, 0.5, 1}, r[3] = {0.0, 1, 0.84}, g[3] = {0.45, 1, 0.37}, b[3] = {0.7, 1, 0};
  plscmap1n(256);
  plscmap1l(1, 3, pos, r, g, b, NULL);
  plinit();
  pladv(0);
  /* Stacked top to bottom; one map keeps the page's 0.12-0.88 band. */
  double band = 1.0 / (double)n;
  for (size_t k = 0; k < n; k++) {
    double top = 1 - band * (double)k, bottom = top - band;
    draw_heatmap(&maps[k], bottom + (n > 1 ? 0.17 : 0.12) * band, top - 0.12 * band);
  }
  return plot_end(path, tmp, err);
}

int lp_plot_heatmap(const char *path, const lp_heatmap *h, int width, int height, lp_error *err) {
  return lp_plot_heatmaps(path, h, 1, width, height, err);
}

int lp_plot_write(const char *path, const lp_panel *panels, size_t npanels, int columns, int width,
                  int height, lp_error *err) {
  char tmp[4200];
  if (plot_begin(path, tmp, sizeof tmp, width, height, err) != LP_OK)
    return err->code;
  int rows = (int)((npanels + (size_t)columns - 1) / (size_t)columns);
  plssub(columns, rows);
  plinit();
  for (size_t i = 0; i < npanels; i++)
    draw_panel(&panels[i], columns >= 3 ? 0.65 : columns == 2 ? 0.8 : 0.9);
  return plot_end(path, tmp, err);
}
