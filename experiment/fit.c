/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

void lp_fit_options_default(lp_fit_options *o, lp_model_kind model) {
  o->starts = model == LP_MODEL_REDUCED ? 6 : 1;
  o->max_iter = model == LP_MODEL_REDUCED ? 200 : 20;
  /* The chain's differences carry its discretisation noise: a step test
   * at 1e-8 would chase it; 1e-5 of a parameter is far inside its error. */
  o->xtol = model == LP_MODEL_REDUCED ? 1e-8 : 1e-5;
  o->gtol = model == LP_MODEL_REDUCED ? 1e-8 : 1e-6;
  /* 0.1 in chi2 moves a parameter by a third of its error: below that a
   * chain fit chases the chain's discretisation noise */
  o->chi2_tol = model == LP_MODEL_REDUCED ? 1e-8 : 0.1;
  o->progress = NULL;
}

/* MINUIT's bounded parameter: theta = lo + (hi - lo) (1 + sin u) / 2. */
static double to_theta(const lp_fit_param *p, double u) {
  return p->lo + 0.5 * (p->hi - p->lo) * (1 + sin(u));
}
static double dtheta_du(const lp_fit_param *p, double u) { return 0.5 * (p->hi - p->lo) * cos(u); }
static double to_u(const lp_fit_param *p, double theta) {
  double s = 2 * (theta - p->lo) / (p->hi - p->lo) - 1;
  return asin(fmax(-1.0, fmin(1.0, s)));
}

typedef struct fit_ctx {
  lp_fit_model *fm;
  const double *sigma; /* per datum, 1 where estimated */
  double *values, *J;  /* scratch: n, n x np */
  lp_error err;        /* the first failure inside GSL's callbacks */
  const lp_progress *progress;
  int start, nstarts;
  double t0;
  int iterating;     /* past the start: a trial step whose run fails is rejected */
  long failed_steps; /* trial steps rejected so */
} fit_ctx;

static void theta_of(const fit_ctx *c, const gsl_vector *u, double *theta) {
  for (int j = 0; j < c->fm->np; j++)
    theta[j] = to_theta(&c->fm->par[j], gsl_vector_get(u, (size_t)j));
}

static int residuals(const gsl_vector *u, void *params, gsl_vector *f) {
  fit_ctx *c = params;
  double theta[LP_FIT_MAX_PARAMS];
  theta_of(c, u, theta);
  lp_error e;
  lp_error_clear(&e);
  const lp_dataset *ds = c->fm->data;
  if (lp_fit_model_eval(c->fm, theta, c->values, NULL, &e) != LP_OK) {
    if (c->iterating && e.code == LP_SIM_FAILED) {
      /* A trial step into a region where the model fails (a chain that comes
       * apart, a string wound up): a huge chi2, so that the trust region
       * rejects the step and shrinks. */
      c->failed_steps++;
      for (size_t k = 0; k < ds->n; k++)
        gsl_vector_set(f, k, 1e6);
      return GSL_SUCCESS;
    }
    if (c->err.code == LP_OK)
      c->err = e;
    return GSL_EBADFUNC;
  }
  for (size_t k = 0; k < ds->n; k++)
    gsl_vector_set(f, k, (c->values[k] - ds->d[k].value) / c->sigma[k]);
  return GSL_SUCCESS;
}

static int jacobian(const gsl_vector *u, void *params, gsl_matrix *Ju) {
  fit_ctx *c = params;
  const int np = c->fm->np;
  double theta[LP_FIT_MAX_PARAMS];
  theta_of(c, u, theta);
  lp_error e;
  lp_error_clear(&e);
  /* GSL asks for the Jacobian where it has the residuals already */
  if (lp_fit_model_eval(c->fm, theta, NULL, c->J, &e) != LP_OK) {
    if (c->err.code == LP_OK)
      c->err = e;
    return GSL_EBADFUNC;
  }
  for (size_t k = 0; k < c->fm->data->n; k++)
    for (int j = 0; j < np; j++)
      gsl_matrix_set(Ju, k, (size_t)j,
                     c->J[k * (size_t)np + (size_t)j] / c->sigma[k] *
                         dtheta_du(&c->fm->par[j], gsl_vector_get(u, (size_t)j)));
  return GSL_SUCCESS;
}

static double now_seconds(void);

/* Starts done, and where the current one is (w NULL: a start has ended). */
static void progress(const size_t iter, void *params, const gsl_multifit_nlinear_workspace *w) {
  fit_ctx *c = params;
  if (!c->progress || !c->progress->report)
    return;
  char note[128] = "";
  if (w) {
    gsl_vector *f = gsl_multifit_nlinear_residual(w);
    double chi2;
    gsl_blas_ddot(f, f, &chi2);
    snprintf(note, sizeof note, "start %d, iteration %zu, chi2 %.6g", c->start + 1, iter, chi2);
  }
  c->progress->report(c->progress->user, (size_t)c->start + (w ? 0 : 1), (size_t)c->nstarts, 0,
                      now_seconds() - c->t0, -1, w ? note : NULL);
}

/* Halton's low-discrepancy sequence: point k (k >= 1) in base b. */
static double halton(int k, int b) {
  double f = 1, r = 0;
  for (; k > 0; k /= b) {
    f /= b;
    r += f * (k % b);
  }
  return r;
}

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Covariance of the parameters from the weighted Jacobian Jw (n x np) by its
 * singular values: C = V S^-2 V^T; directions with singular values below
 * 1e-10 of the largest are undetermined (their parameters' errors infinite).
 * The rank, or -1 when GSL's matrices cannot be had (out of memory) or its
 * SVD fails. */
static int covariance(const double *Jw, size_t n, int np, double C[][LP_FIT_MAX_PARAMS],
                      int *undetermined) {
  gsl_matrix *A = gsl_matrix_alloc(n, (size_t)np);
  gsl_matrix *V = gsl_matrix_alloc((size_t)np, (size_t)np);
  gsl_vector *S = gsl_vector_alloc((size_t)np), *work = gsl_vector_alloc((size_t)np);
  if (!A || !V || !S || !work) {
    gsl_matrix_free(A), gsl_matrix_free(V), gsl_vector_free(S), gsl_vector_free(work);
    return -1;
  }
  for (size_t k = 0; k < n; k++)
    for (int j = 0; j < np; j++)
      gsl_matrix_set(A, k, (size_t)j, Jw[k * (size_t)np + (size_t)j]);
  int rank = -1;
  for (int j = 0; j < np; j++)
    undetermined[j] = 0;
  if (gsl_linalg_SV_decomp(A, V, S, work) == GSL_SUCCESS) {
    rank = 0;
    double smax = gsl_vector_get(S, 0);
    for (int a = 0; a < np; a++)
      for (int b = 0; b < np; b++)
        C[a][b] = 0;
    for (int q = 0; q < np; q++) {
      double sq = gsl_vector_get(S, (size_t)q);
      if (sq > 1e-10 * smax && sq > 0) {
        rank++;
        for (int a = 0; a < np; a++)
          for (int b = 0; b < np; b++)
            C[a][b] += gsl_matrix_get(V, (size_t)a, (size_t)q) *
                       gsl_matrix_get(V, (size_t)b, (size_t)q) / (sq * sq);
      } else {
        for (int a = 0; a < np; a++)
          if (fabs(gsl_matrix_get(V, (size_t)a, (size_t)q)) > 1e-6)
            undetermined[a] = 1;
      }
    }
  }
  gsl_matrix_free(A);
  gsl_matrix_free(V);
  gsl_vector_free(S);
  gsl_vector_free(work);
  return rank;
}

/* Every value has its sigma, or none has (the residuals' rms then stands for
 * them all): a mix would weigh the unstated ones arbitrarily. */
static int check_fit_posed(const lp_dataset *ds, int np, int *sigma_estimated, lp_error *err) {
  const size_t n = ds->n;
  if (n <= (size_t)np)
    return lp_fail(err, LP_BAD_INPUT,
                   "the data hold %zu values for %d free parameters: a fit "
                   "needs more values than parameters",
                   n, np);
  int given = 0;
  for (size_t k = 0; k < n; k++)
    given += ds->d[k].sigma > 0;
  if (given != 0 && given != (int)n) {
    size_t k = 0;
    while (ds->d[k].sigma > 0)
      k++;
    return lp_fail(err, LP_BAD_INPUT,
                   "%s:%d: this value has no sigma while others have theirs: give every value a "
                   "sigma (a <column>_sigma or sigma column, or --sigma), or none",
                   ds->files[ds->d[k].file], ds->d[k].line);
  }
  *sigma_estimated = given == 0;
  return LP_OK;
}

/* Start s: the given values first, then a Halton set over the box, so that
 * the starts spread evenly whatever their number. */
static void place_start(const lp_fit_model *fm, const double *theta0, int s, lp_fit_start *st,
                        gsl_vector *u) {
  static const int primes[LP_FIT_MAX_PARAMS] = {2,  3,  5,  7,  11, 13, 17, 19,
                                                23, 29, 31, 37, 41, 43, 47, 53};
  for (int j = 0; j < fm->np; j++) {
    const lp_fit_param *p = &fm->par[j];
    double span = p->hi - p->lo;
    /* inside the box: at a bound the transformation's slope is zero */
    double x = s == 0 ? fmin(fmax(theta0[j], p->lo + 0.02 * span), p->hi - 0.02 * span)
                      : p->lo + span * (0.05 + 0.9 * halton(s, primes[j]));
    st->theta0[j] = x;
    gsl_vector_set(u, (size_t)j, to_u(p, x));
  }
}

/* GSL's trust-region iterations, one accepted step each, until its step or
 * gradient test passes or chi2 stops falling. */
static void iterate_start(fit_ctx *c, gsl_multifit_nlinear_fdf *fdf,
                          gsl_multifit_nlinear_workspace *w, gsl_vector *u,
                          const lp_fit_options *opt, int sigma_estimated, lp_fit_start *st) {
  const size_t n = c->fm->data->n;
  const int np = c->fm->np;
  c->iterating = 0;
  st->status = gsl_multifit_nlinear_init(u, fdf, w);
  c->iterating = 1;
  double chi2_prev = INFINITY;
  for (int it = 0; st->status == GSL_SUCCESS && it < opt->max_iter; it++) {
    int status = gsl_multifit_nlinear_iterate(w);
    if (status != GSL_SUCCESS) {
      st->status = status;
      break;
    }
    double chi2;
    gsl_vector *fr = gsl_multifit_nlinear_residual(w);
    gsl_blas_ddot(fr, fr, &chi2);
    progress((size_t)it + 1, c, w);
    int info = 0;
    if (gsl_multifit_nlinear_test(opt->xtol, opt->gtol, 0.0, &info, w) == GSL_SUCCESS)
      break;
    double scale = sigma_estimated ? chi2 / (double)(n - (size_t)np) : 1.0;
    if (chi2_prev - chi2 < opt->chi2_tol * scale)
      break;
    chi2_prev = chi2;
    if (it + 1 == opt->max_iter)
      st->status = GSL_EMAXITER;
  }
}

/* Where a start ended and its chi2; 0 where it ended in a failure, which
 * leaves it out of the choice of the answer. */
static int settle_start(const fit_ctx *c, gsl_multifit_nlinear_workspace *w, lp_fit_start *st) {
  st->iterations = (int)gsl_multifit_nlinear_niter(w);
  st->converged = st->status == GSL_SUCCESS;
  if (st->status == GSL_EBADFUNC ||
      (st->status != GSL_SUCCESS && st->status != GSL_EMAXITER && st->status != GSL_ENOPROG)) {
    st->chi2 = NAN;
    return 0;
  }
  theta_of(c, gsl_multifit_nlinear_position(w), st->theta);
  gsl_vector *f = gsl_multifit_nlinear_residual(w);
  gsl_blas_ddot(f, f, &st->chi2);
  /* no progress possible at a minimum counts as converged there */
  if (st->status == GSL_ENOPROG)
    st->converged = 1;
  return 1;
}

/* A converged start beats one that is not; among equals the lower chi2. */
static int better_start(const lp_fit_start *st, const lp_fit_start *best) {
  return !best || (st->converged && !best->converged) ||
         (st->converged == best->converged && st->chi2 < best->chi2);
}

/* Runs every start; the best one's index, -1 where none ended usably. */
static int run_starts(fit_ctx *c, const double *theta0, const lp_fit_options *opt,
                      lp_fit_result *res) {
  const size_t n = c->fm->data->n;
  const int np = c->fm->np;
  gsl_multifit_nlinear_fdf fdf = {residuals, jacobian, NULL, n, (size_t)np, c, 0, 0, 0};
  gsl_multifit_nlinear_parameters fpar = gsl_multifit_nlinear_default_parameters();
  fpar.trs = gsl_multifit_nlinear_trs_lm;
  gsl_multifit_nlinear_workspace *w =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fpar, n, (size_t)np);
  gsl_vector *u = gsl_vector_alloc((size_t)np);
  if (!w || !u) {
    gsl_vector_free(u);
    gsl_multifit_nlinear_free(w);
    lp_fail(&c->err, LP_SIM_FAILED, "out of memory for GSL's least-squares workspace");
    return -1;
  }
  int nstarts = opt->starts < 1                   ? 1
                : opt->starts > LP_FIT_MAX_STARTS ? LP_FIT_MAX_STARTS
                                                  : opt->starts;
  int best = -1;
  for (int s = 0; s < nstarts; s++) {
    lp_fit_start *st = &res->starts[s];
    place_start(c->fm, theta0, s, st, u);
    c->start = s;
    iterate_start(c, &fdf, w, u, opt, res->sigma_estimated, st);
    res->nstarts = s + 1;
    progress(0, c, NULL);
    if (!settle_start(c, w, st))
      continue;
    if (better_start(st, best < 0 ? NULL : &res->starts[best]))
      best = s;
  }
  gsl_vector_free(u);
  gsl_multifit_nlinear_free(w);
  return best;
}

/* The standard errors and correlations from the weighted Jacobian; without
 * stated sigmas the residuals' rms scales them. -1 when the covariance
 * cannot be had (out of memory, or GSL's SVD failed). */
static int parameter_errors(const lp_fit_model *fm, const double *Jw, double ssr,
                            lp_fit_result *res) {
  const int np = fm->np;
  double C[LP_FIT_MAX_PARAMS][LP_FIT_MAX_PARAMS];
  int undetermined[LP_FIT_MAX_PARAMS];
  res->rank = covariance(Jw, fm->data->n, np, C, undetermined);
  if (res->rank < 0)
    return -1;
  double scale2 = res->sigma_estimated ? ssr / res->dof : 1.0;
  for (int a = 0; a < np; a++) {
    res->error[a] = undetermined[a] ? INFINITY : sqrt(C[a][a] * scale2);
    const lp_fit_param *p = &fm->par[a];
    res->at_bound[a] = fmin(res->value[a] - p->lo, p->hi - res->value[a]) <= 1e-6 * (p->hi - p->lo);
    for (int b2 = 0; b2 < np; b2++)
      res->corr[a][b2] =
          undetermined[a] || undetermined[b2] ? NAN : C[a][b2] / sqrt(C[a][a] * C[b2][b2]);
  }
  return 0;
}

/* The best start's answer. One more model run there: GSL's Jacobian is in
 * the bounded transformation's variables, the errors want the parameters'. */
static int report_answer(fit_ctx *c, const lp_fit_start *b, lp_fit_result *res, lp_error *err) {
  lp_fit_model *fm = c->fm;
  const lp_dataset *ds = fm->data;
  const size_t n = ds->n;
  const int np = fm->np;
  memcpy(res->value, b->theta, sizeof res->value);
  res->converged = b->converged;
  res->iterations = b->iterations;
  snprintf(res->stop_reason, sizeof res->stop_reason, "%s",
           b->status == GSL_SUCCESS    ? "converged (GSL's step or gradient test)"
           : b->status == GSL_ENOPROG  ? "converged (no further decrease possible)"
           : b->status == GSL_EMAXITER ? "not converged: iteration limit"
                                       : gsl_strerror(b->status));
  lp_error e;
  lp_error_clear(&e);
  if (lp_fit_model_eval(fm, res->value, c->values, c->J, &e) != LP_OK)
    return lp_fail(err, e.code, "%s", e.msg);
  double ssr = 0;
  for (size_t k = 0; k < n; k++) {
    res->model[k] = c->values[k];
    res->residual[k] = (c->values[k] - ds->d[k].value) / c->sigma[k];
    ssr += res->residual[k] * res->residual[k];
    for (int j = 0; j < np; j++)
      c->J[k * (size_t)np + (size_t)j] /= c->sigma[k];
  }
  res->chi2 = ssr;
  res->dof = (int)n - np;
  res->sigma_scale = sqrt(ssr / res->dof);
  res->p_value = res->sigma_estimated ? NAN : gsl_cdf_chisq_Q(ssr, res->dof);
  if (parameter_errors(fm, c->J, ssr, res) != 0)
    return lp_fail(err, LP_SIM_FAILED,
                   "the parameters' covariance failed (out of memory, or GSL's SVD of the "
                   "Jacobian did not converge)");
  return LP_OK;
}

int lp_fit_run(lp_fit_model *fm, const double *theta0, const lp_fit_options *opt,
               lp_fit_result *res, lp_error *err) {
  double wall0 = now_seconds();
  memset(res, 0, sizeof *res);
  const lp_dataset *ds = fm->data;
  const size_t n = ds->n;
  const int np = fm->np;
  res->np = np;
  res->n = n;
  int rc = check_fit_posed(ds, np, &res->sigma_estimated, err);
  if (rc != LP_OK)
    return rc;
  double *sigma = malloc(n * sizeof *sigma);
  res->model = calloc(n, sizeof *res->model);
  res->residual = calloc(n, sizeof *res->residual);
  fit_ctx c = {fm,
               sigma,
               malloc(n * sizeof(double)),
               malloc(n * (size_t)np * sizeof(double)),
               {0, ""},
               opt->progress,
               0,
               opt->starts,
               now_seconds(),
               0,
               0};
  if (!sigma || !res->model || !res->residual || !c.values || !c.J) {
    free(sigma);
    free(c.values);
    free(c.J);
    return lp_fail(err, LP_SIM_FAILED, "out of memory");
  }
  for (size_t k = 0; k < n; k++)
    sigma[k] = res->sigma_estimated ? 1.0 : ds->d[k].sigma;

  gsl_set_error_handler_off();
  int best = run_starts(&c, theta0, opt, res);
  if (best < 0)
    rc = c.err.code ? lp_fail(err, c.err.code, "%s", c.err.msg)
                    : lp_fail(err, LP_SIM_FAILED, "the fit failed from every start");
  else
    rc = report_answer(&c, &res->starts[best], res, err);
  free(sigma);
  free(c.values);
  free(c.J);
  res->failed_steps = c.failed_steps;
  res->wall_seconds = now_seconds() - wall0;
  return rc;
}

void lp_fit_result_free(lp_fit_result *res) {
  free(res->model);
  free(res->residual);
  res->model = res->residual = NULL;
}
