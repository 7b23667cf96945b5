/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp paper: the report's table reproduced side by side.
 *
 * paper-code runs on the published script's setup (rod 0.0003 m, theta0 =
 * +pi/2), where it must reproduce the published simulation column; paper,
 * corrected and the multibody model run on the text's experiment (rod 0.003 m,
 * theta0 = -pi/2). Drops are given at the report's time spans and at each
 * model's predicted arrest (the first time the heavy bob stops). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "commands.h"
#include "csv_out.h"
#include "data_dir.h"
#include "plot.h"

enum {
  PUBLISHED,
  PC_SPAN,
  PC_ARREST,
  PAPER_SPAN,
  PAPER_ARREST,
  CORR_SPAN,
  CORR_ARREST,
  MB_ARREST,
  NCOLS
};
static const char *const col_names[NCOLS] = {
    "published",       "paper_code_at_span", "paper_code_at_arrest", "paper_at_span",
    "paper_at_arrest", "corrected_at_span",  "corrected_at_arrest",  "multibody_at_arrest"};

typedef struct row {
  double ratio, exp_mean, exp_unc, span;
  double drop[NCOLS];
  double arrest_time[NCOLS];
  char note[NCOLS][160];
  double min_free_length_pc; /* paper-code over the span */
  double time_matching_published;
} row;

static lp_reduced_workspace ws;

/* Runs one model; returns the drop at t_end (span) or at the arrest. */
static double drop_of(lp_model_kind kind, const lp_scenario *base, lp_preset preset, double ratio,
                      double t_end, int at_arrest, double *arrest_time, char *note, size_t nn,
                      lp_run_summary *sum_out) {
  lp_scenario sc = *base;
  sc.heavy_mass = ratio * sc.light_mass;
  sc.t_end = t_end;
  sc.reduced.preset = preset;
  sc.reduced.sw = base->reduced.sw;
  lp_reduced_resolve(&sc.reduced);
  lp_run_summary sum;
  lp_error err;
  lp_error_clear(&err);
  int rc = lp_run_model(kind, &ws, &sc, NULL, &sum, &err);
  if (sum_out)
    *sum_out = sum;
  *arrest_time = sum.arrested ? sum.arrest_time : NAN;
  if (rc != LP_OK) {
    snprintf(note, nn, "failed: %.140s", err.msg);
    return NAN;
  }
  if (!at_arrest)
    return sum.final_drop;
  if (!sum.arrested) {
    snprintf(note, nn, "no arrest within %.2g s (drop %.3f m there)", t_end, sum.final_drop);
    return NAN;
  }
  return sum.arrest_drop;
}

/* First time the paper-code drop reaches `target`, by the output grid. */
static double time_of_drop(const lp_scenario *script, double ratio, double target) {
  lp_scenario sc = *script;
  sc.heavy_mass = ratio * sc.light_mass;
  sc.t_end = 1.0;
  sc.output_dt = 1e-4;
  lp_traj tr;
  lp_run_summary sum;
  lp_error err;
  lp_error_clear(&err);
  double t = NAN;
  if (lp_run_model(LP_MODEL_REDUCED, &ws, &sc, &tr, &sum, &err) == LP_OK || tr.nrows > 1) {
    for (size_t r = 1; r < tr.nrows; r++) {
      double a = -lp_traj_at(&tr, r - 1, LP_COL_HEAVY_Y), b = -lp_traj_at(&tr, r, LP_COL_HEAVY_Y);
      if (a < target && b >= target) {
        double ta = lp_traj_at(&tr, r - 1, LP_COL_T), tb = lp_traj_at(&tr, r, LP_COL_T);
        t = ta + (tb - ta) * (target - a) / (b - a);
        break;
      }
    }
  }
  lp_traj_free(&tr);
  return t;
}

static double deviation(double model, double exp) { return 100.0 * (model - exp) / exp; }

static void fmt(char *buf, size_t n, double v, const char *f) {
  if (isfinite(v))
    snprintf(buf, n, f, v);
  else
    snprintf(buf, n, "n/a");
}

static int write_markdown(const char *path, const row *rows, size_t nrows, int with_mb,
                          const char *exp_desc, double horizon, lp_error *err) {
  lp_atomic_file f;
  if (lp_atomic_open(&f, path, err) != LP_OK)
    return err->code;
  FILE *o = f.fp;
  fprintf(o, "# The report's table, reproduced\n\n");
  fprintf(o, "Regenerate with `lp paper --out-dir results/paper` (from the repository root).\n\n");
  fprintf(o,
          "Final drop of the heavy bob, m. *paper-code* is the published script on its own setup "
          "(rod 0.0003 m, theta0 = +pi/2); *paper* (eqs. 6, 21, 22 as printed), *corrected* and "
          "the *multibody* chain run on the text's experiment (%s). \"@span\": at the report's "
          "time span; \"@arrest\": when the model's heavy bob first stops (searched up to %.2g s "
          "for the reduced models).\n\n",
          exp_desc, horizon);
  fprintf(
      o,
      "| M/m | experiment | published sim @span | paper-code @span | paper-code @arrest | "
      "paper @span | paper @arrest | corrected @span | corrected @arrest | multibody @arrest |\n");
  fprintf(o, "|---|---|---|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < nrows; i++) {
    const row *r = &rows[i];
    char c[NCOLS][32];
    for (int k = 0; k < NCOLS; k++)
      fmt(c[k], sizeof c[k], r->drop[k], "%.3f");
    if (!with_mb)
      snprintf(c[MB_ARREST], sizeof c[MB_ARREST], "not run");
    fprintf(o, "| %.2f | %.3f ± %.4f | %s (%.2f s) | %s | %s | %s | %s | %s | %s | %s |\n",
            r->ratio, r->exp_mean, r->exp_unc, c[PUBLISHED], r->span, c[PC_SPAN], c[PC_ARREST],
            c[PAPER_SPAN], c[PAPER_ARREST], c[CORR_SPAN], c[CORR_ARREST], c[MB_ARREST]);
  }
  fprintf(o,
          "\nArrest times, s:\n\n| M/m | paper @arrest | corrected @arrest | multibody @arrest |\n"
          "|---|---|---|---|\n");
  for (size_t i = 0; i < nrows; i++) {
    char a[3][32];
    fmt(a[0], sizeof a[0], rows[i].arrest_time[PAPER_ARREST], "%.3f");
    fmt(a[1], sizeof a[1], rows[i].arrest_time[CORR_ARREST], "%.3f");
    fmt(a[2], sizeof a[2], rows[i].arrest_time[MB_ARREST], "%.3f");
    fprintf(o, "| %.2f | %s | %s | %s |\n", rows[i].ratio, a[0], a[1], with_mb ? a[2] : "not run");
  }
  fprintf(o, "\n## Deviation from the experiment, %%\n\n"
             "| M/m | published sim | paper-code @span | paper @arrest | corrected @arrest | "
             "multibody @arrest |\n|---|---|---|---|---|---|\n");
  const int dev_cols[] = {PUBLISHED, PC_SPAN, PAPER_ARREST, CORR_ARREST, MB_ARREST};
  double sum_abs[5] = {0};
  int count[5] = {0};
  for (size_t i = 0; i < nrows; i++) {
    fprintf(o, "| %.2f |", rows[i].ratio);
    for (int k = 0; k < 5; k++) {
      double d = deviation(rows[i].drop[dev_cols[k]], rows[i].exp_mean);
      char b[32];
      fmt(b, sizeof b, d, "%+.1f");
      fprintf(o, " %s |", (k == 4 && !with_mb) ? "not run" : b);
      if (isfinite(d)) {
        sum_abs[k] += fabs(d);
        count[k]++;
      }
    }
    fprintf(o, "\n");
  }
  fprintf(o, "| mean \\|dev\\| |");
  for (int k = 0; k < 5; k++) {
    char b[32];
    fmt(b, sizeof b, count[k] ? sum_abs[k] / count[k] : NAN, "%.1f");
    fprintf(o, " %s |", (k == 4 && !with_mb) ? "not run" : b);
  }
  fprintf(o,
          "\n\nThe report quotes a 13%% mean difference between experiment and simulation; its "
          "own table's published column gives %.1f%%.\n",
          count[0] ? sum_abs[0] / count[0] : NAN);

  fprintf(o, "\n## Does the printed script reproduce the published column?\n\n"
             "| M/m | published | paper-code @span | deviation | reproduced (<= 0.5%%) | "
             "paper-code reaches the published drop at | min free length over the span |\n"
             "|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < nrows; i++) {
    const row *r = &rows[i];
    double d = deviation(r->drop[PC_SPAN], r->drop[PUBLISHED]);
    char t[32];
    fmt(t, sizeof t, r->time_matching_published, "%.4f s");
    fprintf(o, "| %.2f | %.3f | %.4f | %+.2f%% | %s | %s (table: %.2f s) | %.4f m |\n", r->ratio,
            r->drop[PUBLISHED], r->drop[PC_SPAN], d, fabs(d) <= 0.5 ? "yes" : "**no**", t, r->span,
            r->min_free_length_pc);
  }
  fprintf(o,
          "\nThe script's theta runs the wrong way from its theta0 = +pi/2: the wrap angle pi + "
          "theta shrinks and goes negative, e^{mu sigma} falls towards 0 and the heavy bob never "
          "stops (paper-code @arrest is n/a): the published values are where its heavy bob "
          "happens to be at the experiment's stop times. Where the free length passes within a "
          "centimetre of the rod the equations are close to their l = 0 singularity.\n");
  for (size_t i = 0; i < nrows; i++)
    for (int k = 0; k < NCOLS; k++)
      if (rows[i].note[k][0])
        fprintf(o, "\n- M/m %.2f, %s: %s", rows[i].ratio, col_names[k], rows[i].note[k]);
  fprintf(o, "\n");
  return lp_atomic_commit(&f, err);
}

static int write_csv(const char *path, const row *rows, size_t nrows, lp_error *err) {
  lp_csv_out c;
  if (lp_csv_out_open(&c, path, err) != LP_OK)
    return err->code;
  const char *head[] = {"mass_ratio", "experiment_mean", "experiment_uncertainty",
                        "published_time_span"};
  for (int k = 0; k < 4; k++)
    lp_csv_out_text(&c, head[k]);
  for (int k = 0; k < NCOLS; k++)
    lp_csv_out_text(&c, col_names[k]);
  for (int k = 1; k < NCOLS; k++) {
    char name[64];
    snprintf(name, sizeof name, "%s_deviation_pct", col_names[k]);
    lp_csv_out_text(&c, name);
  }
  lp_csv_out_text(&c, "paper_code_time_matching_published");
  lp_csv_out_end_row(&c);
  for (size_t i = 0; i < nrows; i++) {
    const row *r = &rows[i];
    lp_csv_out_number(&c, r->ratio);
    lp_csv_out_number(&c, r->exp_mean);
    lp_csv_out_number(&c, r->exp_unc);
    lp_csv_out_number(&c, r->span);
    for (int k = 0; k < NCOLS; k++)
      lp_csv_out_number(&c, r->drop[k]);
    for (int k = 1; k < NCOLS; k++)
      lp_csv_out_number(&c, deviation(r->drop[k], r->exp_mean));
    lp_csv_out_number(&c, r->time_matching_published);
    lp_csv_out_end_row(&c);
  }
  return lp_csv_out_close(&c, err);
}

/* The table's rows, each model at the report's time span and at its arrest. */
static void fill_rows(row *rows, const lp_traj *table, const lp_scenario *script,
                      const lp_scenario *experiment, int with_mb, double horizon) {
  for (size_t i = 0; i < table->nrows; i++) {
    row *r = &rows[i];
    r->ratio = lp_traj_at(table, i, (size_t)lp_traj_column(table, "mass_ratio"));
    r->exp_mean = lp_traj_at(table, i, (size_t)lp_traj_column(table, "experiment_mean"));
    r->exp_unc = lp_traj_at(table, i, (size_t)lp_traj_column(table, "experiment_uncertainty"));
    r->span = lp_traj_at(table, i, (size_t)lp_traj_column(table, "published_time_span"));
    r->drop[PUBLISHED] =
        lp_traj_at(table, i, (size_t)lp_traj_column(table, "published_simulation"));
    r->arrest_time[PUBLISHED] = NAN;
    lp_run_summary sum;
    r->drop[PC_SPAN] = drop_of(LP_MODEL_REDUCED, script, LP_PRESET_PAPER_CODE, r->ratio, r->span, 0,
                               &r->arrest_time[PC_SPAN], r->note[PC_SPAN], 160, &sum);
    r->min_free_length_pc = sum.min_free_length;
    r->drop[PC_ARREST] = drop_of(LP_MODEL_REDUCED, script, LP_PRESET_PAPER_CODE, r->ratio, horizon,
                                 1, &r->arrest_time[PC_ARREST], r->note[PC_ARREST], 160, NULL);
    static const struct {
      int column;
      lp_preset preset;
      int at_arrest;
    } runs[] = {{PAPER_SPAN, LP_PRESET_PAPER, 0},
                {PAPER_ARREST, LP_PRESET_PAPER, 1},
                {CORR_SPAN, LP_PRESET_CORRECTED, 0},
                {CORR_ARREST, LP_PRESET_CORRECTED, 1}};
    for (size_t k = 0; k < sizeof runs / sizeof runs[0]; k++) {
      int c = runs[k].column;
      r->drop[c] = drop_of(LP_MODEL_REDUCED, experiment, runs[k].preset, r->ratio,
                           runs[k].at_arrest ? horizon : r->span, runs[k].at_arrest,
                           &r->arrest_time[c], r->note[c], 160, NULL);
    }
    if (with_mb) {
      fprintf(stderr, "lp paper: multibody run M/m = %.2f ...\n", r->ratio);
      r->drop[MB_ARREST] =
          drop_of(LP_MODEL_MULTIBODY, experiment, experiment->reduced.preset, r->ratio,
                  experiment->t_end, 1, &r->arrest_time[MB_ARREST], r->note[MB_ARREST], 160, NULL);
    } else {
      r->drop[MB_ARREST] = NAN;
      r->arrest_time[MB_ARREST] = NAN;
    }
    r->time_matching_published = time_of_drop(script, r->ratio, r->drop[PUBLISHED]);
  }
}

/* Fig. 25 of the report: drop against mass ratio, models as curves. */
static int write_figure(const char *path, const row *rows, size_t n, const lp_scenario *experiment,
                        int with_mb, double horizon, lp_error *err) {
  enum { NCURVE = 73 };
  static double cx[NCURVE], cpaper[NCURVE], ccorr[NCURVE];
  for (int k = 0; k < NCURVE; k++) {
    double at, ratio = 4 + 36.0 * k / (NCURVE - 1);
    char note[160];
    cx[k] = ratio;
    cpaper[k] = drop_of(LP_MODEL_REDUCED, experiment, LP_PRESET_PAPER, ratio, horizon, 1, &at, note,
                        sizeof note, NULL);
    ccorr[k] = drop_of(LP_MODEL_REDUCED, experiment, LP_PRESET_CORRECTED, ratio, horizon, 1, &at,
                       note, sizeof note, NULL);
  }
  double *v = malloc(6 * (n + 1) * sizeof *v);
  if (!v)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  double *rx = v, *rexp = v + n + 1, *runc = v + 2 * (n + 1), *rpub = v + 3 * (n + 1),
         *rpc = v + 4 * (n + 1), *rmb = v + 5 * (n + 1);
  for (size_t i = 0; i < n; i++) {
    rx[i] = rows[i].ratio;
    rexp[i] = rows[i].exp_mean;
    runc[i] = rows[i].exp_unc;
    rpub[i] = rows[i].drop[PUBLISHED];
    rpc[i] = rows[i].drop[PC_SPAN];
    rmb[i] = rows[i].drop[MB_ARREST];
  }
  lp_series series[] = {
      {rx, rexp, runc, n, "experiment (mean, (max-min)/2)", LP_SERIES_ERRORBARS, 7},
      {rx, rpub, NULL, n, "published simulation", LP_SERIES_POINTS, 2},
      {rx, rpc, NULL, n, "paper-code @span (script setup)", LP_SERIES_POINTS, 5},
      {cx, cpaper, NULL, NCURVE, "paper @arrest (experiment)", LP_SERIES_DASHED, 1},
      {cx, ccorr, NULL, NCURVE, "corrected @arrest (experiment)", LP_SERIES_LINE, 3},
      {rx, rmb, NULL, with_mb ? n : 0, "multibody @arrest (experiment)", LP_SERIES_POINTS, 4},
  };
  lp_panel panel = {"Heavy bob drop against mass ratio (cf. the report's Fig. 25)",
                    "mass ratio M/m",
                    "drop (m)",
                    series,
                    6,
                    0,
                    0,
                    1,
                    0};
  int rc = lp_plot_write(path, &panel, 1, 1, 1100, 750, err);
  free(v);
  return rc;
}

int lp_cli_cmd_paper(void *opts, lp_error *err) {
  paper_opts *o = opts;
  const int with_mb = !o->no_multibody;
  const double horizon = 1.0;
  char table_path[4200];
  if (o->table)
    snprintf(table_path, sizeof table_path, "%s", o->table);
  else if (lp_data_path(table_path, sizeof table_path, "reference/paper_table.csv", err) != LP_OK)
    return err->code;
  o->req.runs_multibody = with_mb;
  lp_scenario experiment, script;
  char desc[512];
  if (lp_scenario_build(&o->req, LP_BASE_EXPERIMENT, &experiment, desc, sizeof desc, err))
    return err->code;
  lp_scenario_default_script(&script);
  lp_reduced_resolve(&script.reduced);
  const char *cols[] = {"mass_ratio", "experiment_mean", "experiment_uncertainty",
                        "published_simulation", "published_time_span"};
  lp_traj table;
  if (lp_table_read_csv(&table, table_path, cols, 5, "mass_ratio", err))
    return err->code;
  char path[4200];
  if (lp_make_dirs(o->out_dir, err) ||
      lp_output_probe(lp_path_join(path, sizeof path, o->out_dir, "paper_table.md"), err) ||
      lp_reduced_workspace_init(&ws, err)) {
    lp_traj_free(&table);
    return err->code;
  }
  size_t n = table.nrows;
  row *rows = calloc(n + 1, sizeof *rows);
  fill_rows(rows, &table, &script, &experiment, with_mb, horizon);
  int rc =
      write_markdown(lp_path_join(path, sizeof path, o->out_dir, "paper_table.md"), rows, n,
                     with_mb, "rod 0.003 m, theta0 = -pi/2, L = 0.5 m, mu = 0.257", horizon, err);
  if (rc == LP_OK)
    rc = write_csv(lp_path_join(path, sizeof path, o->out_dir, "paper_table.csv"), rows, n, err);
  if (rc == LP_OK)
    rc = write_figure(lp_path_join(path, sizeof path, o->out_dir, "paper_fig25.png"), rows, n,
                      &experiment, with_mb, horizon, err);
  if (rc == LP_OK) {
    lp_cli_print_file(lp_path_join(path, sizeof path, o->out_dir, "paper_table.md"));
    printf("\nwrote %s/paper_table.md, paper_table.csv, paper_fig25.png\n", o->out_dir);
  }
  free(rows);
  lp_traj_free(&table);
  lp_reduced_workspace_free(&ws);
  return rc;
}
