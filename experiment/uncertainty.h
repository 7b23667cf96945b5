/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Monte Carlo propagation of stated input uncertainties: every sample is a
 * point of a sweep whose random keys (lp_sweep_add_random) are drawn from
 * the seed and the sample's index alone, so any thread count gives the same
 * numbers. The result: each sample's outcome and heavy_y(t), the mean,
 * standard deviation, median and 5-95% band of the drop at arrest, and (the
 * reduced model) the linear propagation from CVODES' sensitivities. */
#ifndef LP_UNCERTAINTY_H
#define LP_UNCERTAINTY_H

#include <stdio.h>

#include "data.h"
#include "scenario_request.h"
#include "sweep.h"

struct cJSON;

typedef struct lp_uncertainty_sample {
  int rc;             /* 0, 2 (the draw broke a scenario rule) or 3 (the run failed) */
  int arrested;       /* the heavy bob stopped */
  double drop;        /* m, at arrest, else at t_end */
  double arrest_time; /* s, NaN when not arrested */
  size_t nrows;       /* output rows the run gave */
  char message[1024];
} lp_uncertainty_sample;

typedef struct lp_uncertainty {
  const lp_sweep *sw; /* the random keys, the samples and the seed; sw->base is the scenario */
  lp_model_kind model;
  size_t nsamples, ntimes;
  lp_uncertainty_sample *samples;
  double *draws;   /* nsamples x nrandom: each key's draw, added to its base value */
  double *heavy_y; /* nsamples x ntimes, m; NaN past a sample's last row */
  double *t;       /* ntimes output times, s: k output_dt, the last at t_end */
  size_t ran, rejected, failed, arrested;
  double drop_mean, drop_std, drop_median, drop_p05, drop_p95; /* m */
  double drop_std_linear; /* m, sqrt(sum (d drop/d key sigma)^2); NaN for the chain */
} lp_uncertainty;

/* lp uncertainty as the CLI and liblp ask for it. */
typedef struct lp_uncertainty_task_request {
  lp_scenario_request scenario; /* the built-in base is the report's experiment */
  lp_model_kind model;
  lp_sweep *sweep; /* its random keys added (lp_sweep_add_random); the rest set here */
  long samples;    /* 0: 1000 for the reduced model, 40 for the chain */
  unsigned long seed;
  const char *files[LP_DATA_MAX_FILES]; /* measured heavy-bob data for the figure */
  int nfiles;
  lp_data_options data; /* tracks */
} lp_uncertainty_task_request;

/* Reads the data and builds the sweep of samples on the scenario: every
 * input checked before any run (code 2). */
int lp_uncertainty_prepare(const lp_uncertainty_task_request *rq, lp_dataset *data,
                           char *description, size_t n, lp_error *err);

/* Runs every sample (threads 0: all cores) and fills u. Code 3 when fewer
 * than two samples ran; u is filled all the same (lp_uncertainty_free it). */
int lp_uncertainty_run(lp_uncertainty *u, const lp_sweep *sw, lp_model_kind model, int threads,
                       const lp_progress *progress, lp_error *err);
void lp_uncertainty_free(lp_uncertainty *u);

/* What lp uncertainty prints. */
void lp_uncertainty_print(const lp_uncertainty *u, const char *description, FILE *out);
/* The report `lp uncertainty --json` writes. */
struct cJSON *lp_uncertainty_json(const lp_uncertainty *u);
/* samples.csv: every sample's drawn values, status, drop, arrest time and message. */
int lp_uncertainty_write_samples(const lp_uncertainty *u, const char *path, lp_error *err);
/* heavy_y(t)'s band over the samples that ran: its rows (the longest run's
 * output rows), and t, the 5%, 50% and 95% quantiles per row into band
 * (rows x 4). */
size_t lp_uncertainty_band_rows(const lp_uncertainty *u);
void lp_uncertainty_band(const lp_uncertainty *u, double *band);
/* uncertainty.png: heavy_y(t)'s median and 5-95% band against any measured
 * heavy-bob data. */
int lp_uncertainty_plot(const lp_uncertainty *u, const lp_dataset *data, const char *path,
                        lp_error *err);

#endif
