/* lp sweep: a parameter grid in parallel (OpenMP), deterministic (rows in
 * point order whatever the thread count), shardable (--shard K/N, merged by
 * `lp sweep merge`) and resumable.
 *
 * Memory does not grow with the sweep. Every finished row goes at once to
 * OUT.journal (the source of truth), and rows leave a bounded reorder buffer
 * for OUT.partial in point order as soon as every earlier point of the shard
 * is done; a thread waits rather than run a point further than the window
 * ahead of the first unfinished one. OUT.partial is renamed to OUT when the
 * shard is complete. So an interrupted sweep's partial output is a prefix of
 * the shard in point order, and its journal holds the few rows beyond it:
 * --resume reads both row by row, keeps only those few, and appends. */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "atomic_file.h"
#include "cli_common.h"
#include "csv_out.h"
#include "sweep.h"
#include "sweep_file.h"

/* Rows a thread may run ahead of the first unfinished point: enough that
 * one slow point rarely stalls the others, few enough not to matter. */
#define ROWS_AHEAD_PER_THREAD 256

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The points of shard K/N: point(p) = first + p * stride, p < count. */
typedef struct shard {
  size_t first, stride, count;
} shard;

static size_t shard_point(const shard *sh, size_t p) { return sh->first + p * sh->stride; }

/* Position of point i in the shard, or SIZE_MAX if it is another shard's. */
static size_t shard_position(const shard *sh, size_t i) {
  if (i < sh->first || (i - sh->first) % sh->stride)
    return SIZE_MAX;
  return (i - sh->first) / sh->stride;
}

static int is_failed(const char *status) {
  return strcmp(status, "failed") == 0 || strcmp(status, "bad-input") == 0;
}

static int same_header(char **cells, size_t n, char *const *header, size_t ncols) {
  if (n != ncols)
    return 0;
  for (size_t c = 0; c < n; c++)
    if (strcmp(cells[c], header[c]) != 0)
      return 0;
  return 1;
}

/* A row of a sweep of npoints points: its point index, checked. */
static int row_point(const lp_row_reader *r, char **cells, size_t n, size_t ncols, size_t npoints,
                     size_t *point, lp_error *err) {
  if (n != ncols)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: row has %zu fields, the header has %zu", r->path,
                   r->row_line, n, ncols);
  char *end, *end_n;
  errno = 0;
  unsigned long long i = strtoull(cells[0], &end, 10);
  unsigned long long total = strtoull(cells[1], &end_n, 10);
  if (errno || end == cells[0] || *end || end_n == cells[1] || *end_n || total != npoints ||
      i >= npoints)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: point %s of %s is not a point of this sweep",
                   r->path, r->row_line, cells[0], cells[1]);
  *point = (size_t)i;
  return LP_OK;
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

/* The partial output of an earlier run: a prefix of the shard in point order.
 * Sets *prefix to its row count and *failed to its failed points; cuts a
 * last row cut short if trim. */
static int scan_prefix(const lp_sweep *sw, const shard *sh, const char *path, int trim,
                       size_t *prefix, size_t *failed, lp_error *err) {
  lp_row_reader r;
  *prefix = *failed = 0;
  if (lp_row_open(&r, path, 1, 1, err) != LP_OK)
    return err->code;
  char **cells;
  size_t n;
  int got = lp_row_next(&r, &cells, &n), rc = LP_OK;
  if (got == 1 && !same_header(cells, n, sw->header, sw->ncols))
    rc = lp_fail(err, LP_BAD_INPUT, "%s: its columns are not this sweep's; cannot resume from it",
                 path);
  lp_row_free(cells, n);
  if (got < 0)
    rc = got;
  while (rc == LP_OK && got == 1 && (got = lp_row_next(&r, &cells, &n)) == 1) {
    size_t i;
    rc = row_point(&r, cells, n, sw->ncols, sw->npoints, &i, err);
    if (rc == LP_OK && (*prefix >= sh->count || i != shard_point(sh, *prefix)))
      rc = lp_fail(err, LP_BAD_INPUT,
                   "%s:%zu: point %zu where this shard's output has point %zu next; "
                   "cannot resume from it",
                   path, r.row_line, i, *prefix < sh->count ? shard_point(sh, *prefix) : i);
    if (rc == LP_OK) {
      *failed += is_failed(cells[2 + sw->naxes]);
      (*prefix)++;
    }
    lp_row_free(cells, n);
  }
  if (rc == LP_OK && got < 0)
    rc = got;
  long long end = r.end;
  int exists = r.fp != NULL;
  lp_row_close(&r);
  if (rc == LP_OK && exists && trim)
    rc = truncate_to(path, end, err);
  return rc;
}

/* The reorder buffer: done rows not yet in the output, slot[p % cap]. */
typedef struct reorder {
  char ***slot;
  size_t cap;
} reorder;

/* Rows of the journal beyond the partial output's prefix go to the buffer. */
static int scan_journal(const lp_sweep *sw, const shard *sh, const char *path, size_t prefix,
                        size_t window, reorder *buf, size_t *loaded, lp_error *err) {
  lp_row_reader r;
  *loaded = 0;
  if (lp_row_open(&r, path, 1, 1, err) != LP_OK)
    return err->code;
  char ***rows = NULL; /* by p - prefix while the span is unknown */
  size_t span = 0;
  char **cells;
  size_t n;
  int got = lp_row_next(&r, &cells, &n), rc = LP_OK;
  if (got == 1 && !same_header(cells, n, sw->header, sw->ncols))
    rc = lp_fail(err, LP_BAD_INPUT, "%s: its columns are not this sweep's; cannot resume from it",
                 path);
  lp_row_free(cells, n);
  if (got < 0)
    rc = got;
  while (rc == LP_OK && got == 1 && (got = lp_row_next(&r, &cells, &n)) == 1) {
    size_t i, p;
    rc = row_point(&r, cells, n, sw->ncols, sw->npoints, &i, err);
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
  if (rc == LP_OK && got < 0)
    rc = got;
  long long end = r.end;
  int exists = r.fp != NULL;
  lp_row_close(&r);
  if (rc == LP_OK && exists)
    rc = truncate_to(path, end, err);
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
  shard sh;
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
  int show;
  double t0, last_shown;
} sweep_run;

/* Writes the rows that are next in point order; under lock. */
static void advance(sweep_run *s) {
  size_t before = s->next_write;
  size_t status_col = 2 + s->sw->naxes;
  while (s->next_write < s->sh.count && s->buf.slot[s->next_write % s->buf.cap]) {
    char ***slot = &s->buf.slot[s->next_write % s->buf.cap];
    if (!s->stop && lp_row_write(s->partial, *slot, s->sw->ncols) != 0) {
      lp_fail(&s->err, LP_BAD_INPUT, "%s: cannot write output: %s", s->partial_path,
              strerror(errno));
      s->stop = 1;
    }
    s->failed += is_failed((*slot)[status_col]);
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
  if (!s->show || (t - s->last_shown <= 0.5 && s->ran != s->todo))
    return;
  s->last_shown = t;
  double eta = t / (double)s->ran * (double)(s->todo - s->ran);
  fprintf(stderr, "\rlp sweep: %zu/%zu points, %zu failed, %.1f s elapsed, ETA %.1f s   ",
          s->ran + (s->sh.count - s->todo), s->sh.count, s->ran_failed, t, eta);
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

/* Runs the shard's missing points; on success OUT holds the shard. */
static int run_shard(const lp_sweep *sw, const shard *sh, const char *out, int resume, int threads,
                     int quiet, size_t *ran, size_t *failed, double *seconds, lp_error *err) {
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
  s.show = !quiet && isatty(STDERR_FILENO);
  s.t0 = now();
  pthread_mutex_init(&s.lock, NULL);
  pthread_cond_init(&s.moved, NULL);
  pthread_mutex_lock(&s.lock);
  advance(&s); /* journal rows that follow the prefix at once */
  pthread_mutex_unlock(&s.lock);
#pragma omp parallel
  work(&s);
  if (s.show)
    fputc('\n', stderr);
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
  *ran = s.ran;
  *failed = s.failed;
  *seconds = now() - s.t0;
  return rc;
}

/* Missing points, named in the merge's refusal: the first few, the last,
 * and whether they are exactly one shard's. */
typedef struct missing_points {
  size_t count, first[8], last, stride;
  int arithmetic;
} missing_points;

static void note_missing(missing_points *m, size_t from, size_t to) {
  for (size_t i = from; i < to; i++) {
    if (m->count < 8)
      m->first[m->count] = i;
    if (m->count == 1)
      m->stride = i - m->first[0];
    else if (m->count > 1 && i - m->last != m->stride)
      m->arithmetic = 0;
    m->last = i;
    m->count++;
  }
}

static void describe_missing(const missing_points *m, size_t npoints, char *buf, size_t n) {
  size_t len = 0;
  size_t shown = m->count < 8 ? m->count : 8;
  for (size_t k = 0; k < shown && len < n; k++)
    len += (size_t)snprintf(buf + len, n - len, "%s%zu", k ? ", " : "", m->first[k]);
  if (m->count > 8 && len < n)
    len += (size_t)snprintf(buf + len, n - len, ", ..., %zu", m->last);
  if (m->count > 2 && m->arithmetic && m->first[0] < m->stride && m->last + m->stride >= npoints &&
      len < n)
    snprintf(buf + len, n - len, " (points %zu + %zu k: all of shard %zu/%zu)", m->first[0],
             m->stride, m->first[0] + 1, m->stride);
}

/* One shard being merged: its next row. */
typedef struct merge_input {
  lp_row_reader r;
  char **cells;
  size_t n, point, added;
  int has;
} merge_input;

/* The input's next row. The first row read sets the sweep's point count. */
static int merge_next(merge_input *in, lp_sweep *sw, lp_error *err) {
  size_t before = in->has ? in->point : 0;
  int had = in->has;
  lp_row_free(in->cells, in->n);
  in->cells = NULL;
  int got = lp_row_next(&in->r, &in->cells, &in->n);
  in->has = got == 1;
  if (got < 0)
    return got;
  if (!in->has)
    return LP_OK;
  if (sw->npoints == 0) {
    char *end;
    unsigned long long total = in->n >= 2 ? strtoull(in->cells[1], &end, 10) : 0;
    if (in->n < 2 || end == in->cells[1] || *end || total == 0 || total > (size_t)1e8)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: no valid point count", in->r.path, in->r.row_line);
    sw->npoints = (size_t)total;
  }
  if (row_point(&in->r, in->cells, in->n, sw->ncols, sw->npoints, &in->point, err) != LP_OK)
    return err->code;
  if (had && in->point <= before)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: point %zu after point %zu: not in point order",
                   in->r.path, in->r.row_line, in->point, before);
  return LP_OK;
}

/* lp sweep merge --out OUT SHARD...: the shards' rows in point order, read
 * row by row (each shard is in point order) and joined like sorted runs. */
static int cmd_merge(int argc, char **argv) {
  lp_error err;
  lp_error_clear(&err);
  const char *out = NULL;
  enum { MAX_INPUTS = 1024 };
  static const char *paths[MAX_INPUTS];
  int n = 0;
  for (int i = 2; i < argc; i++) {
    if (strcmp(argv[i], "--out") == 0) {
      if (!(out = lp_cli_value(argc, argv, &i, &err)))
        return lp_cli_report(&err);
    } else if (n < MAX_INPUTS) {
      paths[n++] = argv[i];
    } else {
      lp_fail(&err, LP_BAD_INPUT, "lp sweep merge: at most %d shard files", MAX_INPUTS);
      return lp_cli_report(&err);
    }
  }
  if (!out || n == 0) {
    lp_fail(&err, LP_BAD_INPUT, "usage: lp sweep merge --out OUT.csv SHARD.csv...");
    return lp_cli_report(&err);
  }
  if (lp_output_probe(out, &err) != LP_OK)
    return lp_cli_report(&err);
  merge_input *in = calloc((size_t)n, sizeof *in);
  lp_sweep sw;
  memset(&sw, 0, sizeof sw);
  int rc = in ? LP_OK : lp_fail(&err, LP_BAD_INPUT, "out of memory");
  for (int k = 0; k < n && rc == LP_OK; k++) {
    if ((rc = lp_row_open(&in[k].r, paths[k], 0, 0, &err)) != LP_OK)
      break;
    char **head;
    size_t nh;
    int got = lp_row_next(&in[k].r, &head, &nh);
    if (got < 0) {
      rc = got;
    } else if (got == 0 || nh < 2 || strcmp(head[0], "point") || strcmp(head[1], "points")) {
      rc = lp_fail(&err, LP_BAD_INPUT, "%s:1: not a sweep output (no point,points columns)",
                   paths[k]);
    } else if (k == 0) {
      sw.header = head;
      sw.ncols = nh;
      head = NULL;
    } else if (!same_header(head, nh, sw.header, sw.ncols)) {
      rc = lp_fail(&err, LP_BAD_INPUT, "%s:1: its columns are not those of %s", paths[k], paths[0]);
    }
    lp_row_free(head, nh);
  }
  for (int k = 0; k < n && rc == LP_OK; k++)
    rc = merge_next(&in[k], &sw, &err);
  if (rc == LP_OK && sw.npoints == 0)
    rc = lp_fail(&err, LP_BAD_INPUT, "%s: no rows in any shard", paths[0]);
  lp_csv_out c;
  int opened = rc == LP_OK && lp_csv_out_open(&c, out, &err) == LP_OK;
  if (rc == LP_OK && !opened)
    rc = err.code;
  missing_points miss = {0, {0}, 0, 0, 1};
  size_t written = 0, next = 0; /* next: the point the output needs */
  if (opened) {
    for (size_t k = 0; k < sw.ncols; k++)
      lp_csv_out_cell(&c, sw.header[k]);
    lp_csv_out_end_row(&c);
  }
  while (rc == LP_OK) {
    int best = -1;
    for (int k = 0; k < n; k++)
      if (in[k].has && (best < 0 || in[k].point < in[best].point))
        best = k;
    if (best < 0)
      break;
    merge_input *b = &in[best];
    if (b->point >= next) { /* else a point another shard gave already */
      note_missing(&miss, next, b->point);
      for (size_t col = 0; col < sw.ncols; col++)
        lp_csv_out_cell(&c, b->cells[col]);
      lp_csv_out_end_row(&c);
      next = b->point + 1;
      written++;
      b->added++;
    }
    rc = merge_next(b, &sw, &err);
  }
  if (rc == LP_OK)
    note_missing(&miss, next, sw.npoints);
  if (rc == LP_OK && miss.count) {
    char list[512];
    describe_missing(&miss, sw.npoints, list, sizeof list);
    rc = lp_fail(&err, LP_BAD_INPUT, "the shards hold %zu of %zu points; %zu missing: %s", written,
                 sw.npoints, miss.count, list);
  }
  if (opened) {
    if (rc == LP_OK)
      rc = lp_csv_out_close(&c, &err);
    else
      lp_csv_out_abort(&c);
  }
  for (int k = 0; in && k < n; k++) {
    if (rc == LP_OK && in[k].added == 0)
      fprintf(stderr, "lp sweep merge: %s adds no new points\n", paths[k]);
    lp_row_free(in[k].cells, in[k].n);
    lp_row_close(&in[k].r);
  }
  if (rc == LP_OK)
    printf("merged %zu points from %d file%s into %s\n", written, n, n == 1 ? "" : "s", out);
  free(in);
  lp_row_free(sw.header, sw.ncols);
  return lp_cli_report(&err);
}

int lp_cmd_sweep(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "merge") == 0)
    return cmd_merge(argc, argv);
  lp_error err;
  lp_error_clear(&err);
  static lp_cli_scenario opts;
  static lp_sweep sw;
  memset(&opts, 0, sizeof opts); /* large, so static; fresh for each call (lp study calls twice) */
  memset(&sw, 0, sizeof sw);
  const char *out = NULL;
  int threads = 0, resume = 0, quiet = 0;
  long shard_k = 1, shard_n = 1;
  const char *varies[LP_SWEEP_MAX_AXES];
  int nvary = 0;
  sw.models = LP_SWEEP_REDUCED;
  lp_tolerances_default(&sw.tol);
  for (int i = 1; i < argc; i++) {
    int used = lp_cli_scenario_option(&opts, argc, argv, &i, &err);
    if (used < 0)
      return lp_cli_report(&err);
    if (used)
      continue;
    const char *a = argv[i], *v = NULL;
    if (strcmp(a, "--resume") == 0) {
      resume = 1;
    } else if (strcmp(a, "--quiet") == 0) {
      quiet = 1;
    } else if (!(v = lp_cli_value(argc, argv, &i, &err))) {
      return lp_cli_report(&err);
    } else if (strcmp(a, "--vary") == 0) {
      if (nvary == LP_SWEEP_MAX_AXES) {
        lp_fail(&err, LP_BAD_INPUT, "--vary: at most %d axes", LP_SWEEP_MAX_AXES);
        return lp_cli_report(&err);
      }
      varies[nvary++] = v;
    } else if (strcmp(a, "--out") == 0) {
      out = v;
    } else if (strcmp(a, "--model") == 0) {
      sw.models = strcmp(v, "reduced") == 0     ? LP_SWEEP_REDUCED
                  : strcmp(v, "multibody") == 0 ? LP_SWEEP_MULTIBODY
                  : strcmp(v, "both") == 0      ? LP_SWEEP_BOTH
                                                : 0;
      if (!sw.models) {
        lp_fail(&err, LP_BAD_INPUT, "--model '%s': expected reduced, multibody or both", v);
        return lp_cli_report(&err);
      }
    } else if (strcmp(a, "--threads") == 0) {
      long n;
      if (lp_cli_count(a, v, 1, 1024, &n, &err) != LP_OK)
        return lp_cli_report(&err);
      threads = (int)n;
    } else if (strcmp(a, "--shard") == 0) {
      char *end;
      shard_k = strtol(v, &end, 10);
      if (*end != '/' || (shard_n = strtol(end + 1, &end, 10), *end) || shard_n < 1 ||
          shard_k < 1 || shard_k > shard_n) {
        lp_fail(&err, LP_BAD_INPUT, "--shard '%s': expected K/N with 1 <= K <= N", v);
        return lp_cli_report(&err);
      }
    } else if (strcmp(a, "--also-preset") == 0) {
      lp_preset ap;
      if (lp_preset_parse(v, &ap) != 0) {
        lp_fail(&err, LP_BAD_INPUT, "--also-preset '%s': not a preset", v);
        return lp_cli_report(&err);
      }
      sw.also = 1;
      snprintf(sw.also_name, sizeof sw.also_name, "%s", v);
    } else if (strcmp(a, "--tol") == 0) {
      if (lp_tolerances_parse(&sw.tol, v, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--uncertain") == 0) {
      if (lp_sweep_add_random(&sw, v, &err) != LP_OK)
        return lp_cli_report(&err);
    } else if (strcmp(a, "--samples") == 0 || strcmp(a, "--seed") == 0) {
      char *end;
      unsigned long long n = strtoull(v, &end, 10);
      int samples = a[3] == 'a';
      if (*end || v[0] == '-' || (samples && (n < 1 || n > 100000000ULL))) {
        lp_fail(&err, LP_BAD_INPUT, "%s '%s': expected %s", a, v,
                samples ? "a count from 1 to 1e8" : "a non-negative integer");
        return lp_cli_report(&err);
      }
      if (samples)
        sw.samples = (size_t)n;
      else
        sw.seed = (unsigned long)n;
    } else {
      lp_fail(&err, LP_BAD_INPUT, "lp sweep: unknown option '%s'", a);
      return lp_cli_report(&err);
    }
  }
  if (!out) {
    lp_fail(&err, LP_BAD_INPUT, "lp sweep: --out FILE is required");
    return lp_cli_report(&err);
  }
  if (lp_output_probe(out, &err) != LP_OK)
    return lp_cli_report(&err);
  /* The base scenario: built and checked once, then copied for each point. */
  lp_scenario check;
  char desc[512];
  lp_base base = sw.models & LP_SWEEP_MULTIBODY ? LP_BASE_EXPERIMENT : LP_BASE_SCRIPT;
  opts.runs_multibody = (sw.models & LP_SWEEP_MULTIBODY) != 0;
  if (lp_cli_build_scenario(&opts, base, &check, desc, sizeof desc, &err) != LP_OK)
    return lp_cli_report(&err);
  lp_builder_init(&sw.base, LP_BASE_SCRIPT);
  sw.base.sc = check;
  sw.base.for_multibody = opts.runs_multibody;
  if (sw.also) { /* the same base, file and --set, with the other preset */
    static lp_cli_scenario also_opts;
    also_opts = opts;
    also_opts.preset = sw.also_name;
    also_opts.runs_multibody = 0;
    lp_scenario also_check;
    char also_desc[512];
    if (lp_cli_build_scenario(&also_opts, base, &also_check, also_desc, sizeof also_desc, &err) !=
        LP_OK)
      return lp_cli_report(&err);
    lp_builder_init(&sw.also_base, LP_BASE_SCRIPT);
    sw.also_base.sc = also_check;
  }
  for (int k = 0; k < nvary; k++)
    if (lp_sweep_add_axis(&sw, varies[k], &err) != LP_OK)
      return lp_cli_report(&err);
  if (lp_sweep_prepare(&sw, &err) != LP_OK)
    return lp_cli_report(&err);

  shard sh = {(size_t)(shard_k - 1), (size_t)shard_n, 0};
  if (sh.first < sw.npoints)
    sh.count = (sw.npoints - sh.first + sh.stride - 1) / sh.stride;
  size_t ran = 0, failed = 0;
  double seconds = 0;
  int rc = run_shard(&sw, &sh, out, resume, threads, quiet, &ran, &failed, &seconds, &err);
  if (rc == LP_OK)
    printf("lp sweep: %zu point%s (%zu run now, %zu resumed) of %zu in shard %ld/%ld, %zu failed, "
           "%.3g s; wrote %s\n",
           sh.count, sh.count == 1 ? "" : "s", ran, sh.count - ran, sw.npoints, shard_k, shard_n,
           failed, seconds, out);
  lp_sweep_free(&sw);
  return lp_cli_report(&err);
}
