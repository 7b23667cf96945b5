/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The string's thickness in the wrap (string.thick_wrap): each new turn lies
 * on the last, so the wound radius grows by one string diameter per turn.
 * The rule both models use: a wrapped point at cumulative wrap angle phi
 * (rad, measured along the string from the heavy side's tangent point, 0
 * there, growing towards the light side) lies on layer k = floor(phi / 2 pi)
 * at centreline radius r_rod + r_string (2 k + 1); with the switch off every
 * point lies on layer 0, at r_rod + r_string. Pure functions, SI units. */
#ifndef LP_THICK_WRAP_H
#define LP_THICK_WRAP_H

/* k = floor(phi / 2 pi), 0 for phi < 2 pi (negative phi included). */
int lp_wrap_layer(double phi);
/* Centreline radius of layer k: r_rod + r_string (2 k + 1). */
double lp_wrap_layer_radius(double r_rod, double r_string, int k);
/* String wound between the heavy side's tangent point and cumulative angle
 * phi (0 for phi <= 0): the integral of the layers' centreline radius over
 * [0, phi], 2 pi r_k for each completed layer k plus the last one's part. */
double lp_wrap_wound_length(double r_rod, double r_string, double phi);

#endif
