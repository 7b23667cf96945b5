/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report's eq. 21 variant (presets paper-code, paper, corrected); what
 * each function computes is in reduced_eq21.h. */
#include "reduced_eq21.h"

#include <math.h>

#include "drag.h"
#include "reduced_variant.h"
#include "thick_wrap.h"

void lp_light_drag(const lp_reduced_params *p, const double *s, double l, double *radial,
                   double *tangential) {
  if (p->k_light == 0) {
    *radial = *tangential = 0;
    return;
  }
  double v_r = p->sw.wrap_geometry == LP_GEOMETRY_DRAPE
                   ? s[LP_Y_DOT]
                   : lp_free_length_rate(p, s[LP_THETA], s[LP_THETA_DOT], s[LP_Y_DOT]);
  double v_t = l * s[LP_THETA_DOT];
  double speed = hypot(v_r, v_t);
  *radial = -p->k_light * speed * v_r;
  *tangential = -p->k_light * speed * v_t;
}

/* The wrapped string's length, for its inertia in eq. 21: r sigma, or the
 * wound length with thick_wrap. */
static double wrapped_length(const lp_reduced_params *p, double sigma) {
  return p->thick_wrap ? lp_wrap_wound_length(p->r, p->r_string, sigma) : p->r * sigma;
}

/* The bodies below take cos(theta) or sin(theta) from the caller, so that the
 * right-hand side, which needs both, has them from one sincos (GCC merges the
 * two calls once they are in one function): 4% of a Dormand-Prince run. */
static inline double static_light_tension(const lp_reduced_params *p, const double *s,
                                          double cos_theta) {
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]);
  double w = lp_eq21_omega(p, s[LP_THETA_DOT]);
  double t = p->m * p->g * cos_theta + p->m * l * w * w;
  if (p->k_light > 0) { /* the drag along the string pulls on it too (eq. 18 with drag) */
    double radial, tangential;
    lp_light_drag(p, s, l, &radial, &tangential);
    t += radial;
  }
  return t;
}

double lp_static_light_tension(const lp_reduced_params *p, const double *s) {
  return static_light_tension(p, s, cos(s[LP_THETA]));
}

static inline double heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                                 double cos_theta, double *tension_light, double *tension_heavy) {
  double theta = s[LP_THETA];
  double sigma = lp_wrap_angle(theta);
  double tr_static = static_light_tension(p, s, cos_theta); /* m g cos(theta) + m l omega^2 */
  /* The heavy bob's weight less its air drag (-k |v| v, up while it falls):
   * M a = T_v - M g - k |v| v. */
  double drag_heavy = 0; /* added as + 0.0 without drag: the printed arithmetic stays bit for bit */
  if (p->k_heavy > 0 && mode != LP_HEAVY_STUCK)
    drag_heavy = -p->k_heavy * fabs(s[LP_Y_DOT]) * s[LP_Y_DOT];
  double a, tr;
  if (mode == LP_HEAVY_STUCK) {
    a = 0;
    tr = tr_static;
  } else {
    /* tr = tr_static - m a (eq. 18) with a substituted, so that it does not
     * cancel to exactly 0 once m e^{mu sigma} dwarfs M (a large wrap): an
     * exact zero there, at two nearby times, stalled SUNDIALS' rootfinding. */
    double mu = lp_effective_mu(p, mode);
    double e = exp(mu * sigma);
    if (p->sw.mu_divided_out) {
      /* eq. 19 divided through by mu: the string's inertia term becomes
       * lambda r sigma (e^{mu sigma} - 1)/(mu sigma), finite at mu = 0. */
      double inertia = p->thick_wrap
                           ? p->lambda * wrapped_length(p, sigma) * lp_expm1_ratio(mu * sigma)
                           : p->lambda * p->r * sigma * lp_expm1_ratio(mu * sigma);
      double den = p->M + p->m * e + inertia;
      a = (tr_static * e - p->M * p->g + drag_heavy) / den;
      tr = (tr_static * (p->M + inertia) + p->m * p->M * p->g - p->m * drag_heavy) / den;
    } else {
      /* As printed (eq. 21): 0/0 at mu = 0. */
      double inertia = p->thick_wrap ? p->lambda * wrapped_length(p, sigma) / sigma * (e - 1)
                                     : p->lambda * p->r * (e - 1);
      double den = p->M * mu + inertia + p->m * mu * e;
      a = (mu * tr_static * e - mu * p->M * p->g + mu * drag_heavy) / den;
      tr = (tr_static * (p->M * mu + inertia) + p->m * mu * p->M * p->g - p->m * mu * drag_heavy) /
           den;
    }
  }
  if (tension_light)
    *tension_light = tr;
  if (tension_heavy)
    *tension_heavy = p->heavy_fixed ? tr : p->M * (a + p->g) - drag_heavy; /* eq. 8 */
  return a;
}

double lp_heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                      double *tension_light, double *tension_heavy) {
  return heavy_accel(p, mode, s, cos(s[LP_THETA]), tension_light, tension_heavy);
}

static inline double theta_accel(const lp_reduced_params *p, double sin_theta, double theta_dot,
                                 double l, double l_dot) {
  return -(p->angular_factor / l) * p->g * sin_theta - (2.0 / l) * theta_dot * l_dot;
}

double lp_theta_accel(const lp_reduced_params *p, double theta, double theta_dot, double l,
                      double l_dot) {
  return theta_accel(p, sin(theta), theta_dot, l, l_dot);
}

int lp_reduced_rhs(const lp_reduced_params *p, lp_heavy_mode mode, const double *s, double *ds) {
  if (p->heavy_fixed)
    mode = LP_HEAVY_STUCK;
  double y_dot = mode == LP_HEAVY_STUCK ? 0.0 : s[LP_Y_DOT];
  double sin_theta = sin(s[LP_THETA]), cos_theta = cos(s[LP_THETA]);
  double y_acc = heavy_accel(p, mode, s, cos_theta, NULL, NULL);
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]);
  double l_dot = lp_free_length_rate(p, s[LP_THETA], s[LP_THETA_DOT], y_dot);
  ds[LP_THETA] = s[LP_THETA_DOT];
  ds[LP_THETA_DOT] = theta_accel(p, sin_theta, s[LP_THETA_DOT], l, l_dot);
  if (p->k_light > 0) { /* the drag across the string: a torque F l on I = (m + Ms/3) l^2 */
    double radial, tangential;
    lp_light_drag(p, s, l, &radial, &tangential);
    ds[LP_THETA_DOT] += tangential / (p->light_inertia * l);
  }
  ds[LP_Y] = y_dot;
  ds[LP_Y_DOT] = y_acc;
  for (int i = 0; i < LP_REDUCED_NSTATE; i++)
    if (!isfinite(ds[i]))
      return -1;
  return 0;
}

int lp_capstan_hold(const lp_reduced_params *p, const double *s, double mu_hold) {
  double tr = lp_static_light_tension(p, s);
  double weight = p->M * p->g;
  double sigma = lp_wrap_angle(s[LP_THETA]);
  if (tr <= 0)
    return weight > 0 ? +1 : 0; /* slack light side holds nothing */
  if (weight > tr * exp(mu_hold * sigma))
    return +1;
  if (weight < tr * exp(-mu_hold * sigma))
    return -1;
  return 0;
}

lp_heavy_mode lp_mode_from_rest(const lp_reduced_params *p, const double *s) {
  if (p->heavy_fixed)
    return LP_HEAVY_STUCK;
  if (p->sw.sticking && lp_capstan_hold(p, s, p->mu_static) == 0)
    return LP_HEAVY_STUCK;
  if (p->sw.friction_direction == LP_FRICTION_FIXED)
    return LP_HEAVY_SLIP_DOWN; /* the printed model has one friction sign */
  if (lp_heavy_accel(p, LP_HEAVY_SLIP_DOWN, s, NULL, NULL) < 0)
    return LP_HEAVY_SLIP_DOWN;
  if (lp_heavy_accel(p, LP_HEAVY_SLIP_UP, s, NULL, NULL) > 0)
    return LP_HEAVY_SLIP_UP;
  /* Neither direction of slip is consistent: the kinetic capstan holds it. */
  return LP_HEAVY_STUCK;
}

/* The stick-to-slip test of eqs. 18 and 21: the weight M g against the light
 * side's tension at rest times e^{+-mu sigma}. */
static void eq21_hold_margins(const lp_reduced_params *p, const double *s, double mu_hold,
                              double *down, double *up) {
  double tr = lp_static_light_tension(p, s);
  double sigma = lp_wrap_angle(s[LP_THETA]);
  *down = p->M * p->g - tr * exp(mu_hold * sigma);
  *up = tr * exp(-mu_hold * sigma) - p->M * p->g;
}

const lp_reduced_variant lp_variant_eq21 = {
    "eq21",
    lp_reduced_params_from,
    lp_reduced_state_size4,
    lp_reduced_release_state4,
    lp_reduced_rhs,
    lp_heavy_accel,
    eq21_hold_margins,
    lp_mode_from_rest,
    lp_reduced_light_bob4,
    NULL,
    1,
};
