/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Preset massive: the reduced model with the string's own mass carried
 * through everywhere the report drops it: the free light side's inertia,
 * weight and swing (straight, from its tangent point P to the light bob), the
 * hanging side, the wrap's inertia and weight, and the capstan of a heavy
 * string moving round the rod (its centripetal load). The whole string slides
 * at the heavy bob's speed y' and the free side turns about P on top of that,
 * so no element changes velocity where it passes from one part to the next
 * and no energy is lost there: at mu = 0 the equations conserve T + V
 * exactly (lp_massive_energy). The derivation, its assumptions (A1-A6) and
 * every equation below are in docs/reduced_massive.md:
 *     I th'' + 2 B th' (l' + r th' / 2) + g B sin th = 0,
 *     y'' (H + E A + W) = E (A g cos th + B th'^2) - lambda y'^2 (E - 1) - H g - lambda r g G,
 * A = m + lambda l, B = m l + lambda l^2 / 2, I = m l^2 + lambda l^3 / 3,
 * H = M + lambda h, E = e^{mu_e sigma}, W = lambda r (E - 1) / mu_e,
 * G the wrap's weight (lp_massive_wrap_weight). */
#include "reduced_massive.h"

#include <math.h>

void lp_massive_params_from(const lp_scenario *sc, lp_reduced_params *p) {
  lp_reduced_params_from(sc, p);
  double ms = sc->string_mass > 0 ? sc->string_mass : sc->linear_density * sc->string_length;
  p->string_length = sc->string_length;
  p->lambda_string = ms / sc->string_length;
}

double lp_massive_hanging_length(const lp_reduced_params *p, double theta, double l) {
  return p->string_length - l - p->r * lp_wrap_angle(theta);
}

double lp_massive_wrap_weight(double mu, double sigma) {
  double e = exp(mu * sigma);
  return (e * (2 * mu * cos(sigma) + (1 - mu * mu) * sin(sigma)) - 2 * mu) / (1 + mu * mu);
}

/* The light side's mass A, first moment B and moment of inertia I about P. */
typedef struct light_side {
  double l, A, B, I;
} light_side;

static light_side light_side_of(const lp_reduced_params *p, double l) {
  double lam = p->lambda_string;
  light_side ls = {l, p->m + lam * l, p->m * l + 0.5 * lam * l * l,
                   p->m * l * l + lam * l * l * l / 3.0};
  return ls;
}

static double static_light_tension(const lp_reduced_params *p, const light_side *ls,
                                   double cos_theta, double theta_dot) {
  double w = lp_eq21_omega(p, theta_dot);
  return ls->A * p->g * cos_theta + ls->B * w * w;
}

double lp_massive_static_light_tension(const lp_reduced_params *p, const double *s) {
  light_side ls = light_side_of(p, lp_free_length(p, s[LP_THETA], s[LP_Y]));
  return static_light_tension(p, &ls, cos(s[LP_THETA]), s[LP_THETA_DOT]);
}

static double heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                          const light_side *ls, double cos_theta, double *tension_light,
                          double *tension_heavy) {
  const double lam = p->lambda_string, g = p->g;
  double sigma = lp_wrap_angle(s[LP_THETA]);
  double tr_static = static_light_tension(p, ls, cos_theta, s[LP_THETA_DOT]);
  double a, tr;
  if (mode == LP_HEAVY_STUCK) {
    a = 0;
    tr = tr_static;
  } else {
    double y_dot = s[LP_Y_DOT];
    double H = p->M + lam * lp_massive_hanging_length(p, s[LP_THETA], ls->l);
    double mu = lp_effective_mu(p, mode);
    double x = mu * sigma;
    double e = exp(x);
    double inertia = lam * p->r * sigma * lp_expm1_ratio(x);                     /* W */
    double loads = lam * y_dot * y_dot * expm1(x)                                /* centripetal */
                   + H * g + lam * p->r * g * lp_massive_wrap_weight(mu, sigma); /* weights */
    double den = H + e * ls->A + inertia;
    a = (e * tr_static - loads) / den;
    /* tr = tr_static - A a with a substituted: no cancellation to an exact 0
     * (see reduced_eq21.c). */
    tr = (tr_static * (H + inertia) + ls->A * loads) / den;
  }
  if (tension_light)
    *tension_light = tr;
  if (tension_heavy)
    *tension_heavy = p->heavy_fixed ? tr : p->M * (a + g);
  return a;
}

double lp_massive_heavy_accel(const lp_reduced_params *p, lp_heavy_mode mode, const double *s,
                              double *tension_light, double *tension_heavy) {
  if (p->heavy_fixed)
    mode = LP_HEAVY_STUCK;
  light_side ls = light_side_of(p, lp_free_length(p, s[LP_THETA], s[LP_Y]));
  return heavy_accel(p, mode, s, &ls, cos(s[LP_THETA]), tension_light, tension_heavy);
}

static double theta_accel(const lp_reduced_params *p, const light_side *ls, double sin_theta,
                          double theta_dot, double l_dot) {
  return -(p->g * ls->B * sin_theta + 2 * ls->B * theta_dot * (l_dot + 0.5 * p->r * theta_dot)) /
         ls->I;
}

double lp_massive_theta_accel(const lp_reduced_params *p, double theta, double theta_dot, double l,
                              double l_dot) {
  light_side ls = light_side_of(p, l);
  return theta_accel(p, &ls, sin(theta), theta_dot, l_dot);
}

int lp_massive_rhs(const lp_reduced_params *p, lp_heavy_mode mode, const double *s, double *ds) {
  if (p->heavy_fixed)
    mode = LP_HEAVY_STUCK;
  double y_dot = mode == LP_HEAVY_STUCK ? 0.0 : s[LP_Y_DOT];
  double sin_theta = sin(s[LP_THETA]), cos_theta = cos(s[LP_THETA]);
  light_side ls = light_side_of(p, lp_free_length(p, s[LP_THETA], s[LP_Y]));
  ds[LP_THETA] = s[LP_THETA_DOT];
  ds[LP_THETA_DOT] = theta_accel(p, &ls, sin_theta, s[LP_THETA_DOT],
                                 lp_free_length_rate(p, s[LP_THETA], s[LP_THETA_DOT], y_dot));
  ds[LP_Y] = y_dot;
  ds[LP_Y_DOT] = heavy_accel(p, mode, s, &ls, cos_theta, NULL, NULL);
  for (int i = 0; i < LP_REDUCED_NSTATE; i++)
    if (!isfinite(ds[i]))
      return -1;
  return 0;
}

void lp_massive_hold_margins(const lp_reduced_params *p, const double *s, double tension_light,
                             double mu_hold, double *down, double *up) {
  double sigma = lp_wrap_angle(s[LP_THETA]);
  double w = p->lambda_string * p->r * p->g;
  double hi = tension_light * exp(mu_hold * sigma) - w * lp_massive_wrap_weight(mu_hold, sigma);
  double lo = tension_light * exp(-mu_hold * sigma) - w * lp_massive_wrap_weight(-mu_hold, sigma);
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]);
  double weight = (p->M + p->lambda_string * lp_massive_hanging_length(p, s[LP_THETA], l)) * p->g;
  *down = weight - hi;
  *up = lo - weight;
}

static void hold_margins(const lp_reduced_params *p, const double *s, double mu_hold, double *down,
                         double *up) {
  lp_massive_hold_margins(p, s, lp_massive_static_light_tension(p, s), mu_hold, down, up);
}

static lp_heavy_mode mode_from_rest(const lp_reduced_params *p, const double *s) {
  return lp_variant_mode_from_rest(&lp_variant_massive, p, s);
}

double lp_massive_energy(const lp_reduced_params *p, lp_heavy_mode mode, const double *s) {
  const double lam = p->lambda_string, g = p->g, r = p->r;
  double theta = s[LP_THETA];
  double y_dot = mode == LP_HEAVY_STUCK || p->heavy_fixed ? 0.0 : s[LP_Y_DOT];
  double l = lp_free_length(p, theta, s[LP_Y]);
  double sigma = lp_wrap_angle(theta);
  double h = lp_massive_hanging_length(p, theta, l);
  light_side ls = light_side_of(p, l);
  double total_mass = p->M + p->m + lam * (l + r * sigma + h);
  double kinetic =
      0.5 * total_mass * y_dot * y_dot + 0.5 * ls.I * s[LP_THETA_DOT] * s[LP_THETA_DOT];
  double potential = -p->M * g * h - 0.5 * lam * g * h * h + lam * g * r * r * (1 - cos(sigma)) -
                     ls.A * g * r * sin(theta) - ls.B * g * cos(theta);
  return kinetic + potential;
}

const lp_reduced_variant lp_variant_massive = {
    "massive",
    lp_massive_params_from,
    lp_reduced_state_size4,
    lp_reduced_release_state4,
    lp_massive_rhs,
    lp_massive_heavy_accel,
    hold_margins,
    mode_from_rest,
    lp_reduced_light_bob4,
    NULL,
    1,
};
