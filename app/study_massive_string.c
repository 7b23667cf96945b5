/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp study massive-string: string mass from 0.01 m to 10 m (log) crossed
 * with M/m: where the report's rod-like string treatment (Ms/3 inertia, Ms/2
 * torque; preset corrected), the massive preset (a straight heavy string) and
 * the links preset (a free string that bends) part from the multibody chain,
 * with the chain's convergence in N checked where links misses its bound,
 * points off the map, and the no-light-bob limit the report claims its model
 * covers. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <stdlib.h>

#include "atomic_file.h"
#include "compare.h"
#include "plot.h"
#include "reduced_links.h"
#include "study.h"
#include "sweep.h"

/* One run of the no-light-bob limit: the experiment with the string's own
 * mass, bob masses and t_end as given, then the user's --set. */
static int limit_run(const study_opts *o, int multibody, const char *preset, const char *m,
                     const char *t_end, lp_reduced_workspace *ws, lp_traj *tr, lp_run_summary *sum,
                     lp_error *err) {
  lp_error_clear(err);
  lp_summary_init(sum, multibody ? "multibody" : "reduced");
  const char *keys[] = {"reduced.preset", "bobs.m", "run.t_end"};
  const char *values[] = {preset, m, t_end};
  lp_scenario sc;
  int rc = lp_study_scenario(o, multibody, keys, values, 3, &sc, err);
  if (rc == LP_OK)
    rc = lp_run_model(multibody ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED, ws, &sc, tr, sum, err);
  return rc;
}

static void limit_row(FILE *md, const char *model, const char *m, const char *t_end, int rc,
                      const lp_run_summary *sum, const lp_error *err) {
  char at[32] = "", drop[32] = "";
  if (sum->arrested) {
    snprintf(at, sizeof at, "%.4f", sum->arrest_time);
    snprintf(drop, sizeof drop, "%.4f", sum->arrest_drop);
  } else {
    snprintf(drop, sizeof drop, "%.4f (final)", sum->final_drop);
  }
  fprintf(md, "| %s | %s | %s | %s | %s | %s | %.2f | %.200s |\n", model, m, t_end,
          rc ? "failed" : sum->status, at, drop, sum->max_wrap, rc ? err->msg : sum->status_detail);
}

/* The limit of no light bob: m = 0 with the string's own mass (the massive
 * preset and the chain), and corrected approaching it (it cannot take m = 0). */
static void light_bob_limit(FILE *md, const study_opts *o) {
  fprintf(md, "\n## The limit the report claims: a looping string with no light bob\n\n"
              "The report says its equations cover a string with no light bob (m = 0). The "
              "experiment's setup with the string 0.0004 kg and M = 0.030732 kg; the massive "
              "preset and the chain take m = 0 (the chain's last bead is the string's own "
              "end), the corrected preset only approaches it (m = 1e-5 kg):\n\n"
              "| model | m (kg) | t_end (s) | status | arrest time (s) | drop at arrest (m) | max "
              "wrap (rad) | note |\n|---|---|---|---|---|---|---|---|\n");
  static lp_reduced_workspace ws;
  lp_error err;
  lp_error_clear(&err);
  lp_reduced_workspace_init(&ws, &err);
  lp_run_summary sum[2];
  lp_traj tr[2] = {{0}, {0}};
  int rc[2];
  /* To 0.3 s, past the arrest (0.29 s) and before the chain's free string
   * has wound down to its last few segments. */
  for (int k = 0; k < 2; k++) {
    rc[k] = limit_run(o, k, "massive", "0", "0.3", &ws, &tr[k], &sum[k], &err);
    limit_row(md, k ? "multibody" : "reduced, massive", "0", "0.3", rc[k], &sum[k], &err);
  }
  lp_compare_report rep;
  lp_tolerances tol;
  lp_tolerances_default(&tol);
  int compared = rc[0] == LP_OK && rc[1] == LP_OK &&
                 lp_compare_trajectories(&tr[0], &tr[1], &tol, &rep, &err) == LP_OK;
  lp_run_summary s;
  for (int k = 0; k < 2; k++) {
    int r = limit_run(o, k, "massive", "0", "0.4", &ws, NULL, &s, &err);
    limit_row(md, k ? "multibody" : "reduced, massive", "0", "0.4", r, &s, &err);
  }
  int r = limit_run(o, 0, "corrected", "1e-5", "0.4", &ws, NULL, &s, &err);
  limit_row(md, "reduced, corrected", "1e-5", "0.4", r, &s, &err);
  if (compared && sum[0].arrested && sum[1].arrested) {
    double d0 = sum[0].arrest_drop, d1 = sum[1].arrest_drop;
    fprintf(md,
            "\nAt m = 0 the massive preset and the chain agree: the drop at arrest %.4f m "
            "against %.4f m (%+.1f%% of the chain's), the arrest at %.4f s against %.4f s, "
            "heavy_y %.1f mm RMS apart over the first 0.3 s (largest %.1f mm).",
            d0, d1, 100 * (d0 - d1) / d1, sum[0].arrest_time, sum[1].arrest_time,
            1e3 * rep.ch[LP_CH_HEAVY_Y].rms, 1e3 * rep.ch[LP_CH_HEAVY_Y].max_abs);
  }
  lp_traj_free(&tr[0]);
  lp_traj_free(&tr[1]);
  lp_reduced_workspace_free(&ws);
  fprintf(md,
          "%sPast the arrest the light side keeps winding on, faster as it shortens: the "
          "reduced model reaches its wound threshold, and the chain's last few centimetres of "
          "free string, with no bob at their end, whip round the rod fast enough to pull its "
          "links apart (the whip's tip speed grows without bound as the free mass goes to zero; "
          "halving dt moves the failure by 0.2 ms). In the corrected preset the light side's "
          "tension (eq. 18) is m times the bob's acceleration terms, so with m -> 0 nothing is "
          "left to multiply by e^{mu sigma}: eq. 21 gives the heavy bob a free fall slowed only "
          "by the wrapped string's inertia, whatever the string's mass; the string's own weight "
          "and swing appear in eq. 6 but never reach the capstan.\n",
          compared ? " " : "\n");
}

/* The massive preset against corrected at the report's own setup (its
 * experiment, string 0.0004 kg, the table's four mass ratios). */
static void report_setup(FILE *md, const study_opts *o) {
  static const double ratios[] = {7.88, 12.92, 18.16, 29.03};
  fprintf(md, "\n## At the report's setup\n\nThe experiment with the report's string (0.0004 kg, "
              "Ms/m = 0.103) at its table's four mass ratios, drop at arrest:\n\n| M/m | "
              "corrected (m) | massive (m) | massive - corrected |\n|---|---|---|---|\n");
  static lp_reduced_workspace ws;
  lp_error err;
  lp_error_clear(&err);
  lp_reduced_workspace_init(&ws, &err);
  double worst = 0;
  lp_scenario experiment;
  lp_scenario_default_experiment(&experiment);
  const double light_mass = experiment.light_mass;
  for (size_t k = 0; k < sizeof ratios / sizeof ratios[0]; k++) {
    double d[2] = {NAN, NAN};
    for (int p = 0; p < 2; p++) {
      char M[64];
      snprintf(M, sizeof M, "%.17g", ratios[k] * light_mass);
      const char *keys[] = {"reduced.preset", "bobs.M"};
      const char *values[] = {p ? "massive" : "corrected", M};
      lp_error_clear(&err);
      lp_scenario sc;
      lp_run_summary sum;
      int rc = lp_study_scenario(o, 0, keys, values, 2, &sc, &err);
      if (rc == LP_OK && lp_run_model(LP_MODEL_REDUCED, &ws, &sc, NULL, &sum, &err) == LP_OK)
        d[p] = sum.arrested ? sum.arrest_drop : sum.final_drop;
    }
    double rel = 100 * (d[1] - d[0]) / d[0];
    worst = fmax(worst, fabs(rel));
    fprintf(md, "| %.2f | %.4f | %.4f | %+.2f%% |\n", ratios[k], d[0], d[1], rel);
  }
  lp_reduced_workspace_free(&ws);
  fprintf(md, "\nThe largest difference is %.2f%%.\n", worst);
}

/* Per grid cell of the sweep: a reduced preset's drop against the chain's, %
 * of the chain's, and its heavy_y RMS difference (m). */
typedef struct cell_map {
  double v[256], rms[256];
} cell_map;

static void cell_maps(const lp_csv_table *t, const double *xs, size_t nx, const double *ys,
                      size_t ny, const char *prefix, const char *rms_column, cell_map *out) {
  for (size_t k = 0; k < 256; k++)
    out->v[k] = out->rms[k] = NAN;
  char status[64];
  snprintf(status, sizeof status, "%s_status", prefix);
  for (size_t r = 0; r < t->nrows; r++) {
    double x = log10(lp_study_number(t, r, "string.mass_ratio")),
           y = lp_study_number(t, r, "bobs.mass_ratio");
    size_t i = 0, j = 0;
    while (i < nx && fabs(xs[i] - x) > 1e-9)
      i++;
    while (j < ny && fabs(ys[j] - y) > 1e-9)
      j++;
    double dr = lp_study_model_drop(t, r, prefix), dm = lp_study_model_drop(t, r, "multibody");
    int ok = strcmp(lp_study_text(t, r, "multibody_status"), "failed") != 0 &&
             strcmp(lp_study_text(t, r, status), "failed") != 0;
    if (i < nx && j < ny && ok && isfinite(dr) && isfinite(dm) && dm != 0) {
      out->v[j * nx + i] = 100 * (dr - dm) / dm;
      out->rms[j * nx + i] = lp_study_number(t, r, rms_column);
    }
  }
}

/* marks: NULL, or per cell a note after its value ("*": the chain not converged in N). */
static void cell_table(FILE *md, const char *title, const double *xs, size_t nx, const double *ys,
                       size_t ny, const cell_map *c, const char *const *marks) {
  fprintf(md, "%s\n\n| M/m \\ Ms/m |", title);
  for (size_t i = 0; i < nx; i++)
    fprintf(md, " %.3g |", pow(10, xs[i]));
  fprintf(md, "\n|---|");
  for (size_t i = 0; i < nx; i++)
    fprintf(md, "---|");
  fprintf(md, "\n");
  for (size_t j = 0; j < ny; j++) {
    fprintf(md, "| %.0f |", ys[j]);
    for (size_t i = 0; i < nx; i++) {
      if (isfinite(c->v[j * nx + i]))
        fprintf(md, " %+.1f%% (%.0f)%s |", c->v[j * nx + i], 1e3 * c->rms[j * nx + i],
                marks && marks[j * nx + i] ? marks[j * nx + i] : "");
      else
        fprintf(md, " failed |");
    }
    fprintf(md, "\n");
  }
}

static void first_above(FILE *md, const double *xs, size_t nx, const double *ys, size_t ny,
                        const cell_map *c) {
  for (size_t j = 0; j < ny; j++) {
    double at = NAN;
    for (size_t i = 0; i < nx && isnan(at); i++)
      if (isfinite(c->v[j * nx + i]) && fabs(c->v[j * nx + i]) > 5)
        at = pow(10, xs[i]);
    if (isfinite(at))
      fprintf(md, "- M/m = %.0f: Ms = %.3g m\n", ys[j], at);
    else
      fprintf(md, "- M/m = %.0f: within 5%% up to Ms = 10 m\n", ys[j]);
  }
}

/* The links preset's bound on the map and off it: its drop within 3% of the
 * chain's (issue 22). The chain's convergence in N is checked at 2 N segments
 * wherever links is more than CONVERGENCE_CHECK % from it, short of the bound
 * too, so that a point the chain's N moves across the bound is seen; it
 * counts as converged where its drop moves by at most CHAIN_CONVERGED %. */
#define LINKS_BOUND 3.0
#define CONVERGENCE_CHECK 2.0
#define CHAIN_CONVERGED 1.0

/* The map's grid: the axes' values as the sweep made them (exact), and their
 * log10 / plain values as the maps index them. */
typedef struct grid {
  double x[16], y[16]; /* Ms/m, M/m */
  double xs[16], ys[16];
  size_t nx, ny;
} grid;

static const char *const map_vary[] = {"string.mass_ratio=0.01:10:7:log",
                                       "bobs.mass_ratio=5,10,20,40"};

static int grid_of(grid *g, lp_error *err) {
  lp_sweep *sw = calloc(1, sizeof *sw);
  if (!sw)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  int rc = lp_sweep_add_axis(sw, map_vary[0], err);
  if (rc == LP_OK)
    rc = lp_sweep_add_axis(sw, map_vary[1], err);
  if (rc == LP_OK) {
    g->nx = sw->axes[0].n < 16 ? sw->axes[0].n : 16;
    g->ny = sw->axes[1].n < 16 ? sw->axes[1].n : 16;
    for (size_t i = 0; i < g->nx; i++)
      g->xs[i] = log10(g->x[i] = sw->axes[0].values[i]);
    for (size_t j = 0; j < g->ny; j++)
      g->ys[j] = g->y[j] = sw->axes[1].values[j];
  }
  lp_sweep_free(sw);
  free(sw);
  return rc;
}

/* The study's options with the chain at `segments`, after the user's --set
 * (malloc'd, the assignment's text with them; NULL when out of memory or the
 * request is full). */
typedef struct chain_opts {
  study_opts o;
  char set[64];
} chain_opts;

static chain_opts *with_segments(const study_opts *o, int segments, lp_error *err) {
  chain_opts *c = malloc(sizeof *c);
  if (!c) {
    lp_fail(err, LP_BAD_INPUT, "out of memory");
    return NULL;
  }
  c->o = *o;
  snprintf(c->set, sizeof c->set, "multibody.segments=%d", segments);
  if (lp_scenario_request_add_set(&c->o.req, c->set, 0, err) != LP_OK) {
    free(c);
    return NULL;
  }
  return c;
}

/* Appends to spec, comma-separated, the values of one axis (along_x: Ms/m,
 * else M/m) at which some point of the other axis is marked in miss[j * nx +
 * i]; 1 if there was one. */
static int covering_values(char *spec, size_t size, const grid *g, const int *miss, int along_x) {
  size_t n = along_x ? g->nx : g->ny, m = along_x ? g->ny : g->nx;
  int any = 0;
  for (size_t a = 0; a < n; a++) {
    int hit = 0;
    for (size_t b = 0; b < m && !hit; b++)
      hit = miss[along_x ? b * g->nx + a : a * g->nx + b];
    if (hit) {
      snprintf(spec + strlen(spec), size - strlen(spec), "%s%.17g", any ? "," : "",
               along_x ? g->x[a] : g->y[a]);
      any = 1;
    }
  }
  return any;
}

/* The chain at twice the study's N on the smallest grid that covers every
 * point where links is more than CONVERGENCE_CHECK % from the chain at N, or a
 * run failed (miss[j * nx + i]); its drops into conv[] (NaN where not run or
 * failed).
 * The sweep is the study's own, so --resume resumes it. */
static int chain_convergence(const study_opts *o, const grid *g, const int *miss, int segments,
                             double *conv, lp_error *err) {
  size_t n = g->nx * g->ny;
  for (size_t k = 0; k < n; k++)
    conv[k] = NAN;
  char xs[512] = "string.mass_ratio=", ys[512] = "bobs.mass_ratio=";
  if (!covering_values(xs, sizeof xs, g, miss, 1) || !covering_values(ys, sizeof ys, g, miss, 0))
    return LP_OK;
  chain_opts *twice = with_segments(o, 2 * segments, err);
  if (!twice)
    return err->code;
  char csv[4200];
  const char *vary[2] = {xs, ys};
  int rc =
      lp_study_sweep(&twice->o, lp_path_join(csv, sizeof csv, o->out_dir, "chain_convergence.csv"),
                     "corrected", LP_SWEEP_MULTIBODY, NULL, vary, 2, err);
  free(twice);
  lp_csv_table t;
  if (rc == LP_OK && lp_csv_table_read(&t, csv, 0, err) == LP_OK) {
    for (size_t r = 0; r < t.nrows; r++) {
      double x = lp_study_number(&t, r, "string.mass_ratio"),
             y = lp_study_number(&t, r, "bobs.mass_ratio");
      for (size_t i = 0; i < g->nx; i++)
        for (size_t j = 0; j < g->ny; j++)
          if (fabs(log10(x) - g->xs[i]) < 1e-9 && fabs(y - g->ys[j]) < 1e-9 &&
              strcmp(lp_study_text(&t, r, "multibody_status"), "failed") != 0)
            conv[j * g->nx + i] = lp_study_model_drop(&t, r, "multibody");
    }
    lp_csv_table_free(&t);
  }
  return rc == LP_OK ? err->code : rc;
}

static double pct(double a, double b) { return 100 * (a - b) / b; }

/* A drop as a table cell (m), "failed" where the run failed. */
static const char *drop_cell(char *buf, size_t n, double d) {
  if (isfinite(d))
    snprintf(buf, n, "%.5f", d);
  else
    snprintf(buf, n, "failed");
  return buf;
}

/* A preset's drop against the chain's, % of it, or "" where either failed. */
static const char *against_cell(char *buf, size_t n, double d, double chain) {
  if (isfinite(d) && isfinite(chain))
    snprintf(buf, n, "%+.1f%%", pct(d, chain));
  else
    snprintf(buf, n, "%s", isfinite(chain) ? "failed" : "");
  return buf;
}

/* A number as a CSV cell: empty where it is not finite (a failed run). */
static void csv_number(FILE *f, double v) {
  if (isfinite(v))
    fprintf(f, "%.10g", v);
  fputc(',', f);
}

/* The links preset on the map: its table (a * where the chain is not
 * converged in N), the convergence check's table and the bound's summary. */
static void links_section(FILE *md, const lp_csv_table *t, const grid *g, const cell_map *lk,
                          const double *conv, int segments) {
  const size_t nx = g->nx, ny = g->ny;
  const char *marks[256] = {0};
  double chain[256], links[256];
  for (size_t k = 0; k < 256; k++)
    chain[k] = links[k] = NAN;
  for (size_t r = 0; r < t->nrows; r++)
    for (size_t i = 0; i < nx; i++)
      for (size_t j = 0; j < ny; j++)
        if (fabs(log10(lp_study_number(t, r, "string.mass_ratio")) - g->xs[i]) < 1e-9 &&
            fabs(lp_study_number(t, r, "bobs.mass_ratio") - g->ys[j]) < 1e-9) {
          chain[j * nx + i] = lp_study_model_drop(t, r, "multibody");
          links[j * nx + i] = lp_study_model_drop(t, r, "links");
        }
  for (size_t k = 0; k < nx * ny; k++)
    if (isfinite(conv[k]) && fabs(pct(conv[k], chain[k])) > CHAIN_CONVERGED)
      marks[k] = " *";
  fprintf(md, "\n");
  cell_table(md, "### links", g->xs, nx, g->ys, ny, lk, marks);
  fprintf(md,
          "\nThe links preset at its defaults: K by the string's mass against the heavy bob's, "
          "1 (the straight string) where Ms/M < %.2g, 8 elsewhere (docs/reduced_links.md, "
          "\"The default K\"); K = 1 here at",
          LP_LINKS_STRAIGHT_BELOW);
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++)
      if (lp_links_default_count(g->x[i], g->y[j]) == 1)
        fprintf(md, " %.3g/%.0f", g->x[i], g->y[j]);
  fprintf(md, " (Ms/m / M/m).\n");
  fprintf(md,
          "\nThe chain's convergence in N: at every point where links differs from the chain "
          "at N = %d by more than %.0f%% (short of its %.0f%% bound, so that points near it "
          "are checked too; or where a run failed) the chain again at N = %d, on the smallest "
          "grid of the map's values that covers them (`chain_convergence.csv`). "
          "Where its drop moves by more than %.0f%% the chain is not converged in N there (* "
          "above), and links is held to the chain at N = %d:\n\n"
          "| Ms/m | M/m | chain N = %d (m) | chain N = %d (m) | the chain's change | links (m) | "
          "links against N = %d | links against N = %d |\n|---|---|---|---|---|---|---|---|\n",
          segments, CONVERGENCE_CHECK, LINKS_BOUND, 2 * segments, CHAIN_CONVERGED, 2 * segments,
          segments, 2 * segments, segments, 2 * segments);
  size_t within = 0, total = 0, unconverged = 0, rescued = 0;
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      size_t k = j * nx + i;
      total++;
      int ok = isfinite(lk->v[k]) && fabs(lk->v[k]) <= LINKS_BOUND;
      within += ok;
      if (!isfinite(conv[k]))
        continue;
      double change = pct(conv[k], chain[k]), against = pct(links[k], conv[k]);
      int moved = fabs(change) > CHAIN_CONVERGED;
      unconverged += !ok && moved;
      rescued += !ok && moved && fabs(against) <= LINKS_BOUND;
      char c[6][32];
      fprintf(md, "| %.3g | %.0f | %s | %s | %s%s | %s | %s | %s |\n", g->x[i], g->y[j],
              drop_cell(c[0], 32, chain[k]), drop_cell(c[1], 32, conv[k]),
              against_cell(c[2], 32, conv[k], chain[k]), moved ? " (not converged)" : "",
              drop_cell(c[3], 32, links[k]), against_cell(c[4], 32, links[k], chain[k]),
              against_cell(c[5], 32, links[k], conv[k]));
    }
  fprintf(md,
          "\n%zu of %zu points within %.0f%% of the chain at N = %d. Of the %zu others, %zu "
          "are points where the chain is not converged in N, and links is within %.0f%% of the "
          "chain at N = %d at %zu of them.\n",
          within, total, LINKS_BOUND, segments, total - within, unconverged, LINKS_BOUND,
          2 * segments, rescued);
}

/* One model's drop at a point (Ms/m, M/m) of the experiment, lambda = Ms /
 * length, as the sweep's mass-ratio axes set them. NaN where the run fails
 * (its message into why). */
static int point_run(const study_opts *o, const lp_scenario *base, double x, double y,
                     const char *model, const char *links, lp_run_summary *sum, lp_error *err) {
  char M[64], ms[64], lam[64];
  snprintf(M, sizeof M, "%.17g", y * base->light_mass);
  snprintf(ms, sizeof ms, "%.17g", x * base->light_mass);
  snprintf(lam, sizeof lam, "%.17g", x * base->light_mass / base->string_length);
  int chain = strcmp(model, "multibody") == 0;
  const char *keys[5] = {"bobs.M", "string.mass", "string.linear_density", "reduced.preset",
                         "reduced.links"};
  const char *values[5] = {M, ms, lam, model, links};
  static lp_reduced_workspace ws;
  static int made;
  lp_error_clear(err);
  if (!made)
    made = lp_reduced_workspace_init(&ws, err) == LP_OK;
  lp_scenario sc;
  int rc = lp_study_scenario(o, chain, keys, values, chain ? 3 : links ? 5 : 4, &sc, err);
  if (rc == LP_OK)
    rc = lp_run_model(chain ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED, &ws, &sc, NULL, sum, err);
  return rc;
}

static double point_drop(const study_opts *o, const lp_scenario *base, double x, double y,
                         const char *model, char *why, size_t nwhy) {
  lp_run_summary sum;
  lp_error err;
  int rc = point_run(o, base, x, y, model, NULL, &sum, &err);
  snprintf(why, nwhy, "%.300s", rc == LP_OK ? "" : err.msg);
  return rc != LP_OK ? NAN : sum.arrested ? sum.arrest_drop : sum.final_drop;
}

/* Points between and beyond the map's rows and columns, chosen after links'
 * default K and grading were fixed: the chain at N, and at 2 N where links
 * misses its bound; `offmap.csv` and a table. */
static int offmap_section(FILE *md, const study_opts *o, int segments, lp_error *err) {
  static const double points[][2] = {{2, 7.5}, {5, 15}, {0.5, 30}, {6.5, 8}};
  lp_scenario base;
  if (lp_study_scenario(o, 1, NULL, NULL, 0, &base, err) != LP_OK)
    return err->code;
  chain_opts *twice_opts = with_segments(o, 2 * segments, err);
  if (!twice_opts)
    return err->code;
  char path[4200];
  lp_atomic_file f;
  if (lp_atomic_open(&f, lp_path_join(path, sizeof path, o->out_dir, "offmap.csv"), err)) {
    free(twice_opts);
    return err->code;
  }
  fprintf(f.fp,
          "string.mass_ratio,bobs.mass_ratio,links_K,chain_drop,chain_%d_drop,links_drop,"
          "massive_drop,corrected_drop,message\n",
          2 * segments);
  fprintf(md,
          "\n## Off the map\n\nPoints between and beyond the map's rows and columns, chosen "
          "after the links preset's default K and grading were fixed; the chain at N = %d, and "
          "at N = %d where links misses %.0f%% of it (`offmap.csv`). Drop (m), and each reduced "
          "preset's against the chain:\n\n| Ms/m | M/m | K | chain (m) | chain N = %d (m) | "
          "links | massive | corrected |\n|---|---|---|---|---|---|---|---|\n",
          segments, 2 * segments, LINKS_BOUND, 2 * segments);
  for (size_t p = 0; p < sizeof points / sizeof points[0]; p++) {
    double x = points[p][0], y = points[p][1];
    char why[512] = "", w[512];
    double chain = point_drop(o, &base, x, y, "multibody", why, sizeof why);
    double d[3];
    const char *presets[3] = {"links", "massive", "corrected"};
    for (int k = 0; k < 3; k++) {
      d[k] = point_drop(o, &base, x, y, presets[k], w, sizeof w);
      if (!why[0] && w[0])
        snprintf(why, sizeof why, "%s: %.300s", presets[k], w);
    }
    double twice = NAN;
    if (!(fabs(pct(d[0], chain)) <= LINKS_BOUND))
      twice = point_drop(&twice_opts->o, &base, x, y, "multibody", w, sizeof w);
    int K = lp_links_default_count(x * base.light_mass, y * base.light_mass);
    for (char *c = why; *c; c++)
      if (*c == ',' || *c == '\n')
        *c = ';';
    fprintf(f.fp, "%.10g,%.10g,%d,", x, y, K);
    csv_number(f.fp, chain);
    csv_number(f.fp, twice);
    for (int k = 0; k < 3; k++)
      csv_number(f.fp, d[k]);
    fprintf(f.fp, "%s\n", why);
    char twice_cell[96] = "", c[4][32];
    if (!(fabs(pct(d[0], chain)) <= LINKS_BOUND))
      snprintf(twice_cell, sizeof twice_cell, "%s (links %s)", drop_cell(c[0], 32, twice),
               against_cell(c[1], 32, d[0], twice));
    fprintf(md, "| %.3g | %.3g | %d | %s | %s |", x, y, K, drop_cell(c[0], 32, chain), twice_cell);
    for (int k = 0; k < 3; k++)
      fprintf(md, " %s |", against_cell(c[k + 1], 32, d[k], chain));
    fprintf(md, "\n");
  }
  free(twice_opts);
  return lp_atomic_commit(&f, err);
}

/* Why the links preset's default K is what it is: at every point of the
 * map the links preset itself at K = 1 (a straight free string) and at
 * K = 8, the change in the drop (the bend's effect on it) and the cost,
 * against the string's mass over the heavy bob's; a table and
 * links_default_k.png. */
typedef struct bend_point {
  double ms_over_M, x, y, d1, d8, effect;
  long rhs1, rhs8;
} bend_point;

static int by_mass_ratio(const void *a, const void *b) {
  double u = ((const bend_point *)a)->ms_over_M, v = ((const bend_point *)b)->ms_over_M;
  return (u > v) - (u < v);
}

static int bend_plot(const study_opts *o, const bend_point *bp, size_t n, const grid *g,
                     lp_error *err) {
  static double bx[4][32], by[4][32], cx[32], c1[32], c8[32], lx[2], ly[2];
  lp_series effect[5], cost[3];
  size_t m[4] = {0};
  for (size_t k = 0; k < n; k++) {
    size_t j = 0;
    while (j + 1 < g->ny && fabs(g->y[j] - bp[k].y) > 1e-9)
      j++;
    if (j < 4 && bp[k].effect > 0) {
      bx[j][m[j]] = log10(bp[k].ms_over_M);
      by[j][m[j]++] = log10(bp[k].effect);
    }
    cx[k] = log10(bp[k].ms_over_M);
    c1[k] = log10((double)bp[k].rhs1);
    c8[k] = log10((double)bp[k].rhs8);
  }
  static char labels[4][32];
  for (size_t j = 0; j < 4 && j < g->ny; j++) {
    snprintf(labels[j], sizeof labels[j], "M/m = %.0f", g->y[j]);
    effect[j] = (lp_series){bx[j], by[j], NULL, m[j], labels[j], LP_SERIES_POINTS, (int)j + 1};
  }
  lx[0] = lx[1] = log10(LP_LINKS_STRAIGHT_BELOW);
  ly[0] = -2.5;
  ly[1] = 2.5;
  effect[4] =
      (lp_series){lx, ly, NULL, 2, "Ms/M = 0.04: K = 1 below, 8 above", LP_SERIES_DASHED, 7};
  cost[0] = (lp_series){cx, c1, NULL, n, "K = 1", LP_SERIES_POINTS, 2};
  cost[1] = (lp_series){cx, c8, NULL, n, "K = 8", LP_SERIES_POINTS, 1};
  cost[2] = (lp_series){lx, (double[]){2, 6.5}, NULL, 2, "Ms/M = 0.04", LP_SERIES_DASHED, 7};
  lp_panel panels[2] = {
      {"the bend's effect: drop at K = 1 minus drop at K = 8, % of K = 8 (log10)",
       "string mass / heavy bob mass Ms/M (log scale)", "log10 (effect, %)", effect, 5, 0, 1, 2, 0},
      {"cost: right-hand sides a run (log10), Dormand-Prince, links_atol = 1e-3",
       "string mass / heavy bob mass Ms/M (log scale)", "log10 (RHS evaluations)", cost, 3, 0, 1, 0,
       0},
  };
  char path[4200];
  return lp_plot_write(lp_path_join(path, sizeof path, o->out_dir, "links_default_k.png"), panels,
                       2, 1, 1000, 1100, err);
}

static int default_k_section(FILE *md, const study_opts *o, const grid *g, lp_error *err) {
  lp_scenario base;
  if (lp_study_scenario(o, 0, NULL, NULL, 0, &base, err) != LP_OK)
    return err->code;
  bend_point bp[32];
  size_t n = 0;
  for (size_t j = 0; j < g->ny; j++)
    for (size_t i = 0; i < g->nx && n < 32; i++) {
      lp_run_summary s1, s8;
      lp_error e;
      bend_point *b = &bp[n];
      b->x = g->x[i];
      b->y = g->y[j];
      b->ms_over_M = g->x[i] / g->y[j];
      int ok = point_run(o, &base, b->x, b->y, "links", "1", &s1, &e) == LP_OK &&
               point_run(o, &base, b->x, b->y, "links", "8", &s8, &e) == LP_OK;
      b->d1 = ok ? s1.arrested ? s1.arrest_drop : s1.final_drop : NAN;
      b->d8 = ok ? s8.arrested ? s8.arrest_drop : s8.final_drop : NAN;
      b->effect = pct(b->d1, b->d8);
      b->rhs1 = ok ? s1.rhs_evals : 0;
      b->rhs8 = ok ? s8.rhs_evals : 0;
      n++;
    }
  qsort(bp, n, sizeof bp[0], by_mass_ratio);
  fprintf(md,
          "\n### The links preset's default K\n\nThe links preset itself at K = 1 (its free "
          "string straight: the massive preset's equations) and at K = 8 at every point of the "
          "map, in order of the string's mass over the heavy bob's: the bend's effect on the "
          "drop (K = 1 minus K = 8, %% of K = 8) and the right-hand sides a run costs "
          "(`links_default_k.png`). The default K is 1 below Ms/M = %.2g, 8 above.\n\n"
          "| Ms/M | Ms/m | M/m | drop, K = 1 (m) | drop, K = 8 (m) | the bend's effect | RHS, "
          "K = 1 | RHS, K = 8 |\n|---|---|---|---|---|---|---|---|\n",
          LP_LINKS_STRAIGHT_BELOW);
  double below = 0, above = INFINITY;
  for (size_t k = 0; k < n; k++) {
    char c1[32], c8[32];
    fprintf(md, "| %.4f | %.3g | %.0f | %s | %s | %+.2f%% | %ld | %ld |\n", bp[k].ms_over_M,
            bp[k].x, bp[k].y, drop_cell(c1, 32, bp[k].d1), drop_cell(c8, 32, bp[k].d8),
            bp[k].effect, bp[k].rhs1, bp[k].rhs8);
    if (bp[k].ms_over_M < LP_LINKS_STRAIGHT_BELOW)
      below = fmax(below, fabs(bp[k].effect));
    else
      above = fmin(above, fabs(bp[k].effect));
  }
  fprintf(md,
          "\nBelow Ms/M = %.2g the bend moves the drop by at most %.2f%%; above it by at least "
          "%.2f%%.\n",
          LP_LINKS_STRAIGHT_BELOW, below, above);
  return bend_plot(o, bp, n, g, err);
}

/* The massive preset against its bound: 5% of the chain's drop up to Ms/m =
 * 3.16, 10% at 10. */
static void massive_bound(FILE *md, const grid *g, const cell_map *mass) {
  size_t within = 0, total = 0;
  fprintf(md, "\nThe massive preset against its bound (5%% of the chain's drop up to Ms/m = "
              "3.16, 10%% at Ms/m = 10), the points it misses:\n\n");
  for (size_t j = 0; j < g->ny; j++)
    for (size_t i = 0; i < g->nx; i++) {
      double ms = g->x[i], v = mass->v[j * g->nx + i];
      double bound = ms > 5 ? 10 : 5;
      total++;
      if (isfinite(v) && fabs(v) <= bound)
        within++;
      else
        fprintf(md, "- Ms/m = %.3g, M/m = %.0f: %+.1f%% (bound %.0f%%)\n", ms, g->ys[j], v, bound);
    }
  fprintf(md,
          "\n%zu of %zu points within the bound; README's \"The massive string\" says "
          "why the others are not (the chain's free string is not straight: "
          "`free_string.md`).\n",
          within, total);
}

static void failed_points(FILE *md, const lp_csv_table *t) {
  const char *models[4] = {"reduced", "massive", "links", "multibody"};
  size_t failed = 0;
  for (size_t r = 0; r < t->nrows; r++)
    for (int k = 0; k < 4; k++) {
      char st[64];
      snprintf(st, sizeof st, "%s_status", models[k]);
      failed += strcmp(lp_study_text(t, r, st), "failed") == 0;
    }
  if (!failed)
    return;
  fprintf(md, "\nFailed points (status and message in `sweep.csv`):\n\n");
  for (size_t r = 0; r < t->nrows; r++)
    for (int k = 0; k < 4; k++) {
      char st[64], msg[64];
      snprintf(st, sizeof st, "%s_status", models[k]);
      snprintf(msg, sizeof msg, "%s_message", models[k]);
      if (strcmp(lp_study_text(t, r, st), "failed") == 0)
        fprintf(md, "- Ms/m %s, M/m %s: %s failed: %.160s\n",
                lp_study_text(t, r, "string.mass_ratio"), lp_study_text(t, r, "bobs.mass_ratio"),
                k == 0 ? "corrected" : models[k], lp_study_text(t, r, msg));
    }
}

static int write_map(const study_opts *o, const grid *g, const cell_map *corr, const cell_map *mass,
                     const cell_map *lk, lp_error *err) {
  /* The colour saturates at +-50% for corrected and massive: the largest
   * strings differ by over 1000%, which would wash out the onset the map is
   * for; at +-10% for links, whose bound is 3%, on a page of its own (three
   * panels on one page leave too little of each below its text). */
  const char *xl = "string mass / light bob mass (log scale)", *yl = "mass ratio M/m";
  lp_heatmap h[3] = {
      {"corrected minus chain: drop, % of the chain's (colour saturates at 50%)", xl, yl, g->xs,
       g->ys, corr->v, g->nx, g->ny, 1, "%+.0f%%", 50},
      {"massive minus chain: drop, % of the chain's (colour saturates at 50%)", xl, yl, g->xs,
       g->ys, mass->v, g->nx, g->ny, 1, "%+.0f%%", 50},
      {"links minus chain: drop, % of the chain's (colour saturates at 10%)", xl, yl, g->xs, g->ys,
       lk->v, g->nx, g->ny, 1, "%+.1f%%", 10},
  };
  char path[4200];
  int rc = lp_plot_heatmaps(lp_path_join(path, sizeof path, o->out_dir, "massive_string.png"), h, 2,
                            1100, 1300, err);
  if (rc == LP_OK)
    rc = lp_plot_heatmap(lp_path_join(path, sizeof path, o->out_dir, "links_map.png"), &h[2], 1100,
                         650, err);
  return rc;
}

static void intro(FILE *md) {
  fprintf(md, "# The massive string\n\nRegenerate with `lp study massive-string` (from the "
              "repository root). The experiment's setup with the string's mass Ms from 0.01 m "
              "to 10 m (log; lambda = Ms / length follows) and M/m = 5, 10, 20, 40; the chain "
              "and three reduced presets: corrected (the report's rod-like string: Ms/3 inertia "
              "and Ms/2 torque in eq. 6, the wrapped part's inertia in eq. 21), massive (the "
              "string's mass in the free side's inertia, weight and swing, the hanging side and "
              "the wrap; README, \"The massive string\") and links (massive with the free string "
              "K rigid links that can bend; docs/reduced_links.md). `sweep.csv` holds every "
              "point (the massive and links presets' columns prefixed `massive_` and `links_`); "
              "`massive_string.png` maps corrected's and massive's drop differences, "
              "`links_map.png` links'.\n\n");
  fprintf(md, "Reduced minus multibody drop (at arrest, else at the end), %% of the multibody "
              "drop; heavy_y RMS difference over the run in brackets (mm).\n\n");
}

int lp_study_massive_string(const study_opts *o, lp_error *err) {
  char csv[4200], path[4200];
  lp_path_join(csv, sizeof csv, o->out_dir, "sweep.csv");
  lp_error sweep_err;
  lp_error_clear(&sweep_err);
  int rc =
      lp_study_sweep(o, csv, "corrected", LP_SWEEP_BOTH, "massive,links", map_vary, 2, &sweep_err);
  if (rc != LP_OK)
    return lp_fail(err, rc, "the massive-string sweep failed: %s", sweep_err.msg);
  grid g;
  lp_scenario base;
  if (grid_of(&g, err) != LP_OK || lp_study_scenario(o, 1, NULL, NULL, 0, &base, err) != LP_OK)
    return err->code;
  const int segments = base.multibody.segments;
  lp_csv_table t;
  if (lp_csv_table_read(&t, csv, 0, err))
    return err->code;
  static cell_map corr, mass, lk;
  cell_maps(&t, g.xs, g.nx, g.ys, g.ny, "reduced", "heavy_y_rms", &corr);
  cell_maps(&t, g.xs, g.nx, g.ys, g.ny, "massive", "massive_heavy_y_rms", &mass);
  cell_maps(&t, g.xs, g.nx, g.ys, g.ny, "links", "links_heavy_y_rms", &lk);
  int miss[256] = {0};
  static double conv[256];
  for (size_t k = 0; k < g.nx * g.ny; k++)
    miss[k] = !(fabs(lk.v[k]) <= CONVERGENCE_CHECK);
  rc = chain_convergence(o, &g, miss, segments, conv, err);
  if (rc == LP_OK)
    rc = write_map(o, &g, &corr, &mass, &lk, err);
  lp_atomic_file f;
  if (rc == LP_OK)
    rc = lp_atomic_open(&f, lp_path_join(path, sizeof path, o->out_dir, "massive_string.md"), err);
  if (rc == LP_OK) {
    FILE *md = f.fp;
    intro(md);
    cell_table(md, "### corrected", g.xs, g.nx, g.ys, g.ny, &corr, NULL);
    fprintf(md, "\n");
    cell_table(md, "### massive", g.xs, g.nx, g.ys, g.ny, &mass, NULL);
    fprintf(md, "\nThe lightest string at which the drops differ by more than 5%%, corrected:\n\n");
    first_above(md, g.xs, g.nx, g.ys, g.ny, &corr);
    fprintf(md, "\nmassive:\n\n");
    first_above(md, g.xs, g.nx, g.ys, g.ny, &mass);
    massive_bound(md, &g, &mass);
    links_section(md, &t, &g, &lk, conv, segments);
    failed_points(md, &t);
    rc = default_k_section(md, o, &g, err);
    if (rc == LP_OK)
      rc = offmap_section(md, o, segments, err);
    if (rc == LP_OK) {
      report_setup(md, o);
      light_bob_limit(md, o);
      rc = lp_atomic_commit(&f, err);
    } else {
      lp_atomic_abort(&f);
    }
  }
  if (rc == LP_OK)
    lp_cli_print_file(path);
  lp_csv_table_free(&t);
  return rc;
}
