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

#endif
