/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp study mass-ratio: the report's research question, the drop against
 * M/m from 4 to 40, both models on the experiment, with its four points. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "data_dir.h"
#include "plot.h"
#include "study.h"

int lp_study_mass_ratio(const study_opts *o, lp_error *err) {
  char reduced_csv[4200], both_csv[4200], path[4200];
  lp_path_join(reduced_csv, sizeof reduced_csv, o->out_dir, "reduced.csv");
  lp_path_join(both_csv, sizeof both_csv, o->out_dir, "both.csv");
  const char *reduced_vary[] = {"bobs.mass_ratio=4:40:73"};
  const char *both_vary[] = {"bobs.mass_ratio=4,7.88,8,12,12.92,16,18.16,20,24,28,29.03,32,36,40"};
  char table_path[4200];
  if (lp_data_path(table_path, sizeof table_path, "reference/paper_table.csv", err) != LP_OK)
    return err->code;
  lp_error sweep_err;
  lp_error_clear(&sweep_err);
  int rc = lp_study_sweep(o, reduced_csv, "corrected", LP_SWEEP_REDUCED, NULL, reduced_vary, 1,
                          &sweep_err);
  if (rc == LP_OK)
    rc = lp_study_sweep(o, both_csv, "corrected", LP_SWEEP_BOTH, NULL, both_vary, 1, &sweep_err);
  if (rc != LP_OK)
    return lp_fail(err, rc, "the mass-ratio sweeps failed: %s", sweep_err.msg);
  lp_csv_table red, both, table;
  if (lp_csv_table_read(&red, reduced_csv, 0, err) || lp_csv_table_read(&both, both_csv, 0, err) ||
      lp_csv_table_read(&table, table_path, 0, err))
    return err->code;
  double rx[128], ry[128], bx[32], br[32], bm[32], ex[8], ey[8], eu[8], px[8], py[8];
  size_t nr = 0, nb = 0, ne = 0;
  for (size_t r = 0; r < red.nrows && nr < 128; r++) {
    rx[nr] = lp_study_number(&red, r, "bobs.mass_ratio");
    ry[nr++] = lp_study_model_drop(&red, r, "reduced");
  }
  for (size_t r = 0; r < both.nrows && nb < 32; r++) {
    bx[nb] = lp_study_number(&both, r, "bobs.mass_ratio");
    br[nb] = lp_study_model_drop(&both, r, "reduced");
    bm[nb++] = strcmp(lp_study_text(&both, r, "multibody_status"), "failed") == 0
                   ? NAN
                   : lp_study_model_drop(&both, r, "multibody");
  }
  for (size_t r = 0; r < table.nrows && ne < 8; r++) {
    ex[ne] = lp_study_number(&table, r, "mass_ratio");
    ey[ne] = lp_study_number(&table, r, "experiment_mean");
    eu[ne] = lp_study_number(&table, r, "experiment_uncertainty");
    px[ne] = ex[ne];
    py[ne++] = lp_study_number(&table, r, "published_simulation");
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
              dm, lp_study_text(&both, r, "multibody_status"));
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
    lp_cli_print_file(path);
  lp_csv_table_free(&red);
  lp_csv_table_free(&both);
  lp_csv_table_free(&table);
  return rc;
}
