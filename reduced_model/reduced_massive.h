/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Preset massive: the reduced model with the string's own mass carried
 * through the free light side, the hanging heavy side and the wrap. The
 * derivation and its assumptions are in reduced_massive.c; the functions here
 * are its pieces, pure, in SI units, for the run loop (lp_variant_massive) and
 * for tests. The state is the reduced model's (theta, theta_dot, y, y_dot). */
#ifndef LP_REDUCED_MASSIVE_H
#define LP_REDUCED_MASSIVE_H

#include "reduced_variant.h"

/* lp_reduced_params_from, then the string's length and its mass per length
 * (string.mass / length, or linear_density when string.mass is 0). */
void lp_massive_params_from(const lp_scenario *sc, lp_reduced_params *p);

/* The string on the heavy side, from its tangent point down to the heavy bob:
 * S - l - r sigma, m. */
double lp_massive_hanging_length(const lp_reduced_params *p, double theta, double l);

/* Int_0^sigma e^{mu phi} (cos phi - mu sin phi) dphi: the wrap's weight in the
 * capstan (its tangential and normal parts). */
double lp_massive_wrap_weight(double mu, double sigma);

/* Heavy bob acceleration (m/s^2); the tension at the light side's tangent
 * point and at the heavy bob (N) if non-NULL. */
double lp_massive_heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                              double *tension_light, double *tension_heavy);
/* theta'' of the free side (rad/s^2) for the free length l and its rate. */
double lp_massive_theta_accel(const lp_reduced_params *p, double theta, double theta_dot, double l,
                              double l_dot);
int lp_massive_rhs(const lp_reduced_params *p, lp_heavy_mode mode, const double *s, double *ds);

/* The tension at the light side's tangent point with the heavy bob at rest. */
double lp_massive_static_light_tension(const lp_reduced_params *p, const double *s);
/* The hanging side's weight against the range [lo, hi] the rod holds at
 * rest with mu_hold, given the light side's tension at the tangent point (N;
 * the static capstan of a heavy string): *down = weight - hi, *up = lo -
 * weight. The links variant's too, with its own light side. */
void lp_massive_hold_margins(const lp_reduced_params *p, const double *s, double tension_light,
                             double mu_hold, double *down, double *up);

/* Kinetic plus potential energy of bobs and string, J (heights from the rod
 * axis). Constant at mu = 0; y_dot is taken as 0 when stuck. */
double lp_massive_energy(const lp_reduced_params *p, lp_heavy_mode mode, const double *s);

#endif
