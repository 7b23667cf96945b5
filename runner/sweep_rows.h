/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sweep files (outputs, shards, journals) read one row at a time, so that a
 * resume or a merge holds a bounded number of rows whatever the file's size.
 * libcsv parses them, fed one line at a time: the byte offset after each
 * complete row is known, and a file cut short by a kill can be truncated to
 * its last whole row. */
#ifndef LP_SWEEP_ROWS_H
#define LP_SWEEP_ROWS_H

#include <csv.h>
#include <stdio.h>

#include "lp_error.h"

typedef struct lp_row_reader {
  FILE *fp;
  const char *path;
  int torn_ok; /* a last row without its line end is dropped, not an error */
  struct csv_parser parser;
  char **fields; /* the row being parsed */
  size_t nfields, fields_cap;
  char ***queue; /* complete rows not yet returned, and their widths */
  size_t *queue_n, queue_len, queue_head, queue_cap;
  size_t *queue_line;
  char *line;
  size_t line_cap, line_no;
  long long fed;   /* bytes given to the parser */
  long long end;   /* bytes up to the end of the last complete row */
  size_t row_line; /* line on which the row last returned ends */
  int row_ended_at_newline, done;
  lp_error *err;
} lp_row_reader;

/* Opens path. A missing file is code 2 unless missing_ok, which gives a
 * reader with no rows (fp NULL). torn_ok: see above (journals and partial
 * outputs, which a kill may cut mid-row). */
int lp_row_open(lp_row_reader *r, const char *path, int missing_ok, int torn_ok, lp_error *err);
/* The next row (the header first): 1 and *cells (malloc'd, the caller frees
 * them with lp_row_free), 0 at the end of the file, or the error code. */
int lp_row_next(lp_row_reader *r, char ***cells, size_t *ncells);
void lp_row_close(lp_row_reader *r);
void lp_row_free(char **cells, size_t n);

/* One row as the sweep writes it: cells through lp_csv_write_cell, commas,
 * a line end. Nonzero on a write error. */
int lp_row_write(FILE *fp, char *const *cells, size_t n);

/* 1 if a sweep row's status cell says the point failed ("failed", "bad-input"). */
int lp_sweep_status_failed(const char *status);
/* 1 if any model's status cell of a row under header (the columns named
 * *_status: the reduced model's, the chain's, each --also-preset's) says
 * the point failed, as lp_sweep_run_point's return does. */
int lp_sweep_row_failed(char *const *cells, char *const *header, size_t ncols);
/* 1 if the row is exactly the header. */
int lp_sweep_same_header(char **cells, size_t n, char *const *header, size_t ncols);
/* The point index of a row of a sweep of npoints points (its "point" and
 * "points" cells), checked; code 2 naming the file and line otherwise. */
int lp_sweep_row_point(const lp_row_reader *r, char **cells, size_t n, size_t ncols, size_t npoints,
                       size_t *point, lp_error *err);

#endif
