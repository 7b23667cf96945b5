/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing result tables as CSV: text cells through libcsv's quoting, numbers
 * as they are, a missing number as an empty cell. Atomic like every output. */
#ifndef LP_CSV_OUT_H
#define LP_CSV_OUT_H

#include "atomic_file.h"

typedef struct lp_csv_out {
  lp_atomic_file file;
  int column;
  int failed;
} lp_csv_out;

int lp_csv_out_open(lp_csv_out *c, const char *path, lp_error *err);
void lp_csv_out_text(lp_csv_out *c, const char *text);
void lp_csv_out_number(lp_csv_out *c, double value); /* NaN: empty cell */
/* A cell as text, quoted by libcsv only where CSV needs it (a comma, quote or
 * line break in it), so numbers stay bare. */
void lp_csv_out_cell(lp_csv_out *c, const char *text);
/* The same rule for any stream (journals written as rows finish). */
int lp_csv_write_cell(FILE *fp, const char *text);
void lp_csv_out_end_row(lp_csv_out *c);
int lp_csv_out_close(lp_csv_out *c, lp_error *err);
void lp_csv_out_abort(lp_csv_out *c);

#endif
