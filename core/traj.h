/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A trajectory table: named columns of doubles, one row per output time, as
 * docs/design.md's trajectory CSV holds it. Both models fill one; lp compare reads
 * two back. */
#ifndef LP_TRAJ_H
#define LP_TRAJ_H

#include <stddef.h>

#include "lp_error.h"

/* The required columns, in their order. */
enum {
  LP_COL_T,
  LP_COL_HEAVY_Y,
  LP_COL_HEAVY_VY,
  LP_COL_LIGHT_X,
  LP_COL_LIGHT_Y,
  LP_COL_THETA,
  LP_COL_THETA_DOT,
  LP_COL_FREE_LENGTH,
  LP_COL_WRAP_ANGLE,
  LP_COL_TENSION_HEAVY,
  LP_NREQUIRED
};

extern const char *const lp_required_columns[LP_NREQUIRED];

typedef struct lp_traj {
  size_t ncols;
  char **names;
  size_t nrows, cap;
  double *data; /* row-major, nrows x ncols */
} lp_traj;

/* Columns: the required ones followed by `nextra` model-specific names. */
int lp_traj_init(lp_traj *tr, const char *const *extra, size_t nextra, lp_error *err);
/* Any table: exactly these column names (node positions, tables of results). */
int lp_traj_init_named(lp_traj *tr, const char *const *names, size_t n, lp_error *err);
void lp_traj_free(lp_traj *tr);
/* Appends a row of ncols values; a non-finite value is refused (no silent NaN). */
int lp_traj_append(lp_traj *tr, const double *row, lp_error *err);
/* Column index by name, or -1. */
int lp_traj_column(const lp_traj *tr, const char *name);
static inline double lp_traj_at(const lp_traj *tr, size_t row, size_t col) {
  return tr->data[row * tr->ncols + col];
}

/* Writes CSV through libcsv to a temporary file renamed into place: a failure
 * leaves nothing at path. */
int lp_traj_write_csv(const lp_traj *tr, const char *path, lp_error *err);
/* Reads a trajectory CSV with libcsv; rejects (code 2, naming file and line)
 * missing required columns, non-numeric cells, ragged rows, non-increasing
 * time, non-finite values and empty files. */
int lp_traj_read_csv(lp_traj *tr, const char *path, lp_error *err);
/* Any all-numeric CSV table (fixtures, the paper's table) with the same rules:
 * the named columns must exist; `increasing` (or NULL) must strictly increase. */
int lp_table_read_csv(lp_traj *tr, const char *path, const char *const *required, size_t nrequired,
                      const char *increasing, lp_error *err);

#endif
