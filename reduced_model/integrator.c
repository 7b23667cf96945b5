/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "integrator.h"

#include "nvector_small.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int lp_integrator_create(lp_integrator *ig, int n, lp_error *err) {
  memset(ig, 0, sizeof *ig);
  if (SUNContext_Create(NULL, &ig->ctx) != 0)
    return lp_fail(err, LP_SIM_FAILED, "SUNContext_Create failed");
  ig->y = N_VNew_Serial(n, ig->ctx);
  if (!ig->y)
    return lp_fail(err, LP_SIM_FAILED, "N_VNew_Serial failed");
  /* Fused vector operations: one call per linear combination instead of a
   * loop of N_VLinearSum, which dominates the cost for a 4-element state. */
  if (N_VEnableFusedOps_Serial(ig->y, SUNTRUE) != 0)
    return lp_fail(err, LP_SIM_FAILED, "N_VEnableFusedOps_Serial failed");
  lp_nvector_small_install(ig->y);
  return LP_OK;
}

int lp_integrator_start(lp_integrator *ig, lp_method method, const lp_integrator_problem *prob,
                        double t0, const double *y0, lp_error *err) {
  const lp_integrator_ops *ops =
      method == LP_METHOD_ARKODE_DP ? &lp_integrator_arkode_dp : &lp_integrator_cvode;
  if (ig->mem && (ig->ops != ops || ig->method != method)) {
    ig->ops->free_mem(ig);
    ig->nroots_set = -1;
  }
  if (!ig->mem)
    ig->nroots_set = -1;
  ig->ops = ops;
  ig->method = method;
  ig->prob = *prob;
  return ops->start(ig, t0, y0, err);
}

void lp_integrator_destroy(lp_integrator *ig) {
  if (ig->ops && ig->mem)
    ig->ops->free_mem(ig);
  if (ig->atol_each)
    N_VDestroy(ig->atol_each);
  if (ig->y)
    N_VDestroy(ig->y);
  if (ig->ctx)
    SUNContext_Free(&ig->ctx);
  memset(ig, 0, sizeof *ig);
}

static double scaled_rms(int n, const double *v, const double *scale) {
  double s = 0;
  for (int i = 0; i < n; i++)
    s += (v[i] / scale[i]) * (v[i] / scale[i]);
  return sqrt(s / n);
}

int lp_rk_initial_step(lp_ode_rhs rhs, void *user, int n, double t0, const double *y0,
                       const double *f0, double rtol, double atol, const double *atol_each,
                       int order, double *h) {
  enum { MAXN = LP_RK_INITIAL_STEP_MAXN };
  double scale[MAXN] = {0}, y1[MAXN] = {0}, f1[MAXN] = {0}, df[MAXN] = {0};
  if (n < 1 || n > MAXN)
    return -1;
  for (int i = 0; i < n; i++)
    scale[i] = (atol_each ? atol_each[i] : atol) + fabs(y0[i]) * rtol;
  double d0 = scaled_rms(n, y0, scale), d1 = scaled_rms(n, f0, scale);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  for (int i = 0; i < n; i++)
    y1[i] = y0[i] + h0 * f0[i];
  int rc = rhs(t0 + h0, y1, f1, user);
  if (rc != 0)
    return rc;
  for (int i = 0; i < n; i++)
    df[i] = f1[i] - f0[i];
  double d2 = scaled_rms(n, df, scale) / h0;
  double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? fmax(1e-6, h0 * 1e-3)
                                           : pow(0.01 / fmax(d1, d2), 1.0 / (order + 1));
  *h = fmin(100 * h0, h1);
  return 0;
}

int lp_integrator_set_tolerances(lp_integrator *ig, lp_ss_tolerances ss, lp_sv_tolerances sv) {
  const lp_integrator_problem *pb = &ig->prob;
  if (!pb->atol_each)
    return ss(ig->mem, pb->rtol, pb->atol);
  if (!ig->atol_each || N_VGetLength(ig->atol_each) != pb->n) {
    if (ig->atol_each)
      N_VDestroy(ig->atol_each);
    ig->atol_each = N_VClone(ig->y);
    if (!ig->atol_each)
      return -1;
  }
  double *a = N_VGetArrayPointer(ig->atol_each);
  for (int i = 0; i < pb->n; i++)
    a[i] = pb->atol_each[i];
  return sv(ig->mem, pb->rtol, ig->atol_each);
}

int lp_integrator_rhs(realtype t, N_Vector y, N_Vector dy, void *ud) {
  lp_integrator *ig = ud;
  return ig->prob.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(dy), ig->prob.user);
}

int lp_integrator_roots(realtype t, N_Vector y, realtype *g, void *ud) {
  lp_integrator *ig = ud;
  return ig->prob.roots(t, N_VGetArrayPointer(y), g, ig->prob.user);
}

void lp_integrator_error(int code, const char *module, const char *function, char *msg, void *ud) {
  lp_integrator *ig = ud;
  snprintf(ig->message, sizeof ig->message, "%s %s (%d): %s", module, function, code, msg);
}
