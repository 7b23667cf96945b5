/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Weighted least squares of a model against measured data (GSL's
 * trust-region Levenberg-Marquardt, gsl_multifit_nlinear), from several
 * starts, with the bounds kept by MINUIT's transformation
 * theta = lo + (hi - lo) (1 + sin u) / 2 of each parameter onto an unbounded u.
 *
 * The uncertainties are the linearised ones: the covariance (J^T W J)^-1 of
 * the weighted Jacobian at the optimum, in the parameters' own units (not
 * u's). Without stated sigmas the residuals set the scale: each datum's
 * sigma is taken as sqrt(SSR / dof), the covariance scaled to match, and no
 * p-value is given. */
#ifndef LP_FIT_H
#define LP_FIT_H

#include "fit_model.h"
#include "progress.h"

#define LP_FIT_MAX_STARTS 64

typedef struct lp_fit_options {
  int starts;        /* starting points: the scenario's values, then a Halton set over the box */
  int max_iter;      /* per start */
  double xtol, gtol; /* GSL's step and gradient tests */
  double chi2_tol;   /* also converged when an accepted step lowers chi2 by less than this
                        (times chi2/dof when the residuals set sigma): the chain's noise floor */
  const lp_progress *progress; /* starts done, the current start's iteration; NULL: none */
} lp_fit_options;

typedef struct lp_fit_start {
  double theta0[LP_FIT_MAX_PARAMS];
  double theta[LP_FIT_MAX_PARAMS];
  double chi2;
  int converged, iterations, status;
} lp_fit_start;

typedef struct lp_fit_result {
  int np;
  double value[LP_FIT_MAX_PARAMS];
  double error[LP_FIT_MAX_PARAMS]; /* standard errors; inf where not determined */
  double corr[LP_FIT_MAX_PARAMS][LP_FIT_MAX_PARAMS];
  int at_bound[LP_FIT_MAX_PARAMS]; /* within 1e-6 of the range of a bound */
  double chi2;         /* sum of squared normalised residuals (SSR in data units without sigma) */
  int dof;             /* data - parameters */
  double p_value;      /* P(chi2' >= chi2) for dof; NaN without stated sigmas */
  int sigma_estimated; /* no sigma given: the residuals' rms is the sigma */
  double sigma_scale;  /* sqrt(chi2 / dof) */
  int rank;            /* of the weighted Jacobian (np: every parameter determined) */
  int converged;       /* the best start met GSL's convergence tests */
  int iterations;
  char stop_reason[64];
  int nstarts;
  lp_fit_start starts[LP_FIT_MAX_STARTS];
  size_t n;
  double *model;     /* model value of each datum at the optimum */
  double *residual;  /* (model - measured) / sigma, sigma = 1 in data units when estimated */
  long failed_steps; /* trial steps whose model run failed, rejected as steps of huge chi2 */
  double wall_seconds;
} lp_fit_result;

void lp_fit_options_default(lp_fit_options *o, lp_model_kind model);
/* fm must be prepared (lp_fit_model_prepare). theta0: the first start
 * (clipped into the box). Code 2 on an ill-posed fit (fewer data than
 * parameters, mixed sigmas), 3 when no start gives a model run. */
int lp_fit_run(lp_fit_model *fm, const double *theta0, const lp_fit_options *opt,
               lp_fit_result *res, lp_error *err);
void lp_fit_result_free(lp_fit_result *res);

#endif
