/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading any CSV into text cells with libcsv (sweep journals and shards,
 * whose rows mix numbers, statuses and messages). */
#ifndef LP_CSV_IN_H
#define LP_CSV_IN_H

#include <stddef.h>

#include "lp_error.h"

typedef struct lp_csv_table {
  size_t ncols, nrows;
  char **header; /* ncols */
  char **cells;  /* nrows x ncols, row-major */
} lp_csv_table;

/* Rows must all have the header's width. A missing file is code 2 unless
 * missing_ok, which gives an empty table with no header. */
int lp_csv_table_read(lp_csv_table *t, const char *path, int missing_ok, lp_error *err);
void lp_csv_table_free(lp_csv_table *t);
static inline const char *lp_csv_cell(const lp_csv_table *t, size_t row, size_t col) {
  return t->cells[row * t->ncols + col];
}

/* Every record of a delimited text file with the line it ends on, its cells
 * as text, rows of any width (measured-data files: Tracker's exports, whose
 * header rows end in a delimiter and data rows do not). delim: ',', '\t',
 * ';' or ' '. Empty lines are skipped. Code 2 on an unreadable file or a
 * malformed quoted field, naming the line. */
typedef struct lp_csv_record {
  size_t line;
  size_t ncells;
  char **cells;
} lp_csv_record;

typedef struct lp_csv_records {
  size_t n, cap;
  lp_csv_record *rec;
} lp_csv_records;

int lp_csv_records_read(lp_csv_records *out, const char *path, unsigned char delim, lp_error *err);

/* Appends a copy of a field libcsv hands over (len bytes at s; NULL: an
 * empty field) to the row *cells of *n cells and room for *cap, growing it;
 * -1 when out of memory. */
int lp_csv_cells_push(char ***cells, size_t *n, size_t *cap, const void *s, size_t len);

/* A user's CSV file through libcsv (csv_init's options; delim and space as
 * csv_set_delim and csv_set_space_func take them, 0 and NULL for the
 * defaults), one line at a time past a byte-order mark, *line the line
 * being parsed (1-based) when a callback runs. Code 2 naming the file and
 * line of a malformed record, a NUL byte or a read error. */
int lp_csv_parse_file(const char *path, int options, unsigned char delim,
                      int (*space)(unsigned char), void (*on_field)(void *, size_t, void *),
                      void (*on_row)(int, void *), void *user, size_t *line, lp_error *err);
void lp_csv_records_free(lp_csv_records *r);

#endif
