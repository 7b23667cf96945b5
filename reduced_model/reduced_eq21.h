/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report's reduced equations as small pure functions: eq. (6) for the
 * light bob's angle, eq. (21) for the heavy bob, eq. (22) for the free length,
 * each with the assumption switches of lp_reduced_switches (presets
 * paper-code, paper, corrected: lp_variant_eq21). SI units; the state is
 * reduced_params.h's (theta, theta_dot, y, y_dot). */
#ifndef LP_REDUCED_EQ21_H
#define LP_REDUCED_EQ21_H

#include "reduced_params.h"

/* The light bob's quadratic air drag along the string (outward from the rod,
 * *radial) and across it (in theta's sense, *tangential), N: its velocity is
 * y_dot along the string (drape: the tangent point moves with the string) or
 * dl/dt (paper geometry, measured from the axis), and l theta_dot across. */
void lp_light_drag(const lp_reduced_params *p, const double *state, double l, double *radial,
                   double *tangential);
/* Heavy bob acceleration, eq. 21 generalised by the switches. Writes the
 * light-side tension T_r (eq. 18) and heavy-side tension T_v if non-NULL.
 * Returns NaN where the printed form is 0/0 (mu = 0 without mu_divided_out). */
double lp_heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *state,
                      double *tension_light, double *tension_heavy);
/* Light bob angular acceleration, eq. 6. */
double lp_theta_accel(const lp_reduced_params *p, double theta, double theta_dot, double l,
                      double l_dot);
/* d(state)/dt for a mode. Returns 0, or -1 when a value is not finite. */
int lp_reduced_rhs(const lp_reduced_params *p, lp_heavy_mode mode, const double *state,
                   double *dstate);

/* Tension on the light side with the heavy bob at rest (eq. 18 with y'' = 0). */
double lp_static_light_tension(const lp_reduced_params *p, const double *state);
/* Static capstan test with coefficient mu_hold: 0 if the rod holds the heavy
 * bob (T_light e^{-mu sigma} <= M g <= T_light e^{mu sigma}), +1 if it must
 * slide down, -1 up. */
int lp_capstan_hold(const lp_reduced_params *p, const double *state, double mu_hold);
/* The mode the heavy bob takes from rest (y_dot = 0) by the switches. */
lp_heavy_mode lp_mode_from_rest(const lp_reduced_params *p, const double *state);

#endif
