/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One small interface over the SUNDIALS integrators, one file each:
 * integrator_cvode.c (Adams or BDF) and integrator_arkode_dp.c (explicit
 * Dormand-Prince 5(4), the pair of MATLAB's ode45). Created once and reused
 * across runs (ReInit), so sweeps and benchmarks pay no set-up per run. */
#ifndef LP_INTEGRATOR_H
#define LP_INTEGRATOR_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "lp_error.h"
#include "scenario.h"

typedef int (*lp_ode_rhs)(double t, const double *y, double *dy, void *user);
typedef int (*lp_ode_roots)(double t, const double *y, double *g, void *user);

/* Forward sensitivities of the state to ns parameters (CVODES only). The rhs
 * reads the parameters from p through its user data, and CVODES perturbs
 * p[i] itself to form the sensitivity equations' right-hand sides (centred
 * difference quotients of the rhs, with the state and p perturbed together).
 * s0: the sensitivities at the start time, ns rows of n; set before every
 * lp_integrator_start (a restart after an event carries them across it). */
enum { LP_SENS_MAX = 16 };
typedef struct lp_integrator_sens {
  int ns;
  double *p;          /* ns values, read by the rhs */
  const double *pbar; /* ns scales: the magnitude of each parameter */
  const double *s0;   /* ns x n */
} lp_integrator_sens;

typedef struct lp_integrator_problem {
  int n; /* state size */
  lp_ode_rhs rhs;
  lp_ode_roots roots; /* NULL: none */
  int nroots;
  const int *root_directions; /* +1 rising, -1 falling, 0 both */
  void *user;
  double rtol, atol;
  const double *atol_each;        /* n absolute tolerances, one a state number; NULL: atol */
  long max_steps;                 /* per advance call */
  double t_stop;                  /* never step past this time (the end of the run) */
  const lp_integrator_sens *sens; /* NULL: no sensitivities */
} lp_integrator_problem;

typedef struct lp_integrator {
  lp_method method;
  SUNContext ctx;
  N_Vector y;
  N_Vector atol_each; /* the problem's atol_each as a vector, made on first use */
  void *mem;
  SUNNonlinearSolver nls;
  SUNMatrix jac;
  SUNLinearSolver ls;
  lp_integrator_problem prob;
  int nroots_set;
  N_Vector *yS; /* sensitivity vectors (CVODES), ns_alloc of them */
  int ns_alloc; /* ns of the sensitivity memory CVODES holds; 0: none */
  int sens_on;  /* sensitivities active for this start */
  SUNNonlinearSolver nls_sens;
  long rhs_outside;  /* rhs evaluations made outside SUNDIALS (the starting step) */
  char message[512]; /* the last diagnosis SUNDIALS reported */
  const struct lp_integrator_ops *ops;
} lp_integrator;

enum { LP_ADVANCE_REACHED, LP_ADVANCE_ROOT };

typedef struct lp_integrator_ops {
  const char *name;
  /* Creates the solver memory on first use, else re-initialises it. */
  int (*start)(lp_integrator *ig, double t0, const double *y0, lp_error *err);
  /* Integrates towards tout; stops early at a root. */
  int (*advance)(lp_integrator *ig, double tout, double *t, int *status, int *roots_found,
                 lp_error *err);
  void (*stats)(lp_integrator *ig, long *steps, long *rhs_evals);
  /* The sensitivities at the last returned time, ns rows of n (NULL where the
   * method has none). */
  int (*get_sens)(lp_integrator *ig, double *s, lp_error *err);
  void (*free_mem)(lp_integrator *ig);
} lp_integrator_ops;

extern const lp_integrator_ops lp_integrator_cvode;
extern const lp_integrator_ops lp_integrator_arkode_dp;

/* SUNContext and vector; the method's memory is made by start(). */
int lp_integrator_create(lp_integrator *ig, int n, lp_error *err);
/* Points the integrator at a problem and a method, then starts it at (t0, y0). */
int lp_integrator_start(lp_integrator *ig, lp_method method, const lp_integrator_problem *prob,
                        double t0, const double *y0, lp_error *err);
/* The current state after advance. */
static inline double *lp_integrator_state(lp_integrator *ig) { return N_VGetArrayPointer(ig->y); }
void lp_integrator_destroy(lp_integrator *ig);

/* A starting step for an explicit Runge-Kutta pair whose error estimate is of
 * order `order`: the algorithm of Hairer, Norsett & Wanner (Solving ODEs I,
 * sec. II.4) that SciPy's solve_ivp and MATLAB's ode45 use, with the RMS norm
 * scaled by atol_i + rtol |y0_i| (atol_each[i], or atol where it is NULL).
 * f0 = rhs(t0, y0); one more rhs evaluation. Returns rhs's status (non-zero:
 * no estimate, *h untouched). */
enum { LP_RK_INITIAL_STEP_MAXN = 130 }; /* the largest n it takes (preset links at 64 links) */
int lp_rk_initial_step(lp_ode_rhs rhs, void *user, int n, double t0, const double *y0,
                       const double *f0, double rtol, double atol, const double *atol_each,
                       int order, double *h);
/* The problem's tolerances set by one of SUNDIALS' pair of setters (a scalar
 * atol, or one a state number). */
typedef int (*lp_ss_tolerances)(void *mem, double rtol, double atol);
typedef int (*lp_sv_tolerances)(void *mem, double rtol, N_Vector atol);
int lp_integrator_set_tolerances(lp_integrator *ig, lp_ss_tolerances ss, lp_sv_tolerances sv);

/* The callbacks both backends hand to SUNDIALS (CVODE's and ARKODE's function
 * types agree): user data is the lp_integrator. */
int lp_integrator_rhs(realtype t, N_Vector y, N_Vector dy, void *ud);
int lp_integrator_roots(realtype t, N_Vector y, realtype *g, void *ud);
/* Keeps SUNDIALS' own diagnosis for the failure message. */
void lp_integrator_error(int code, const char *module, const char *function, char *msg, void *ud);

#endif
