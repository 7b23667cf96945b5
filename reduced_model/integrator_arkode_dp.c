/* SPDX-License-Identifier: GPL-3.0-or-later */
/* ARKODE's explicit Dormand-Prince 5(4) pair: the method of MATLAB's ode45,
 * so that the published script can be reproduced with its own integrator.
 * Step control as the explicit codes we are compared with (SciPy's RK45):
 * an I controller h' = 0.9 h err^(-1/5), growth at most 10 per step, no
 * error bias, and Hairer's starting step. ARKODE's defaults (PID, bias 1.5,
 * a hold band [1, 1.5]) and its starting step, which is bounded by atol/|f|
 * on the velocities that start at zero (1.5e-11 s in the default scenario),
 * took 34 steps and 262 right-hand sides where this takes 22 and 142. */
#include <arkode/arkode_erkstep.h>
#include <math.h>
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
  if (pb->sens)
    return lp_fail(err, LP_BAD_INPUT,
                   "forward sensitivities need reduced.method = cvode or cvode-bdf (CVODES); "
                   "ARKODE's explicit methods have none");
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
  CHECK(lp_integrator_set_tolerances(ig, ERKStepSStolerances, ERKStepSVtolerances));
  /* I controller (2) with its default parameters, exponent from the method's
   * order q = 5 rather than the embedding's (pq = 1). */
  CHECK(ERKStepSetAdaptivityMethod(ig->mem, 2, 1, 1, NULL));
  CHECK(ERKStepSetErrorBias(ig->mem, 1.0));
  CHECK(ERKStepSetSafetyFactor(ig->mem, 0.9));
  CHECK(ERKStepSetMaxGrowth(ig->mem, 10.0));
  CHECK(ERKStepSetFixedStepBounds(ig->mem, 1.0, 1.0));
  /* Order 4: the embedded estimate's, as SciPy's RK45 passes it. A failed
   * rhs leaves ARKODE its own estimate, and ARKODE then reports the failure. */
  double f0[LP_RK_INITIAL_STEP_MAXN], h0 = 0;
  ig->rhs_outside = 0;
  if (pb->n <= LP_RK_INITIAL_STEP_MAXN && pb->rhs(t0, y0, f0, pb->user) == 0) {
    ig->rhs_outside = 2;
    if (lp_rk_initial_step(pb->rhs, pb->user, pb->n, t0, y0, f0, pb->rtol, pb->atol, pb->atol_each,
                           4, &h0) != 0 ||
        !isfinite(h0) || h0 <= 0)
      h0 = 0;
  }
  CHECK(ERKStepSetInitStep(ig->mem, fmin(h0, pb->t_stop - t0)));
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
  *rhs_evals += ig->rhs_outside;
}

static void dp_free(lp_integrator *ig) { ERKStepFree(&ig->mem); }

const lp_integrator_ops lp_integrator_arkode_dp = {"arkode-dp", dp_start, dp_advance,
                                                   dp_stats,    NULL,     dp_free};
