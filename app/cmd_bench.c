/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp bench: timing runs, written to results/bench/ with the machine they ran
 * on, one file per benchmark (bench_reduced.c, bench_sweep.c,
 * bench_multibody.c, bench_fit.c). Not part of the tests. */
#include <pthread.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "atomic_file.h"
#include "bench.h"
#include "commands.h"

/* A benchmark's length is not known ahead: on a terminal, a line that says
 * how long it has run, redrawn twice a second by a thread of its own. */
typedef struct ticker {
  const lp_progress *progress;
  pthread_mutex_t lock;
  pthread_cond_t stop;
  int done;
} ticker;

static void *tick(void *arg) {
  ticker *t = arg;
  double t0 = lp_bench_now();
  pthread_mutex_lock(&t->lock);
  while (!t->done) {
    struct timespec at;
    clock_gettime(CLOCK_REALTIME, &at);
    at.tv_nsec += 500000000L;
    at.tv_sec += at.tv_nsec / 1000000000L;
    at.tv_nsec %= 1000000000L;
    pthread_cond_timedwait(&t->stop, &t->lock, &at);
    if (!t->done)
      t->progress->report(t->progress->user, 0, 0, 0, lp_bench_now() - t0, -1, NULL);
  }
  pthread_mutex_unlock(&t->lock);
  return NULL;
}

static int run_timed(int (*bench)(const char *, int, lp_error *), const bench_opts *o,
                     const char *what, lp_error *err) {
  char label[64];
  snprintf(label, sizeof label, "lp bench %s", what);
  lp_cli_progress p;
  ticker t = {lp_cli_progress_start(&p, label, "", o->quiet), PTHREAD_MUTEX_INITIALIZER,
              PTHREAD_COND_INITIALIZER, 0};
  pthread_t tid;
  int ticking = t.progress && pthread_create(&tid, NULL, tick, &t) == 0;
  int rc = bench(o->out_dir, o->quick, err);
  if (ticking) {
    pthread_mutex_lock(&t.lock);
    t.done = 1;
    pthread_cond_signal(&t.stop);
    pthread_mutex_unlock(&t.lock);
    pthread_join(tid, NULL);
  }
  lp_cli_progress_end(&p);
  return rc;
}

int lp_cli_cmd_bench(void *opts, lp_error *err) {
  bench_opts *o = opts;
  static const struct {
    const char *name;
    int (*run)(const char *out_dir, int quick, lp_error *err);
  } benches[] = {{"reduced", lp_bench_reduced},
                 {"sweep", lp_bench_sweep},
                 {"multibody", lp_bench_multibody},
                 {"fit", lp_bench_fit}};
  const char *what = o->nnames ? o->names[0] : "reduced";
  for (size_t k = 0; k < sizeof benches / sizeof benches[0]; k++) {
    if (strcmp(what, benches[k].name) != 0)
      continue;
    char name[32], probe[4200];
    snprintf(name, sizeof name, "%s.md", what);
    if (lp_make_dirs(o->out_dir, err) ||
        lp_output_probe(lp_path_join(probe, sizeof probe, o->out_dir, name), err))
      return err->code;
    return run_timed(benches[k].run, o, what, err);
  }
  return lp_fail(err, LP_BAD_INPUT,
                 "lp bench: unknown benchmark '%s' (reduced, multibody, sweep, fit)", what);
}
