#include "csv_in.h"

#include <csv.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "text_file.h"

typedef struct reader {
  lp_csv_table *t;
  const char *path;
  lp_error *err;
  size_t line, field, cap;
  char **row;
  size_t row_cap;
} reader;

static char *copy(const void *s, size_t n) {
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, s, n);
    d[n] = '\0';
  }
  return d;
}

static void on_field(void *s, size_t len, void *data) {
  reader *r = data;
  if (r->err->code)
    return;
  if (r->field >= r->row_cap) {
    size_t cap = r->row_cap ? 2 * r->row_cap : 32;
    char **row = realloc(r->row, cap * sizeof *row);
    if (!row) {
      lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
      return;
    }
    r->row = row;
    r->row_cap = cap;
  }
  r->row[r->field] = copy(s ? s : "", s ? len : 0);
  if (!r->row[r->field]) {
    lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
    return;
  }
  r->field++;
}

static void drop_row(reader *r) {
  for (size_t i = 0; i < r->field; i++)
    free(r->row[i]);
  r->field = 0;
}

static void on_row(int c, void *data) {
  (void)c;
  reader *r = data;
  lp_csv_table *t = r->t;
  if (r->err->code) {
    drop_row(r);
    return;
  }
  if (!t->header) {
    t->ncols = r->field;
    t->header = malloc(r->field * sizeof *t->header);
    if (!t->header) {
      lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
      drop_row(r);
      return;
    }
    memcpy(t->header, r->row, r->field * sizeof *r->row);
    r->field = 0;
  } else if (r->field != t->ncols) {
    lp_fail(r->err, LP_BAD_INPUT, "%s:%zu: row has %zu fields, the header has %zu", r->path,
            r->line, r->field, t->ncols);
    drop_row(r);
  } else {
    if (t->nrows == r->cap) {
      size_t cap = r->cap ? 2 * r->cap : 64;
      char **cells = realloc(t->cells, cap * t->ncols * sizeof *cells);
      if (!cells) {
        lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
        drop_row(r);
        return;
      }
      t->cells = cells;
      r->cap = cap;
    }
    memcpy(t->cells + t->nrows * t->ncols, r->row, t->ncols * sizeof *r->row);
    t->nrows++;
    r->field = 0;
  }
  r->line++;
}

int lp_csv_table_read(lp_csv_table *t, const char *path, int missing_ok, lp_error *err) {
  memset(t, 0, sizeof *t);
  if (missing_ok && access(path, F_OK) != 0 && errno == ENOENT)
    return LP_OK;
  FILE *fp = lp_text_open(path, err);
  if (!fp)
    return err->code;
  struct csv_parser p;
  if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI) != 0) {
    fclose(fp);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot start the CSV parser", path);
  }
  reader r = {t, path, err, 1, 0, 0, NULL, 0};
  char buf[65536];
  size_t n, text_line = 1;
  while (!err->code && (n = fread(buf, 1, sizeof buf, fp)) > 0)
    if (lp_text_check(path, buf, n, &text_line, err) == LP_OK &&
        csv_parse(&p, buf, n, on_field, on_row, &r) != n)
      lp_fail(err, LP_BAD_INPUT, "%s:%zu: malformed CSV: %s", path, r.line,
              csv_strerror(csv_error(&p)));
  if (!err->code && csv_fini(&p, on_field, on_row, &r) != 0)
    lp_fail(err, LP_BAD_INPUT, "%s:%zu: malformed CSV (unterminated quoted field)", path, r.line);
  drop_row(&r);
  free(r.row);
  csv_free(&p);
  fclose(fp);
  if (err->code) {
    lp_csv_table_free(t);
    return err->code;
  }
  return LP_OK;
}

void lp_csv_table_free(lp_csv_table *t) {
  for (size_t i = 0; i < t->ncols && t->header; i++)
    free(t->header[i]);
  for (size_t i = 0; i < t->nrows * t->ncols; i++)
    free(t->cells[i]);
  free(t->header);
  free(t->cells);
  memset(t, 0, sizeof *t);
}

/* ---------- records with their line numbers (measured data) ---------- */

typedef struct record_reader {
  lp_csv_records *out;
  const char *path;
  lp_error *err;
  size_t line;
  char **cells;
  size_t ncells, cap;
} record_reader;

static void record_field(void *s, size_t len, void *data) {
  record_reader *r = data;
  if (r->err->code)
    return;
  if (r->ncells == r->cap) {
    size_t cap = r->cap ? 2 * r->cap : 16;
    char **cells = realloc(r->cells, cap * sizeof *cells);
    if (!cells) {
      lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
      return;
    }
    r->cells = cells;
    r->cap = cap;
  }
  if (!(r->cells[r->ncells] = copy(s ? s : "", s ? len : 0))) {
    lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
    return;
  }
  r->ncells++;
}

static void record_end(int c, void *data) {
  (void)c;
  record_reader *r = data;
  lp_csv_records *o = r->out;
  if (!r->err->code && o->n == o->cap) {
    size_t cap = o->cap ? 2 * o->cap : 64;
    lp_csv_record *rec = realloc(o->rec, cap * sizeof *rec);
    if (!rec)
      lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
    else {
      o->rec = rec;
      o->cap = cap;
    }
  }
  if (r->err->code) {
    for (size_t i = 0; i < r->ncells; i++)
      free(r->cells[i]);
    free(r->cells);
  } else {
    o->rec[o->n++] = (lp_csv_record){r->line, r->ncells, r->cells};
  }
  r->cells = NULL;
  r->ncells = r->cap = 0;
}

/* The blanks trimmed around unquoted cells: spaces and tabs, but never the
 * delimiter itself. */
static int blank_not_tab(unsigned char c) { return c == ' '; }
static int blank_not_space(unsigned char c) { return c == '\t'; }
static int blank(unsigned char c) { return c == ' ' || c == '\t'; }

int lp_csv_records_read(lp_csv_records *out, const char *path, unsigned char delim, lp_error *err) {
  memset(out, 0, sizeof *out);
  FILE *fp = lp_text_open(path, err);
  if (!fp)
    return err->code;
  struct csv_parser p;
  if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI) != 0) {
    fclose(fp);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot start the CSV parser", path);
  }
  csv_set_delim(&p, delim);
  csv_set_space_func(&p, delim == '\t' ? blank_not_tab : delim == ' ' ? blank_not_space : blank);
  record_reader r = {out, path, err, 0, NULL, 0, 0};
  char *line = NULL;
  size_t cap = 0;
  ssize_t len;
  /* One line at a time, so that each record is tagged with the line it ends on. */
  while (!err->code && (len = getline(&line, &cap, fp)) > 0) {
    r.line++;
    size_t text_line = r.line;
    if (lp_text_check(path, line, (size_t)len, &text_line, err) != LP_OK)
      break;
    if (csv_parse(&p, line, (size_t)len, record_field, record_end, &r) != (size_t)len)
      lp_fail(err, LP_BAD_INPUT, "%s:%zu: malformed line: %s", path, r.line,
              csv_strerror(csv_error(&p)));
  }
  if (!err->code && ferror(fp))
    lp_fail(err, LP_BAD_INPUT, "%s: read error", path);
  if (!err->code && csv_fini(&p, record_field, record_end, &r) != 0)
    lp_fail(err, LP_BAD_INPUT, "%s:%zu: malformed line (unterminated quoted field)", path, r.line);
  for (size_t i = 0; i < r.ncells; i++)
    free(r.cells[i]);
  free(r.cells);
  free(line);
  csv_free(&p);
  fclose(fp);
  if (err->code) {
    lp_csv_records_free(out);
    return err->code;
  }
  return LP_OK;
}

void lp_csv_records_free(lp_csv_records *r) {
  for (size_t k = 0; k < r->n; k++) {
    for (size_t i = 0; i < r->rec[k].ncells; i++)
      free(r->rec[k].cells[i]);
    free(r->rec[k].cells);
  }
  free(r->rec);
  memset(r, 0, sizeof *r);
}
