/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Exact motion of a uniform heavy rope over a rod, both sides hanging straight
 * down (the Atwood drape, wrap pi): the expected values of the massive-string
 * tests of both models (test_reduced_massive.c, multibody/test_mb_heavy.c).
 *
 * The rope: linear density lambda, length S, over a rod of radius r; a bob m
 * on the light side's end and M on the heavy side's (either may be 0); at
 * rest the light side hangs l0 and the heavy side h0. z is the heavy end's
 * displacement, up positive, so l = l0 + z and h = h0 - z. Each side is a
 * vertical body of mass m + lambda l (M + lambda h) moving at z'; the string
 * it takes up or gives off at its tangent point already moves at z', so
 * Newton's law for each side is that of a fixed mass:
 *     (m + lambda l) (-z'') = (m + lambda l) g - T_l,  (M + lambda h) z'' = T_h - (M + lambda h) g,
 * T_l and T_h the tensions at the two tangent points. The wrapped half-turn
 * slides round the rod at z' with Coulomb friction mu (mu_e = +mu while the
 * heavy side falls, -mu while it rises); an element lambda r dphi (phi = 0 at
 * the heavy side, pi at the light side) feels the normal force
 * dN = (T - lambda z'^2 + lambda r g sin phi) dphi and
 *     dT/dphi = -mu_e (T - lambda z'^2) + lambda r z'' + lambda r g (cos phi - mu_e sin phi).
 * Solved over the half-turn with E = e^{mu_e pi}:
 *     T_h = (T_l - lambda z'^2) E + lambda z'^2 - W z'' - lambda r g G,
 *     W = lambda r (E - 1) / mu_e,  G = -2 mu_e (E + 1) / (1 + mu_e^2).
 * Eliminating the tensions: D(z) z'' = f(z) - delta z'^2 with
 *     D = M + lambda h + E (m + lambda l) + W = D0 + delta z,  delta = lambda (E - 1),
 *     f = g [E (m + lambda l) - M - lambda h] - lambda r g G = alpha + beta z,
 *     beta = g lambda (E + 1).
 * With w = z'^2 (dw/dz = 2 z'') this is linear in w, dw/dz + (2 delta / D) w
 * = 2 f / D, with the integrating factor D^2: from rest,
 *     z'^2 = w(z) = 2 [alpha D0 z + (alpha delta + beta D0) z^2 / 2 + beta delta z^3 / 3] / D(z)^2,
 * and t(z) = Int_0^z dz / sqrt(w). At mu = 0 (delta = 0) it is the classic
 * variable-mass rope, z'' = (alpha + beta z) / D0: with no bobs, x = (l - h)/2
 * obeys x'' = (2 g / S) x, and from rest z = (alpha / beta) (cosh(k t) - 1),
 * k = sqrt(beta / D0) (a = g (h1 - h2) / S at release). */
#ifndef LP_ROPE_EXACT_H
#define LP_ROPE_EXACT_H

#include <math.h>

typedef struct rope_exact {
  double lambda, r, m, M, l0, h0, mu_e, g;
  double D0, delta, alpha, beta; /* from rope_setup */
} rope_exact;

static inline void rope_setup(rope_exact *p) {
  double mu = p->mu_e, E = exp(mu * M_PI);
  double W = mu == 0 ? p->lambda * p->r * M_PI : p->lambda * p->r * (E - 1) / mu;
  double G = -2 * mu * (E + 1) / (1 + mu * mu);
  p->D0 = p->M + p->lambda * p->h0 + E * (p->m + p->lambda * p->l0) + W;
  p->delta = p->lambda * (E - 1);
  p->alpha = p->g * (E * (p->m + p->lambda * p->l0) - p->M - p->lambda * p->h0) -
             p->lambda * p->r * p->g * G;
  p->beta = p->g * p->lambda * (E + 1);
}

/* z'^2 at displacement z. */
static inline double rope_speed2(const rope_exact *p, double z) {
  double D = p->D0 + p->delta * z;
  return 2 *
         (p->alpha * p->D0 * z + 0.5 * (p->alpha * p->delta + p->beta * p->D0) * z * z +
          p->beta * p->delta * z * z * z / 3) /
         (D * D);
}

/* t(z) = Int_0^z dz'/sqrt(w): with z' = z u^2 the integrand 2 |z| u / sqrt(w)
 * is smooth on [0, 1] (w ~ 2 alpha z / D0 near rest); Simpson's rule. */
static inline double rope_time(const rope_exact *p, double z) {
  const int n = 2000;
  double sum = 0;
  for (int i = 0; i <= n; i++) {
    double u = (double)i / n, f;
    if (i == 0)
      f = 2 * fabs(z) / sqrt(2 * p->alpha * z / p->D0);
    else
      f = 2 * fabs(z) * u / sqrt(rope_speed2(p, z * u * u));
    sum += f * (i == 0 || i == n ? 1 : i % 2 ? 4 : 2);
  }
  return sum / (3.0 * n);
}

/* z at time t (bisection on t(z); the rope moves the way alpha says). */
static inline double rope_position(const rope_exact *p, double t, double z_limit) {
  double lo = 0, hi = copysign(fabs(z_limit), p->alpha);
  for (int k = 0; k < 80; k++) {
    double mid = 0.5 * (lo + hi);
    if (rope_time(p, mid) < t)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

#endif
