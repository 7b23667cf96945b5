/* SPDX-License-Identifier: GPL-3.0-or-later */
/* liblp's sweeps: lp sweep's grid, run in memory on a pool of threads. */
#include <stdlib.h>

#include "api_internal.h"

struct lp_sweep_job {
  lp_sweep sw;
  char ***rows; /* npoints x ncols cells, after the run */
};

lp_sweep_job *lp_sweep_job_new(const lp_config *base, const char *const *varies, size_t nvaries,
                               const char *const *tols, size_t ntols, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_sweep_job *job = calloc(1, sizeof *job);
  if (!job)
    return lp_api_fail_null(st, &err, LP_BAD_INPUT, "out of memory");
  lp_sweep *sw = &job->sw;
  sw->models = base->models;
  /* As lp sweep: the base scenario, checked once, then copied for each point. */
  lp_builder_init(&sw->base, LP_BASE_SCRIPT);
  sw->base.sc = base->sc;
  sw->base.for_multibody = (base->models & LP_SWEEP_MULTIBODY) != 0;
  int rc = lp_api_tolerances(&sw->tol, tols, ntols, &err);
  for (size_t k = 0; rc == LP_OK && k < nvaries; k++)
    rc = lp_sweep_add_axis(sw, varies[k], &err);
  if (rc == LP_OK)
    rc = lp_sweep_prepare(sw, &err);
  lp_api_report(st, &err);
  if (rc != LP_OK) {
    lp_sweep_job_free(job);
    return NULL;
  }
  return job;
}

size_t lp_sweep_job_points(const lp_sweep_job *job) { return job->sw.npoints; }
size_t lp_sweep_job_columns(const lp_sweep_job *job) { return job->sw.ncols; }
const char *lp_sweep_job_column_name(const lp_sweep_job *job, size_t col) {
  return col < job->sw.ncols ? job->sw.header[col] : NULL;
}

static void free_rows(lp_sweep_job *job) {
  if (!job->rows)
    return;
  for (size_t i = 0; i < job->sw.npoints; i++) {
    if (!job->rows[i])
      continue;
    for (size_t c = 0; c < job->sw.ncols; c++)
      free(job->rows[i][c]);
    free(job->rows[i]);
  }
  free(job->rows);
  job->rows = NULL;
}

int lp_sweep_job_run(lp_sweep_job *job, int threads, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  free_rows(job);
  job->rows = calloc(job->sw.npoints + 1, sizeof *job->rows);
  if (!job->rows)
    return lp_fail(&err, LP_SIM_FAILED, "out of memory"), lp_api_report(st, &err);
  if (lp_sweep_run_in_memory(&job->sw, threads, job->rows, &err) != LP_OK)
    free_rows(job);
  return lp_api_report(st, &err);
}

const char *lp_sweep_job_cell(const lp_sweep_job *job, size_t point, size_t col) {
  if (!job->rows || point >= job->sw.npoints || col >= job->sw.ncols || !job->rows[point])
    return NULL;
  return job->rows[point][col];
}

void lp_sweep_job_free(lp_sweep_job *job) {
  if (!job)
    return;
  free_rows(job);
  lp_sweep_free(&job->sw);
  free(job);
}
