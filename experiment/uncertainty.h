/* Monte Carlo propagation of stated input uncertainties: every sample is a
 * point of a sweep whose random keys (lp_sweep_add_random) are drawn from
 * the seed and the sample's index alone, so any thread count gives the same
 * numbers. The result: each sample's outcome and heavy_y(t), the mean,
 * standard deviation, median and 5-95% band of the drop at arrest, and (the
 * reduced model) the linear propagation from CVODES' sensitivities. */
#ifndef LP_UNCERTAINTY_H
#define LP_UNCERTAINTY_H

#include "data.h"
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

/* Runs every sample (threads 0: all cores) and fills u. Code 3 when fewer
 * than two samples ran; u is filled all the same (lp_uncertainty_free it). */
int lp_uncertainty_run(lp_uncertainty *u, const lp_sweep *sw, lp_model_kind model, int threads,
                       const lp_progress *progress, lp_error *err);
void lp_uncertainty_free(lp_uncertainty *u);

/* The report `lp uncertainty --json` writes. */
struct cJSON *lp_uncertainty_json(const lp_uncertainty *u);
/* samples.csv: every sample's drawn values, status, drop, arrest time and message. */
int lp_uncertainty_write_samples(const lp_uncertainty *u, const char *path, lp_error *err);
/* uncertainty.png: heavy_y(t)'s median and 5-95% band against any measured
 * heavy-bob data. */
int lp_uncertainty_plot(const lp_uncertainty *u, const lp_dataset *data, const char *path,
                        lp_error *err);

#endif
