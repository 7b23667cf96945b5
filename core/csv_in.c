/* SPDX-License-Identifier: GPL-3.0-or-later */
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

static void free_cells(char **cells, size_t n) {
  for (size_t i = 0; i < n; i++)
    free(cells[i]);
  free(cells);
}

int lp_csv_cells_push(char ***cells, size_t *n, size_t *cap, const void *s, size_t len) {
  if (*n == *cap) {
    size_t more = *cap ? 2 * *cap : 16;
    char **grown = realloc(*cells, more * sizeof *grown);
    if (!grown)
      return -1;
    *cells = grown;
    *cap = more;
  }
  if (!((*cells)[*n] = copy(s ? s : "", s ? len : 0)))
    return -1;
  (*n)++;
  return 0;
}

static void on_field(void *s, size_t len, void *data) {
  reader *r = data;
  if (!r->err->code && lp_csv_cells_push(&r->row, &r->field, &r->row_cap, s, len) != 0)
    lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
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
  reader r = {t, path, err, 1, 0, 0, NULL, 0};
  size_t line;
  lp_csv_parse_file(path, 0, 0, NULL, on_field, on_row, &r, &line, err);
  drop_row(&r);
  free(r.row);
  if (err->code)
    lp_csv_table_free(t);
  return err->code;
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
  if (!r->err->code && lp_csv_cells_push(&r->cells, &r->ncells, &r->cap, s, len) != 0)
    lp_fail(r->err, LP_BAD_INPUT, "%s: out of memory", r->path);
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
    free_cells(r->cells, r->ncells);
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
  record_reader r = {out, path, err, 0, NULL, 0, 0};
  lp_csv_parse_file(path, 0, delim,
                    delim == '\t'  ? blank_not_tab
                    : delim == ' ' ? blank_not_space
                                   : blank,
                    record_field, record_end, &r, &r.line, err);
  free_cells(r.cells, r.ncells); /* a record the file's end cut short */
  if (err->code)
    lp_csv_records_free(out);
  return err->code;
}

void lp_csv_records_free(lp_csv_records *r) {
  for (size_t k = 0; k < r->n; k++)
    free_cells(r->rec[k].cells, r->rec[k].ncells);
  free(r->rec);
  memset(r, 0, sizeof *r);
}

int lp_csv_parse_file(const char *path, int options, unsigned char delim,
                      int (*space)(unsigned char), void (*on_field)(void *, size_t, void *),
                      void (*on_row)(int, void *), void *user, size_t *line, lp_error *err) {
  *line = 0;
  FILE *fp = lp_text_open(path, err);
  if (!fp)
    return err->code;
  struct csv_parser p;
  if (csv_init(&p, (unsigned char)(CSV_STRICT | CSV_STRICT_FINI | options)) != 0) {
    fclose(fp);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot start the CSV parser", path);
  }
  if (delim)
    csv_set_delim(&p, delim);
  if (space)
    csv_set_space_func(&p, space);
  char *text = NULL;
  size_t cap = 0;
  ssize_t len;
  /* One line at a time, so that each callback knows the line it is on. */
  while (!err->code && (len = getline(&text, &cap, fp)) > 0) {
    size_t next = ++*line;
    if (lp_text_check(path, text, (size_t)len, &next, err) != LP_OK)
      break;
    if (csv_parse(&p, text, (size_t)len, on_field, on_row, user) != (size_t)len)
      lp_fail(err, LP_BAD_INPUT, "%s:%zu: malformed CSV: %s", path, *line,
              csv_strerror(csv_error(&p)));
  }
  if (!err->code && ferror(fp))
    lp_fail(err, LP_BAD_INPUT, "%s: read error", path);
  if (!err->code && csv_fini(&p, on_field, on_row, user) != 0)
    lp_fail(err, LP_BAD_INPUT, "%s:%zu: malformed CSV (unterminated quoted field)", path, *line);
  free(text);
  csv_free(&p);
  fclose(fp);
  return err->code;
}
