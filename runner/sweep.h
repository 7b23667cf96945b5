/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parameter sweeps: a grid of scenarios (the product of --vary axes), each
 * point run by one or both models, one output row per point. Rows are kept as
 * text cells so that a sharded, resumed or merged sweep writes the same bytes
 * as a single run. */
#ifndef LP_SWEEP_H
#define LP_SWEEP_H

#include "compare.h"
#include "progress.h"
#include "run_model.h"

#define LP_SWEEP_MAX_AXES 8
#define LP_SWEEP_MAX_ALSO 4 /* the presets besides the main one */

enum { LP_SWEEP_REDUCED = 1, LP_SWEEP_MULTIBODY = 2, LP_SWEEP_BOTH = 3 };

/* Keys that are not scenario keys but set them: bobs.mass_ratio sets M = r m;
 * string.mass_ratio sets the string mass to r m (and lambda to mass/length). */
enum { LP_AXIS_KEY, LP_AXIS_MASS_RATIO, LP_AXIS_STRING_MASS_RATIO };

typedef struct lp_sweep_axis {
  char section[32], name[64];
  int kind;
  size_t n;
  double *values;
} lp_sweep_axis;

/* A key drawn at random for each sample of a Monte Carlo sweep: the point's
 * value plus sigma times a standard normal, or a uniform of standard
 * deviation sigma (half-width sqrt(3) sigma). */
#define LP_SWEEP_MAX_RANDOM 16
typedef enum { LP_DRAW_NORMAL, LP_DRAW_UNIFORM } lp_draw;
typedef struct lp_sweep_random {
  char section[32], name[64];
  double sigma;
  lp_draw dist;
} lp_sweep_random;

typedef struct lp_sweep {
  lp_scenario_builder base; /* defaults, file and --set applied */
  size_t naxes;
  lp_sweep_axis axes[LP_SWEEP_MAX_AXES];
  /* Monte Carlo: every grid point is run for `samples` draws of the random
   * keys (point i: grid point i / samples, sample i % samples); sample s's
   * draws depend only on (seed, s), so any thread count, shard or resume
   * gives the same numbers, and every grid point sees the same draws. */
  size_t nrandom;
  lp_sweep_random random[LP_SWEEP_MAX_RANDOM];
  size_t samples; /* 0 or 1: no sampling */
  unsigned long seed;
  size_t npoints;
  int models;
  lp_tolerances tol;
  size_t ncols;
  char **header;
  /* --also-preset P (repeatable): the reduced model run again at every point
   * with each preset P (its base built like base's), in columns prefixed
   * "P_" in the order given, each with its divergence from the same chain run
   * under --model both. */
  size_t nalso;
  char also_name[LP_SWEEP_MAX_ALSO][32];
  lp_scenario_builder also_base[LP_SWEEP_MAX_ALSO];
} lp_sweep;

/* --also-preset: one preset, or several comma-separated, appended in order;
 * code 2 for a name that is not a preset, one given twice, or more than
 * LP_SWEEP_MAX_ALSO. */
int lp_sweep_add_also(lp_sweep *sw, const char *presets, lp_error *err);

/* "key=start:stop:count", "key=start:stop:count:log" or "key=v1,v2,...". */
int lp_sweep_add_axis(lp_sweep *sw, const char *spec, lp_error *err);
/* "section.key=SIGMA[:normal|uniform]": a key drawn for each sample. */
int lp_sweep_add_random(lp_sweep *sw, const char *spec, lp_error *err);
/* The draws of sample s, nrandom of them, in units of each key's sigma
 * scaled: value = point's value + draw. */
void lp_sweep_draws(const lp_sweep *sw, size_t sample, double *delta);

/* Counts the grid and names the output columns. */
int lp_sweep_prepare(lp_sweep *sw, lp_error *err);
void lp_sweep_free(lp_sweep *sw);

/* Runs point i and fills its ncols cells (malloc'd strings). ws is the
 * calling thread's reduced-model workspace. Never fails: a failed point is a
 * row with its status and message. Returns 1 if the point failed. */
int lp_sweep_point(const lp_sweep *sw, size_t i, lp_reduced_workspace *ws, char **cells);

/* The scenario of point i (for callers that want to run it themselves). */
int lp_sweep_scenario(const lp_sweep *sw, size_t i, lp_scenario *sc, lp_error *err);

/* ---------- running a sweep into a file ---------- */

/* The points of shard K/N: point(p) = first + p * stride, p < count. */
typedef struct lp_shard {
  size_t first, stride, count;
} lp_shard;

/* Shard k of n (1 <= k <= n): points k-1, k-1+n, k-1+2n, ... */
lp_shard lp_sweep_shard(const lp_sweep *sw, size_t k, size_t n);

typedef struct lp_shard_run {
  int resume;  /* 1: run only the points OUT.partial and OUT.journal (or OUT) lack */
  int threads; /* OpenMP threads, 0: all cores */
  const lp_progress *progress; /* may be NULL */
  /* results */
  size_t ran;     /* points run now */
  size_t failed;  /* failed points in the whole shard */
  double seconds; /* wall time */
} lp_shard_run;

/* Runs the shard's missing points in parallel, journaling each row to
 * OUT.journal and streaming them in point order to OUT.partial, which
 * becomes OUT when the shard is complete (see sweep_shard.c). One at a time
 * per process. */
int lp_sweep_run_shard(const lp_sweep *sw, const lp_shard *sh, const char *out, lp_shard_run *run,
                       lp_error *err);

/* Joins shard files into OUT in point order (lp sweep merge); code 2 naming
 * the missing points when the shards do not hold them all, and then nothing
 * is written. added[k] (n entries) gets the points file k contributed. */
int lp_sweep_merge(const char *const *paths, size_t n, const char *out, size_t *written,
                   size_t *added, lp_error *err);

/* Runs every point on `threads` threads (0: one per core), holding the rows
 * in memory: rows[i] gets point i's ncols cells (malloc'd). For a caller
 * that wants the table, not a file (liblp). */
int lp_sweep_run_in_memory(const lp_sweep *sw, int threads, char ***rows, lp_error *err);

#endif
