/* lp study: the two sweep studies whose results are committed in results/.
 *
 *   mass-ratio      the report's research question: the drop against M/m from
 *                   4 to 40, both models on the experiment, with its four points.
 *   massive-string  string mass from 0.01 m to 10 m (log) crossed with M/m:
 *                   where the report's rod-like string treatment (Ms/3 inertia,
 *                   Ms/2 torque; preset corrected) and the massive preset part
 *                   from the multibody chain, and the no-light-bob limit the
 *                   report claims its model covers.
 *
 * Both run through lp sweep (journal, --resume, threads) and then draw and
 * summarise its output. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "cli_common.h"
#include "compare.h"
#include "csv_in.h"
#include "plot.h"
#include "run_model.h"

#ifndef LP_SOURCE_DIR
#define LP_SOURCE_DIR "."
#endif

typedef struct study_opts {
  const char *out_dir;
  const char *threads;
  int resume;
  int nsets;
  const char *sets[64];
} study_opts;

/* Runs lp sweep with the study's own arguments plus the user's --set. */
static int run_sweep(const study_opts *o, const char *out, const char *const *args, int nargs) {
  const char *argv[128];
  int argc = 0;
  argv[argc++] = "sweep";
  for (int i = 0; i < nargs; i++)
    argv[argc++] = args[i];
  for (int i = 0; i < o->nsets; i++) {
    argv[argc++] = "--set";
    argv[argc++] = o->sets[i];
  }
  if (o->threads) {
    argv[argc++] = "--threads";
    argv[argc++] = o->threads;
  }
  if (o->resume)
    argv[argc++] = "--resume";
  argv[argc++] = "--out";
  argv[argc++] = out;
  return lp_cmd_sweep(argc, (char **)argv);
}

static int column(const lp_csv_table *t, const char *name) {
  for (size_t c = 0; c < t->ncols; c++)
    if (strcmp(t->header[c], name) == 0)
      return (int)c;
  return -1;
}

static double cell_number(const lp_csv_table *t, size_t r, const char *name) {
  int c = column(t, name);
  if (c < 0)
    return NAN;
  const char *s = lp_csv_cell(t, r, (size_t)c);
  char *end;
  double v = strtod(s, &end);
  return end == s ? NAN : v;
}

static const char *cell_text(const lp_csv_table *t, size_t r, const char *name) {
  int c = column(t, name);
  return c < 0 ? "" : lp_csv_cell(t, r, (size_t)c);
}

/* The drop a model predicts: at its arrest, or at the end if it never stops. */
static double model_drop(const lp_csv_table *t, size_t r, const char *model) {
  char a[64], f[64];
  snprintf(a, sizeof a, "%s_arrest_drop", model);
  snprintf(f, sizeof f, "%s_final_drop", model);
  double d = cell_number(t, r, a);
  return isfinite(d) ? d : cell_number(t, r, f);
}

static void print_file(const char *path) {
  FILE *in = fopen(path, "r");
  char line[2048];
  while (in && fgets(line, sizeof line, in))
    fputs(line, stdout);
  if (in)
    fclose(in);
}

static int mass_ratio_study(const study_opts *o, lp_error *err) {
  char reduced_csv[4200], both_csv[4200], path[4200];
  lp_path_join(reduced_csv, sizeof reduced_csv, o->out_dir, "reduced.csv");
  lp_path_join(both_csv, sizeof both_csv, o->out_dir, "both.csv");
  const char *reduced_args[] = {"--preset", "corrected", "--vary", "bobs.mass_ratio=4:40:73"};
  const char *both_args[] = {
      "--model",   "both",   "--preset",
      "corrected", "--vary", "bobs.mass_ratio=4,7.88,8,12,12.92,16,18.16,20,24,28,29.03,32,36,40"};
  int rc = run_sweep(o, reduced_csv, reduced_args, 4);
  if (rc == LP_OK)
    rc = run_sweep(o, both_csv, both_args, 6);
  if (rc != LP_OK)
    return lp_fail(err, rc, "the mass-ratio sweeps failed (see above)");
  lp_csv_table red, both, table;
  if (lp_csv_table_read(&red, reduced_csv, 0, err) || lp_csv_table_read(&both, both_csv, 0, err) ||
      lp_csv_table_read(&table, LP_SOURCE_DIR "/reference/paper_table.csv", 0, err))
    return err->code;
  double rx[128], ry[128], bx[32], br[32], bm[32], ex[8], ey[8], eu[8], px[8], py[8];
  size_t nr = 0, nb = 0, ne = 0;
  for (size_t r = 0; r < red.nrows && nr < 128; r++) {
    rx[nr] = cell_number(&red, r, "bobs.mass_ratio");
    ry[nr++] = model_drop(&red, r, "reduced");
  }
  for (size_t r = 0; r < both.nrows && nb < 32; r++) {
    bx[nb] = cell_number(&both, r, "bobs.mass_ratio");
    br[nb] = model_drop(&both, r, "reduced");
    bm[nb++] = strcmp(cell_text(&both, r, "multibody_status"), "failed") == 0
                   ? NAN
                   : model_drop(&both, r, "multibody");
  }
  for (size_t r = 0; r < table.nrows && ne < 8; r++) {
    ex[ne] = cell_number(&table, r, "mass_ratio");
    ey[ne] = cell_number(&table, r, "experiment_mean");
    eu[ne] = cell_number(&table, r, "experiment_uncertainty");
    px[ne] = ex[ne];
    py[ne++] = cell_number(&table, r, "published_simulation");
  }
  lp_series series[] = {
      {ex, ey, eu, ne, "experiment (report's table)", LP_SERIES_ERRORBARS, 7},
      {px, py, NULL, ne, "published simulation", LP_SERIES_POINTS, 2},
      {rx, ry, NULL, nr, "reduced, corrected", LP_SERIES_LINE, 3},
      {bx, bm, NULL, nb, "multibody chain", LP_SERIES_POINTS, 4},
  };
  lp_panel panel = {"Drop at arrest against mass ratio (the report's experiment)",
                    "mass ratio M/m",
                    "drop (m)",
                    series,
                    4,
                    0,
                    0,
                    1,
                    0};
  rc = lp_plot_write(lp_path_join(path, sizeof path, o->out_dir, "mass_ratio.png"), &panel, 1, 1,
                     1100, 750, err);
  lp_atomic_file f;
  if (rc == LP_OK)
    rc = lp_atomic_open(&f, lp_path_join(path, sizeof path, o->out_dir, "mass_ratio.md"), err);
  if (rc == LP_OK) {
    FILE *md = f.fp;
    fprintf(md, "# Drop against mass ratio\n\nRegenerate with `lp study mass-ratio` (from the "
                "repository root). The report's experiment (rod 0.003 m, theta0 = -pi/2, L = 0.5 "
                "m, mu = 0.257), the drop at the heavy bob's arrest (the final drop where a model "
                "does not stop). `reduced.csv` holds the reduced model at 73 mass ratios, "
                "`both.csv` both models at 14 (the experiment's four among them); "
                "`mass_ratio.png` draws them with the experiment.\n\n"
                "| M/m | experiment (m) | reduced, corrected (m) | multibody (m) | multibody - "
                "reduced (m) | reduced vs experiment | multibody vs experiment | multibody "
                "status |\n|---|---|---|---|---|---|---|---|\n");
    double sum_r = 0, sum_m = 0;
    int count_r = 0, count_m = 0;
    for (size_t r = 0; r < nb; r++) {
      double e = NAN;
      for (size_t k = 0; k < ne; k++)
        if (fabs(ex[k] - bx[r]) < 1e-9)
          e = ey[k];
      char es[32] = "", dr[32] = "", dm[32] = "", ms[32] = "n/a";
      if (isfinite(e)) {
        snprintf(es, sizeof es, "%.3f", e);
        snprintf(dr, sizeof dr, "%+.1f%%", 100 * (br[r] / e - 1));
        sum_r += fabs(br[r] / e - 1);
        count_r++;
        if (isfinite(bm[r])) {
          snprintf(dm, sizeof dm, "%+.1f%%", 100 * (bm[r] / e - 1));
          sum_m += fabs(bm[r] / e - 1);
          count_m++;
        }
      }
      if (isfinite(bm[r]))
        snprintf(ms, sizeof ms, "%.4f", bm[r]);
      char diff[32] = "";
      if (isfinite(bm[r]))
        snprintf(diff, sizeof diff, "%+.4f", bm[r] - br[r]);
      fprintf(md, "| %.2f | %s | %.4f | %s | %s | %s | %s | %s |\n", bx[r], es, br[r], ms, diff, dr,
              dm, cell_text(&both, r, "multibody_status"));
    }
    if (count_r)
      fprintf(md,
              "\nMean |deviation| from the experiment over its four mass ratios: reduced %.1f%%%s",
              100 * sum_r / count_r, count_m ? "" : ".\n");
    if (count_m)
      fprintf(md, ", multibody %.1f%%.\n", 100 * sum_m / count_m);
    rc = lp_atomic_commit(&f, err);
  }
  if (rc == LP_OK)
    print_file(path);
  lp_csv_table_free(&red);
  lp_csv_table_free(&both);
  lp_csv_table_free(&table);
  return rc;
}

/* One run of the no-light-bob limit: the experiment with the string's own
 * mass, bob masses and t_end as given, then the user's --set. */
static int limit_run(const study_opts *o, int multibody, const char *preset, const char *m,
                     const char *t_end, lp_reduced_workspace *ws, lp_traj *tr, lp_run_summary *sum,
                     lp_error *err) {
  static lp_scenario_builder b;
  lp_builder_init(&b, LP_BASE_EXPERIMENT);
  b.for_multibody = multibody;
  lp_key_origin origin = {NULL, 0, 1};
  lp_error_clear(err);
  lp_summary_init(sum, multibody ? "multibody" : "reduced");
  int rc = lp_builder_set_value(&b, "reduced", "preset", preset, origin, err);
  if (rc == LP_OK)
    rc = lp_builder_set_value(&b, "bobs", "m", m, origin, err);
  if (rc == LP_OK)
    rc = lp_builder_set_value(&b, "run", "t_end", t_end, origin, err);
  for (int i = 0; i < o->nsets && rc == LP_OK; i++)
    rc = lp_builder_set(&b, o->sets[i], i + 1, err);
  lp_scenario sc;
  if (rc == LP_OK)
    rc = lp_builder_finish(&b, &sc, err);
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
  for (size_t k = 0; k < sizeof ratios / sizeof ratios[0]; k++) {
    double d[2] = {NAN, NAN};
    for (int p = 0; p < 2; p++) {
      static lp_scenario_builder b;
      lp_builder_init(&b, LP_BASE_EXPERIMENT);
      lp_key_origin origin = {NULL, 0, 1};
      char M[64];
      snprintf(M, sizeof M, "%.17g", ratios[k] * b.sc.light_mass);
      lp_error_clear(&err);
      int rc =
          lp_builder_set_value(&b, "reduced", "preset", p ? "massive" : "corrected", origin, &err);
      if (rc == LP_OK)
        rc = lp_builder_set_value(&b, "bobs", "M", M, origin, &err);
      for (int i = 0; i < o->nsets && rc == LP_OK; i++)
        rc = lp_builder_set(&b, o->sets[i], i + 1, &err);
      lp_scenario sc;
      lp_run_summary sum;
      if (rc == LP_OK)
        rc = lp_builder_finish(&b, &sc, &err);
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
    double x = log10(cell_number(t, r, "string.mass_ratio")),
           y = cell_number(t, r, "bobs.mass_ratio");
    size_t i = 0, j = 0;
    while (i < nx && fabs(xs[i] - x) > 1e-9)
      i++;
    while (j < ny && fabs(ys[j] - y) > 1e-9)
      j++;
    double dr = model_drop(t, r, prefix), dm = model_drop(t, r, "multibody");
    int ok = strcmp(cell_text(t, r, "multibody_status"), "failed") != 0 &&
             strcmp(cell_text(t, r, status), "failed") != 0;
    if (i < nx && j < ny && ok && isfinite(dr) && isfinite(dm) && dm != 0) {
      out->v[j * nx + i] = 100 * (dr - dm) / dm;
      out->rms[j * nx + i] = cell_number(t, r, rms_column);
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

static int massive_string_study(const study_opts *o, lp_error *err) {
  char csv[4200], path[4200];
  lp_path_join(csv, sizeof csv, o->out_dir, "sweep.csv");
  const char *args[] = {"--model",       "both",
                        "--preset",      "corrected",
                        "--also-preset", "massive",
                        "--vary",        "string.mass_ratio=0.01:10:7:log",
                        "--vary",        "bobs.mass_ratio=5,10,20,40"};
  int rc = run_sweep(o, csv, args, 10);
  if (rc != LP_OK)
    return lp_fail(err, rc, "the massive-string sweep failed (see above)");
  lp_csv_table t;
  if (lp_csv_table_read(&t, csv, 0, err))
    return err->code;
  double xs[16], ys[16];
  size_t nx = 0, ny = 0;
  for (size_t r = 0; r < t.nrows; r++) {
    double x = log10(cell_number(&t, r, "string.mass_ratio")),
           y = cell_number(&t, r, "bobs.mass_ratio");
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
      failed += strcmp(cell_text(&t, r, "multibody_status"), "failed") == 0 ||
                strcmp(cell_text(&t, r, "reduced_status"), "failed") == 0 ||
                strcmp(cell_text(&t, r, "massive_status"), "failed") == 0;
    if (failed) {
      fprintf(md, "\nFailed points (status and message in `sweep.csv`):\n\n");
      const char *models[3] = {"reduced", "massive", "multibody"};
      for (size_t r = 0; r < t.nrows; r++)
        for (int k = 0; k < 3; k++) {
          char st[64], msg[64];
          snprintf(st, sizeof st, "%s_status", models[k]);
          snprintf(msg, sizeof msg, "%s_message", models[k]);
          if (strcmp(cell_text(&t, r, st), "failed") == 0)
            fprintf(md, "- Ms/m %s, M/m %s: %s failed: %.160s\n",
                    cell_text(&t, r, "string.mass_ratio"), cell_text(&t, r, "bobs.mass_ratio"),
                    k == 0 ? "corrected" : models[k], cell_text(&t, r, msg));
        }
    }
    report_setup(md, o);
    light_bob_limit(md, o);
    rc = lp_atomic_commit(&f, err);
  }
  if (rc == LP_OK)
    print_file(path);
  lp_csv_table_free(&t);
  return rc;
}

int lp_cmd_study(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "experiment") == 0)
    return lp_study_experiment(argc, argv);
  lp_error err;
  lp_error_clear(&err);
  static study_opts o;
  const char *name = NULL;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--resume") == 0) {
      o.resume = 1;
    } else if (strcmp(a, "--out-dir") == 0 || strcmp(a, "--threads") == 0 ||
               strcmp(a, "--set") == 0) {
      const char *v = lp_cli_value(argc, argv, &i, &err);
      if (!v)
        return lp_cli_report(&err);
      if (a[2] == 'o')
        o.out_dir = v;
      else if (a[2] == 't')
        o.threads = v;
      else if (o.nsets < 64)
        o.sets[o.nsets++] = v;
    } else if (!name && a[0] != '-') {
      name = a;
    } else {
      lp_fail(&err, LP_BAD_INPUT, "lp study: unknown option '%s'", a);
      return lp_cli_report(&err);
    }
  }
  int which = !name                                 ? -1
              : strcmp(name, "mass-ratio") == 0     ? 0
              : strcmp(name, "massive-string") == 0 ? 1
                                                    : -1;
  if (which < 0) {
    lp_fail(&err, LP_BAD_INPUT,
            "usage: lp study mass-ratio|massive-string|experiment [--out-dir DIR] "
            "[--threads N] [--set section.key=value]... [--resume]");
    return lp_cli_report(&err);
  }
  if (!o.out_dir)
    o.out_dir = which == 0 ? "results/sweeps/mass_ratio" : "results/sweeps/massive_string";
  char probe[4200];
  if (lp_make_dirs(o.out_dir, &err) == LP_OK &&
      lp_output_probe(lp_path_join(probe, sizeof probe, o.out_dir,
                                   which == 0 ? "mass_ratio.md" : "massive_string.md"),
                      &err) == LP_OK)
    (which == 0 ? mass_ratio_study : massive_string_study)(&o, &err);
  return lp_cli_report(&err);
}
