/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Joining a sweep's shards: their rows in point order, read row by row
 * (each shard is in point order) and merged like sorted runs; every point
 * must be there. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv_out.h"
#include "sweep.h"
#include "sweep_rows.h"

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
  if (lp_sweep_row_point(&in->r, in->cells, in->n, sw->ncols, sw->npoints, &in->point, err) !=
      LP_OK)
    return err->code;
  if (had && in->point <= before)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: point %zu after point %zu: not in point order",
                   in->r.path, in->r.row_line, in->point, before);
  return LP_OK;
}

/* Opens every shard and reads its header; the first sets the columns. */
static int open_inputs(merge_input *in, const char *const *paths, size_t n, lp_sweep *sw,
                       lp_error *err) {
  int rc = LP_OK;
  for (size_t k = 0; k < n && rc == LP_OK; k++) {
    if ((rc = lp_row_open(&in[k].r, paths[k], 0, 0, err)) != LP_OK)
      break;
    char **head;
    size_t nh;
    int got = lp_row_next(&in[k].r, &head, &nh);
    if (got < 0) {
      rc = got;
    } else if (got == 0 || nh < 2 || strcmp(head[0], "point") || strcmp(head[1], "points")) {
      rc = lp_fail(err, LP_BAD_INPUT, "%s:1: not a sweep output (no point,points columns)",
                   paths[k]);
    } else if (k == 0) {
      sw->header = head;
      sw->ncols = nh;
      head = NULL;
    } else if (!lp_sweep_same_header(head, nh, sw->header, sw->ncols)) {
      rc = lp_fail(err, LP_BAD_INPUT, "%s:1: its columns are not those of %s", paths[k], paths[0]);
    }
    lp_row_free(head, nh);
  }
  for (size_t k = 0; k < n && rc == LP_OK; k++)
    rc = merge_next(&in[k], sw, err);
  if (rc == LP_OK && sw->npoints == 0)
    rc = lp_fail(err, LP_BAD_INPUT, "%s: no rows in any shard", paths[0]);
  return rc;
}

/* Writes the rows in point order, the smallest next point of any shard
 * first; a point two shards hold is written once. */
static int write_merged(merge_input *in, size_t n, lp_sweep *sw, lp_csv_out *c,
                        missing_points *miss, size_t *written, lp_error *err) {
  size_t next = 0; /* the point the output needs */
  for (size_t k = 0; k < sw->ncols; k++)
    lp_csv_out_cell(c, sw->header[k]);
  lp_csv_out_end_row(c);
  int rc = LP_OK;
  while (rc == LP_OK) {
    merge_input *b = NULL;
    for (size_t k = 0; k < n; k++)
      if (in[k].has && (!b || in[k].point < b->point))
        b = &in[k];
    if (!b)
      break;
    if (b->point >= next) { /* else a point another shard gave already */
      note_missing(miss, next, b->point);
      for (size_t col = 0; col < sw->ncols; col++)
        lp_csv_out_cell(c, b->cells[col]);
      lp_csv_out_end_row(c);
      next = b->point + 1;
      (*written)++;
      b->added++;
    }
    rc = merge_next(b, sw, err);
  }
  if (rc == LP_OK)
    note_missing(miss, next, sw->npoints);
  if (rc == LP_OK && miss->count) {
    char list[512];
    describe_missing(miss, sw->npoints, list, sizeof list);
    rc = lp_fail(err, LP_BAD_INPUT, "the shards hold %zu of %zu points; %zu missing: %s", *written,
                 sw->npoints, miss->count, list);
  }
  return rc;
}

int lp_sweep_merge(const char *const *paths, size_t n, const char *out, size_t *written,
                   size_t *added, lp_error *err) {
  *written = 0;
  merge_input *in = calloc(n, sizeof *in);
  lp_sweep sw;
  memset(&sw, 0, sizeof sw);
  int rc = in ? open_inputs(in, paths, n, &sw, err) : lp_fail(err, LP_BAD_INPUT, "out of memory");
  lp_csv_out c;
  if (rc == LP_OK)
    rc = lp_csv_out_open(&c, out, err);
  if (rc == LP_OK) {
    missing_points miss = {0, {0}, 0, 0, 1};
    rc = write_merged(in, n, &sw, &c, &miss, written, err);
    if (rc == LP_OK)
      rc = lp_csv_out_close(&c, err);
    else
      lp_csv_out_abort(&c);
  }
  for (size_t k = 0; in && k < n; k++) {
    added[k] = in[k].added;
    lp_row_free(in[k].cells, in[k].n);
    lp_row_close(&in[k].r);
  }
  free(in);
  lp_row_free(sw.header, sw.ncols);
  return rc;
}
