/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A drop table: one row per mass ratio, each run as its own scenario
 * (M = mass_ratio x m) and compared by the heavy bob's drop at arrest.
 * Columns: mass_ratio, then the measured values, either
 *   drop (or depth: the heavy bob's depth below the rod axis at arrest), or
 *   trial_1, trial_2, ... (each trial a datum; empty cells are trials not made),
 * and optionally sigma (each value's standard uncertainty). Without a sigma
 * column, a row of several trials takes its trials' sample standard
 * deviation as each trial's sigma. Other columns (the report's
 * experiment_mean, published_simulation, ...) are read past. Whether drop
 * and trial values are drops or depths is the --reading option: the
 * report's heading says one, its Fig. 23(b) caption the other. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv_in.h"
#include "data.h"

#define MAX_COLS LP_DATA_MAX_COLUMNS

static int add_group(lp_dataset *ds, double ratio, int file, int line, lp_error *err) {
  if (lp_data_reserve((void **)&ds->groups, &ds->gcap, ds->ngroups, sizeof *ds->groups, err))
    return err->code;
  ds->groups[ds->ngroups++] = (lp_data_group){ratio, file, line};
  return LP_OK;
}

int lp_data_read_drop_table(lp_dataset *ds, const lp_csv_records *recs, int file,
                            const lp_data_options *opt, lp_error *err) {
  const char *path = ds->files[file];
  const lp_csv_record *h = lp_data_header(path, recs, err);
  if (!h)
    return err->code;
  int c_ratio = -1, c_sigma = -1, c_drop = -1, c_depth = -1;
  int trials[MAX_COLS], ntrials = 0;
  for (size_t c = 0; c < h->ncells; c++) {
    const char *nm = h->cells[c];
    if (strcmp(nm, "mass_ratio") == 0)
      c_ratio = (int)c;
    else if (strcmp(nm, "sigma") == 0)
      c_sigma = (int)c;
    else if (strcmp(nm, "drop") == 0)
      c_drop = (int)c;
    else if (strcmp(nm, "depth") == 0)
      c_depth = (int)c;
    else if (strncmp(nm, "trial_", 6) == 0)
      trials[ntrials++] = (int)c;
  }
  if (c_ratio < 0)
    return lp_fail(err, LP_BAD_INPUT, "%s:%zu: no mass_ratio column", path, h->line);
  int nkinds = (c_drop >= 0) + (c_depth >= 0) + (ntrials > 0);
  if (nkinds != 1)
    return lp_fail(err, LP_BAD_INPUT,
                   "%s:%zu: a drop table needs exactly one of: a drop column, a depth column, "
                   "trial_* columns (found %d)",
                   path, h->line, nkinds);
  lp_measure_kind kind = c_depth >= 0 ? LP_MEASURE_DEPTH : opt->reading;
  if (ntrials == 0)
    trials[ntrials++] = c_drop >= 0 ? c_drop : c_depth;
  snprintf(ds->sigma_note[file], sizeof ds->sigma_note[file], "%s",
           c_sigma >= 0     ? "the sigma column"
           : ntrials > 1    ? "each row's sample standard deviation of its trials"
           : opt->sigma > 0 ? "--sigma"
                            : "none given: estimated from the residuals");
  for (size_t r = 1; r < recs->n; r++) {
    const lp_csv_record *row = &recs->rec[r];
    if (row->ncells != h->ncells)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: row has %zu fields, the header has %zu", path,
                     row->line, row->ncells, h->ncells);
    double ratio;
    if (lp_data_number(row->cells[c_ratio], 0, &ratio) != 0 || !(ratio > 0))
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column mass_ratio: '%s' is not a ratio > 0", path,
                     row->line, row->cells[c_ratio]);
    double v[MAX_COLS];
    int nv = 0, which[MAX_COLS];
    for (int i = 0; i < ntrials; i++) {
      int rc = lp_data_number(row->cells[trials[i]], 0, &v[nv]);
      if (rc < 0 || (rc == 0 && !(v[nv] > 0)))
        return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column %s: '%s' is not a length > 0 m", path,
                       row->line, h->cells[trials[i]], row->cells[trials[i]]);
      if (rc == 0)
        which[nv++] = trials[i];
    }
    if (nv == 0)
      return lp_fail(err, LP_BAD_INPUT, "%s:%zu: no measured value in this row", path, row->line);
    double sigma = opt->sigma;
    if (c_sigma >= 0) {
      if (lp_data_number(row->cells[c_sigma], 0, &sigma) != 0 || !(sigma > 0))
        return lp_fail(err, LP_BAD_INPUT, "%s:%zu: column sigma: '%s' is not a sigma > 0 m", path,
                       row->line, row->cells[c_sigma]);
    } else if (ntrials > 1) {
      if (nv < 2)
        return lp_fail(err, LP_BAD_INPUT,
                       "%s:%zu: one trial and no sigma column: its uncertainty is unknown", path,
                       row->line);
      double mean = 0, ss = 0;
      for (int i = 0; i < nv; i++)
        mean += v[i] / nv;
      for (int i = 0; i < nv; i++)
        ss += (v[i] - mean) * (v[i] - mean);
      sigma = sqrt(ss / (nv - 1));
      if (!(sigma > 0))
        return lp_fail(err, LP_BAD_INPUT,
                       "%s:%zu: the trials are identical: their spread gives no uncertainty (add a "
                       "sigma column)",
                       path, row->line);
    }
    int group = (int)ds->ngroups;
    if (add_group(ds, ratio, file, (int)row->line, err) != LP_OK)
      return err->code;
    for (int i = 0; i < nv; i++) {
      lp_datum d = {kind, "", 0, group, v[i], sigma, file, (int)row->line, ""};
      snprintf(d.label, sizeof d.label, "M/m %.4g %.24s", ratio, h->cells[which[i]]);
      if (lp_data_add(ds, &d, err) != LP_OK)
        return err->code;
    }
  }
  return LP_OK;
}
