/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "drag.h"

#include <math.h>

double lp_bob_radius(double mass, double radius, double density) {
  if (radius > 0)
    return radius;
  return cbrt(3.0 * mass / (4.0 * M_PI * density));
}

double lp_drag_sphere_k(double air_density, double cd, double radius) {
  return 0.5 * air_density * cd * M_PI * radius * radius;
}

void lp_drag_sphere_force(double k, const double v[3], double f[3]) {
  double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int i = 0; i < 3; i++)
    f[i] = -k * speed * v[i];
}

double lp_drag_cylinder_c(double air_density, double cd, double diameter) {
  return 0.5 * air_density * cd * diameter;
}

void lp_drag_cylinder_force(double c, double length, const double axis[3], const double v[3],
                            double f[3]) {
  double along = v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
  double vn[3] = {v[0] - along * axis[0], v[1] - along * axis[1], v[2] - along * axis[2]};
  double speed = sqrt(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]);
  for (int i = 0; i < 3; i++)
    f[i] = -c * length * speed * vn[i];
}
