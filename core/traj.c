/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "traj.h"

#include <csv.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "csv_in.h"

const char *const lp_required_columns[LP_NREQUIRED] = {
    "t",     "heavy_y",   "heavy_vy",    "light_x",    "light_y",
    "theta", "theta_dot", "free_length", "wrap_angle", "tension_heavy"};

static char *dup_string(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d)
    memcpy(d, s, n);
  return d;
}

int lp_traj_init(lp_traj *tr, const char *const *extra, size_t nextra, lp_error *err) {
  memset(tr, 0, sizeof *tr);
  tr->ncols = LP_NREQUIRED + nextra;
  tr->names = calloc(tr->ncols, sizeof *tr->names);
  if (!tr->names)
    return lp_fail(err, LP_SIM_FAILED, "out of memory");
  for (size_t i = 0; i < tr->ncols; i++) {
    tr->names[i] = dup_string(i < LP_NREQUIRED ? lp_required_columns[i] : extra[i - LP_NREQUIRED]);
    if (!tr->names[i])
      return lp_fail(err, LP_SIM_FAILED, "out of memory");
  }
  return LP_OK;
}

int lp_traj_init_named(lp_traj *tr, const char *const *names, size_t n, lp_error *err) {
  memset(tr, 0, sizeof *tr);
  tr->ncols = n;
  tr->names = calloc(n, sizeof *tr->names);
  if (!tr->names)
    return lp_fail(err, LP_SIM_FAILED, "out of memory");
  for (size_t i = 0; i < n; i++)
    if (!(tr->names[i] = dup_string(names[i])))
      return lp_fail(err, LP_SIM_FAILED, "out of memory");
  return LP_OK;
}

void lp_traj_free(lp_traj *tr) {
  if (tr->names)
    for (size_t i = 0; i < tr->ncols; i++)
      free(tr->names[i]);
  free(tr->names);
  free(tr->data);
  memset(tr, 0, sizeof *tr);
}

static int reserve_row(lp_traj *tr) {
  if (tr->nrows < tr->cap)
    return 0;
  size_t cap = tr->cap ? 2 * tr->cap : 256;
  double *d = realloc(tr->data, cap * tr->ncols * sizeof *d);
  if (!d)
    return -1;
  tr->data = d;
  tr->cap = cap;
  return 0;
}

int lp_traj_append(lp_traj *tr, const double *row, lp_error *err) {
  for (size_t c = 0; c < tr->ncols; c++)
    if (!isfinite(row[c]))
      return lp_fail(err, LP_SIM_FAILED, "non-finite %s = %g at t = %.9g s", tr->names[c], row[c],
                     row[0]);
  if (reserve_row(tr) != 0)
    return lp_fail(err, LP_SIM_FAILED, "out of memory for %zu output rows", tr->nrows + 1);
  memcpy(tr->data + tr->nrows * tr->ncols, row, tr->ncols * sizeof *row);
  tr->nrows++;
  return LP_OK;
}

int lp_traj_column(const lp_traj *tr, const char *name) {
  for (size_t i = 0; i < tr->ncols; i++)
    if (strcmp(tr->names[i], name) == 0)
      return (int)i;
  return -1;
}

int lp_traj_write_csv(const lp_traj *tr, const char *path, lp_error *err) {
  lp_atomic_file f;
  if (lp_atomic_open(&f, path, err) != LP_OK)
    return err->code;
  int bad = 0;
  for (size_t c = 0; c < tr->ncols && !bad; c++) {
    if (c && fputc(',', f.fp) == EOF)
      bad = 1;
    if (csv_fwrite(f.fp, tr->names[c], strlen(tr->names[c])) != 0)
      bad = 1;
  }
  if (fputc('\n', f.fp) == EOF)
    bad = 1;
  for (size_t r = 0; r < tr->nrows && !bad; r++) {
    const double *row = tr->data + r * tr->ncols;
    for (size_t c = 0; c < tr->ncols; c++)
      if (fprintf(f.fp, c ? ",%.12g" : "%.12g", row[c]) < 0)
        bad = 1;
    if (fputc('\n', f.fp) == EOF)
      bad = 1;
  }
  if (bad) {
    int e = errno;
    lp_atomic_abort(&f);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", path, strerror(e));
  }
  return lp_atomic_commit(&f, err);
}

/* Reading: libcsv hands over fields and row ends; rows are checked as they end. */
typedef struct reader {
  lp_traj *tr;
  const char *path;
  lp_error *err;
  const char *const *required;
  size_t nrequired;
  const char *increasing; /* column that must strictly increase, or NULL */
  size_t line;            /* current row's line number (1 = header) */
  size_t field;           /* field index within the row */
  double *row;
  int header_done;
} reader;

static void on_field(void *s, size_t len, void *data) {
  reader *rd = data;
  if (rd->err->code != LP_OK)
    return;
  const char *text = s ? (const char *)s : "";
  (void)len;
  if (!rd->header_done) {
    char **names = realloc(rd->tr->names, (rd->tr->ncols + 1) * sizeof *names);
    if (!names) {
      lp_fail(rd->err, LP_BAD_INPUT, "%s: out of memory", rd->path);
      return;
    }
    rd->tr->names = names;
    names[rd->tr->ncols] = dup_string(text);
    if (!names[rd->tr->ncols]) {
      lp_fail(rd->err, LP_BAD_INPUT, "%s: out of memory", rd->path);
      return;
    }
    rd->tr->ncols++;
    rd->field++;
    return;
  }
  if (rd->field >= rd->tr->ncols) {
    rd->field++;
    return; /* reported at the row's end with the row's width */
  }
  char *end;
  errno = 0;
  double v = strtod(text, &end);
  while (*end == ' ' || *end == '\t' || *end == '\r')
    end++;
  if (end == text || *end != '\0') {
    lp_fail(rd->err, LP_BAD_INPUT, "%s:%zu: column %s: '%s' is not a number", rd->path, rd->line,
            rd->tr->names[rd->field], text);
    return;
  }
  if (!isfinite(v)) {
    lp_fail(rd->err, LP_BAD_INPUT, "%s:%zu: column %s: non-finite value '%s'", rd->path, rd->line,
            rd->tr->names[rd->field], text);
    return;
  }
  rd->row[rd->field++] = v;
}

static void on_row(int c, void *data) {
  (void)c;
  reader *rd = data;
  if (rd->err->code != LP_OK) {
    rd->line++;
    return;
  }
  if (!rd->header_done) {
    rd->header_done = 1;
    for (size_t i = 0; i < rd->nrequired; i++) {
      if (lp_traj_column(rd->tr, rd->required[i]) < 0) {
        lp_fail(rd->err, LP_BAD_INPUT, "%s:1: missing required column '%s'", rd->path,
                rd->required[i]);
        return;
      }
    }
    rd->row = malloc(rd->tr->ncols * sizeof *rd->row);
    if (!rd->row)
      lp_fail(rd->err, LP_BAD_INPUT, "%s: out of memory", rd->path);
  } else {
    if (rd->field != rd->tr->ncols) {
      lp_fail(rd->err, LP_BAD_INPUT, "%s:%zu: row has %zu fields, the header has %zu", rd->path,
              rd->line, rd->field, rd->tr->ncols);
      return;
    }
    int tcol = rd->increasing ? lp_traj_column(rd->tr, rd->increasing) : -1;
    if (tcol >= 0 && rd->tr->nrows > 0 &&
        !(rd->row[tcol] > lp_traj_at(rd->tr, rd->tr->nrows - 1, (size_t)tcol))) {
      lp_fail(rd->err, LP_BAD_INPUT, "%s:%zu: %s %.12g is not after the previous row's %.12g",
              rd->path, rd->line, rd->increasing, rd->row[tcol],
              lp_traj_at(rd->tr, rd->tr->nrows - 1, (size_t)tcol));
      return;
    }
    if (reserve_row(rd->tr) != 0) {
      lp_fail(rd->err, LP_BAD_INPUT, "%s: out of memory", rd->path);
      return;
    }
    memcpy(rd->tr->data + rd->tr->nrows * rd->tr->ncols, rd->row, rd->tr->ncols * sizeof(double));
    rd->tr->nrows++;
  }
  rd->line++;
  rd->field = 0;
}

int lp_traj_read_csv(lp_traj *tr, const char *path, lp_error *err) {
  return lp_table_read_csv(tr, path, lp_required_columns, LP_NREQUIRED, "t", err);
}

int lp_table_read_csv(lp_traj *tr, const char *path, const char *const *required, size_t nrequired,
                      const char *increasing, lp_error *err) {
  memset(tr, 0, sizeof *tr);
  reader rd = {tr, path, err, required, nrequired, increasing, 1, 0, NULL, 0};
  size_t line;
  lp_csv_parse_file(path, CSV_APPEND_NULL, 0, NULL, on_field, on_row, &rd, &line, err);
  free(rd.row);
  if (err->code == LP_OK && !rd.header_done)
    lp_fail(err, LP_BAD_INPUT, "%s: empty file (no header row)", path);
  if (err->code == LP_OK && tr->nrows == 0)
    lp_fail(err, LP_BAD_INPUT, "%s: no data rows after the header", path);
  if (err->code != LP_OK) {
    lp_traj_free(tr);
    return err->code;
  }
  return LP_OK;
}
