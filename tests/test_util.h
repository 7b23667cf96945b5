/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal assertions for the physics tests: each failure prints the expected
 * value, where it comes from, and what we got. */
#ifndef LP_TEST_UTIL_H
#define LP_TEST_UTIL_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "scenario.h"

/* Failures so far. Where a test's checks sit in more than one file (the
 * reduced tests and tests/reduced/reduced_check.c), TEST_FAILURES_SHARED, which
 * that library's target passes on, makes them one count: reduced_check.c holds it. */
#ifdef TEST_FAILURES_SHARED
extern int test_failures;
#else
static int test_failures = 0;
#endif

#define EXPECT(cond, ...)                                                                          \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      test_failures++;                                                                             \
      fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                                         \
      fprintf(stderr, __VA_ARGS__);                                                                \
      fputc('\n', stderr);                                                                         \
    }                                                                                              \
  } while (0)

/* |got - want| <= tol */
#define EXPECT_NEAR(got, want, tol, what)                                                          \
  do {                                                                                             \
    double g_ = (got), w_ = (want), t_ = (tol);                                                    \
    int ok_ = fabs(g_ - w_) <= t_;                                                                 \
    printf("%s %-48s got %.10g want %.10g (|diff| %.3g, tol %.3g)\n", ok_ ? "ok  " : "FAIL", what, \
           g_, w_, fabs(g_ - w_), t_);                                                             \
    if (!ok_)                                                                                      \
      test_failures++;                                                                             \
  } while (0)

/* |got/want - 1| <= rel */
#define EXPECT_REL(got, want, rel, what)                                                           \
  do {                                                                                             \
    double g_ = (got), w_ = (want), r_ = (rel);                                                    \
    double e_ = fabs(g_ / w_ - 1);                                                                 \
    int ok_ = e_ <= r_;                                                                            \
    printf("%s %-48s got %.10g want %.10g (rel %.3g, tol %.3g)\n", ok_ ? "ok  " : "FAIL", what,    \
           g_, w_, e_, r_);                                                                        \
    if (!ok_)                                                                                      \
      test_failures++;                                                                             \
  } while (0)

/* Builds a scenario from a base and n "section.key=value" strings in an
 * array; aborts the test on a rejected value (a test bug). */
static inline void test_scenario_list(lp_scenario *sc, lp_base base, int n,
                                      const char *const *sets) {
  static lp_scenario_builder b;
  lp_error err;
  lp_error_clear(&err);
  lp_builder_init(&b, base);
  for (int i = 0; i < n; i++)
    if (lp_builder_set(&b, sets[i], i + 1, &err) != 0)
      break;
  if (err.code == 0)
    lp_builder_finish(&b, sc, &err);
  if (err.code != 0) {
    fprintf(stderr, "test scenario rejected: %s\n", err.msg);
    exit(2);
  }
}

/* The most strings test_scenario takes. */
#define TEST_SCENARIO_MAX_SETS 32

/* test_scenario_list with the strings as arguments. */
static inline void test_scenario(lp_scenario *sc, lp_base base, int n, ...) {
  const char *sets[TEST_SCENARIO_MAX_SETS];
  if (n > TEST_SCENARIO_MAX_SETS) {
    fprintf(stderr, "test_scenario: %d strings, at most %d\n", n, TEST_SCENARIO_MAX_SETS);
    exit(2);
  }
  va_list ap;
  va_start(ap, n);
  for (int i = 0; i < n; i++)
    sets[i] = va_arg(ap, const char *);
  va_end(ap);
  test_scenario_list(sc, base, n, sets);
}

static inline int test_finish(const char *name) {
  printf("%s: %s (%d failure%s)\n", name, test_failures ? "FAILED" : "passed", test_failures,
         test_failures == 1 ? "" : "s");
  return test_failures ? 1 : 0;
}

#endif
