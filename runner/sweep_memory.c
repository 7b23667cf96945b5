/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A sweep held in memory: every point on a pool of threads, each with its
 * own reduced-model workspace, the rows kept by point (liblp's sweep jobs). */
#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

#include "sweep.h"

typedef struct sweep_worker {
  const lp_sweep *sw;
  char ***rows;
  pthread_mutex_t *lock;
  size_t *next;
  int failed; /* the thread's workspace could not be made */
  lp_error err;
} sweep_worker;

static void *sweep_thread(void *arg) {
  sweep_worker *w = arg;
  lp_reduced_workspace ws;
  lp_error_clear(&w->err);
  if (lp_reduced_workspace_init(&ws, &w->err) != LP_OK) {
    w->failed = 1;
    lp_reduced_workspace_free(&ws);
    return NULL;
  }
  for (;;) {
    pthread_mutex_lock(w->lock);
    size_t i = (*w->next)++;
    pthread_mutex_unlock(w->lock);
    if (i >= w->sw->npoints)
      break;
    char **cells = calloc(w->sw->ncols, sizeof *cells);
    if (!cells) {
      w->failed = 1;
      lp_fail(&w->err, LP_SIM_FAILED, "out of memory for sweep point %zu", i);
      break;
    }
    lp_sweep_point(w->sw, i, &ws, cells);
    w->rows[i] = cells;
  }
  lp_reduced_workspace_free(&ws);
  return NULL;
}

int lp_sweep_run_in_memory(const lp_sweep *sw, int threads, char ***rows, lp_error *err) {
  if (threads <= 0) {
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    threads = n > 0 ? (int)n : 1;
  }
  if ((size_t)threads > sw->npoints)
    threads = (int)sw->npoints;
  if (threads < 1)
    threads = 1;
  sweep_worker *w = calloc((size_t)threads, sizeof *w);
  pthread_t *tid = calloc((size_t)threads, sizeof *tid);
  if (!w || !tid) {
    free(w), free(tid);
    return lp_fail(err, LP_SIM_FAILED, "out of memory");
  }
  pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
  size_t next = 0;
  int started = 0;
  for (int k = 0; k < threads; k++) {
    w[k] = (sweep_worker){sw, rows, &lock, &next, 0, {0, ""}};
    if (k > 0 && pthread_create(&tid[k], NULL, sweep_thread, &w[k]) != 0)
      break; /* the threads already started share the points */
    started = k + 1;
  }
  sweep_thread(&w[0]);
  for (int k = 1; k < started; k++)
    pthread_join(tid[k], NULL);
  for (int k = 0; k < started; k++)
    if (w[k].failed)
      lp_fail(err, w[k].err.code ? w[k].err.code : LP_SIM_FAILED, "%s", w[k].err.msg);
  free(w);
  free(tid);
  return err->code;
}
