/* SPDX-License-Identifier: GPL-3.0-or-later */
/* PNG figures through PLplot's cairo driver: panels of line, point and
 * error-bar series. Written to a temporary file and renamed into place. */
#ifndef LP_PLOT_H
#define LP_PLOT_H

#include <stddef.h>

#include "lp_error.h"

typedef enum {
  LP_SERIES_LINE,
  LP_SERIES_DASHED,
  LP_SERIES_POINTS,
  LP_SERIES_ERRORBARS
} lp_series_kind;

typedef struct lp_series {
  const double *x, *y;
  const double *yerr; /* LP_SERIES_ERRORBARS: half-widths */
  size_t n;
  const char *label;
  lp_series_kind kind;
  int color; /* 1..9, see plot.c's palette (7 is black) */
} lp_series;

typedef struct lp_panel {
  const char *title, *xlabel, *ylabel;
  const lp_series *series;
  size_t nseries;
  int equal_aspect;    /* x and y share a scale (paths in the x-y plane) */
  int log_x;           /* x data are log10 values, labelled as powers */
  int legend_corner;   /* 0 top right, 1 bottom right, 2 top left, 3 bottom left */
  double legend_scale; /* of the legend's text and spacing; 0 is 1 */
} lp_panel;

/* columns x rows panels on one page of width x height pixels. */
int lp_plot_write(const char *path, const lp_panel *panels, size_t npanels, int columns, int width,
                  int height, lp_error *err);

/* A map of values over a grid (x centres nx, y centres ny, v row-major ny x
 * nx), cells coloured on a diverging scale about zero and labelled with their
 * value; NaN cells are grey and labelled "failed". log_x: x given as log10. */
typedef struct lp_heatmap {
  const char *title, *xlabel, *ylabel;
  const double *x, *y, *v;
  size_t nx, ny;
  int log_x;
  const char *label_format; /* printf format of the cell labels, e.g. "%+.1f" */
  double saturate;          /* |v| at which the colour saturates; 0: the largest |v| */
} lp_heatmap;
int lp_plot_heatmap(const char *path, const lp_heatmap *h, int width, int height, lp_error *err);
/* n maps on one page, stacked from the top. */
int lp_plot_heatmaps(const char *path, const lp_heatmap *maps, size_t n, int width, int height,
                     lp_error *err);

#endif
