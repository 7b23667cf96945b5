#include "integrator.h"

#include "nvector_small.h"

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
  if (ig->y)
    N_VDestroy(ig->y);
  if (ig->ctx)
    SUNContext_Free(&ig->ctx);
  memset(ig, 0, sizeof *ig);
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
