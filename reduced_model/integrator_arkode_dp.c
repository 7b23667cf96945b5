/* ARKODE's explicit Dormand-Prince 5(4) pair: the method of MATLAB's ode45,
 * so that the published script can be reproduced with its own integrator. */
#include <arkode/arkode_erkstep.h>
#include <stdio.h>
#include <stdlib.h>

#include "integrator.h"

#define CHECK(call)                                                                                \
  do {                                                                                             \
    int flag_ = (call);                                                                            \
    if (flag_ < 0)                                                                                 \
      return lp_fail(err, LP_SIM_FAILED, "ARKODE set-up failed: %s returned %d", #call, flag_);    \
  } while (0)

static int dp_start(lp_integrator *ig, double t0, const double *y0, lp_error *err) {
  const lp_integrator_problem *pb = &ig->prob;
  double *y = N_VGetArrayPointer(ig->y);
  for (int i = 0; i < pb->n; i++)
    y[i] = y0[i];
  if (!ig->mem) {
    ig->mem = ERKStepCreate(lp_integrator_rhs, t0, ig->y, ig->ctx);
    if (!ig->mem)
      return lp_fail(err, LP_SIM_FAILED, "ERKStepCreate failed");
    CHECK(ERKStepSetUserData(ig->mem, ig));
    CHECK(ERKStepSetErrHandlerFn(ig->mem, lp_integrator_error, ig));
    CHECK(ERKStepSetTableNum(ig->mem, ARKODE_DORMAND_PRINCE_7_4_5));
  } else {
    CHECK(ERKStepReInit(ig->mem, lp_integrator_rhs, t0, ig->y));
  }
  CHECK(ERKStepSStolerances(ig->mem, pb->rtol, pb->atol));
  CHECK(ERKStepSetMaxNumSteps(ig->mem, pb->max_steps));
  CHECK(ERKStepSetStopTime(ig->mem, pb->t_stop));
  if (pb->nroots > 0 && ig->nroots_set != pb->nroots) {
    CHECK(ERKStepRootInit(ig->mem, pb->nroots, lp_integrator_roots));
    CHECK(ERKStepSetNoInactiveRootWarn(ig->mem));
    ig->nroots_set = pb->nroots;
  }
  if (pb->nroots > 0)
    CHECK(ERKStepSetRootDirection(ig->mem, (int *)pb->root_directions));
  return LP_OK;
}

static int dp_advance(lp_integrator *ig, double tout, double *t, int *status, int *roots_found,
                      lp_error *err) {
  ig->message[0] = '\0';
  realtype tret = 0;
  int flag = ERKStepEvolve(ig->mem, tout, ig->y, &tret, ARK_NORMAL);
  *t = tret;
  if (flag == ARK_ROOT_RETURN) {
    *status = LP_ADVANCE_ROOT;
    CHECK(ERKStepGetRootInfo(ig->mem, roots_found));
    return LP_OK;
  }
  if (flag < 0) {
    realtype tcur = tret;
    ERKStepGetCurrentTime(ig->mem, &tcur);
    char *name = ERKStepGetReturnFlagName(flag);
    lp_fail(err, LP_SIM_FAILED, "ARKODE (Dormand-Prince) failed at t = %.9g s: %s%s%s",
            (double)tcur, name ? name : "error", ig->message[0] ? ": " : "", ig->message);
    free(name);
    return err->code;
  }
  *status = LP_ADVANCE_REACHED;
  return LP_OK;
}

static void dp_stats(lp_integrator *ig, long *steps, long *rhs_evals) {
  ERKStepGetNumSteps(ig->mem, steps);
  ERKStepGetNumRhsEvals(ig->mem, rhs_evals);
}

static void dp_free(lp_integrator *ig) { ERKStepFree(&ig->mem); }

const lp_integrator_ops lp_integrator_arkode_dp = {"arkode-dp", dp_start, dp_advance, dp_stats,
                                                   dp_free};
