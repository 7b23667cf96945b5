/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The studies' shared pieces (study.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study.h"

int lp_study_sweep(const study_opts *o, const char *out, const char *preset, int models,
                   const char *also, const char *const *vary, int nvary, lp_error *err) {
  lp_cli_sweep_job *job = calloc(1, sizeof *job);
  if (!job)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  job->req = o->req;
  job->req.preset = preset;
  job->sw.models = models;
  lp_tolerances_default(&job->sw.tol);
  for (int k = 0; k < nvary && k < LP_SWEEP_MAX_AXES; k++)
    job->vary[job->nvary++] = vary[k];
  job->also = also;
  job->out = out;
  job->shard_k = job->shard_n = 1;
  job->threads = o->threads;
  job->resume = o->resume;
  job->quiet = o->quiet;
  int rc = lp_cli_sweep_run(job, err);
  free(job);
  return rc;
}

static int column(const lp_csv_table *t, const char *name) {
  for (size_t c = 0; c < t->ncols; c++)
    if (strcmp(t->header[c], name) == 0)
      return (int)c;
  return -1;
}

double lp_study_number(const lp_csv_table *t, size_t r, const char *name) {
  int c = column(t, name);
  if (c < 0)
    return NAN;
  const char *s = lp_csv_cell(t, r, (size_t)c);
  char *end;
  double v = strtod(s, &end);
  return end == s ? NAN : v;
}

const char *lp_study_text(const lp_csv_table *t, size_t r, const char *name) {
  int c = column(t, name);
  return c < 0 ? "" : lp_csv_cell(t, r, (size_t)c);
}

/* The drop a model predicts: at its arrest, or at the end if it never stops. */
double lp_study_model_drop(const lp_csv_table *t, size_t r, const char *model) {
  char a[64], f[64];
  snprintf(a, sizeof a, "%s_arrest_drop", model);
  snprintf(f, sizeof f, "%s_final_drop", model);
  double d = lp_study_number(t, r, a);
  return isfinite(d) ? d : lp_study_number(t, r, f);
}

int lp_study_scenario(const study_opts *o, int multibody, const char *const *keys,
                      const char *const *values, int n, lp_scenario *sc, lp_error *err) {
  lp_scenario_builder *b = malloc(sizeof *b);
  if (!b)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  lp_builder_init(b, LP_BASE_EXPERIMENT);
  b->for_multibody = multibody;
  lp_key_origin origin = {NULL, 0, 1};
  int rc = LP_OK;
  for (int k = 0; k < n && rc == LP_OK; k++) {
    const char *dot = strchr(keys[k], '.');
    char section[32];
    snprintf(section, sizeof section, "%.*s", (int)(dot - keys[k]), keys[k]);
    rc = lp_builder_set_value(b, section, dot + 1, values[k], origin, err);
  }
  for (int i = 0; i < o->req.nsets && rc == LP_OK; i++)
    rc = lp_builder_set(b, o->req.sets[i], o->req.set_position[i], err);
  if (rc == LP_OK)
    rc = lp_builder_finish(b, sc, err);
  free(b);
  return rc;
}
