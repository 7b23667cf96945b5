/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sweep_rows.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "csv_in.h"
#include "csv_out.h"

void lp_row_free(char **cells, size_t n) {
  if (!cells)
    return;
  for (size_t i = 0; i < n; i++)
    free(cells[i]);
  free(cells);
}

static void on_field(void *s, size_t len, void *data) {
  lp_row_reader *r = data;
  r->row_ended_at_newline = 0;
  if (!r->err->code && lp_csv_cells_push(&r->fields, &r->nfields, &r->fields_cap, s, len) != 0)
    lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
}

static void on_row(int c, void *data) {
  lp_row_reader *r = data;
  r->row_ended_at_newline = c == '\n' || c == '\r';
  char **cells = r->nfields ? realloc(r->fields, r->nfields * sizeof *cells) : NULL;
  if (r->err->code || !cells || r->done) {
    /* An error, or the cut-short last row of a journal (r->done): dropped. */
    lp_row_free(r->fields, r->nfields);
    r->fields = NULL;
    r->nfields = r->fields_cap = 0;
    if (!r->err->code && r->done && !r->torn_ok)
      lp_fail(r->err, LP_BAD_INPUT, "%s:%zu: the last row has no line end (cut short?)", r->path,
              r->line_no);
    return;
  }
  if (r->queue_len == r->queue_cap) {
    size_t cap = r->queue_cap ? 2 * r->queue_cap : 8;
    char ***q = realloc(r->queue, cap * sizeof *q);
    size_t *qn = q ? realloc(r->queue_n, cap * sizeof *qn) : NULL;
    size_t *ql = qn ? realloc(r->queue_line, cap * sizeof *ql) : NULL;
    if (q)
      r->queue = q;
    if (qn)
      r->queue_n = qn;
    if (!ql) {
      lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
      lp_row_free(cells, r->nfields);
      r->fields = NULL;
      r->nfields = r->fields_cap = 0;
      return;
    }
    r->queue_line = ql;
    r->queue_cap = cap;
  }
  r->queue[r->queue_len] = cells;
  r->queue_n[r->queue_len] = r->nfields;
  r->queue_line[r->queue_len] = r->line_no;
  r->queue_len++;
  r->fields = NULL;
  r->nfields = r->fields_cap = 0;
}

int lp_row_open(lp_row_reader *r, const char *path, int missing_ok, int torn_ok, lp_error *err) {
  memset(r, 0, sizeof *r);
  r->path = path;
  r->torn_ok = torn_ok;
  r->err = err;
  r->fp = fopen(path, "rb");
  if (!r->fp) {
    r->done = 1;
    if (missing_ok && errno == ENOENT)
      return LP_OK;
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot read: %s", path, strerror(errno));
  }
  if (csv_init(&r->parser, CSV_STRICT | CSV_STRICT_FINI) != 0) {
    fclose(r->fp);
    r->fp = NULL;
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot start the CSV parser", path);
  }
  return LP_OK;
}

/* Feeds lines until a row is complete or the file ends. */
static void fill(lp_row_reader *r) {
  while (!r->err->code && !r->done && r->queue_head == r->queue_len) {
    r->queue_head = r->queue_len = 0;
    ssize_t n = getline(&r->line, &r->line_cap, r->fp);
    if (n < 0) {
      if (ferror(r->fp)) {
        lp_fail(r->err, LP_BAD_INPUT, "%s: read error: %s", r->path, strerror(errno));
        return;
      }
      r->done = 1; /* rows the end of the file completes are cut short */
      if (csv_fini(&r->parser, on_field, on_row, r) != 0 && !r->torn_ok)
        lp_fail(r->err, LP_BAD_INPUT, "%s:%zu: malformed CSV (unterminated quoted field)", r->path,
                r->line_no);
      lp_row_free(r->fields, r->nfields);
      r->fields = NULL;
      r->nfields = r->fields_cap = 0;
      return;
    }
    r->line_no++;
    if (csv_parse(&r->parser, r->line, (size_t)n, on_field, on_row, r) != (size_t)n) {
      lp_fail(r->err, LP_BAD_INPUT, "%s:%zu: malformed CSV: %s", r->path, r->line_no,
              csv_strerror(csv_error(&r->parser)));
      return;
    }
    r->fed += n;
    if (r->row_ended_at_newline)
      r->end = r->fed;
  }
}

int lp_row_next(lp_row_reader *r, char ***cells, size_t *ncells) {
  *cells = NULL;
  *ncells = 0;
  if (!r->fp)
    return 0;
  fill(r);
  if (r->err->code)
    return r->err->code;
  if (r->queue_head == r->queue_len)
    return 0;
  *cells = r->queue[r->queue_head];
  *ncells = r->queue_n[r->queue_head];
  r->row_line = r->queue_line[r->queue_head];
  r->queue[r->queue_head++] = NULL;
  return 1;
}

void lp_row_close(lp_row_reader *r) {
  if (r->fp) {
    csv_free(&r->parser);
    fclose(r->fp);
  }
  for (size_t i = r->queue_head; i < r->queue_len; i++)
    lp_row_free(r->queue[i], r->queue_n[i]);
  lp_row_free(r->fields, r->nfields);
  free(r->queue);
  free(r->queue_n);
  free(r->queue_line);
  free(r->line);
  memset(r, 0, sizeof *r);
}

int lp_row_write(FILE *fp, char *const *cells, size_t n) {
  int bad = 0;
  for (size_t c = 0; c < n; c++) {
    if (c && fputc(',', fp) == EOF)
      bad = 1;
    if (lp_csv_write_cell(fp, cells[c]) != 0)
      bad = 1;
  }
  if (fputc('\n', fp) == EOF)
    bad = 1;
  return bad;
}

int lp_sweep_status_failed(const char *status) {
  return strcmp(status, "failed") == 0 || strcmp(status, "bad-input") == 0;
}

int lp_sweep_row_failed(char *const *cells, char *const *header, size_t ncols) {
  static const char suffix[] = "_status";
  const size_t ns = sizeof suffix - 1;
  for (size_t c = 0; c < ncols; c++) {
    size_t n = strlen(header[c]);
    if (n > ns && strcmp(header[c] + n - ns, suffix) == 0 && lp_sweep_status_failed(cells[c]))
      return 1;
  }
  return 0;
}

int lp_sweep_same_header(char **cells, size_t n, char *const *header, size_t ncols) {
  if (n != ncols)
    return 0;
  for (size_t c = 0; c < n; c++)
    if (strcmp(cells[c], header[c]) != 0)
      return 0;
  return 1;
}

/* A row of a sweep of npoints points: its point index, checked. */
int lp_sweep_row_point(const lp_row_reader *r, char **cells, size_t n, size_t ncols, size_t npoints,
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
