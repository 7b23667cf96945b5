/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sweep's shard runner: a shard's points in parallel (OpenMP),
 * deterministic (rows in point order whatever the thread count) and
 * resumable.
 *
 * Memory does not grow with the sweep. Every finished row goes at once to
 * OUT.journal (the source of truth), and rows leave a bounded reorder buffer
 * for OUT.partial in point order as soon as every earlier point of the shard
 * is done; a thread waits rather than run a point further than the window
 * ahead of the first unfinished one. OUT.partial is renamed to OUT when the
 * shard is complete. So an interrupted sweep's partial output is a prefix of
 * the shard in point order, and its journal holds the few rows beyond it:
 * resuming reads both row by row, keeps only those few, and appends. */
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "sweep.h"
#include "sweep_rows.h"

/* Rows a thread may run ahead of the first unfinished point: enough that
 * one slow point rarely stalls the others, few enough not to matter. */
#define ROWS_AHEAD_PER_THREAD 256

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static size_t shard_point(const lp_shard *sh, size_t p) { return sh->first + p * sh->stride; }

/* Position of point i in the shard, or SIZE_MAX if it is another shard's. */
static size_t shard_position(const lp_shard *sh, size_t i) {
  if (i < sh->first || (i - sh->first) % sh->stride)
    return SIZE_MAX;
  return (i - sh->first) / sh->stride;
}

/* Drops a cut-short last row: a journal or partial output ends at its last
 * whole row before more rows are appended. */
static int truncate_to(const char *path, long long end, lp_error *err) {
  if (truncate(path, (off_t)end) != 0 && errno != ENOENT)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot truncate to its last whole row: %s", path,
                   strerror(errno));
  return LP_OK;
}

static int copy_file(const char *from, const char *to, lp_error *err) {
  FILE *in = fopen(from, "rb");
  if (!in)
    return errno == ENOENT
               ? LP_OK
               : lp_fail(err, LP_BAD_INPUT, "%s: cannot read: %s", from, strerror(errno));
  FILE *out = fopen(to, "wb");
  if (!out) {
    fclose(in);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", to, strerror(errno));
  }
  char buf[65536];
  size_t n;
  int bad = 0;
  while ((n = fread(buf, 1, sizeof buf, in)) > 0)
    bad |= fwrite(buf, 1, n, out) != n;
  bad |= ferror(in);
  fclose(in);
  bad |= fclose(out) != 0;
  return bad ? lp_fail(err, LP_BAD_INPUT, "%s: cannot copy %s to it", to, from) : LP_OK;
}

/* Opens a journal or partial output of this sweep (a missing one has no
 * rows) and reads its header, which must be this sweep's; *got is 1 while
 * rows may follow. */
static int open_rows_of(const lp_sweep *sw, const char *path, lp_row_reader *r, int *got,
                        lp_error *err) {
  *got = 0;
  if (lp_row_open(r, path, 1, 1, err) != LP_OK)
    return err->code;
  char **cells;
  size_t n;
  int rc = LP_OK;
  *got = lp_row_next(r, &cells, &n);
  if (*got == 1 && !lp_sweep_same_header(cells, n, sw->header, sw->ncols))
    rc = lp_fail(err, LP_BAD_INPUT, "%s: its columns are not this sweep's; cannot resume from it",
                 path);
  if (*got == 1)
    lp_row_free(cells, n);
  if (*got < 0)
    rc = *got;
  return rc;
}

/* Closes what open_rows_of opened; with trim, cuts a last row cut short
 * (appends follow). got: the last lp_row_next's answer. */
static int close_rows_of(lp_row_reader *r, const char *path, int rc, int got, int trim,
                         lp_error *err) {
  if (rc == LP_OK && got < 0)
    rc = got;
  long long end = r->end;
  int exists = r->fp != NULL;
  lp_row_close(r);
  if (rc == LP_OK && exists && trim)
    rc = truncate_to(path, end, err);
  return rc;
}

/* The partial output of an earlier run: a prefix of the shard in point order.
 * Sets *prefix to its row count and *failed to its failed points; cuts a
 * last row cut short if trim. */
static int scan_prefix(const lp_sweep *sw, const lp_shard *sh, const char *path, int trim,
                       size_t *prefix, size_t *failed, lp_error *err) {
  lp_row_reader r;
  *prefix = *failed = 0;
  char **cells;
  size_t n;
  int got, rc = open_rows_of(sw, path, &r, &got, err);
  while (rc == LP_OK && got == 1 && (got = lp_row_next(&r, &cells, &n)) == 1) {
    size_t i;
    rc = lp_sweep_row_point(&r, cells, n, sw->ncols, sw->npoints, &i, err);
    if (rc == LP_OK && (*prefix >= sh->count || i != shard_point(sh, *prefix)))
      rc = lp_fail(err, LP_BAD_INPUT,
                   "%s:%zu: point %zu where this shard's output has point %zu next; "
                   "cannot resume from it",
                   path, r.row_line, i, *prefix < sh->count ? shard_point(sh, *prefix) : i);
    if (rc == LP_OK) {
      *failed += lp_sweep_row_failed(cells, sw->header, sw->ncols);
      (*prefix)++;
    }
    lp_row_free(cells, n);
  }
  return close_rows_of(&r, path, rc, got, trim, err);
}

/* The reorder buffer: done rows not yet in the output, slot[p % cap]. */
typedef struct reorder {
  char ***slot;
  size_t cap;
} reorder;

/* Rows of the journal beyond the partial output's prefix go to the buffer. */
static int scan_journal(const lp_sweep *sw, const lp_shard *sh, const char *path, size_t prefix,
                        size_t window, reorder *buf, size_t *loaded, lp_error *err) {
  lp_row_reader r;
  *loaded = 0;
  char ***rows = NULL; /* by p - prefix while the span is unknown */
  size_t span = 0;
  char **cells;
  size_t n;
  int got, rc = open_rows_of(sw, path, &r, &got, err);
  while (rc == LP_OK && got == 1 && (got = lp_row_next(&r, &cells, &n)) == 1) {
    size_t i, p;
    rc = lp_sweep_row_point(&r, cells, n, sw->ncols, sw->npoints, &i, err);
    if (rc == LP_OK && (p = shard_position(sh, i)) != SIZE_MAX && p >= prefix) {
      if (p - prefix >= span) {
        size_t grown = span ? span : 64;
        while (grown <= p - prefix)
          grown *= 2;
        char ***more = realloc(rows, grown * sizeof *more);
        if (!more) {
          rc = lp_fail(err, LP_BAD_INPUT, "%s: out of memory", path);
        } else {
          memset(more + span, 0, (grown - span) * sizeof *more);
          rows = more;
          span = grown;
        }
      }
      if (rc == LP_OK && !rows[p - prefix]) {
        rows[p - prefix] = cells;
        cells = NULL;
        (*loaded)++;
      }
    }
    lp_row_free(cells, n);
  }
  rc = close_rows_of(&r, path, rc, got, 1, err);
  size_t last = 0; /* one past the furthest row loaded */
  for (size_t k = 0; k < span; k++)
    if (rows[k])
      last = k + 1;
  buf->cap = window > last ? window : last;
  buf->slot = calloc(buf->cap, sizeof *buf->slot);
  if (!buf->slot && rc == LP_OK)
    rc = lp_fail(err, LP_BAD_INPUT, "out of memory");
  for (size_t k = 0; k < last; k++) {
    if (rc == LP_OK)
      buf->slot[(prefix + k) % buf->cap] = rows[k];
    else
      lp_row_free(rows[k], sw->ncols);
  }
  free(rows);
  return rc;
}

/* What the threads share, under lock. */
typedef struct sweep_run {
  const lp_sweep *sw;
  lp_shard sh;
  reorder buf;
  size_t window;
  size_t next_write; /* first point (position) not yet in the partial output */
  size_t next_hand;  /* positions below it are done, running or buffered */
  FILE *journal, *partial;
  const char *journal_path, *partial_path;
  pthread_mutex_t lock;
  pthread_cond_t moved;
  int stop;
  lp_error err;
  size_t ran, ran_failed, failed, todo;
  const lp_progress *progress;
  double t0, last_shown;
} sweep_run;

/* Writes the rows that are next in point order; under lock. */
static void advance(sweep_run *s) {
  size_t before = s->next_write;
  while (s->next_write < s->sh.count && s->buf.slot[s->next_write % s->buf.cap]) {
    char ***slot = &s->buf.slot[s->next_write % s->buf.cap];
    if (!s->stop && lp_row_write(s->partial, *slot, s->sw->ncols) != 0) {
      lp_fail(&s->err, LP_BAD_INPUT, "%s: cannot write output: %s", s->partial_path,
              strerror(errno));
      s->stop = 1;
    }
    s->failed += lp_sweep_row_failed(*slot, s->sw->header, s->sw->ncols);
    lp_row_free(*slot, s->sw->ncols);
    *slot = NULL;
    s->next_write++;
  }
  if (s->next_write != before) {
    if (!s->stop && fflush(s->partial) != 0) {
      lp_fail(&s->err, LP_BAD_INPUT, "%s: cannot write output: %s", s->partial_path,
              strerror(errno));
      s->stop = 1;
    }
    pthread_cond_broadcast(&s->moved);
  }
}

static void progress(sweep_run *s) {
  double t = now() - s->t0;
  if (!s->progress || !s->progress->report || (t - s->last_shown <= 0.5 && s->ran != s->todo))
    return;
  s->last_shown = t;
  double eta = t / (double)s->ran * (double)(s->todo - s->ran);
  s->progress->report(s->progress->user, s->ran + (s->sh.count - s->todo), s->sh.count,
                      s->ran_failed, t, eta, NULL);
}

/* One thread: takes the next point within the window, runs it, journals it
 * and hands it to the reorder buffer. */
static void work(sweep_run *s) {
  lp_reduced_workspace ws;
  lp_error werr;
  lp_error_clear(&werr);
  int ws_ok = lp_reduced_workspace_init(&ws, &werr) == LP_OK;
  pthread_mutex_lock(&s->lock);
  if (!ws_ok) {
    lp_fail(&s->err, werr.code ? werr.code : LP_SIM_FAILED, "%s", werr.msg);
    s->stop = 1;
    pthread_cond_broadcast(&s->moved);
  }
  for (;;) {
    /* Every buffered point lies in [next_write, next_write + cap): a slot
     * further on would be another point's. */
    while (s->next_hand < s->sh.count && s->next_hand < s->next_write + s->buf.cap &&
           (s->next_hand < s->next_write || s->buf.slot[s->next_hand % s->buf.cap]))
      s->next_hand++;
    if (s->stop || s->next_hand >= s->sh.count)
      break;
    if (s->next_hand >= s->next_write + s->window) {
      pthread_cond_wait(&s->moved, &s->lock);
      continue;
    }
    size_t p = s->next_hand++;
    pthread_mutex_unlock(&s->lock);
    char **cells = calloc(s->sw->ncols, sizeof *cells);
    int bad = cells ? lp_sweep_point(s->sw, shard_point(&s->sh, p), &ws, cells) : 1;
    pthread_mutex_lock(&s->lock);
    if (!cells) {
      lp_fail(&s->err, LP_BAD_INPUT, "out of memory");
      s->stop = 1;
      pthread_cond_broadcast(&s->moved);
      break;
    }
    if (!s->stop && (lp_row_write(s->journal, cells, s->sw->ncols) != 0 || fflush(s->journal))) {
      lp_fail(&s->err, LP_BAD_INPUT, "%s: writing the journal failed: %s", s->journal_path,
              strerror(errno));
      s->stop = 1;
      pthread_cond_broadcast(&s->moved);
    }
    s->buf.slot[p % s->buf.cap] = cells;
    s->ran++;
    s->ran_failed += (size_t)bad;
    advance(s);
    progress(s);
  }
  pthread_mutex_unlock(&s->lock);
  if (ws_ok)
    lp_reduced_workspace_free(&ws);
}

/* Opens path for appending rows after its header (written if absent). */
static FILE *open_rows(const char *path, int append, char *const *header, size_t ncols,
                       const char *what, lp_error *err) {
  FILE *f = fopen(path, append ? "a" : "w");
  if (!f) {
    lp_fail(err, LP_BAD_INPUT, "%s: cannot write the sweep %s: %s", path, what, strerror(errno));
    return NULL;
  }
  if ((ftell(f) == 0 && lp_row_write(f, header, ncols) != 0) || fflush(f) != 0) {
    lp_fail(err, LP_BAD_INPUT, "%s: cannot write the sweep %s: %s", path, what, strerror(errno));
    fclose(f);
    return NULL;
  }
  return f;
}

lp_shard lp_sweep_shard(const lp_sweep *sw, size_t k, size_t n) {
  lp_shard sh = {k - 1, n, 0};
  if (sh.first < sw->npoints)
    sh.count = (sw->npoints - sh.first + sh.stride - 1) / sh.stride;
  return sh;
}

int lp_sweep_run_shard(const lp_sweep *sw, const lp_shard *sh, const char *out, lp_shard_run *run,
                       lp_error *err) {
  const int resume = run->resume, threads = run->threads;
  char journal[4200], partial[4200];
  snprintf(journal, sizeof journal, "%s.journal", out);
  snprintf(partial, sizeof partial, "%s.partial", out);
#ifdef _OPENMP
  if (threads > 0)
    omp_set_num_threads(threads);
  size_t nthreads = (size_t)omp_get_max_threads();
#else
  (void)threads;
  size_t nthreads = 1;
#endif
  static sweep_run s; /* one sweep at a time per process */
  memset(&s, 0, sizeof s);
  s.sw = sw;
  s.sh = *sh;
  s.window = ROWS_AHEAD_PER_THREAD * nthreads;
  s.journal_path = journal;
  s.partial_path = partial;
  lp_error_clear(&s.err);
  size_t prefix = 0, prefix_failed = 0, loaded = 0;
  int rc = LP_OK;
  if (resume) {
    /* A finished output resumes like a partial one (lp study --resume). */
    if (access(partial, F_OK) != 0 && access(out, F_OK) == 0) {
      rc = scan_prefix(sw, sh, out, 0, &prefix, &prefix_failed, err);
      if (rc == LP_OK)
        rc = copy_file(out, partial, err);
    } else {
      rc = scan_prefix(sw, sh, partial, 1, &prefix, &prefix_failed, err);
    }
    if (rc == LP_OK)
      rc = scan_journal(sw, sh, journal, prefix, s.window, &s.buf, &loaded, err);
  } else {
    s.buf.cap = s.window;
    s.buf.slot = calloc(s.buf.cap, sizeof *s.buf.slot);
    if (!s.buf.slot)
      rc = lp_fail(err, LP_BAD_INPUT, "out of memory");
  }
  if (rc == LP_OK &&
      !(s.journal = open_rows(journal, resume, sw->header, sw->ncols, "journal", err)))
    rc = err->code;
  if (rc == LP_OK &&
      !(s.partial = open_rows(partial, resume, sw->header, sw->ncols, "partial output", err)))
    rc = err->code;
  if (rc != LP_OK) {
    if (s.journal)
      fclose(s.journal);
    for (size_t k = 0; s.buf.slot && k < s.buf.cap; k++)
      lp_row_free(s.buf.slot[k], sw->ncols);
    free(s.buf.slot);
    return rc;
  }
  s.next_write = s.next_hand = prefix;
  s.failed = prefix_failed;
  s.todo = sh->count - prefix - loaded;
  s.progress = run->progress;
  s.t0 = now();
  pthread_mutex_init(&s.lock, NULL);
  pthread_cond_init(&s.moved, NULL);
  pthread_mutex_lock(&s.lock);
  advance(&s); /* journal rows that follow the prefix at once */
  pthread_mutex_unlock(&s.lock);
#pragma omp parallel
  work(&s);
  pthread_mutex_destroy(&s.lock);
  pthread_cond_destroy(&s.moved);
  fclose(s.journal);
  for (size_t k = 0; k < s.buf.cap; k++)
    lp_row_free(s.buf.slot[k], sw->ncols);
  free(s.buf.slot);
  rc = s.err.code;
  if (rc != LP_OK)
    lp_fail(err, rc, "%s", s.err.msg);
  else if (s.next_write != sh->count)
    rc = lp_fail(err, LP_BAD_INPUT, "lp sweep: %zu of %zu points written", s.next_write, sh->count);
  int failed_close = fflush(s.partial) != 0 || fsync(fileno(s.partial)) != 0;
  failed_close |= fclose(s.partial) != 0;
  if (rc == LP_OK && failed_close)
    rc = lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", partial, strerror(errno));
  if (rc == LP_OK && rename(partial, out) != 0)
    rc = lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", out, strerror(errno));
  if (rc == LP_OK)
    unlink(journal);
  run->ran = s.ran;
  run->failed = s.failed;
  run->seconds = now() - s.t0;
  return rc;
}
