/* Randomized reduced-model runs across and beyond the valid ranges: masses
 * over four decades (and some zero or negative), mu 0..1.5 (and negative), rod
 * radius 1e-5..1e-2 m (and zero), theta0 over and past the full circle, t_end
 * up to 5 s, every preset and method. Each run must end with code 0 and finite
 * output that keeps the model's string geometry, or code 2/3 with a message:
 * never a crash, a hang (each run's wall time is bounded), or a NaN.
 *   test_random_reduced [runs] [seed]   prints a tally the reliability report reads */
#include <string.h>
#include <time.h>

#include "reduced_model.h"
#include "test_util.h"

static unsigned long long rng_state;
static double uniform(void) { /* xorshift64*: reproducible across machines */
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}
static double between(double a, double b) { return a + (b - a) * uniform(); }
static double decades(double lo, double hi) { return pow(10, between(lo, hi)); }
static int chance(double p) { return uniform() < p; }

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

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
  double worst_wall = 0, worst_geometry = 0;
  for (int k = 0; k < runs; k++) {
    char s[16][96];
    int n = 0;
    snprintf(s[n++], 96, "bobs.m=%.9g", chance(0.02) ? -decades(-4, 0) : decades(-4, 0));
    snprintf(s[n++], 96, "bobs.M=%.9g", chance(0.02) ? 0.0 : decades(-4, 0));
    double ms = chance(0.05) ? 0.0 : decades(-6, -1);
    snprintf(s[n++], 96, "string.mass=%.9g", chance(0.01) ? -ms : ms);
    snprintf(s[n++], 96, "string.linear_density=%.9g", ms / 0.67);
    double mu = chance(0.02) ? -0.1 : between(0, 1.5);
    snprintf(s[n++], 96, "rod.mu=%.9g", mu);
    snprintf(s[n++], 96, "rod.mu_static=%.9g", fabs(mu) * between(1, 1.3));
    snprintf(s[n++], 96, "rod.radius=%.9g", chance(0.02) ? 0.0 : decades(-5, -2));
    snprintf(s[n++], 96, "release.theta0=%.9g",
             chance(0.8) ? between(-M_PI, M_PI) : between(-2 * M_PI, 3 * M_PI));
    snprintf(s[n++], 96, "release.theta_dot0=%.9g", chance(0.7) ? 0.0 : between(-20, 20));
    snprintf(s[n++], 96, "release.free_length=%.9g", chance(0.03) ? 0.9 : between(0.05, 0.6));
    double t_end = between(0.01, 5);
    snprintf(s[n++], 96, "run.t_end=%.9g", t_end);
    snprintf(s[n++], 96, "run.output_dt=%.9g", t_end / 200);
    snprintf(s[n++], 96, "reduced.preset=%s", presets[(int)(3 * uniform()) % 3]);
    snprintf(s[n++], 96, "reduced.method=%s", methods[(int)(3 * uniform()) % 3]);
    snprintf(s[n++], 96, "reduced.max_steps=2000");
    static lp_scenario_builder b;
    lp_builder_init(&b, LP_BASE_EXPERIMENT);
    lp_error_clear(&err);
    int rc = 0;
    for (int i = 0; i < n && rc == 0; i++)
      rc = lp_builder_set(&b, s[i], i + 1, &err);
    lp_scenario sc;
    if (rc == 0)
      rc = lp_builder_finish(&b, &sc, &err);
    if (rc) {
      EXPECT(rc == 2 && err.msg[0], "run %d: rejected with code %d and message '%s'", k, rc,
             err.msg);
      n_bad_input++;
      continue;
    }
    lp_traj tr;
    lp_run_summary sum;
    lp_reduced_traj_init(&tr, &err);
    double t0 = now();
    rc = lp_reduced_run(&ws, &sc, &tr, &sum, &err);
    double wall = now() - t0;
    worst_wall = fmax(worst_wall, wall);
    EXPECT(wall < 5.0, "run %d took %.2f s of wall time (%s %s)", k, wall, s[12], s[13]);
    if (rc == 0) {
      n_ok++;
      n_wound += sum.wound;
      n_arrested += sum.arrested;
      EXPECT(tr.nrows >= 1 && isfinite(sum.final_drop) && isfinite(sum.max_wrap),
             "run %d: finite summary", k);
      for (size_t r = 0; r < tr.nrows; r++)
        worst_geometry = fmax(worst_geometry, geometry_residual(&sc, &tr, r));
    } else {
      n_failed++;
      if (getenv("LP_RANDOM_VERBOSE"))
        printf("FAILED %d: %s\n", k, err.msg);
      EXPECT(rc == 3 && strstr(err.msg, "at t = "), "run %d: code %d, message '%s'", k, rc,
             err.msg);
    }
    lp_traj_free(&tr);
  }
  EXPECT(worst_geometry < 1e-10, "string geometry residual %.3g", worst_geometry);
  printf("TALLY runs=%d completed=%d bad_input=%d failed=%d wound=%d arrested=%d "
         "max_wall=%.3f geometry_residual=%.2e\n",
         runs, n_ok, n_bad_input, n_failed, n_wound, n_arrested, worst_wall, worst_geometry);
  lp_reduced_workspace_free(&ws);
  return test_finish("test_random_reduced");
}
