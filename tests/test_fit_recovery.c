/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp fit recovers known parameters from synthetic noisy data: each model
 * makes data at known parameter values, Gaussian noise of a known sigma is
 * added (GSL's generator, one seed per dataset), the data go to a file in
 * one of the three formats lp fit reads, and the fit starts away from the
 * truth. Asserted, over SEEDS datasets:
 *   - the first dataset's fit has the true values within 3 standard errors;
 *   - the fitted values scatter about the truth without bias (the mean
 *     within 3 standard errors of the mean);
 *   - their spread (sample standard deviation) agrees with the standard
 *     error the fit reports within 30%: the reported uncertainty is right.
 * Usage: test_fit_recovery CASE [SEEDS]
 *   reduced_trajectory   trajectory CSV with _sigma columns, rod.mu and release.free_length
 *   reduced_tracker      Tracker #multi: export at 30 frames/s, tabs, no sigma (estimated
 *                        from the residuals), rod.mu and the unknown release time data.t0
 *   reduced_drop_table   the report's four mass ratios, six trials each, sigma column,
 *                        rod.mu and release.free_length
 *   multibody_trajectory the chain (34 segments, a 0.2 m string), heavy_y and the light
 *                        bob's path, rod.mu by central differences
 *   multibody_drop_table the chain, M/m 3 and 5.5, three trials each, rod.mu */
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <string.h>
#include <unistd.h>

#include "fit.h"
#include "test_util.h"

#define MAXP 4

typedef struct fit_case {
  const char *name;
  lp_model_kind model;
  int np;
  const char *free[MAXP];
  double truth[MAXP], start[MAXP];
  double sigma; /* of the noise, m */
} fit_case;

static lp_scenario base_scenario(const fit_case *fc) {
  lp_scenario sc;
  if (fc->model == LP_MODEL_MULTIBODY)
    /* a short string (0.2 m, 34 segments of 5.9 mm) on a thick rod (12 mm: a wrapped segment
     * turns by 28 degrees), which the chain runs in 0.3 s */
    test_scenario(&sc, LP_BASE_EXPERIMENT, 8, "rod.radius=0.012", "string.length=0.2",
                  "string.mass=1.2e-4", "string.linear_density=6e-4", "release.free_length=0.12",
                  "multibody.segments=34", "multibody.dt=1e-4", "run.t_end=0.18");
  else
    test_scenario(&sc, LP_BASE_EXPERIMENT, 0);
  return sc;
}

/* The scenario with the case's parameters at the given values. */
static void set_params(const fit_case *fc, lp_scenario *sc, const double *v) {
  for (int j = 0; j < fc->np; j++) {
    lp_fit_param p;
    lp_error e;
    lp_error_clear(&e);
    char spec[128];
    snprintf(spec, sizeof spec, "%s=0:1", fc->free[j]);
    lp_fit_param_parse(spec, &p, &e);
    if (p.key)
      lp_key_set_number(sc, p.key, v[j]);
  }
}

static void run_truth(const fit_case *fc, lp_scenario *sc, lp_traj *tr, lp_run_summary *sum) {
  lp_reduced_workspace ws;
  lp_error err;
  lp_error_clear(&err);
  lp_reduced_workspace_init(&ws, &err);
  if (lp_run_model(fc->model, &ws, sc, tr, sum, &err) != LP_OK) {
    fprintf(stderr, "truth run failed: %s\n", err.msg);
    exit(2);
  }
  lp_reduced_workspace_free(&ws);
}

static const double ratios[4] = {7.88, 12.92, 18.16, 29.03};
static const double ratios_chain[2] = {3, 5.5}; /* the short string winds up past 7 */

/* Writes dataset `seed` of the case to path. */
static void write_data(const fit_case *fc, unsigned long seed, const char *path) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 1000 + seed);
  FILE *f = fopen(path, "w");
  lp_scenario sc = base_scenario(fc);
  set_params(fc, &sc, fc->truth);
  const double s = fc->sigma;
  if (strstr(fc->name, "drop_table")) {
    int nrows = fc->model == LP_MODEL_MULTIBODY ? 2 : 4,
        ntr = fc->model == LP_MODEL_MULTIBODY ? 3 : 6;
    fprintf(f, "mass_ratio");
    for (int k = 0; k < ntr; k++)
      fprintf(f, ",trial_%d", k + 1);
    fprintf(f, ",sigma,note\n");
    for (int r = 0; r < nrows; r++) {
      lp_scenario row = sc;
      const double ratio = fc->model == LP_MODEL_MULTIBODY ? ratios_chain[r] : ratios[r];
      row.heavy_mass = ratio * row.light_mass;
      lp_run_summary sum;
      run_truth(fc, &row, NULL, &sum);
      fprintf(f, "%.4f", ratio);
      for (int k = 0; k < ntr; k++)
        fprintf(f, ",%.6f", sum.arrest_drop + gsl_ran_gaussian(rng, s));
      fprintf(f, ",%.6g,synthetic\n", s);
    }
  } else {
    lp_traj tr = {0};
    lp_run_summary sum;
    lp_scenario fine = sc;
    fine.output_dt = 0.001;
    run_truth(fc, &fine, &tr, &sum);
    if (strstr(fc->name, "tracker")) {
      /* Tracker's #multi: layout, tabs: the light bob's x, y and the heavy
       * bob's y in the rod frame, every 1/30 s of a video whose release is
       * at t0 = truth[1]; frames before release show the bobs at rest. */
      double t0 = fc->truth[1], y_release = -lp_release_heavy_length(&sc);
      fprintf(f, "#multi:\n\tlight bob\t\theavy bob\t\t\nt\tx\ty\tx\ty\t\n");
      for (int k = 0;; k++) {
        double t = k / 30.0, tm = t - t0;
        if (tm > sc.t_end - 0.01)
          break;
        /* the model at the frame's time: rows every 1 ms, linear between */
        double w = tm <= 0 ? 0 : tm / 0.001 - floor(tm / 0.001);
        size_t r0 = tm <= 0 ? 0 : (size_t)floor(tm / 0.001);
        double v[3];
        const int cols[3] = {LP_COL_LIGHT_X, LP_COL_LIGHT_Y, LP_COL_HEAVY_Y};
        for (int q = 0; q < 3; q++) {
          double a = lp_traj_at(&tr, r0, (size_t)cols[q]);
          double b = lp_traj_at(&tr, r0 + 1 < tr.nrows ? r0 + 1 : r0, (size_t)cols[q]);
          v[q] = a + w * (b - a) + gsl_ran_gaussian(rng, s);
        }
        fprintf(f, "%.6E\t%.6E\t%.6E\t%.6E\t%.6E\n", t, v[0], v[1], -sc.rod_radius,
                v[2] + y_release);
      }
    } else {
      fprintf(f, "t,heavy_y,heavy_y_sigma,light_x,light_x_sigma,light_y,light_y_sigma\n");
      size_t stride = fc->model == LP_MODEL_MULTIBODY ? 2 : 10;
      for (size_t r = 0; r < tr.nrows; r += stride)
        fprintf(f, "%.6f,%.6f,%g,%.6f,%g,%.6f,%g\n", lp_traj_at(&tr, r, LP_COL_T),
                lp_traj_at(&tr, r, LP_COL_HEAVY_Y) + gsl_ran_gaussian(rng, s), s,
                lp_traj_at(&tr, r, LP_COL_LIGHT_X) + gsl_ran_gaussian(rng, s), s,
                lp_traj_at(&tr, r, LP_COL_LIGHT_Y) + gsl_ran_gaussian(rng, s), s);
    }
    lp_traj_free(&tr);
  }
  fclose(f);
  gsl_rng_free(rng);
}

static int fit_once(const fit_case *fc, const char *path, double *value, double *error) {
  static lp_dataset ds;
  static lp_fit_model fm;
  memset(&ds, 0, sizeof ds);
  memset(&fm, 0, sizeof fm);
  lp_data_options opt;
  memset(&opt, 0, sizeof opt);
  opt.reading = LP_MEASURE_DROP;
  lp_error err;
  lp_error_clear(&err);
  if (lp_data_read(&ds, path, &opt, &err) != LP_OK) {
    fprintf(stderr, "reading %s: %s\n", path, err.msg);
    exit(2);
  }
  fm.model = fc->model;
  fm.jac = LP_JAC_SENSITIVITIES;
  fm.base = base_scenario(fc);
  set_params(fc, &fm.base, fc->start);
  fm.data = &ds;
  fm.np = fc->np;
  for (int j = 0; j < fc->np; j++) {
    static const char *const range[] = {"rod.mu=0.1:0.5", "release.free_length=0.3:0.6",
                                        "data.t0=0:0.1"};
    for (size_t r = 0; r < 3; r++)
      if (strncmp(range[r], fc->free[j], strlen(fc->free[j])) == 0)
        lp_fit_param_parse(range[r], &fm.par[j], &err);
  }
  if (lp_fit_model_prepare(&fm, &err) != LP_OK) {
    fprintf(stderr, "prepare: %s\n", err.msg);
    exit(2);
  }
  lp_fit_options o;
  lp_fit_options_default(&o, fc->model);
  o.starts = fc->model == LP_MODEL_MULTIBODY ? 1 : 2; /* the recovery is under test, not the
                                                          global search */
  static lp_fit_result res;
  int rc = lp_fit_run(&fm, fc->start, &o, &res, &err);
  if (rc != LP_OK) {
    fprintf(stderr, "fit: %s\n", err.msg);
    exit(2);
  }
  for (int j = 0; j < fc->np; j++) {
    value[j] = res.value[j];
    error[j] = res.error[j];
  }
  int ok = res.converged;
  printf("    %s chi2/dof %.3f (%s), %ld runs, %.2f s\n",
         res.converged ? "converged" : "NOT converged", res.chi2 / res.dof,
         res.sigma_estimated ? "sigma from the residuals" : "sigma given", fm.runs,
         res.wall_seconds);
  lp_fit_result_free(&res);
  lp_fit_model_free(&fm);
  lp_dataset_free(&ds);
  return ok;
}

int main(int argc, char **argv) {
  static const fit_case cases[] = {
      {"reduced_trajectory",
       LP_MODEL_REDUCED,
       2,
       {"rod.mu", "release.free_length"},
       {0.3, 0.45},
       {0.257, 0.5},
       0.002},
      {"reduced_tracker",
       LP_MODEL_REDUCED,
       2,
       {"rod.mu", "data.t0"},
       {0.3, 0.0437},
       {0.257, 0.02},
       0.003},
      {"reduced_drop_table",
       LP_MODEL_REDUCED,
       2,
       {"rod.mu", "release.free_length"},
       {0.3, 0.45},
       {0.257, 0.5},
       0.006},
      {"multibody_trajectory", LP_MODEL_MULTIBODY, 1, {"rod.mu"}, {0.3}, {0.27}, 0.003},
      {"multibody_drop_table", LP_MODEL_MULTIBODY, 1, {"rod.mu"}, {0.3}, {0.27}, 0.002},
  };
  const fit_case *fc = NULL;
  for (size_t i = 0; argc > 1 && i < sizeof cases / sizeof *cases; i++)
    if (strcmp(argv[1], cases[i].name) == 0)
      fc = &cases[i];
  if (!fc) {
    fprintf(stderr, "usage: test_fit_recovery CASE [SEEDS]\n");
    return 2;
  }
  int seeds = argc > 2 ? atoi(argv[2]) : 20;
  char dir[] = "/tmp/lp_fit_recoveryXXXXXX";
  if (!mkdtemp(dir))
    return 2;
  char path[256];
  snprintf(path, sizeof path, "%s/data.%s", dir, strstr(fc->name, "tracker") ? "txt" : "csv");
  double v[64][MAXP], e[64][MAXP];
  int conv = 0;
  for (int s = 0; s < seeds && s < 64; s++) {
    write_data(fc, (unsigned long)s, path);
    printf("  dataset %d:", s);
    conv += fit_once(fc, path, v[s], e[s]);
    for (int j = 0; j < fc->np; j++)
      printf("      %s = %.6g +- %.3g (truth %.6g, %+.2f standard errors)\n", fc->free[j], v[s][j],
             e[s][j], fc->truth[j], (v[s][j] - fc->truth[j]) / e[s][j]);
  }
  unlink(path);
  rmdir(dir);
  EXPECT(conv == seeds, "%d of %d fits converged", conv, seeds);
  for (int j = 0; j < fc->np; j++) {
    char what[160];
    snprintf(what, sizeof what, "%s: dataset 0 within 3 standard errors", fc->free[j]);
    EXPECT_NEAR(v[0][j], fc->truth[j], 3 * e[0][j], what);
    double mean = 0, err_mean = 0, ss = 0;
    for (int s = 0; s < seeds; s++) {
      mean += v[s][j] / seeds;
      err_mean += e[s][j] / seeds;
    }
    for (int s = 0; s < seeds; s++)
      ss += (v[s][j] - mean) * (v[s][j] - mean);
    double spread = sqrt(ss / (seeds - 1));
    snprintf(what, sizeof what, "%s: mean of %d fits about the truth", fc->free[j], seeds);
    EXPECT_NEAR(mean, fc->truth[j], 3 * err_mean / sqrt(seeds), what);
    snprintf(what, sizeof what, "%s: spread of %d fits / reported error", fc->free[j], seeds);
    EXPECT_REL(spread, err_mean, 0.30, what);
  }
  return test_finish(fc->name);
}
