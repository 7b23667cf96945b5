/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reduced model's physics behind one small interface (REBOUND style): the
 * run loop (reduced_model.c) calls the variant the preset selects, and each
 * variant's equations live in their own file, named after it.
 *
 *   lp_variant_eq21     the report's eqs. (6), (18), (21), (22) with the
 *                       assumption switches (reduced_eq21.c): presets
 *                       paper-code, paper, corrected;
 *   lp_variant_massive  the string's own mass carried through the light side,
 *                       the hanging side and the wrap (reduced_massive.c):
 *                       preset massive;
 *   lp_variant_links    massive with the free string a chain of K rigid
 *                       links that can bend (reduced_links.c): preset links.
 *
 * A variant's state begins with reduced_params.h's four numbers (theta,
 * theta_dot, y, y_dot: what the events and the summary read) and may carry
 * more after them (state_size). Every function is pure: parameters and state
 * in, numbers out. SI units. */
#ifndef LP_REDUCED_VARIANT_H
#define LP_REDUCED_VARIANT_H

#include "reduced_params.h"

typedef struct lp_reduced_variant {
  const char *name;
  /* Fills p from the scenario (lp_reduced_params_from and what the variant adds). */
  void (*params_from)(const lp_scenario *sc, lp_reduced_params *p);
  /* The number of state variables, at most LP_REDUCED_MAXSTATE. */
  int (*state_size)(const lp_reduced_params *p);
  /* The state at release. */
  void (*release_state)(const lp_scenario *sc, const lp_reduced_params *p, double *s);
  /* d(state)/dt for a mode; 0, or -1 when a value is not finite. */
  int (*rhs)(const lp_reduced_params *p, lp_heavy_mode mode, const double *s, double *ds);
  /* Heavy bob acceleration; the tension at the light side's tangent point on
   * the rod and at the heavy bob if non-NULL. */
  double (*heavy_accel)(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                        double *tension_light, double *tension_heavy);
  /* With the heavy bob at rest and friction coefficient mu_hold: *down > 0
   * when the rod cannot hold it from sliding down, *up > 0 when it cannot hold
   * it from being pulled up (the stick-to-slip root functions). */
  void (*hold_margins)(const lp_reduced_params *p, const double *s, double mu_hold, double *down,
                       double *up);
  /* The mode the heavy bob takes from rest (y_dot = 0) by the switches. */
  lp_heavy_mode (*mode_from_rest)(const lp_reduced_params *p, const double *s);
  /* What the trajectory reports of the light bob at free length l: its
   * position in DESIGN.md's frame and the angle theta (and its rate) of its
   * string from the tangent point. */
  void (*light_bob)(const lp_reduced_params *p, const double *s, double l, double *x, double *y,
                    double *theta, double *theta_dot);
  /* Each state number's absolute tolerance, given the scenario's atol; NULL:
   * atol for every one. */
  void (*abs_tolerances)(const lp_reduced_params *p, double atol, double *each);
  /* 1: CVODES' forward sensitivities of the run hold (the jump conditions of
   * reduced_model.h are written for the four-number state). */
  int has_sensitivities;
} lp_reduced_variant;

/* The mode the heavy bob takes from rest by v's hold margins (stuck where
 * sticking is on and mu_static holds it both ways) and v's acceleration in
 * each direction of slip; the massive and links variants' mode_from_rest. */
lp_heavy_mode lp_variant_mode_from_rest(const lp_reduced_variant *v, const lp_reduced_params *p,
                                        const double *s);

extern const lp_reduced_variant lp_variant_eq21;
extern const lp_reduced_variant lp_variant_massive;
extern const lp_reduced_variant lp_variant_links;

/* The variant a preset runs. */
const lp_reduced_variant *lp_reduced_variant_of(lp_preset preset);

/* The four-number state's pieces of the interface (eq21 and massive). */
int lp_reduced_state_size4(const lp_reduced_params *p);
void lp_reduced_release_state4(const lp_scenario *sc, const lp_reduced_params *p, double *s);
void lp_reduced_light_bob4(const lp_reduced_params *p, const double *s, double l, double *x,
                           double *y, double *theta, double *theta_dot);

#endif
