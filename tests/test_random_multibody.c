/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Randomized multibody runs (small N, short times) across and beyond the
 * valid ranges: each ends with code 0, finite output and the chain within its
 * bounds (joint gaps under max_stretch of the length, rod penetration under the
 * string radius), or with code 2/3 and a message; never a crash or a hang.
 *   test_random_multibody [runs] [seed]   prints a tally the reliability report reads */
#include <string.h>

#include "multibody_model.h"
#include "test_random.h"
#include "test_util.h"

static int run_chain(void *ctx, const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum,
                     lp_error *err) {
  (void)ctx;
  lp_multibody_traj_init(tr, err);
  return lp_multibody_run(sc, tr, sum, err);
}

int main(int argc, char **argv) {
  int runs = argc > 1 ? atoi(argv[1]) : 50;
  rng_state = argc > 2 ? strtoull(argv[2], NULL, 10) : 4711ULL;
  int n_ok = 0, n_bad = 0, n_failed = 0;
  double worst_cpu = 0, worst_stretch = 0, worst_depth = 0;
  for (int k = 0; k < runs; k++) {
    char s[14][RANDOM_SET_LEN];
    int n = 0;
    double m = pow(10, between(-3, -1.5));
    snprintf(s[n++], RANDOM_SET_LEN, "bobs.m=%.9g", chance(0.03) ? -m : m);
    snprintf(s[n++], RANDOM_SET_LEN, "bobs.M=%.9g", m * between(1, 40));
    double mu = chance(0.03) ? -0.2 : between(0, 1.5);
    snprintf(s[n++], RANDOM_SET_LEN, "rod.mu=%.9g", mu);
    snprintf(s[n++], RANDOM_SET_LEN, "rod.mu_static=%.9g", fabs(mu) * between(1, 1.3));
    snprintf(s[n++], RANDOM_SET_LEN, "rod.radius=%.9g",
             chance(0.03) ? 0.0 : pow(10, between(-2.7, -2)));
    snprintf(s[n++], RANDOM_SET_LEN, "string.length=%.9g", between(0.2, 0.4));
    snprintf(s[n++], RANDOM_SET_LEN, "release.free_length=%.9g", between(0.05, 0.15));
    snprintf(s[n++], RANDOM_SET_LEN, "release.theta0=%.9g", between(-M_PI, M_PI));
    snprintf(s[n++], RANDOM_SET_LEN, "string.mass=%.9g", pow(10, between(-5, -3)));
    snprintf(s[n++], RANDOM_SET_LEN, "multibody.segments=%d", (int)between(30, 70));
    double t_end = between(0.005, 0.03);
    snprintf(s[n++], RANDOM_SET_LEN, "run.t_end=%.9g", t_end);
    snprintf(s[n++], RANDOM_SET_LEN, "run.output_dt=%.9g", t_end / 50);
    random_run run;
    if (!random_run_one(&run, s, n, 1, k, run_chain, NULL)) {
      n_bad++;
      continue;
    }
    worst_cpu = fmax(worst_cpu, run.cpu);
    EXPECT(run.cpu < 120, "run %d took %.1f s of CPU time", k, run.cpu);
    if (run.rc == 0) {
      n_ok++;
      double stretch = lp_summary_get(&run.sum, "max_stretch", NAN),
             depth = lp_summary_get(&run.sum, "max_penetration", NAN);
      worst_stretch = fmax(worst_stretch, stretch / run.sc.string_length);
      worst_depth = fmax(worst_depth, depth / run.sc.string_radius);
      EXPECT(stretch <= run.sc.multibody.max_stretch * run.sc.string_length,
             "run %d: joint gaps %.3g m beyond %.3g of the length", k, stretch,
             run.sc.multibody.max_stretch);
      EXPECT(depth <= run.sc.string_radius, "run %d: penetration %.3g m beyond the string radius",
             k, depth);
      EXPECT(run.tr.nrows >= 2 && isfinite(run.sum.final_drop), "run %d: output", k);
    } else if (run.rc == 2) {
      n_bad++; /* a scenario the chain cannot represent (e.g. segments too long to wrap) */
      EXPECT(run.err.msg[0], "run %d: rejected without a message", k);
    } else {
      n_failed++;
      EXPECT(run.rc == 3 && strstr(run.err.msg, "at t = "), "run %d: code %d, message '%s'", k,
             run.rc, run.err.msg);
    }
    lp_traj_free(&run.tr);
  }
  printf("TALLY runs=%d completed=%d rejected=%d failed=%d max_cpu=%.2f "
         "max_stretch_fraction=%.2e max_penetration_fraction=%.2f\n",
         runs, n_ok, n_bad, n_failed, worst_cpu, worst_stretch, worst_depth);
  return test_finish("test_random_multibody");
}
