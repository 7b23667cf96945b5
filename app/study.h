/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What lp study's studies share: their options, running a sweep of the
 * study's own into its folder, and reading cells of its output. */
#ifndef LP_STUDY_H
#define LP_STUDY_H

#include "cli_common.h"
#include "csv_in.h"

typedef struct study_opts {
  const char *names[1]; /* mass-ratio or massive-string */
  int nnames;
  const char *out_dir;
  long threads; /* 0: all cores */
  int resume, quiet;
  lp_scenario_request req; /* --set only */
} study_opts;

/* Runs a sweep into out: the study's own preset, model and axes, with the
 * user's --set, --threads and --resume. */
int lp_study_sweep(const study_opts *o, const char *out, const char *preset, int models,
                   const char *also, const char *const *vary, int nvary, lp_error *err);

/* A cell of a sweep output by column name: a number (NaN when absent or
 * empty), or the text ("" when absent). */
double lp_study_number(const lp_csv_table *t, size_t r, const char *name);
const char *lp_study_text(const lp_csv_table *t, size_t r, const char *name);
/* The drop a model predicts: at its arrest, or at the end if it never stops. */
double lp_study_model_drop(const lp_csv_table *t, size_t r, const char *model);
/* Builds the study's scenario: the experiment with the given (key, value)
 * pairs, then the user's --set. */
int lp_study_scenario(const study_opts *o, int multibody, const char *const *keys,
                      const char *const *values, int n, lp_scenario *sc, lp_error *err);

int lp_study_mass_ratio(const study_opts *o, lp_error *err);
int lp_study_massive_string(const study_opts *o, lp_error *err);

#endif
