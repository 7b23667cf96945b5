/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Preset links: the massive preset (reduced_massive.h) with the free light
 * side a chain of K equal rigid links that share the free length l, so that
 * the free string can bend. The derivation, its assumptions and its energy
 * accounting are in docs/reduced_links.md; the functions here are its pieces,
 * pure, in SI units, for the run loop (lp_variant_links) and for tests.
 *
 * State, 2 (K + 1) numbers, laid out so that the run loop's four (theta,
 * theta_dot, y, y_dot) keep their meaning: s[LP_THETA] is phi_1, the angle of
 * the link that leaves the rod (the wrap is sigma = pi + phi_1, the free
 * length l = L + (y - y0) - r (phi_1 - theta0)), s[LP_THETA_DOT] its rate,
 * s[LP_Y] and s[LP_Y_DOT] the heavy bob's; then phi_2 .. phi_K and their rates
 * (lp_links_angle, lp_links_rate). Angles in the report's convention, from
 * -y anticlockwise. K = 1 is the massive preset's state and equations. */
#ifndef LP_REDUCED_LINKS_H
#define LP_REDUCED_LINKS_H

#include "reduced_variant.h"

enum { LP_LINKS_MAX = 64 };

/* Index in the state of link k's angle and of its rate, k = 1..K. */
static inline int lp_links_angle(int links, int k) {
  (void)links;
  return k == 1 ? LP_THETA : 2 + k;
}
static inline int lp_links_rate(int links, int k) { return k == 1 ? LP_THETA_DOT : links + 1 + k; }

/* The default K (reduced.links = 0): 1, the straight free string of the
 * massive preset, where the string is light against the heavy bob, Ms <
 * LP_LINKS_STRAIGHT_BELOW M, else 8. On the massive-string map the links
 * preset's own drop at K = 8 moves from K = 1's by a function of Ms / M alone,
 * under 0.4% below it (docs/reduced_links.md, "The default K"). Masses in kg. */
#define LP_LINKS_STRAIGHT_BELOW 0.04
int lp_links_default_count(double string_mass, double heavy_mass);
/* lp_massive_params_from, then K from reduced.links (0: the default) and the
 * links' absolute tolerance from reduced.links_atol (0: reduced.atol). */
void lp_links_params_from(const lp_scenario *sc, lp_reduced_params *p);
/* The absolute tolerance of each state number: atol for the heavy bob's y and
 * y_dot, links_atol for the links' angles and rates. */
void lp_links_abs_tolerances(const lp_reduced_params *p, double atol, double *each);
/* 2 (K + 1). */
int lp_links_state_size(const lp_reduced_params *p);
/* Released straight: every link at theta0 with the rate theta_dot0. */
void lp_links_release_state(const lp_scenario *sc, const lp_reduced_params *p, double *s);

/* d(state)/dt for a mode: Lagrange's equations of the K angles and the
 * capstan's equation of y, one (K + 1) x (K + 1) linear system (K x K while
 * the heavy bob is stuck). 0, or -1 when the system is singular or a value is
 * not finite. */
int lp_links_rhs(const lp_reduced_params *p, lp_heavy_mode mode, const double *s, double *ds);
/* Heavy bob acceleration (m/s^2); the tension at the light side's tangent
 * point and at the heavy bob (N) if non-NULL. NaN where the system is
 * singular. */
double lp_links_heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                            double *tension_light, double *tension_heavy);
/* The tension at the tangent point with the heavy bob at rest (N). */
double lp_links_static_light_tension(const lp_reduced_params *p, const double *s);

/* Kinetic plus potential energy of the bobs and the string, J (heights from
 * the rod axis). Constant at mu = 0; y_dot is taken as 0 when stuck. */
double lp_links_energy(const lp_reduced_params *p, lp_heavy_mode mode, const double *s);

/* The K + 1 nodes of the free string, the tangent point first and the light
 * bob last, in DESIGN.md's frame (as lp_light_position: x mirrored). */
void lp_links_nodes(const lp_reduced_params *p, const double *s, double *x, double *y);
/* The chord from the tangent point to the light bob: its angle (report
 * convention, the branch nearest phi_1) and rate, the trajectory's theta. */
void lp_links_chord(const lp_reduced_params *p, const double *s, double *theta, double *theta_dot);

#endif
