/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the randomized runs (test_random_reduced.c, test_random_multibody.c)
 * share: a generator that draws the same runs from a seed on every machine,
 * a CPU clock, and one run: its scenario built from its "section.key=value"
 * strings as the command line's --set builds it, rejected as bad input or
 * run through the model, timed for the run's bound. */
#ifndef LP_TEST_RANDOM_H
#define LP_TEST_RANDOM_H

#include <math.h>
#include <time.h>

#include "scenario.h"
#include "test_util.h"

/* The longest "section.key=value" string a run draws. */
#define RANDOM_SET_LEN 96

static unsigned long long rng_state; /* the seed, then the generator's state */

/* xorshift64*: reproducible across machines, in [0, 1). */
static inline double uniform(void) {
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}
static inline double between(double a, double b) { return a + (b - a) * uniform(); }
static inline double decades(double lo, double hi) { return pow(10, between(lo, hi)); }
static inline int chance(double p) { return uniform() < p; }

/* The calling thread's CPU time (s): a hang's bound that other processes'
 * load on the machine does not stretch, as it stretches wall time. */
static inline double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One model's run: initialises the trajectory, runs the scenario into it and
 * the summary; its exit code. ctx is the model's (the reduced workspace). */
typedef int (*random_model)(void *ctx, const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum,
                            lp_error *err);

/* One randomized run: its scenario, outputs, exit code and CPU time. */
typedef struct random_run {
  lp_scenario sc;
  lp_traj tr;
  lp_run_summary sum;
  lp_error err;
  int rc;
  double cpu; /* s, the model's run on this thread */
} random_run;

/* Builds run k's scenario from the experiment's base and its n strings in
 * order, as --set does (for_multibody: checked for the chain, whose time step
 * must fit output_dt). A rejected scenario must be exit 2 with a message (a
 * failure otherwise) and returns 0, for the caller to tally as bad input.
 * Else runs it through model, timed, and returns 1: r->rc is the run's code,
 * and r->tr is the caller's to free. */
static inline int random_run_one(random_run *r, char s[][RANDOM_SET_LEN], int n, int for_multibody,
                                 int k, random_model model, void *ctx) {
  static lp_scenario_builder b;
  lp_builder_init(&b, LP_BASE_EXPERIMENT);
  b.for_multibody = for_multibody;
  lp_error_clear(&r->err);
  int rc = 0;
  for (int i = 0; i < n && rc == 0; i++)
    rc = lp_builder_set(&b, s[i], i + 1, &r->err);
  if (rc == 0)
    rc = lp_builder_finish(&b, &r->sc, &r->err);
  if (rc) {
    EXPECT(rc == 2 && r->err.msg[0], "run %d: rejected with code %d and message '%s'", k, rc,
           r->err.msg);
    return 0;
  }
  double t0 = now();
  r->rc = model(ctx, &r->sc, &r->tr, &r->sum, &r->err);
  r->cpu = now() - t0;
  return 1;
}

#endif
