/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CVODE (linked from CVODES): variable-order Adams (fixed-point iteration,
 * no Jacobian: the reduced model is not stiff) or BDF with a dense Newton
 * solver; with forward sensitivities when the problem asks for them
 * (staggered corrector, CVODES' own centred difference quotients of the rhs,
 * sensitivities in the error test). */
#include <cvodes/cvodes.h>
#include <stdio.h>
#include <stdlib.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "integrator.h"

#define CHECK(call)                                                                                \
  do {                                                                                             \
    int flag_ = (call);                                                                            \
    if (flag_ < 0)                                                                                 \
      return lp_fail(err, LP_SIM_FAILED, "CVODE set-up failed: %s returned %d", #call, flag_);     \
  } while (0)

/* The sensitivity memory: created on first use, re-initialised at every
 * restart, switched off for runs without sensitivities. */
static int sens_start(lp_integrator *ig, lp_error *err) {
  const lp_integrator_sens *ps = ig->prob.sens;
  const int n = ig->prob.n;
  if (!ps) {
    if (ig->sens_on)
      CHECK(CVodeSensToggleOff(ig->mem));
    ig->sens_on = 0;
    return LP_OK;
  }
  if (ps->ns < 1 || ps->ns > LP_SENS_MAX)
    return lp_fail(err, LP_BAD_INPUT, "forward sensitivities: %d parameters (1 to %d)", ps->ns,
                   LP_SENS_MAX);
  if (ig->ns_alloc && ig->ns_alloc != ps->ns) {
    CVodeSensFree(ig->mem); /* a new parameter count: start the memory again */
    N_VDestroyVectorArray(ig->yS, ig->ns_alloc);
    ig->yS = NULL;
    if (ig->nls_sens)
      SUNNonlinSolFree(ig->nls_sens);
    ig->nls_sens = NULL;
    ig->ns_alloc = 0;
  }
  int fresh = ig->ns_alloc == 0;
  if (fresh) {
    ig->yS = N_VCloneVectorArray(ps->ns, ig->y);
    if (!ig->yS)
      return lp_fail(err, LP_SIM_FAILED, "N_VCloneVectorArray failed");
  }
  for (int i = 0; i < ps->ns; i++) {
    double *si = N_VGetArrayPointer(ig->yS[i]);
    for (int k = 0; k < n; k++)
      si[k] = ps->s0[i * n + k];
  }
  if (fresh) {
    CHECK(CVodeSensInit1(ig->mem, ps->ns, CV_STAGGERED, NULL, ig->yS));
    ig->ns_alloc = ps->ns;
    if (ig->method != LP_METHOD_CVODE_BDF) {
      /* Adams runs without a linear solver: the sensitivities' corrector is a
       * fixed-point iteration too (the default would be Newton). */
      ig->nls_sens = SUNNonlinSol_FixedPointSens(ps->ns, ig->y, 0, ig->ctx);
      if (!ig->nls_sens)
        return lp_fail(err, LP_SIM_FAILED, "SUNNonlinSol_FixedPointSens failed");
      CHECK(CVodeSetNonlinearSolverSensStg(ig->mem, ig->nls_sens));
    }
  } else {
    CHECK(CVodeSensReInit(ig->mem, CV_STAGGERED, ig->yS));
  }
  CHECK(CVodeSetSensParams(ig->mem, ps->p, (double *)ps->pbar, NULL));
  CHECK(CVodeSetSensDQMethod(ig->mem, CV_CENTERED, 0.0));
  CHECK(CVodeSensEEtolerances(ig->mem));
  CHECK(CVodeSetSensErrCon(ig->mem, SUNTRUE));
  ig->sens_on = 1;
  return LP_OK;
}

static int cvode_start(lp_integrator *ig, double t0, const double *y0, lp_error *err) {
  const lp_integrator_problem *pb = &ig->prob;
  double *y = N_VGetArrayPointer(ig->y);
  for (int i = 0; i < pb->n; i++)
    y[i] = y0[i];
  if (!ig->mem) {
    int lmm = ig->method == LP_METHOD_CVODE_BDF ? CV_BDF : CV_ADAMS;
    ig->mem = CVodeCreate(lmm, ig->ctx);
    if (!ig->mem)
      return lp_fail(err, LP_SIM_FAILED, "CVodeCreate failed");
    CHECK(CVodeInit(ig->mem, lp_integrator_rhs, t0, ig->y));
    CHECK(CVodeSetUserData(ig->mem, ig));
    CHECK(CVodeSetErrHandlerFn(ig->mem, lp_integrator_error, ig));
    if (lmm == CV_ADAMS) {
      ig->nls = SUNNonlinSol_FixedPoint(ig->y, 0, ig->ctx);
      if (!ig->nls)
        return lp_fail(err, LP_SIM_FAILED, "SUNNonlinSol_FixedPoint failed");
      CHECK(CVodeSetNonlinearSolver(ig->mem, ig->nls));
    } else {
      ig->jac = SUNDenseMatrix(pb->n, pb->n, ig->ctx);
      if (!ig->jac)
        return lp_fail(err, LP_SIM_FAILED, "SUNDenseMatrix failed");
      ig->ls = SUNLinSol_Dense(ig->y, ig->jac, ig->ctx);
      if (!ig->ls)
        return lp_fail(err, LP_SIM_FAILED, "SUNLinSol_Dense failed");
      CHECK(CVodeSetLinearSolver(ig->mem, ig->ls, ig->jac));
    }
  } else {
    CHECK(CVodeReInit(ig->mem, t0, ig->y));
  }
  ig->rhs_outside = 0;
  CHECK(lp_integrator_set_tolerances(ig, CVodeSStolerances, CVodeSVtolerances));
  CHECK(CVodeSetMaxNumSteps(ig->mem, pb->max_steps));
  CHECK(CVodeSetStopTime(ig->mem, pb->t_stop));
  if (pb->nroots > 0 && ig->nroots_set != pb->nroots) {
    CHECK(CVodeRootInit(ig->mem, pb->nroots, lp_integrator_roots));
    CHECK(CVodeSetNoInactiveRootWarn(ig->mem));
    ig->nroots_set = pb->nroots;
  }
  if (pb->nroots > 0)
    CHECK(CVodeSetRootDirection(ig->mem, (int *)pb->root_directions));
  return sens_start(ig, err);
}

static int cvode_get_sens(lp_integrator *ig, double *s, lp_error *err) {
  if (!ig->sens_on)
    return lp_fail(err, LP_SIM_FAILED, "no sensitivities in this run");
  realtype tret;
  CHECK(CVodeGetSens(ig->mem, &tret, ig->yS));
  const int n = ig->prob.n;
  for (int i = 0; i < ig->ns_alloc; i++) {
    const double *si = N_VGetArrayPointer(ig->yS[i]);
    for (int k = 0; k < n; k++)
      s[i * n + k] = si[k];
  }
  return LP_OK;
}

static int cvode_advance(lp_integrator *ig, double tout, double *t, int *status, int *roots_found,
                         lp_error *err) {
  ig->message[0] = '\0';
  realtype tret = 0;
  int flag = CVode(ig->mem, tout, ig->y, &tret, CV_NORMAL);
  *t = tret;
  if (flag == CV_ROOT_RETURN) {
    *status = LP_ADVANCE_ROOT;
    CHECK(CVodeGetRootInfo(ig->mem, roots_found));
    return LP_OK;
  }
  if (flag < 0) {
    realtype tcur = tret;
    CVodeGetCurrentTime(ig->mem, &tcur);
    char *name = CVodeGetReturnFlagName(flag);
    lp_fail(err, LP_SIM_FAILED, "CVODE failed at t = %.9g s: %s%s%s", (double)tcur,
            name ? name : "error", ig->message[0] ? ": " : "", ig->message);
    free(name);
    return err->code;
  }
  *status = LP_ADVANCE_REACHED;
  return LP_OK;
}

static void cvode_stats(lp_integrator *ig, long *steps, long *rhs_evals) {
  CVodeGetNumSteps(ig->mem, steps);
  CVodeGetNumRhsEvals(ig->mem, rhs_evals);
}

static void cvode_free(lp_integrator *ig) {
  CVodeFree(&ig->mem); /* frees the sensitivity memory too */
  if (ig->yS)
    N_VDestroyVectorArray(ig->yS, ig->ns_alloc);
  if (ig->nls_sens)
    SUNNonlinSolFree(ig->nls_sens);
  ig->yS = NULL;
  ig->nls_sens = NULL;
  ig->ns_alloc = 0;
  ig->sens_on = 0;
  if (ig->nls)
    SUNNonlinSolFree(ig->nls);
  if (ig->ls)
    SUNLinSolFree(ig->ls);
  if (ig->jac)
    SUNMatDestroy(ig->jac);
  ig->nls = NULL;
  ig->ls = NULL;
  ig->jac = NULL;
}

const lp_integrator_ops lp_integrator_cvode = {"cvode",     cvode_start,    cvode_advance,
                                               cvode_stats, cvode_get_sens, cvode_free};
