/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Measured data for lp fit: what a model run must reproduce, one datum per
 * measured number, each remembering the file and line it came from. Three
 * kinds of file, told apart by their content (data.c), one reader each:
 *   data_trajectory.c  our trajectory CSV (t and any of the model's columns,
 *                      optionally <column>_sigma);
 *   data_tracker.c     Tracker's delimited-text export (a track-name line, a
 *                      header line t, x, y, ..., rows; its #multi: form);
 *   data_drop_table.c  a drop table (mass_ratio and drop, depth or trial_*
 *                      columns, optionally sigma), the report's table among them.
 * Frame of every position: metres, origin on the rod axis, x towards the
 * light bob's release side, y up; times in seconds from release (a video's
 * release time can be fitted as data.t0). */
#ifndef LP_DATA_H
#define LP_DATA_H

#include <stddef.h>

#include "lp_error.h"

typedef enum {
  LP_MEASURE_COLUMN,      /* a trajectory column at time t (column names it) */
  LP_MEASURE_HEAVY_Y_ROD, /* the heavy bob's y in the rod frame at time t */
  LP_MEASURE_DROP,        /* the heavy bob's drop at arrest, m */
  LP_MEASURE_DEPTH,       /* the heavy bob's depth below the rod axis at arrest, m */
} lp_measure_kind;

typedef enum { LP_DATA_TRAJECTORY, LP_DATA_TRACKER, LP_DATA_DROP_TABLE } lp_data_kind;

typedef struct lp_datum {
  lp_measure_kind kind;
  char column[32]; /* LP_MEASURE_COLUMN: the model's column */
  double t;        /* s, in the data's clock (the model's time is t - data.t0) */
  int group;       /* drop tables: the row (its scenario) in lp_dataset.groups */
  double value;
  double sigma; /* > 0; 0: not given (the fit then estimates it from the residuals) */
  int file;     /* index into lp_dataset.files */
  int line;
  char label[48]; /* what it is, for reports: "light_x", "trial_3", ... */
} lp_datum;

/* A drop-table row: the scenario it runs (M = mass_ratio x m). */
typedef struct lp_data_group {
  double mass_ratio;
  int file, line;
} lp_data_group;

#define LP_DATA_MAX_FILES 16
#define LP_DATA_MAX_TRACKS 16

typedef struct lp_dataset {
  size_t n, cap;
  lp_datum *d;
  size_t ngroups, gcap;
  lp_data_group *groups;
  int nfiles;
  char files[LP_DATA_MAX_FILES][512];
  lp_data_kind kind[LP_DATA_MAX_FILES];
  char sigma_note[LP_DATA_MAX_FILES][96]; /* where each file's sigma came from */
  double t_max;                           /* s, the latest measured time */
} lp_dataset;

enum { LP_BOB_NONE, LP_BOB_HEAVY, LP_BOB_LIGHT };

typedef struct lp_data_options {
  /* --track NAME=heavy|light; tracks named with "heavy" or "light" need none */
  int ntracks;
  struct {
    char name[128];
    int bob;
    int used;
  } tracks[LP_DATA_MAX_TRACKS];
  /* Drop tables' drop and trial_* values: the drop (LP_MEASURE_DROP) or the
   * depth below the rod axis (LP_MEASURE_DEPTH, the report's Fig. 23(b)). */
  lp_measure_kind reading;
  double sigma; /* m (or the column's unit): for data that give none; 0: none */
} lp_data_options;

/* Parses "NAME=heavy|light" into the options. Code 2 naming the argument. */
int lp_data_track_option(lp_data_options *o, const char *arg, lp_error *err);

/* Reads one file into the dataset (appending), telling its kind from its
 * content. Code 2 naming the file and line of anything malformed. */
int lp_data_read(lp_dataset *ds, const char *path, lp_data_options *opt, lp_error *err);
/* Columns in memory (t and any of the model's columns, optionally
 * <column>_sigma; NaN: not measured at that time) as measured data, read as
 * a trajectory CSV of the same content would be; name stands for the file
 * in messages and reports. */
struct lp_traj;
int lp_data_read_table(lp_dataset *ds, const char *name, const struct lp_traj *table,
                       lp_data_options *opt, lp_error *err);
/* After every file: each --track must have matched a track. */
int lp_data_check_tracks(const lp_data_options *opt, lp_error *err);
void lp_dataset_free(lp_dataset *ds);

/* ---------- shared by the readers ---------- */
typedef struct lp_csv_records lp_csv_records;
struct lp_csv_record;
int lp_data_read_trajectory(lp_dataset *ds, const lp_csv_records *recs, int file,
                            const lp_data_options *opt, lp_error *err);
int lp_data_read_tracker(lp_dataset *ds, const lp_csv_records *recs, int file, lp_data_options *opt,
                         lp_error *err);
int lp_data_read_drop_table(lp_dataset *ds, const lp_csv_records *recs, int file,
                            const lp_data_options *opt, lp_error *err);
#define LP_DATA_MAX_COLUMNS 64
/* A table's header (its first record), checked: data rows follow, at most
 * LP_DATA_MAX_COLUMNS columns, no named column twice; NULL with err set
 * (naming path) when not. */
const struct lp_csv_record *lp_data_header(const char *path, const lp_csv_records *recs,
                                           lp_error *err);
/* A row's time in its first cell, after the previous row's *t_prev. */
int lp_data_row_time(const char *path, const struct lp_csv_record *row, int decimal_comma,
                     double *t_prev, double *t, lp_error *err);
/* Room for one more of an array's items (size bytes each), grown by doubling. */
int lp_data_reserve(void **items, size_t *cap, size_t n, size_t size, lp_error *err);
/* Appends a datum (copies it). */
int lp_data_add(lp_dataset *ds, const lp_datum *d, lp_error *err);
/* A cell as a finite number; 1 if empty (no value), 0 if read, -1 if not a
 * number. decimal_comma: a ',' is read as the decimal point (a Tracker file
 * exported in a locale that writes 0,25, delimited by tabs or spaces). */
int lp_data_number(const char *cell, int decimal_comma, double *out);

#endif
