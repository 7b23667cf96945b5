/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The links preset's free string against the chain's (not a test): runs the
 * links preset on a scenario (the experiment, then "section.key=value"
 * overrides) and writes its nodes every output row in the layout of `lp
 * multibody --nodes` (t, x_0, y_0, ... from the tangent point to the light
 * bob, DESIGN.md's frame), so that one plot can draw both strings; with
 * --chain NODES.csv --plot FILE.png it draws the links' string (solid) over
 * the chain's joints (dotted) every 0.05 s up to the links' arrest, and
 * prints one markdown row: the arrest, the largest lead of the first link
 * over the chord and the largest bow, as free_string.md measures the chain's.
 * `links_shape [--nodes OUT.csv] [--chain NODES.csv --plot FILE.png]
 * [--row LABEL] [section.key=value]...`; scripts/links_shape.sh runs it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"
#include "reduced_links.h"
#include "reduced_model.h"
#include "test_util.h"

#define MAX_SHAPES 12

typedef struct shapes {
  const lp_reduced_params *p;
  FILE *out;
  int n;
  double t[MAX_SHAPES], x[MAX_SHAPES][LP_LINKS_MAX + 1], y[MAX_SHAPES][LP_LINKS_MAX + 1];
  double lead, lead_t, bow;
} shapes;

static void on_row(void *user, double t, const double *s, int n, lp_heavy_mode mode) {
  (void)n;
  (void)mode;
  shapes *sh = user;
  const int K = sh->p->links;
  double x[LP_LINKS_MAX + 1], y[LP_LINKS_MAX + 1];
  lp_links_nodes(sh->p, s, x, y);
  if (sh->out) {
    fprintf(sh->out, "%.6g", t);
    for (int k = 0; k <= K; k++)
      fprintf(sh->out, ",%.6g,%.6g", x[k], y[k]);
    fputc('\n', sh->out);
  }
  double chord, chord_dot;
  lp_links_chord(sh->p, s, &chord, &chord_dot);
  double turn = chord_dot >= 0 ? 1 : -1, lead = turn * (s[LP_THETA] - chord);
  double cx = x[K] - x[0], cy = y[K] - y[0], len = hypot(cx, cy), bow = 0;
  for (int k = 1; k < K; k++)
    bow = fmax(bow, fabs(((x[k] - x[0]) * cy - (y[k] - y[0]) * cx) / len));
  double l = lp_free_length(sh->p, s[LP_THETA], s[LP_Y]);
  if (lead > sh->lead) {
    sh->lead = lead;
    sh->lead_t = t;
  }
  sh->bow = fmax(sh->bow, bow / l);
  int every = (int)llround(t / 0.05);
  if (fabs(t - 0.05 * every) < 1e-9 && sh->n < MAX_SHAPES) {
    sh->t[sh->n] = t;
    memcpy(sh->x[sh->n], x, sizeof x);
    memcpy(sh->y[sh->n], y, sizeof y);
    sh->n++;
  }
}

/* The chain's joints at time t from `lp multibody --nodes` (all of them:
 * the plot shows where its string lies; the wound part is on the rod). */
static int chain_at(const lp_traj *nodes, double t, double *x, double *y, size_t *n) {
  for (size_t r = 0; r < nodes->nrows; r++) {
    if (fabs(lp_traj_at(nodes, r, 0) - t) < 1e-7) {
      *n = (nodes->ncols - 1) / 2;
      for (size_t k = 0; k < *n; k++) {
        x[k] = lp_traj_at(nodes, r, 1 + 2 * k);
        y[k] = lp_traj_at(nodes, r, 2 + 2 * k);
      }
      return 0;
    }
  }
  return -1;
}

int main(int argc, char **argv) {
  const char *nodes_out = NULL, *chain_path = NULL, *plot_path = NULL, *row = NULL;
  const char *sets[64] = {"reduced.preset=links"};
  int nsets = 1;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--nodes") == 0 && i + 1 < argc)
      nodes_out = argv[++i];
    else if (strcmp(argv[i], "--chain") == 0 && i + 1 < argc)
      chain_path = argv[++i];
    else if (strcmp(argv[i], "--plot") == 0 && i + 1 < argc)
      plot_path = argv[++i];
    else if (strcmp(argv[i], "--row") == 0 && i + 1 < argc)
      row = argv[++i];
    else if (nsets < 64)
      sets[nsets++] = argv[i];
  }
  static lp_scenario_builder b;
  lp_scenario sc;
  lp_error err;
  lp_error_clear(&err);
  lp_builder_init(&b, LP_BASE_EXPERIMENT);
  for (int i = 0; i < nsets && err.code == LP_OK; i++)
    lp_builder_set(&b, sets[i], i + 1, &err);
  if (err.code == LP_OK)
    lp_builder_finish(&b, &sc, &err);
  if (err.code != LP_OK) {
    fprintf(stderr, "links_shape: %s\n", err.msg);
    return 2;
  }
  lp_reduced_params p;
  lp_links_params_from(&sc, &p);
  static shapes sh;
  sh.p = &p;
  sh.lead = -INFINITY;
  if (nodes_out && !(sh.out = fopen(nodes_out, "w"))) {
    fprintf(stderr, "links_shape: %s: cannot write output\n", nodes_out);
    return 2;
  }
  if (sh.out) {
    fprintf(sh.out, "t");
    for (int k = 0; k <= p.links; k++)
      fprintf(sh.out, ",x_%d,y_%d", k, k);
    fputc('\n', sh.out);
  }
  lp_reduced_workspace ws;
  lp_traj tr;
  lp_run_summary sum;
  if (lp_reduced_workspace_init(&ws, &err) || lp_reduced_traj_init(&tr, &err))
    return 3;
  ws.on_row = on_row;
  ws.row_user = &sh;
  sc.stop_at_arrest = 1;
  int rc = lp_reduced_run(&ws, &sc, &tr, &sum, &err);
  if (sh.out)
    fclose(sh.out);
  if (rc) {
    fprintf(stderr, "links_shape: %s\n", err.msg);
    return rc;
  }
  if (row)
    printf("| %s | %.3f s, %.5f m | %.2f at %.2f s | %.2f |\n", row, sum.arrest_time,
           sum.arrested ? sum.arrest_drop : sum.final_drop, sh.lead, sh.lead_t, sh.bow);
  if (plot_path && chain_path) {
    lp_traj nodes;
    if (lp_table_read_csv(&nodes, chain_path, NULL, 0, "t", &err) != LP_OK) {
      fprintf(stderr, "links_shape: %s\n", err.msg);
      return 2;
    }
    static lp_series series[2 * MAX_SHAPES];
    static double cx[MAX_SHAPES][2048], cy[MAX_SHAPES][2048];
    static char labels[MAX_SHAPES][32];
    size_t ns = 0;
    for (int q = 0; q < sh.n; q++) {
      size_t n = 0;
      if ((nodes.ncols - 1) / 2 > 2048 || chain_at(&nodes, sh.t[q], cx[q], cy[q], &n) != 0)
        continue;
      snprintf(labels[q], sizeof labels[q], "t = %.2f s", sh.t[q]);
      series[ns++] = (lp_series){sh.x[q],   sh.y[q],        NULL,     (size_t)p.links + 1,
                                 labels[q], LP_SERIES_LINE, 1 + q % 9};
      series[ns++] = (lp_series){cx[q], cy[q], NULL, n, NULL, LP_SERIES_DASHED, 1 + q % 9};
    }
    char title[160];
    snprintf(title, sizeof title,
             "links (K = %d, solid) and the chain (N = %d, dashed), every 0.05 s to the arrest",
             p.links, sc.multibody.segments);
    lp_panel panel = {title, "x (m)", "y (m)", series, ns, 1, 0, 3, 0};
    if (lp_plot_write(plot_path, &panel, 1, 1, 1000, 800, &err) != LP_OK) {
      fprintf(stderr, "links_shape: %s\n", err.msg);
      return 2;
    }
    lp_traj_free(&nodes);
  }
  lp_traj_free(&tr);
  lp_reduced_workspace_free(&ws);
  return 0;
}
