/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "thick_wrap.h"

#include <math.h>

int lp_wrap_layer(double phi) {
  if (!(phi >= 2 * M_PI))
    return 0;
  return (int)floor(phi / (2 * M_PI));
}

double lp_wrap_layer_radius(double r_rod, double r_string, int k) {
  return r_rod + r_string * (2.0 * k + 1.0);
}

double lp_wrap_wound_length(double r_rod, double r_string, double phi) {
  if (!(phi > 0))
    return 0;
  int last = lp_wrap_layer(phi);
  double length = 0;
  for (int k = 0; k < last; k++)
    length += 2 * M_PI * lp_wrap_layer_radius(r_rod, r_string, k);
  return length + (phi - 2 * M_PI * last) * lp_wrap_layer_radius(r_rod, r_string, last);
}
