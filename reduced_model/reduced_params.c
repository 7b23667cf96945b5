/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The geometry and constants every variant shares (reduced_params.h). */
#include "reduced_params.h"

#include <math.h>

#include "drag.h"
#include "thick_wrap.h"

void lp_reduced_params_from(const lp_scenario *sc, lp_reduced_params *p) {
  const lp_reduced_config *rc = &sc->reduced;
  p->m = sc->light_mass;
  p->M = sc->heavy_mass;
  p->string_mass = sc->string_mass;
  p->lambda = sc->linear_density;
  p->r = sc->rod_radius;
  p->mu = sc->mu;
  p->mu_static = sc->mu_static;
  p->g = sc->g;
  p->L = sc->free_length;
  p->theta0 = sc->theta0;
  p->y0 = sc->y0;
  p->omega = rc->omega;
  p->sw = rc->sw;
  p->pi_in_length = rc->sw.exact_pi ? M_PI : 3.14159;
  p->angular_factor =
      1.5 * (sc->string_mass + 2 * sc->light_mass) / (sc->string_mass + 3 * sc->light_mass);
  p->heavy_fixed = rc->heavy_fixed;
  p->light_inertia = sc->light_mass + sc->string_mass / 3;
  p->k_heavy = p->k_light = 0;
  if (sc->air_drag) {
    p->k_heavy = lp_drag_sphere_k(sc->air_density, sc->bob_cd,
                                  lp_bob_radius(sc->heavy_mass, sc->heavy_radius, sc->bob_density));
    p->k_light = lp_drag_sphere_k(sc->air_density, sc->bob_cd,
                                  lp_bob_radius(sc->light_mass, sc->light_radius, sc->bob_density));
  }
  p->thick_wrap = sc->thick_wrap;
  p->r_string = sc->string_radius;
  p->wound0 =
      sc->thick_wrap ? lp_wrap_wound_length(p->r, p->r_string, lp_wrap_angle(p->theta0)) : 0.0;
  p->layer = -1;
  p->links = 0;
  p->links_atol = 0;
  p->links_memo = NULL; /* the run loop gives preset links one */
}

double lp_wrap_angle(double theta) { return M_PI + theta; }

double lp_free_length(const lp_reduced_params *p, double theta, double y) {
  if (p->thick_wrap) /* drape geometry only (the scenario's rules) */
    return p->L + (y - p->y0) -
           (lp_wrap_wound_length(p->r, p->r_string, lp_wrap_angle(theta)) - p->wound0);
  if (p->sw.wrap_geometry == LP_GEOMETRY_DRAPE)
    return p->L + (y - p->y0) - p->r * (theta - p->theta0);
  return p->L + y - p->r * (p->pi_in_length + theta);
}

double lp_departure_radius(const lp_reduced_params *p, double theta) {
  if (!p->thick_wrap)
    return p->r;
  int k = p->layer >= 0 ? p->layer : lp_wrap_layer(lp_wrap_angle(theta));
  return lp_wrap_layer_radius(p->r, p->r_string, k);
}

double lp_free_length_rate(const lp_reduced_params *p, double theta, double theta_dot,
                           double y_dot) {
  return y_dot - lp_departure_radius(p, theta) * theta_dot;
}

double lp_expm1_ratio(double x) { return fabs(x) < 1e-300 ? 1.0 : expm1(x) / x; }

double lp_effective_mu(const lp_reduced_params *p, lp_heavy_mode mode) {
  if (mode == LP_HEAVY_SLIP_UP && p->sw.friction_direction == LP_FRICTION_SLIP)
    return -p->mu;
  return p->mu;
}

double lp_eq21_omega(const lp_reduced_params *p, double theta_dot) {
  return p->sw.omega_mode == LP_OMEGA_CONSTANT ? p->omega : theta_dot;
}

void lp_light_position(const lp_reduced_params *p, double theta, double l, double *x, double *y) {
  /* Report frame: string direction (sin theta, -cos theta); with the drape the
   * string leaves the rod at the tangent point r (cos(theta+pi), sin(theta+pi)).
   * DESIGN.md's frame mirrors x. The script (paper geometry) measures from the
   * rod axis. */
  double xr = l * sin(theta), yr = -l * cos(theta);
  if (p->sw.wrap_geometry == LP_GEOMETRY_DRAPE) {
    double r = p->thick_wrap ? lp_departure_radius(p, theta) : p->r;
    xr -= r * cos(theta);
    yr -= r * sin(theta);
  }
  *x = -xr;
  *y = yr;
}
