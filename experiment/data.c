/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Which kind of measured-data file a path holds, from its content, and the
 * helpers its readers share. */
#include "data.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "csv_in.h"
#include "text_file.h"
#include "traj.h"

int lp_data_reserve(void **items, size_t *cap, size_t n, size_t size, lp_error *err) {
  if (n < *cap)
    return LP_OK;
  size_t more = *cap ? 2 * *cap : 64;
  void *grown = realloc(*items, more * size);
  if (!grown)
    return lp_fail(err, LP_BAD_INPUT, "out of memory reading the data");
  *items = grown;
  *cap = more;
  return LP_OK;
}

const lp_csv_record *lp_data_header(const char *path, const lp_csv_records *recs, lp_error *err) {
  if (recs->n < 2) {
    lp_fail(err, LP_BAD_INPUT, "%s: no data rows after the header", path);
    return NULL;
  }
  const lp_csv_record *h = &recs->rec[0];
  if (h->ncells > LP_DATA_MAX_COLUMNS) {
    lp_fail(err, LP_BAD_INPUT, "%s:%zu: more than %d columns", path, h->line, LP_DATA_MAX_COLUMNS);
    return NULL;
  }
  for (size_t c = 0; c < h->ncells; c++)
    for (size_t o = 0; o < c; o++)
      if (h->cells[c][0] && strcmp(h->cells[o], h->cells[c]) == 0) {
        lp_fail(err, LP_BAD_INPUT, "%s:%zu: column '%s' appears twice", path, h->line, h->cells[c]);
        return NULL;
      }
  return h;
}

int lp_data_row_time(const char *path, const lp_csv_record *row, int decimal_comma, double *t_prev,
                     double *t, lp_error *err) {
  if (lp_data_number(row->cells[0], decimal_comma, t) != 0)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column t: '%s' is not a number", path, row->line,
                   row->cells[0]);
  if (!(*t > *t_prev))
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: t %.12g is not after the previous row's %.12g", path,
                   row->line, *t, *t_prev);
  *t_prev = *t;
  return LP_OK;
}

int lp_data_add(lp_dataset *ds, const lp_datum *d, lp_error *err) {
  if (lp_data_reserve((void **)&ds->d, &ds->cap, ds->n, sizeof *ds->d, err) != LP_OK)
    return err->code;
  ds->d[ds->n++] = *d;
  if ((d->kind == LP_MEASURE_COLUMN || d->kind == LP_MEASURE_HEAVY_Y_ROD) && d->t > ds->t_max)
    ds->t_max = d->t;
  return LP_OK;
}

int lp_data_number(const char *cell, int decimal_comma, double *out) {
  while (*cell == ' ' || *cell == '\t')
    cell++;
  if (*cell == '\0')
    return 1;
  char buf[128];
  size_t n = strlen(cell);
  if (n >= sizeof buf)
    return -1;
  memcpy(buf, cell, n + 1);
  while (n > 0 && (buf[n - 1] == ' ' || buf[n - 1] == '\t' || buf[n - 1] == '\r'))
    buf[--n] = '\0';
  if (decimal_comma)
    for (char *c = buf; *c; c++)
      if (*c == ',')
        *c = '.';
  char *end;
  errno = 0;
  double v = strtod(buf, &end);
  if (end == buf || *end != '\0' || !isfinite(v))
    return -1;
  *out = v;
  return 0;
}

int lp_data_track_option(lp_data_options *o, const char *arg, lp_error *err) {
  const char *eq = strrchr(arg, '=');
  if (!eq || eq == arg || (strcmp(eq + 1, "heavy") != 0 && strcmp(eq + 1, "light") != 0))
    return lp_fail(err, LP_BAD_INPUT, "--track '%s': expected NAME=heavy or NAME=light", arg);
  if (o->ntracks == LP_DATA_MAX_TRACKS)
    return lp_fail(err, LP_BAD_INPUT, "--track: at most %d", LP_DATA_MAX_TRACKS);
  if ((size_t)(eq - arg) >= sizeof o->tracks[0].name)
    return lp_fail(err, LP_BAD_INPUT, "--track '%s': name too long", arg);
  snprintf(o->tracks[o->ntracks].name, sizeof o->tracks[0].name, "%.*s", (int)(eq - arg), arg);
  o->tracks[o->ntracks].bob = strcmp(eq + 1, "heavy") == 0 ? LP_BOB_HEAVY : LP_BOB_LIGHT;
  o->tracks[o->ntracks].used = 0;
  o->ntracks++;
  return LP_OK;
}

int lp_data_check_tracks(const lp_data_options *opt, lp_error *err) {
  for (int i = 0; i < opt->ntracks; i++)
    if (!opt->tracks[i].used)
      return lp_fail(err, LP_BAD_INPUT, "--track '%s': no Tracker file has a track of that name",
                     opt->tracks[i].name);
  return LP_OK;
}

#define PEEK_LINES 3
#define PEEK_LEN 4096

/* The first non-empty lines, raw (for telling the kinds apart). */
static int first_lines(const char *path, char lines[PEEK_LINES][PEEK_LEN], lp_error *err) {
  FILE *fp = lp_text_open(path, err);
  if (!fp)
    return err->code;
  for (int k = 0; k < PEEK_LINES; k++)
    lines[k][0] = '\0';
  int k = 0;
  char *buf = NULL;
  size_t cap = 0, line = 1;
  ssize_t n;
  while (k < PEEK_LINES && (n = getline(&buf, &cap, fp)) > 0) {
    if (lp_text_check(path, buf, (size_t)n, &line, err) != LP_OK)
      break;
    size_t len = strcspn(buf, "\r\n");
    if (len >= PEEK_LEN)
      len = PEEK_LEN - 1;
    buf[len] = '\0';
    if (len > 0)
      memcpy(lines[k++], buf, len + 1);
  }
  free(buf);
  fclose(fp);
  return err->code;
}

/* The delimiter of a Tracker header line "t<d>x<d>y...": the character after t. */
static int tracker_delimiter(const char *header, unsigned char *delim) {
  if (header[0] != 't' || !strchr("\t,; ", header[1]) || header[1] == '\0')
    return -1;
  *delim = (unsigned char)header[1];
  return 0;
}

/* Is every cell of a comma header one of the trajectory's names (or a
 * <name>_sigma)? A loose test: the trajectory reader checks each name. */
static int looks_like_trajectory(const char *line) {
  return strncmp(line, "t,", 2) == 0 && strstr(line, "\t") == NULL;
}

int lp_data_read(lp_dataset *ds, const char *path, lp_data_options *opt, lp_error *err) {
  if (ds->nfiles == LP_DATA_MAX_FILES)
    return lp_fail(err, LP_BAD_INPUT, "--data: at most %d files", LP_DATA_MAX_FILES);
  char lines[PEEK_LINES][PEEK_LEN];
  if (first_lines(path, lines, err) != LP_OK)
    return err->code;
  const char *l1 = lines[0], *l2 = lines[1], *l3 = lines[2];
  if (l1[0] == '\0')
    return lp_fail(err, LP_BAD_INPUT, "%s: empty file", path);
  int file = ds->nfiles;
  snprintf(ds->files[file], sizeof ds->files[file], "%s", path);
  ds->sigma_note[file][0] = '\0';
  unsigned char delim = ',';
  lp_data_kind kind;
  const char *multi = "#multi:";
  if (strncmp(l1, multi, strlen(multi)) == 0) {
    kind = LP_DATA_TRACKER; /* the header is the third line in the #multi: form */
    if (tracker_delimiter(l3, &delim) != 0)
      return lp_fail(err, LP_BAD_INPUT,
                     "%s:3: a Tracker #multi: export needs its column header here (t, then each "
                     "track's columns, delimited by tabs, commas, semicolons or spaces)",
                     path);
  } else if (strstr(l1, "mass_ratio")) {
    kind = LP_DATA_DROP_TABLE;
  } else if (looks_like_trajectory(l1)) {
    kind = LP_DATA_TRAJECTORY;
  } else if (tracker_delimiter(l2, &delim) == 0) {
    kind = LP_DATA_TRACKER;
  } else {
    return lp_fail(err, LP_BAD_INPUT,
                   "%s:1: not measured data that lp fit reads: a trajectory CSV starts with a "
                   "header t,<columns>; a Tracker export with a track-name line and then a "
                   "header t, x, y, ...; a drop table has a mass_ratio column",
                   path);
  }
  lp_csv_records recs;
  if (lp_csv_records_read(&recs, path, delim, err) != LP_OK)
    return err->code;
  ds->kind[file] = kind;
  ds->nfiles++;
  int rc = kind == LP_DATA_TRAJECTORY ? lp_data_read_trajectory(ds, &recs, file, opt, err)
           : kind == LP_DATA_TRACKER  ? lp_data_read_tracker(ds, &recs, file, opt, err)
                                      : lp_data_read_drop_table(ds, &recs, file, opt, err);
  lp_csv_records_free(&recs);
  return rc;
}

int lp_data_read_table(lp_dataset *ds, const char *name, const lp_traj *table, lp_data_options *opt,
                       lp_error *err) {
  if (ds->nfiles == LP_DATA_MAX_FILES)
    return lp_fail(err, LP_BAD_INPUT, "data: at most %d files or tables", LP_DATA_MAX_FILES);
  if (table->ncols == 0 || strcmp(table->names[0], "t") != 0)
    return lp_fail(err, LP_BAD_INPUT, "%s: its first column must be the time, t", name);
  /* The cells a CSV of these numbers holds: %.17g reads back to the same double. */
  lp_csv_records recs = {0, table->nrows + 1, calloc(table->nrows + 1, sizeof(lp_csv_record))};
  int rc = recs.rec ? LP_OK : lp_fail(err, LP_BAD_INPUT, "%s: out of memory", name);
  for (size_t r = 0; rc == LP_OK && r <= table->nrows; r++) {
    lp_csv_record *rec = &recs.rec[recs.n++];
    *rec = (lp_csv_record){r + 1, table->ncols, calloc(table->ncols, sizeof(char *))};
    for (size_t c = 0; rec->cells && c < table->ncols; c++) {
      char cell[32] = "";
      double v = r ? lp_traj_at(table, r - 1, c) : 0;
      if (r && isfinite(v))
        snprintf(cell, sizeof cell, "%.17g", v);
      rec->cells[c] = strdup(r ? cell : table->names[c]);
      if (!rec->cells[c])
        rec->ncells = c;
    }
    if (!rec->cells || rec->ncells != table->ncols)
      rc = lp_fail(err, LP_BAD_INPUT, "%s: out of memory", name);
  }
  int file = ds->nfiles;
  snprintf(ds->files[file], sizeof ds->files[file], "%s", name);
  ds->sigma_note[file][0] = '\0';
  ds->kind[file] = LP_DATA_TRAJECTORY;
  if (rc == LP_OK) {
    ds->nfiles++;
    rc = lp_data_read_trajectory(ds, &recs, file, opt, err);
  }
  lp_csv_records_free(&recs);
  return rc;
}

void lp_dataset_free(lp_dataset *ds) {
  free(ds->d);
  free(ds->groups);
  memset(ds, 0, sizeof *ds);
}
