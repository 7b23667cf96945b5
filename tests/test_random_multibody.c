/* Randomized multibody runs (small N, short times) across and beyond the
 * valid ranges: each ends with code 0, finite output and the chain within its
 * bounds (joint gaps under max_stretch of the length, rod penetration under the
 * string radius), or with code 2/3 and a message; never a crash or a hang.
 *   test_random_multibody [runs] [seed]   prints a tally the reliability report reads */
#include <string.h>
#include <time.h>

#include "multibody_model.h"
#include "test_util.h"

static unsigned long long rng_state;
static double uniform(void) {
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}
static double between(double a, double b) { return a + (b - a) * uniform(); }
static int chance(double p) { return uniform() < p; }

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
  int runs = argc > 1 ? atoi(argv[1]) : 50;
  rng_state = argc > 2 ? strtoull(argv[2], NULL, 10) : 4711ULL;
  int n_ok = 0, n_bad = 0, n_failed = 0;
  double worst_wall = 0, worst_stretch = 0, worst_depth = 0;
  for (int k = 0; k < runs; k++) {
    char s[14][96];
    int n = 0;
    double m = pow(10, between(-3, -1.5));
    snprintf(s[n++], 96, "bobs.m=%.9g", chance(0.03) ? -m : m);
    snprintf(s[n++], 96, "bobs.M=%.9g", m * between(1, 40));
    double mu = chance(0.03) ? -0.2 : between(0, 1.5);
    snprintf(s[n++], 96, "rod.mu=%.9g", mu);
    snprintf(s[n++], 96, "rod.mu_static=%.9g", fabs(mu) * between(1, 1.3));
    snprintf(s[n++], 96, "rod.radius=%.9g", chance(0.03) ? 0.0 : pow(10, between(-2.7, -2)));
    snprintf(s[n++], 96, "string.length=%.9g", between(0.2, 0.4));
    snprintf(s[n++], 96, "release.free_length=%.9g", between(0.05, 0.15));
    snprintf(s[n++], 96, "release.theta0=%.9g", between(-M_PI, M_PI));
    snprintf(s[n++], 96, "string.mass=%.9g", pow(10, between(-5, -3)));
    snprintf(s[n++], 96, "multibody.segments=%d", (int)between(30, 70));
    double t_end = between(0.005, 0.03);
    snprintf(s[n++], 96, "run.t_end=%.9g", t_end);
    snprintf(s[n++], 96, "run.output_dt=%.9g", t_end / 50);
    static lp_scenario_builder b;
    lp_builder_init(&b, LP_BASE_EXPERIMENT);
    b.for_multibody = 1;
    lp_error err;
    lp_error_clear(&err);
    int rc = 0;
    for (int i = 0; i < n && rc == 0; i++)
      rc = lp_builder_set(&b, s[i], i + 1, &err);
    lp_scenario sc;
    if (rc == 0)
      rc = lp_builder_finish(&b, &sc, &err);
    if (rc) {
      EXPECT(rc == 2 && err.msg[0], "run %d: code %d, message '%s'", k, rc, err.msg);
      n_bad++;
      continue;
    }
    lp_traj tr;
    lp_run_summary sum;
    lp_multibody_traj_init(&tr, &err);
    double t0 = now();
    rc = lp_multibody_run(&sc, &tr, &sum, &err);
    double wall = now() - t0;
    worst_wall = fmax(worst_wall, wall);
    EXPECT(wall < 120, "run %d took %.1f s", k, wall);
    if (rc == 0) {
      n_ok++;
      double stretch = lp_summary_get(&sum, "max_stretch", NAN),
             depth = lp_summary_get(&sum, "max_penetration", NAN);
      worst_stretch = fmax(worst_stretch, stretch / sc.string_length);
      worst_depth = fmax(worst_depth, depth / sc.string_radius);
      EXPECT(stretch <= sc.multibody.max_stretch * sc.string_length,
             "run %d: joint gaps %.3g m beyond %.3g of the length", k, stretch,
             sc.multibody.max_stretch);
      EXPECT(depth <= sc.string_radius, "run %d: penetration %.3g m beyond the string radius", k,
             depth);
      EXPECT(tr.nrows >= 2 && isfinite(sum.final_drop), "run %d: output", k);
    } else if (rc == 2) {
      n_bad++; /* a scenario the chain cannot represent (e.g. segments too long to wrap) */
      EXPECT(err.msg[0], "run %d: rejected without a message", k);
    } else {
      n_failed++;
      EXPECT(rc == 3 && strstr(err.msg, "at t = "), "run %d: code %d, message '%s'", k, rc,
             err.msg);
    }
    lp_traj_free(&tr);
  }
  printf("TALLY runs=%d completed=%d rejected=%d failed=%d max_wall=%.2f "
         "max_stretch_fraction=%.2e max_penetration_fraction=%.2f\n",
         runs, n_ok, n_bad, n_failed, worst_wall, worst_stretch, worst_depth);
  return test_finish("test_random_multibody");
}
