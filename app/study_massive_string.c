/* lp study massive-string: string mass from 0.01 m to 10 m (log) crossed
 * with M/m: where the report's rod-like string treatment (Ms/3 inertia, Ms/2
 * torque; preset corrected) and the massive preset part from the multibody
 * chain, and the no-light-bob limit the report claims its model covers. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "compare.h"
#include "plot.h"
#include "study.h"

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

static void cell_table(FILE *md, const char *title, const double *xs, size_t nx, const double *ys,
                       size_t ny, const cell_map *c) {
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
        fprintf(md, " %+.1f%% (%.0f) |", c->v[j * nx + i], 1e3 * c->rms[j * nx + i]);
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

int lp_study_massive_string(const study_opts *o, lp_error *err) {
  char csv[4200], path[4200];
  lp_path_join(csv, sizeof csv, o->out_dir, "sweep.csv");
  const char *vary[] = {"string.mass_ratio=0.01:10:7:log", "bobs.mass_ratio=5,10,20,40"};
  lp_error sweep_err;
  lp_error_clear(&sweep_err);
  int rc = lp_study_sweep(o, csv, "corrected", LP_SWEEP_BOTH, "massive", vary, 2, &sweep_err);
  if (rc != LP_OK)
    return lp_fail(err, rc, "the massive-string sweep failed: %s", sweep_err.msg);
  lp_csv_table t;
  if (lp_csv_table_read(&t, csv, 0, err))
    return err->code;
  double xs[16], ys[16];
  size_t nx = 0, ny = 0;
  for (size_t r = 0; r < t.nrows; r++) {
    double x = log10(lp_study_number(&t, r, "string.mass_ratio")),
           y = lp_study_number(&t, r, "bobs.mass_ratio");
    size_t i = 0, j = 0;
    while (i < nx && fabs(xs[i] - x) > 1e-9)
      i++;
    if (i == nx && nx < 16)
      xs[nx++] = x;
    while (j < ny && fabs(ys[j] - y) > 1e-9)
      j++;
    if (j == ny && ny < 16)
      ys[ny++] = y;
  }
  static cell_map corr, mass;
  cell_maps(&t, xs, nx, ys, ny, "reduced", "heavy_y_rms", &corr);
  cell_maps(&t, xs, nx, ys, ny, "massive", "massive_heavy_y_rms", &mass);
  /* The colour saturates at +-50%: the largest strings differ by over 1000%,
   * which would wash out the onset the map is for. */
  lp_heatmap h[2] = {
      {"corrected minus chain: drop, % of the chain's (colour saturates at 50%)",
       "string mass / light bob mass (log scale)", "mass ratio M/m", xs, ys, corr.v, nx, ny, 1,
       "%+.0f%%", 50},
      {"massive minus chain: drop, % of the chain's (colour saturates at 50%)",
       "string mass / light bob mass (log scale)", "mass ratio M/m", xs, ys, mass.v, nx, ny, 1,
       "%+.0f%%", 50},
  };
  rc = lp_plot_heatmaps(lp_path_join(path, sizeof path, o->out_dir, "massive_string.png"), h, 2,
                        1100, 1300, err);
  lp_atomic_file f;
  if (rc == LP_OK)
    rc = lp_atomic_open(&f, lp_path_join(path, sizeof path, o->out_dir, "massive_string.md"), err);
  if (rc == LP_OK) {
    FILE *md = f.fp;
    fprintf(md, "# The massive string\n\nRegenerate with `lp study massive-string` (from the "
                "repository root). The experiment's setup with the string's mass Ms from 0.01 m "
                "to 10 m (log; lambda = Ms / length follows) and M/m = 5, 10, 20, 40; the chain "
                "and two reduced presets: corrected (the report's rod-like string: Ms/3 inertia "
                "and Ms/2 torque in eq. 6, the wrapped part's inertia in eq. 21) and massive "
                "(the string's mass in the free side's inertia, weight and swing, the hanging "
                "side and the wrap; README, \"The massive string\"). `sweep.csv` holds every "
                "point (the massive preset's columns prefixed `massive_`); "
                "`massive_string.png` maps both presets' drop differences.\n\n");
    fprintf(md, "Reduced minus multibody drop (at arrest, else at the end), %% of the multibody "
                "drop; heavy_y RMS difference over the run in brackets (mm).\n\n");
    cell_table(md, "### corrected", xs, nx, ys, ny, &corr);
    fprintf(md, "\n");
    cell_table(md, "### massive", xs, nx, ys, ny, &mass);
    fprintf(md, "\nThe lightest string at which the drops differ by more than 5%%, corrected:\n\n");
    first_above(md, xs, nx, ys, ny, &corr);
    fprintf(md, "\nmassive:\n\n");
    first_above(md, xs, nx, ys, ny, &mass);
    /* The bound: 5% up to Ms/m = 3.16, 10% at 10. */
    size_t within = 0, total = 0;
    fprintf(md, "\nThe massive preset against its bound (5%% of the chain's drop up to Ms/m = "
                "3.16, 10%% at Ms/m = 10), the points it misses:\n\n");
    for (size_t j = 0; j < ny; j++)
      for (size_t i = 0; i < nx; i++) {
        double ms = pow(10, xs[i]), v = mass.v[j * nx + i];
        double bound = ms > 5 ? 10 : 5;
        total++;
        if (isfinite(v) && fabs(v) <= bound)
          within++;
        else
          fprintf(md, "- Ms/m = %.3g, M/m = %.0f: %+.1f%% (bound %.0f%%)\n", ms, ys[j], v, bound);
      }
    fprintf(md,
            "\n%zu of %zu points within the bound; README's \"The massive string\" says "
            "why the others are not (the chain's free string is not straight: "
            "`free_string.md`).\n",
            within, total);
    size_t failed = 0;
    for (size_t r = 0; r < t.nrows; r++)
      failed += strcmp(lp_study_text(&t, r, "multibody_status"), "failed") == 0 ||
                strcmp(lp_study_text(&t, r, "reduced_status"), "failed") == 0 ||
                strcmp(lp_study_text(&t, r, "massive_status"), "failed") == 0;
    if (failed) {
      fprintf(md, "\nFailed points (status and message in `sweep.csv`):\n\n");
      const char *models[3] = {"reduced", "massive", "multibody"};
      for (size_t r = 0; r < t.nrows; r++)
        for (int k = 0; k < 3; k++) {
          char st[64], msg[64];
          snprintf(st, sizeof st, "%s_status", models[k]);
          snprintf(msg, sizeof msg, "%s_message", models[k]);
          if (strcmp(lp_study_text(&t, r, st), "failed") == 0)
            fprintf(md, "- Ms/m %s, M/m %s: %s failed: %.160s\n",
                    lp_study_text(&t, r, "string.mass_ratio"),
                    lp_study_text(&t, r, "bobs.mass_ratio"), k == 0 ? "corrected" : models[k],
                    lp_study_text(&t, r, msg));
        }
    }
    report_setup(md, o);
    light_bob_limit(md, o);
    rc = lp_atomic_commit(&f, err);
  }
  if (rc == LP_OK)
    lp_cli_print_file(path);
  lp_csv_table_free(&t);
  return rc;
}
