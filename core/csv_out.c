/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "csv_out.h"

#include <csv.h>
#include <math.h>
#include <string.h>

int lp_csv_out_open(lp_csv_out *c, const char *path, lp_error *err) {
  memset(c, 0, sizeof *c);
  return lp_atomic_open(&c->file, path, err);
}

static void separator(lp_csv_out *c) {
  if (c->column++ > 0 && fputc(',', c->file.fp) == EOF)
    c->failed = 1;
}

void lp_csv_out_text(lp_csv_out *c, const char *text) {
  separator(c);
  if (csv_fwrite(c->file.fp, text, strlen(text)) != 0)
    c->failed = 1;
}

int lp_csv_write_cell(FILE *fp, const char *text) {
  if (strpbrk(text, ",\"\r\n") || (text[0] == ' ' || (text[0] && text[strlen(text) - 1] == ' ')))
    return csv_fwrite(fp, text, strlen(text));
  return fputs(text, fp) < 0 ? -1 : 0;
}

void lp_csv_out_cell(lp_csv_out *c, const char *text) {
  separator(c);
  if (lp_csv_write_cell(c->file.fp, text) != 0)
    c->failed = 1;
}

void lp_csv_out_number(lp_csv_out *c, double value) {
  separator(c);
  if (isfinite(value) && fprintf(c->file.fp, "%.10g", value) < 0)
    c->failed = 1;
}

void lp_csv_out_end_row(lp_csv_out *c) {
  if (fputc('\n', c->file.fp) == EOF)
    c->failed = 1;
  c->column = 0;
}

int lp_csv_out_close(lp_csv_out *c, lp_error *err) {
  if (c->failed) {
    lp_atomic_abort(&c->file);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output", c->file.path);
  }
  return lp_atomic_commit(&c->file, err);
}

void lp_csv_out_abort(lp_csv_out *c) { lp_atomic_abort(&c->file); }
