/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "reduced_variant.h"

const lp_reduced_variant *lp_reduced_variant_of(lp_preset preset) {
  switch (preset) {
  case LP_PRESET_MASSIVE:
    return &lp_variant_massive;
  case LP_PRESET_LINKS:
    return &lp_variant_links;
  default:
    return &lp_variant_eq21;
  }
}

int lp_reduced_state_size4(const lp_reduced_params *p) {
  (void)p;
  return LP_REDUCED_NSTATE;
}

void lp_reduced_release_state4(const lp_scenario *sc, const lp_reduced_params *p, double *s) {
  (void)p;
  s[LP_THETA] = sc->theta0;
  s[LP_THETA_DOT] = sc->theta_dot0;
  s[LP_Y] = sc->y0;
  s[LP_Y_DOT] = sc->y_dot0;
}

void lp_reduced_light_bob4(const lp_reduced_params *p, const double *s, double l, double *x,
                           double *y, double *theta, double *theta_dot) {
  lp_light_position(p, s[LP_THETA], l, x, y);
  *theta = s[LP_THETA];
  *theta_dot = s[LP_THETA_DOT];
}

lp_heavy_mode lp_variant_mode_from_rest(const lp_reduced_variant *v, const lp_reduced_params *p,
                                        const double *s) {
  if (p->heavy_fixed)
    return LP_HEAVY_STUCK;
  if (p->sw.sticking) {
    double down, up;
    v->hold_margins(p, s, p->mu_static, &down, &up);
    if (down <= 0 && up <= 0)
      return LP_HEAVY_STUCK;
  }
  if (p->sw.friction_direction == LP_FRICTION_FIXED)
    return LP_HEAVY_SLIP_DOWN;
  if (v->heavy_accel(p, LP_HEAVY_SLIP_DOWN, s, NULL, NULL) < 0)
    return LP_HEAVY_SLIP_DOWN;
  if (v->heavy_accel(p, LP_HEAVY_SLIP_UP, s, NULL, NULL) > 0)
    return LP_HEAVY_SLIP_UP;
  return LP_HEAVY_STUCK; /* neither direction of slip is consistent */
}
