/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tracker's delimited-text export (Open Source Physics Tracker, Export >
 * Data: the video-analysis tool the report used), as Tracker writes it:
 *   [#multi:]                    only when several tracks are exported
 *   <d>name1<d><d>name2<d><d>    each track's name over its first column
 *   t<d>x<d>y<d>x<d>y<d>         t, then each track's columns
 *   0.0<d>0.51<d>0.002<d>...     rows; an empty cell: no mark at that frame
 * <d> a tab, comma, semicolon or space. A file with one track may carry its
 * name alone on the first line (older versions). Positions in metres in the
 * rod frame (origin on the rod axis, y up), times from release. A light
 * track gives light_x and light_y; a heavy track its y in the rod frame (its
 * x is the rod's side in both models, and is not fitted). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "csv_in.h"
#include "data.h"

#define MAX_TRACKS 16

typedef struct track {
  char name[128];
  int first, last; /* its columns in the header, inclusive */
  int bob;
  int col_x, col_y;
} track;

static int contains_word(const char *s, const char *w) {
  size_t n = strlen(w);
  for (; *s; s++)
    if (strncasecmp(s, w, n) == 0)
      return 1;
  return 0;
}

/* Which bob a track is: --track first, then its name. */
static int bob_of(lp_data_options *opt, const char *name) {
  for (int i = 0; i < opt->ntracks; i++)
    if (strcmp(opt->tracks[i].name, name) == 0) {
      opt->tracks[i].used = 1;
      return opt->tracks[i].bob;
    }
  int heavy = contains_word(name, "heavy"), light = contains_word(name, "light");
  if (heavy != light)
    return heavy ? LP_BOB_HEAVY : LP_BOB_LIGHT;
  return LP_BOB_NONE;
}

int lp_data_read_tracker(lp_dataset *ds, const lp_csv_records *recs, int file, lp_data_options *opt,
                         lp_error *err) {
  const char *path = ds->files[file];
  size_t k = 0;
  if (recs->n > 0 && recs->rec[0].ncells >= 1 && strncmp(recs->rec[0].cells[0], "#multi:", 7) == 0)
    k = 1;
  if (recs->n < k + 3)
    return lp_fail(err, LP_BAD_INPUT,
                   "%s: a Tracker export needs a track-name line, a header "
                   "and at least one row",
                   path);
  const lp_csv_record *names = &recs->rec[k], *h = &recs->rec[k + 1];
  /* The header: t, then every track's columns; a trailing delimiter leaves
   * an empty last cell. */
  size_t ncols = h->ncells;
  while (ncols > 1 && h->cells[ncols - 1][0] == '\0')
    ncols--;
  if (strcmp(h->cells[0], "t") != 0)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: the header's first column must be t (got '%s')",
                   path, h->line, h->cells[0]);
  for (size_t c = 1; c < ncols; c++)
    if (h->cells[c][0] == '\0')
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: header column %zu has no name", path, h->line,
                     c + 1);
  /* The tracks: each name over the first column of its block; a single name
   * in the first cell (older exports) is the one track of the file. */
  track tr[MAX_TRACKS];
  int nt = 0;
  for (size_t c = 0; c < names->ncells; c++) {
    const char *nm = names->cells[c];
    if (nm[0] == '\0')
      continue;
    if (nt == MAX_TRACKS)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: more than %d tracks", path, names->line,
                     MAX_TRACKS);
    if (c >= ncols)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: track '%s' stands past the header's columns", path,
                     names->line, nm);
    snprintf(tr[nt].name, sizeof tr[nt].name, "%s", nm);
    tr[nt].first = c == 0 ? 1 : (int)c;
    nt++;
  }
  if (nt == 0)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: no track name on the track-name line", path,
                   names->line);
  if (tr[0].first != 1)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: header columns 2 to %d belong to no track", path,
                   names->line, tr[0].first);
  for (int i = 0; i < nt; i++) {
    tr[i].last = i + 1 < nt ? tr[i + 1].first - 1 : (int)ncols - 1;
    tr[i].col_x = tr[i].col_y = -1;
    for (int c = tr[i].first; c <= tr[i].last; c++) {
      if (strcmp(h->cells[c], "x") == 0)
        tr[i].col_x = c;
      if (strcmp(h->cells[c], "y") == 0)
        tr[i].col_y = c;
    }
    tr[i].bob = bob_of(opt, tr[i].name);
    if (tr[i].bob == LP_BOB_NONE)
      return lp_fail(err, LP_BAD_INPUT,
                     "%s:%zu: track '%s' matches no bob: name it with --track '%s'=heavy or "
                     "--track '%s'=light (or put heavy or light in its name)",
                     path, names->line, tr[i].name, tr[i].name, tr[i].name);
    if (tr[i].col_y < 0 || (tr[i].bob == LP_BOB_LIGHT && tr[i].col_x < 0))
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: track '%s' (%s bob) has no %s column", path,
                     h->line, tr[i].name, tr[i].bob == LP_BOB_HEAVY ? "heavy" : "light",
                     tr[i].col_y < 0 ? "y" : "x");
  }
  /* A cell holds a comma only where it is a decimal comma (a locale's export
   * delimited by tabs, semicolons or spaces): commas that delimit split cells. */
  const int decimal_comma = 1;
  snprintf(ds->sigma_note[file], sizeof ds->sigma_note[file], "%s",
           opt->sigma > 0 ? "--sigma" : "none given: estimated from the residuals");
  double t_prev = -1e300;
  for (size_t r = k + 2; r < recs->n; r++) {
    const lp_csv_record *row = &recs->rec[r];
    if (row->ncells > ncols && !(row->ncells == ncols + 1 && row->cells[ncols][0] == '\0'))
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: row has %zu fields, the header has %zu", path,
                     row->line, row->ncells, ncols);
    double t;
    if (lp_data_row_time(path, row, decimal_comma, &t_prev, &t, err) != LP_OK)
      return err->code;
    for (int i = 0; i < nt; i++) {
      double v[2];
      int got[2] = {1, 1};
      const int cols[2] = {tr[i].col_x, tr[i].col_y};
      for (int q = 0; q < 2; q++) {
        if (cols[q] < 0 || (size_t)cols[q] >= row->ncells)
          continue;
        int rc = lp_data_number(row->cells[cols[q]], decimal_comma, &v[q]);
        if (rc < 0)
          return lp_fail(err, LP_BAD_INPUT, "%s:%zu: track '%s', column %s: '%s' is not a number",
                         path, row->line, tr[i].name, q ? "y" : "x", row->cells[cols[q]]);
        got[q] = rc == 0 ? 0 : 1;
      }
      if (tr[i].bob == LP_BOB_LIGHT) {
        if (got[0] != got[1])
          return lp_fail(err, LP_BAD_INPUT, "%s:%zu: track '%s' has %s but not %s", path, row->line,
                         tr[i].name, got[0] ? "y" : "x", got[0] ? "x" : "y");
        if (got[0])
          continue; /* no mark at this frame */
        const char *col[2] = {"light_x", "light_y"};
        for (int q = 0; q < 2; q++) {
          lp_datum d = {LP_MEASURE_COLUMN, "", t, 0, v[q], opt->sigma, file, (int)row->line, ""};
          snprintf(d.column, sizeof d.column, "%s", col[q]);
          snprintf(d.label, sizeof d.label, "%.20s %s", tr[i].name, q ? "y" : "x");
          if (lp_data_add(ds, &d, err) != LP_OK)
            return err->code;
        }
      } else if (!got[1]) {
        lp_datum d = {LP_MEASURE_HEAVY_Y_ROD, "", t, 0, v[1], opt->sigma, file, (int)row->line, ""};
        snprintf(d.label, sizeof d.label, "%.20s y", tr[i].name);
        if (lp_data_add(ds, &d, err) != LP_OK)
          return err->code;
      }
    }
  }
  return LP_OK;
}
