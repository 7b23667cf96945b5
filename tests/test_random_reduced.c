/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Randomized reduced-model runs across and beyond the valid ranges: masses
 * over four decades (and some zero or negative), mu 0..1.5 (and negative), rod
 * radius 1e-5..1e-2 m (and zero), theta0 over and past the full circle, t_end
 * up to 5 s, every preset and method. Each run must end with code 0 and finite
 * output that keeps the model's string geometry, or code 2/3 with a message:
 * never a crash, a hang (each run's CPU time is bounded), or a NaN.
 *   test_random_reduced [runs] [seed]   prints a tally the reliability report reads */
#include <string.h>

#include "reduced_model.h"
#include "test_random.h"
#include "test_util.h"

/* String length from the output columns: free part + wound part - (heavy
 * side's growth) must stay what it was at release (drape geometry), or eq. 22's
 * L (paper geometry). */
static double geometry_residual(const lp_scenario *sc, const lp_traj *tr, size_t r) {
  double l = lp_traj_at(tr, r, LP_COL_FREE_LENGTH), dy = lp_traj_at(tr, r, LP_COL_HEAVY_Y);
  double wrap = lp_traj_at(tr, r, LP_COL_WRAP_ANGLE);
  double length, want;
  if (sc->reduced.sw.wrap_geometry == LP_GEOMETRY_DRAPE) {
    length = l + sc->rod_radius * wrap - dy;
    want = sc->free_length + sc->rod_radius * (M_PI + sc->theta0);
  } else {
    double pi_l = sc->reduced.sw.exact_pi ? M_PI : 3.14159;
    length = l + sc->rod_radius * (wrap - M_PI + pi_l) - (dy + sc->y0);
    want = sc->free_length;
  }
  return fabs(length - want) / fmax(1e-3, want);
}

static int run_reduced(void *ws, const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum,
                       lp_error *err) {
  lp_reduced_traj_init(tr, err);
  return lp_reduced_run(ws, sc, tr, sum, err);
}

int main(int argc, char **argv) {
  int runs = argc > 1 ? atoi(argv[1]) : 2000;
  rng_state = argc > 2 ? strtoull(argv[2], NULL, 10) : 20261212ULL;
  static const char *presets[] = {"paper-code", "paper", "corrected"};
  static const char *methods[] = {"cvode", "cvode-bdf", "arkode-dp"};
  lp_reduced_workspace ws;
  lp_error err;
  lp_error_clear(&err);
  if (lp_reduced_workspace_init(&ws, &err))
    return 1;
  int n_ok = 0, n_bad_input = 0, n_failed = 0, n_wound = 0, n_arrested = 0;
  double worst_cpu = 0, worst_geometry = 0;
  for (int k = 0; k < runs; k++) {
    char s[16][RANDOM_SET_LEN];
    int n = 0;
    snprintf(s[n++], RANDOM_SET_LEN, "bobs.m=%.9g",
             chance(0.02) ? -decades(-4, 0) : decades(-4, 0));
    snprintf(s[n++], RANDOM_SET_LEN, "bobs.M=%.9g", chance(0.02) ? 0.0 : decades(-4, 0));
    double ms = chance(0.05) ? 0.0 : decades(-6, -1);
    snprintf(s[n++], RANDOM_SET_LEN, "string.mass=%.9g", chance(0.01) ? -ms : ms);
    snprintf(s[n++], RANDOM_SET_LEN, "string.linear_density=%.9g", ms / 0.67);
    double mu = chance(0.02) ? -0.1 : between(0, 1.5);
    snprintf(s[n++], RANDOM_SET_LEN, "rod.mu=%.9g", mu);
    snprintf(s[n++], RANDOM_SET_LEN, "rod.mu_static=%.9g", fabs(mu) * between(1, 1.3));
    snprintf(s[n++], RANDOM_SET_LEN, "rod.radius=%.9g", chance(0.02) ? 0.0 : decades(-5, -2));
    snprintf(s[n++], RANDOM_SET_LEN, "release.theta0=%.9g",
             chance(0.8) ? between(-M_PI, M_PI) : between(-2 * M_PI, 3 * M_PI));
    snprintf(s[n++], RANDOM_SET_LEN, "release.theta_dot0=%.9g",
             chance(0.7) ? 0.0 : between(-20, 20));
    snprintf(s[n++], RANDOM_SET_LEN, "release.free_length=%.9g",
             chance(0.03) ? 0.9 : between(0.05, 0.6));
    double t_end = between(0.01, 5);
    snprintf(s[n++], RANDOM_SET_LEN, "run.t_end=%.9g", t_end);
    snprintf(s[n++], RANDOM_SET_LEN, "run.output_dt=%.9g", t_end / 200);
    snprintf(s[n++], RANDOM_SET_LEN, "reduced.preset=%s", presets[(int)(3 * uniform()) % 3]);
    snprintf(s[n++], RANDOM_SET_LEN, "reduced.method=%s", methods[(int)(3 * uniform()) % 3]);
    snprintf(s[n++], RANDOM_SET_LEN, "reduced.max_steps=2000");
    random_run run;
    if (!random_run_one(&run, s, n, 0, k, run_reduced, &ws)) {
      n_bad_input++;
      continue;
    }
    worst_cpu = fmax(worst_cpu, run.cpu);
    EXPECT(run.cpu < 5.0, "run %d took %.2f s of CPU time (%s %s)", k, run.cpu, s[12], s[13]);
    if (run.rc == 0) {
      n_ok++;
      n_wound += run.sum.wound;
      n_arrested += run.sum.arrested;
      EXPECT(run.tr.nrows >= 1 && isfinite(run.sum.final_drop) && isfinite(run.sum.max_wrap),
             "run %d: finite summary", k);
      for (size_t r = 0; r < run.tr.nrows; r++)
        worst_geometry = fmax(worst_geometry, geometry_residual(&run.sc, &run.tr, r));
    } else {
      n_failed++;
      if (getenv("LP_RANDOM_VERBOSE"))
        printf("FAILED %d: %s\n", k, run.err.msg);
      EXPECT(run.rc == 3 && strstr(run.err.msg, "at t = "), "run %d: code %d, message '%s'", k,
             run.rc, run.err.msg);
    }
    lp_traj_free(&run.tr);
  }
  EXPECT(worst_geometry < 1e-10, "string geometry residual %.3g", worst_geometry);
  printf("TALLY runs=%d completed=%d bad_input=%d failed=%d wound=%d arrested=%d "
         "max_cpu=%.3f geometry_residual=%.2e\n",
         runs, n_ok, n_bad_input, n_failed, n_wound, n_arrested, worst_cpu, worst_geometry);
  lp_reduced_workspace_free(&ws);
  return test_finish("test_random_reduced");
}
