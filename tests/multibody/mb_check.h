/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the multibody test executables (test_mb_hypotheses, test_mb_heavy,
 * test_mb_release) share: one failure count, and the steps that set a case
 * up (its scenario, the chain, the release drape), each of which says FAIL
 * and counts it when it fails, so that a case that cannot start is a
 * failure, never a silent pass. */
#ifndef MB_CHECK_H
#define MB_CHECK_H

#include "mb_cases.h"
#include "mb_internal.h"

/* Failures so far; main returns nonzero when there were any. */
extern int mbt_failures;

/* Prints "ok   " or "FAIL " and the message; counts a failure. */
void mbt_check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* mbc_scenario (the experiment, sets, then cfg); -1 on a rejected value. */
int mbt_scenario(lp_scenario *sc, const char *const *sets, int n, const mbc_config *cfg);

/* mbc_run; its exit code. */
int mbt_run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum);

/* mbt_scenario, then the chain at release (mb_sim_create); -1 when either
 * fails (s then needs no mb_sim_destroy). */
int mbt_sim(mb_sim *s, lp_scenario *sc, const char *const *sets, int n, const mbc_config *cfg);

/* The chain's geometry (lp_mb_geometry_from); -1 when it is rejected. */
int mbt_geometry(const lp_scenario *sc, lp_mb_geometry *g);

/* The release drape's g->n + 1 joint points (lp_mb_release_points) in
 * memory of the caller's to free, and the heavy side's length; NULL when
 * it is refused. */
typedef double mbt_point[3];
mbt_point *mbt_release_points(const lp_scenario *sc, const lp_mb_geometry *g, double *heavy);

/* The settings the release tests vary: theta0, N and the contact point, with
 * the chain that takes it (only capsules take off-joint contacts). sets[0..3]
 * point into the struct; sets[4] is free for a case's own setting. */
typedef struct mbt_release {
  char theta0[64], segments[64], contact[64];
  const char *sets[5];
} mbt_release;
void mbt_release_sets(mbt_release *rs, double theta0, int n, const char *contact);

#endif
