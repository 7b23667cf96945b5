/* Preset massive: the reduced model with the string's own mass carried
 * through everywhere the report drops it.
 *
 * What the report keeps and drops. Eq. 6 gives the free light-side string
 * the inertia Ms l^2 / 3 and the torque Ms g l sin(theta) / 2 of the whole
 * string's mass Ms at the free length l; eq. 18, the tension at the rod, has
 * the light bob's weight and swing only; eq. 8's hanging side weighs
 * nothing; eq. 13's wrap has its inertia but neither its weight nor the load
 * of turning the moving string round the rod. With a light string these are
 * small; the chain shows the corrected preset 5% off from a string a third as
 * heavy as the light bob (M/m = 5) and 1300% off at ten times.
 *
 * ASSUMPTIONS
 *  A1 The string is inextensible, perfectly flexible and uniform: lambda =
 *     Ms / S, S its length, Ms = string.mass (or linear_density x S when that
 *     is 0: the chain's rule, so that both models carry one string).
 *  A2 Planar motion. The string touches the rod (radius r) along one arc, the
 *     wrap, from the heavy side's tangent point Q to the light side's P;
 *     further turns lie on the same radius (a thin string, as eq. 22 has it)
 *     and the string never leaves the rod in between.
 *  A3 The heavy side hangs straight down from Q (the heavy bob moves
 *     vertically, eq. 8).
 *  A4 The free light side is straight from P to the light bob, a rod-like
 *     string as eq. 6 assumes. A real string carries no shear, so this is the
 *     model's limit; see THE STRAIGHT FREE STRING below.
 *  A5 Coulomb friction on the wrap: every wrapped element slides at the same
 *     speed (A1), so one friction direction holds along all of it: mu while
 *     the heavy bob slides, mu_static while it is at rest.
 *  A6 The corrected preset's switches: drape geometry (l = L + (y - y0) -
 *     r (theta - theta0), sigma = pi + theta), friction following the slip,
 *     sticking. The hanging length is h = S - l - r sigma.
 *
 * KINEMATICS. Report frame, e_r = (sin th, -cos th) along the free string,
 * e_t = (cos th, sin th) = d e_r / d th. The tangent point is P = -r e_t, so
 * dP/dt = r th' e_r: it moves along the string, never across it. A free
 * element at distance s from P is at P + s e_r, and for material ds/dt = l'
 * (A1), so with l' = y' - r th' (A6)
 *     v = (l' + r th') e_r + s th' e_t = y' e_r + s th' e_t.
 * Every free element moves along the string at y', the heavy bob's speed, as
 * every wrapped and hanging element does: the whole string slides at y' and
 * the free side turns about P on top of that. At P the velocity is y' e_r on
 * both sides (s th' -> 0), at Q y' on both sides: no element changes velocity
 * abruptly where it passes from one part to the next, so no energy is lost
 * there (unlike a chain dropping off a table's edge). The free elements
 * accelerate at (y'' - s th'^2) e_r + (s th'' + (y' + l') th') e_t, the
 * wrapped ones at y'' along the rod and y'^2 / r towards its axis, the
 * hanging ones at y''.
 *
 * ENERGY, AND THETA BY LAGRANGE. Kinetic energy (y' e_r is orthogonal to
 * s th' e_t, so there is no cross term):
 *     T = 1/2 Mtot y'^2 + 1/2 I th'^2,  Mtot = M + m + lambda S,
 *     I = m l^2 + lambda l^3 / 3  (the free side about P).
 * Potential energy, heights from the rod axis, Q at (r, 0):
 *     V = -M g h - lambda g h^2 / 2                    heavy bob, hanging side
 *         + lambda g r^2 (1 - cos sigma)               wrap (Int lambda r g r sin phi dphi)
 *         - (lambda l + m) g r sin th - (lambda l^2 / 2 + m l) g cos th    free side, bob
 * Friction acts on the wrap alone, and turning theta at fixed y moves no
 * wrapped element (one at string length u from the bob sits at polar angle
 * sigma - (u - l) / r, and d sigma + dl / r = 0 at fixed y): friction does no
 * virtual work in theta, and Lagrange's equation in theta is friction-free.
 * With the first moment B = m l + lambda l^2 / 2 (dI/dl = 2 B, dl/dth = -r):
 *     I th'' + 2 B th' (l' + r th' / 2) + g B sin th = 0.
 * At lambda = 0 this is eq. 6 with Ms = 0 plus -(r / l) th'^2, the tangent
 * point moving out along the string as the string winds on (check: the bob's
 * angular momentum about the rod axis, m (r y' + l^2 th'), changes by the
 * tension's torque -r T_r and the weight's -m g (l sin th - r cos th)). The
 * corrected preset keeps eq. 6's fixed pivot; the term is r th' / (2 l') of
 * the Coriolis term, and without it the energy would not be conserved.
 *
 * THE TENSION AT THE ROD: NEWTON ON THE FREE SIDE. The free string and the
 * bob are a variable-mass system: string leaves it through P as it winds on.
 * Take the material inside it at one instant and sum e_r . (mass x
 * acceleration); the forces along e_r are the tension T_r at P, towards the
 * rod, and the weight's part A g cos th. (The shear that keeps the free
 * string straight, A4, acts across e_r and goes into the rod at P.) So
 *     T_r = A (g cos th - y'') + B th'^2,  A = m + lambda l;
 * eq. 18 is its m-terms. Where the momentum flux goes: bounded at P, the free
 * side's momentum A y' e_r changes by lambda l' y' e_r per second more than
 * A y'' e_r, and exactly that much leaves through P with the string that
 * winds on (-lambda l' per second at velocity y' e_r). It passes into the
 * wrap with no jump in velocity, and carries no angular momentum about P
 * (s = 0). In the wrap the rod turns it round (the centripetal load below)
 * and at Q it passes on to the hanging side, again with no jump. No part sees
 * a thrust, because what enters a part already moves as the part does.
 *
 * THE WRAP: THE CAPSTAN OF A HEAVY, MOVING STRING (eq. 13 completed). An
 * element lambda r dphi at polar angle phi (Q at phi = 0, P at sigma), the
 * string sliding towards the heavy side at v = -y'; normal balance, with the
 * normal part of its weight:
 *     dN = (T - lambda v^2 + lambda r g sin phi) dphi,
 * tangential, phi increasing towards P and friction mu_e dN (mu_e = +mu
 * sliding down, -mu up):
 *     lambda r (-v') dphi = dT + mu_e dN - lambda r g cos phi dphi.
 * v is the same along the wrap, so U = T - lambda v^2 obeys
 *     dU/dphi = -mu_e U + lambda r y'' + lambda r g (cos phi - mu_e sin phi),
 * and from U(sigma) = T_r - lambda y'^2 to U(0) = T_v - lambda y'^2:
 *     T_v = (T_r - lambda y'^2) E + lambda y'^2 - W y'' - lambda r g G,
 *     E = e^{mu_e sigma},  W = lambda r (E - 1) / mu_e = lambda r sigma expm1(x) / x,
 *     G = Int_0^sigma e^{mu_e phi} (cos phi - mu_e sin phi) dphi
 *       = (E (2 mu_e cos sigma + (1 - mu_e^2) sin sigma) - 2 mu_e) / (1 + mu_e^2).
 * Eq. 15 is this without the centripetal load lambda y'^2 and the weight G;
 * W is eq. 21's wrap inertia as the corrected preset has it (mu divided out).
 *
 * THE HANGING SIDE. Mass H = M + lambda h, all moving at y'; the string it
 * gains at Q moves at y' already, so H y'' = T_v - H g (eq. 8, M -> H): its
 * weight and inertia change as string moves from one side to the other.
 *
 * THE HEAVY BOB. Eliminating T_v and T_r:
 *     y'' (H + E A + W) = E (A g cos th + B th'^2) - lambda y'^2 (E - 1) - H g - lambda r g G.
 * At lambda = 0 this is the corrected preset's eq. 21; at mu = 0 it is
 * Lagrange's equation in y with T and V above, so that mu = 0 conserves
 * T + V exactly (lp_massive_energy; test_reduced_massive checks it).
 *
 * AT REST (y' = 0, the sticking switch). The rod holds the hanging side's
 * weight H g while
 *     T_r e^{-mu_s sigma} - lambda r g G(-mu_s) <= H g <= T_r e^{mu_s sigma} - lambda r g G(mu_s),
 * T_r = A g cos th + B th'^2 (the capstan at its static limit, friction
 * everywhere at mu_s N in one direction).
 *
 * m = 0 AND M = 0. Nothing divides by a bob's mass: with lambda > 0, A, B and
 * I stay positive, and at m = 0 theta'' = -(3 g / 2 l) sin th -
 * (3 / l) th' (l' + r th' / 2), the swinging rod of a looping string with no
 * light bob; M = 0 leaves H = lambda h.
 *
 * THE STRAIGHT FREE STRING. See the README's section on the massive string
 * for what the chain's free string does and why no bending correction is
 * carried here. */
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

void lp_massive_hold_range(const lp_reduced_params *p, const double *s, double mu_hold, double *lo,
                           double *hi) {
  double tr = lp_massive_static_light_tension(p, s);
  double sigma = lp_wrap_angle(s[LP_THETA]);
  double w = p->lambda_string * p->r * p->g;
  *hi = tr * exp(mu_hold * sigma) - w * lp_massive_wrap_weight(mu_hold, sigma);
  *lo = tr * exp(-mu_hold * sigma) - w * lp_massive_wrap_weight(-mu_hold, sigma);
}

static void hold_margins(const lp_reduced_params *p, const double *s, double mu_hold, double *down,
                         double *up) {
  double lo, hi;
  lp_massive_hold_range(p, s, mu_hold, &lo, &hi);
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]);
  double weight = (p->M + p->lambda_string * lp_massive_hanging_length(p, s[LP_THETA], l)) * p->g;
  *down = weight - hi;
  *up = lo - weight;
}

static lp_heavy_mode mode_from_rest(const lp_reduced_params *p, const double *s) {
  if (p->heavy_fixed)
    return LP_HEAVY_STUCK;
  if (p->sw.sticking) {
    double down, up;
    hold_margins(p, s, p->mu_static, &down, &up);
    if (down <= 0 && up <= 0)
      return LP_HEAVY_STUCK;
  }
  if (p->sw.friction_direction == LP_FRICTION_FIXED)
    return LP_HEAVY_SLIP_DOWN;
  if (lp_massive_heavy_accel(p, LP_HEAVY_SLIP_DOWN, s, NULL, NULL) < 0)
    return LP_HEAVY_SLIP_DOWN;
  if (lp_massive_heavy_accel(p, LP_HEAVY_SLIP_UP, s, NULL, NULL) > 0)
    return LP_HEAVY_SLIP_UP;
  return LP_HEAVY_STUCK; /* neither direction of slip is consistent */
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
    1,
};
