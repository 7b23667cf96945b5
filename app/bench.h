/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What lp bench's benchmarks share: a clock, medians over repeats, the
 * machine's name. Speed is reported as medians and as ratios taken in one
 * invocation, so that a noisy machine affects both sides alike. */
#ifndef LP_BENCH_H
#define LP_BENCH_H

#include <stddef.h>

#include "lp_error.h"

typedef struct lp_bench_stats {
  double median, lo, hi; /* over the repeats */
} lp_bench_stats;

/* Seconds on the monotonic clock. */
double lp_bench_now(void);
/* Median, min and max of n values (sorts them). */
lp_bench_stats lp_bench_summarize(double *v, int n);
/* "CPU model, N cores online". */
void lp_bench_machine(char *buf, size_t n);
/* Opens out_dir/name for the report (out_dir made if missing), written in
 * place only at lp_atomic_commit. */
struct lp_atomic_file;
int lp_bench_report_open(struct lp_atomic_file *f, const char *out_dir, const char *name,
                         lp_error *err);

int lp_bench_reduced(const char *out_dir, int quick, lp_error *err);
int lp_bench_sweep(const char *out_dir, int quick, lp_error *err);
int lp_bench_multibody(const char *out_dir, int quick, lp_error *err);
int lp_bench_fit(const char *out_dir, int quick, lp_error *err);

#endif
