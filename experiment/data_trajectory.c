/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Our trajectory CSV as measured data: a header t,<column>[,<column>_sigma]...
 * with any of the model's column names (the fit checks them against the
 * model), then rows. An empty cell is a time at which that column was not
 * measured. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv_in.h"
#include "data.h"

#define MAX_COLS LP_DATA_MAX_COLUMNS

int lp_data_read_trajectory(lp_dataset *ds, const lp_csv_records *recs, int file,
                            const lp_data_options *opt, lp_error *err) {
  const char *path = ds->files[file];
  const lp_csv_record *h = lp_data_header(path, recs, err);
  if (!h)
    return err->code;
  /* sigma_of[c]: the column holding c's sigma, or -1; measured[c]: c is a value */
  int sigma_of[MAX_COLS], measured[MAX_COLS];
  for (size_t c = 0; c < h->ncells; c++) {
    sigma_of[c] = -1;
    measured[c] = 0;
  }
  for (size_t c = 1; c < h->ncells; c++) {
    const char *name = h->cells[c];
    if (name[0] == '\0')
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column %zu has no name", path, h->line, c + 1);
    if (strlen(name) >= sizeof ds->d[0].column)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column name '%s' too long", path, h->line, name);
    size_t len = strlen(name);
    const char *suffix = "_sigma";
    if (len > 6 && strcmp(name + len - 6, suffix) == 0) {
      size_t of = 0;
      for (size_t o = 1; o < h->ncells; o++)
        if (strlen(h->cells[o]) == len - 6 && strncmp(h->cells[o], name, len - 6) == 0)
          of = o;
      if (!of)
        return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column '%s' is the sigma of no column", path,
                       h->line, name);
      sigma_of[of] = (int)c;
    } else {
      if (strcmp(name, "t") == 0)
        return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column 't' appears twice", path, h->line);
      measured[c] = 1;
    }
  }
  int any_sigma = 0;
  for (size_t c = 1; c < h->ncells; c++)
    any_sigma |= measured[c] && sigma_of[c] >= 0;
  snprintf(ds->sigma_note[file], sizeof ds->sigma_note[file], "%s",
           any_sigma        ? "the <column>_sigma columns"
           : opt->sigma > 0 ? "--sigma"
                            : "none given: estimated from the residuals");
  double t_prev = -1e300;
  for (size_t r = 1; r < recs->n; r++) {
    const lp_csv_record *row = &recs->rec[r];
    if (row->ncells != h->ncells)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: row has %zu fields, the header has %zu", path,
                     row->line, row->ncells, h->ncells);
    double t;
    if (lp_data_row_time(path, row, 0, &t_prev, &t, err) != LP_OK)
      return err->code;
    for (size_t c = 1; c < h->ncells; c++) {
      if (!measured[c])
        continue;
      double v, sg = opt->sigma;
      int rc = lp_data_number(row->cells[c], 0, &v);
      if (rc < 0)
        return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column %s: '%s' is not a finite number", path,
                       row->line, h->cells[c], row->cells[c]);
      if (rc > 0)
        continue; /* not measured at this time */
      if (sigma_of[c] >= 0) {
        const char *sc = row->cells[sigma_of[c]];
        if (lp_data_number(sc, 0, &sg) != 0 || !(sg > 0))
          return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column %s: '%s' is not a sigma > 0", path,
                         row->line, h->cells[sigma_of[c]], sc);
      } else if (any_sigma) {
        return lp_fail(err, LP_BAD_INPUT,
                       "%s:%zu: column %s has no %s_sigma column while others have theirs: give "
                       "every measured column a sigma, or none",
                       path, row->line, h->cells[c], h->cells[c]);
      }
      lp_datum d = {LP_MEASURE_COLUMN, "", t, 0, v, sg, file, (int)row->line, ""};
      snprintf(d.column, sizeof d.column, "%s", h->cells[c]);
      snprintf(d.label, sizeof d.label, "%s", h->cells[c]);
      if (lp_data_add(ds, &d, err) != LP_OK)
        return err->code;
    }
  }
  return LP_OK;
}
