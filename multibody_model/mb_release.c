/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The release state: segment sizes and the drape of the chain over the rod. */
#include <math.h>
#include <stdlib.h>

#include "mb_internal.h"
#include "multibody_model.h"

double lp_mb_string_mass(const lp_scenario *sc) {
  return sc->string_mass > 0 ? sc->string_mass : sc->linear_density * sc->string_length;
}

int lp_mb_geometry_from(const lp_scenario *sc, lp_mb_geometry *g, lp_error *err) {
  const lp_multibody_config *mb = &sc->multibody;
  g->n = mb->segments;
  g->seg_len = sc->string_length / g->n;
  double ms = lp_mb_string_mass(sc);
  if (!(ms > 0))
    return lp_fail(err, LP_BAD_INPUT,
                   "[string] mass: the multibody chain needs a string mass > 0 (string.mass and "
                   "string.linear_density are both 0)");
  g->seg_mass = ms / g->n;
  g->r_string = sc->string_radius;
  g->r_rod = sc->rod_radius;
  g->sigma0 = lp_release_wrap(sc);
  if (g->sigma0 < 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "[release] theta0: %g rad < -pi puts the light bob past the heavy side; the "
                   "drape has no wrap",
                   sc->theta0);
  /* The wrapped string touches the rod sunk by the surface layer, where its
   * contacts rest (neither pushed out nor drawn in). */
  g->r_contact = g->r_rod + g->r_string - mb->surface_layer;
  g->joint_contact = mb->contact_point == LP_MB_CONTACT_JOINT;
  if (g->joint_contact) {
    if (g->seg_len >= 2 * g->r_contact)
      return lp_fail(err, LP_BAD_INPUT,
                     "[multibody] segments: %d segments of %.3g m cannot wrap a rod of radius "
                     "%.3g m (a chord longer than the wrap's diameter)",
                     g->n, g->seg_len, g->r_rod);
    g->r_joint = g->r_contact;
    g->chord_angle = 2 * asin(0.5 * g->seg_len / g->r_contact);
  } else {
    g->r_joint = sqrt(g->r_contact * g->r_contact + 0.25 * g->seg_len * g->seg_len);
    g->chord_angle = 2 * atan2(0.5 * g->seg_len, g->r_contact);
  }
  g->helix_pitch = (!mb->planar && g->sigma0 > 2 * M_PI) ? 2.2 * g->r_string : 0.0;
  if (sc->thick_wrap && g->sigma0 > 2 * M_PI + 1e-12)
    return lp_fail(err, LP_BAD_INPUT,
                   "[string] thick_wrap: the release drape wraps %g rad, more than one turn; the "
                   "drape lays its wrap on one layer (set release.theta0 <= pi, or thick_wrap "
                   "off)",
                   g->sigma0);
  if (g->seg_len <= 2 * g->r_string)
    return lp_fail(err, LP_BAD_INPUT,
                   "[multibody] segments: %d segments of %.3g m are not longer than the string's "
                   "diameter %.3g m",
                   g->n, g->seg_len, 2 * g->r_string);
  return LP_OK;
}

/* The sagitta of nf chords of length s on a circle of radius R: the
 * distance of the joint nearest the arc's middle from the chord between its
 * ends, R (cos(theta_mid) - cos(alpha)), alpha = nf asin(s / 2R) the half
 * angle and theta_mid 0 (nf even: a joint at the middle) or half a chord's
 * angle (nf odd). It falls from R cos(theta_mid) at a semicircle to 0 as R
 * grows. */
static double polygon_sagitta(double R, int nf, double s) {
  double half = asin(0.5 * s / R);
  return R * (cos(nf % 2 ? half : 0.0) - cos(nf * half));
}

/* R for nf chords with this sagitta (bisection); 0 when even a semicircle of
 * them is not that deep. */
static double bend_radius(int nf, double s, double bend, double r_guess) {
  double lo = 0.5 * s / sin(0.5 * M_PI / nf), hi = fmax(2 * r_guess, 2 * lo);
  if (!(polygon_sagitta(lo, nf, s) > bend))
    return 0;
  for (int k = 0; k < 200 && polygon_sagitta(hi, nf, s) > bend; k++)
    hi *= 2;
  for (int k = 0; k < 200; k++) {
    double mid = 0.5 * (lo + hi);
    if (polygon_sagitta(mid, nf, s) > bend)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

int lp_mb_bend_arc(const double c[2], const double p[2], double bend, double s,
                   const double incoming[2], int *nf_out, double *turn_out, double (*pts)[2],
                   int cap) {
  double u[2] = {p[0] - c[0], p[1] - c[1]};
  const double c0 = hypot(u[0], u[1]);
  if (!(c0 > 0) || !(bend > 0) || !(bend < 0.5 * c0))
    return -1;
  u[0] /= c0;
  u[1] /= c0;
  if (fabs(u[0]) < 1e-9)
    return -1; /* a vertical chord has no side below it */
  double nrm[2] = {u[1], -u[0]};
  if (nrm[1] > 0) { /* the bow hangs on the side gravity pulls to */
    nrm[0] = -nrm[0];
    nrm[1] = -nrm[1];
  }
  /* The continuous arc through c and p with this sagitta is about
   * arc / s chords long; of the two whole numbers of chords next to it, the
   * one whose circle (solved for the exact sagitta) ends nearer p. */
  const double r0 = (0.25 * c0 * c0 + bend * bend) / (2 * bend);
  const double arc = 2 * r0 * asin(0.5 * c0 / r0);
  int nf = 0;
  double R = 0, best = INFINITY;
  for (int k = (int)floor(arc / s); k <= (int)floor(arc / s) + 1; k++) {
    double r = k >= 2 ? bend_radius(k, s, bend, r0) : 0;
    if (!(r > 0))
      continue;
    double miss = fabs(2 * r * sin(k * asin(0.5 * s / r)) - c0);
    if (miss < best)
      best = miss, nf = k, R = r;
  }
  if (nf < 2)
    return -1;
  const double step = 2 * asin(0.5 * s / R), alpha = 0.5 * nf * step;
  const double chord = 2 * R * sin(alpha);
  /* The joints at angles -alpha + j step about the centre, the arc's middle
   * at angle 0 towards nrm: O + R (sin a u + cos a nrm). */
  const double o[2] = {c[0] + 0.5 * chord * u[0] - R * cos(alpha) * nrm[0],
                       c[1] + 0.5 * chord * u[1] - R * cos(alpha) * nrm[1]};
  if (pts) {
    if (cap <= nf)
      return -1;
    pts[0][0] = c[0];
    pts[0][1] = c[1];
    for (int j = 1; j <= nf; j++) {
      double a = -alpha + j * step;
      pts[j][0] = o[0] + R * (sin(a) * u[0] + cos(a) * nrm[0]);
      pts[j][1] = o[1] + R * (sin(a) * u[1] + cos(a) * nrm[1]);
    }
  }
  const double a1 = alpha - 0.5 * step; /* the first chord: u turned towards nrm */
  const double t1[2] = {cos(a1) * u[0] + sin(a1) * nrm[0], cos(a1) * u[1] + sin(a1) * nrm[1]};
  *nf_out = nf;
  *turn_out = lp_mb_turn(incoming, t1);
  return 0;
}

/* Corner k of the wrap polygon (angle pi - (k - off) D on radius rj) and the
 * direction the string arrives at it in: from corner k - 1, or straight up
 * the heavy side at the heavy line's top corner kmin. */
static void wrap_corner(const lp_mb_geometry *g, int k, int kmin, double off, double c[3],
                        double in[2]) {
  double a = M_PI - (k - off) * g->chord_angle;
  c[0] = g->r_joint * cos(a);
  c[1] = g->r_joint * sin(a);
  c[2] = g->helix_pitch * ((k - off) * g->chord_angle) / (2 * M_PI);
  if (k <= kmin) {
    in[0] = 0;
    in[1] = 1;
    return;
  }
  double b = M_PI - (k - 1 - off) * g->chord_angle;
  double e[2] = {c[0] - g->r_joint * cos(b), c[1] - g->r_joint * sin(b)};
  double l = hypot(e[0], e[1]);
  in[0] = e[0] / l;
  in[1] = e[1] / l;
}

/* release.bend: the free side as a circular arc (lp_mb_bend_arc) from the
 * wrap's corner to where the straight release puts the light bob (the hand
 * holds the bob there; the bow is string let out of the hand, so the free
 * side takes more string and the heavy side less). A string under tension
 * leaves the rod along its tangent, so the departure corner moves round the
 * rod until the first chord turns by no more than one corner's turning D
 * from the wrap (the bow's tangent there is its chord turned by the half
 * angle alpha towards the ground: a bow wraps alpha more of the rod). Fills
 * arc[0..*nf] (arc[0] the corner) and *K; 2 (err set) when it cannot. */
static int bent_free_side(const lp_scenario *sc, const lp_mb_geometry *g, int kmin, double off,
                          const double hand[2], int *K, int *nf, double (*arc)[2], int cap,
                          double *z, lp_error *err) {
  const double D = g->chord_angle;
  int k = *K, moved = 0, n_arc = 0;
  double turn = 0, c[3], in[2];
  for (int iter = 0; iter <= g->n; iter++) {
    wrap_corner(g, k, kmin, off, c, in);
    if (lp_mb_bend_arc(c, hand, sc->bend, g->seg_len, in, &n_arc, &turn, NULL, 0) != 0)
      return lp_fail(err, LP_BAD_INPUT,
                     "[release] bend: no bow of %g m fits the free side (%g m from the rod%s)",
                     sc->bend, hypot(hand[0] - c[0], hand[1] - c[1]),
                     fabs(hand[0] - c[0]) < 1e-9 ? ", vertical: no side is below it" : "");
    if (turn > D + 1e-12 && moved >= 0) {
      k++, moved = 1;
      continue;
    }
    if (turn < -1e-12 && k > kmin && moved <= 0) {
      k--, moved = -1;
      continue;
    }
    break;
  }
  if (turn < -1e-12 || turn > D + 1e-12)
    return lp_fail(err, LP_BAD_INPUT,
                   "[release] bend: the bowed string cannot leave the rod along its tangent "
                   "(it turns %g rad at the departure, outside [0, %g])",
                   turn, D);
  if (lp_mb_bend_arc(c, hand, sc->bend, g->seg_len, in, &n_arc, &turn, arc, cap) != 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "[release] bend: %g m needs more segments than the string has", sc->bend);
  for (int j = 1; j <= n_arc; j++)
    if (hypot(arc[j][0], arc[j][1]) < g->r_contact - 1e-12)
      return lp_fail(err, LP_BAD_INPUT,
                     "[release] bend: a bow of %g m passes through the rod (joint %d of the free "
                     "side is %g m from its axis)",
                     sc->bend, j, hypot(arc[j][0], arc[j][1]));
  *K = k;
  *nf = n_arc;
  *z = c[2];
  return LP_OK;
}

/* The drape is a polygon round the circle r_contact (the string's centreline
 * touching the rod), turning the string by D at each wrapped joint, with the
 * heavy side the vertical tangent at x = -r_contact.
 * Midpoint contacts (surface, axis): the polygon circumscribes the circle,
 * each chord tangent at its midpoint, its joints on r_joint outside; the
 * heavy side's top joint is half a chord above its tangent point; at the
 * K-th corner the free light side leaves in the direction d, turned by
 * sigma0 - (K-1) D in (0, D], so it lies outside the circle too: no chord
 * penetrates the rod and every wrapped chord touches it.
 * Joint contacts: the polygon is inscribed, its joints on the circle (the
 * chords between dip inside, but only joints collide); the heavy side's top
 * joint is its tangent point, and the light side leaves from the joint
 * nearest the departure angle.
 * With release.bend the free side is bent_free_side's arc instead, ending
 * where the straight free side would (the hand's place).
 * The free side holds a whole number of segments, the one that puts the
 * light bob nearest to free length L from the tangent point of its line; the
 * heavy side gets the rest of the string. */
int lp_mb_release_points(const lp_scenario *sc, const lp_mb_geometry *g, double (*pts)[3],
                         double *heavy_length, lp_error *err) {
  const int n = g->n;
  const double s = g->seg_len, rc = g->r_contact, rj = g->r_joint, D = g->chord_angle;
  const double d[2] = {-sin(sc->theta0), -cos(sc->theta0)};
  /* Corner k (k >= 1) lies at angle pi - (k - off) D: off = 1/2 for the
   * circumscribed polygon (corner 1 is the heavy line's top), 0 for the
   * inscribed one (corner 0 is). */
  const double off = g->joint_contact ? 0.0 : 0.5;
  int K;
  if (g->joint_contact) {
    K = (int)lround(g->sigma0 / D);
  } else {
    K = (int)floor(g->sigma0 / D) + 1;
    if (K > 1 && g->sigma0 - (K - 1) * D <= 1e-12)
      K--; /* a wrap of exactly (K-1) chords: the free side is the next tangent */
  }
  double ck[3];
  double ang = M_PI - (K - off) * D;
  ck[0] = rj * cos(ang);
  ck[1] = rj * sin(ang);
  ck[2] = g->helix_pitch * ((K - off) * D) / (2 * M_PI);
  double along = ck[0] * d[0] + ck[1] * d[1];          /* C_K . d */
  int nf = (int)lround((sc->free_length - along) / s); /* bob . d = along + nf s ~ L */
  if (nf < 1)
    nf = 1;
  int kmin = g->joint_contact ? 0 : 1; /* the heavy line's top corner */
  double(*arc)[2] = NULL;
  if (sc->bend > 0) {
    const double hand[2] = {ck[0] + nf * s * d[0], ck[1] + nf * s * d[1]};
    arc = malloc(sizeof(double[2]) * (size_t)(n + 2));
    if (!arc)
      return lp_fail(err, LP_SIM_FAILED, "multibody release: out of memory");
    if (bent_free_side(sc, g, kmin, off, hand, &K, &nf, arc, n + 2, &ck[2], err) != LP_OK) {
      free(arc);
      return err->code;
    }
    ck[0] = arc[0][0];
    ck[1] = arc[0][1];
  }
  int nh = n + 1 - nf - 1 - (K - kmin); /* heavy-line joints below that corner */
  double h = g->joint_contact ? nh * s : (nh + 0.5) * s;
  if (heavy_length)
    *heavy_length = h;
  if (nh < 1) {
    free(arc);
    return lp_fail(err, LP_BAD_INPUT,
                   "[string] length: %.6g m of string in %d segments does not reach past the "
                   "drape (free length %.6g m plus a wrap of %.6g rad%s leaves less than one "
                   "segment for the heavy side)",
                   sc->string_length, n, sc->free_length, g->sigma0,
                   arc ? " and the bow's extra string" : "");
  }
  int j = n; /* from the light bob down the chain */
  for (int i = nf; i >= 0; i--, j--) {
    pts[j][0] = arc ? arc[i][0] : ck[0] + i * s * d[0];
    pts[j][1] = arc ? arc[i][1] : ck[1] + i * s * d[1];
    pts[j][2] = ck[2];
  }
  free(arc);
  for (int k = K - 1; k >= kmin; k--, j--) {
    double a = M_PI - (k - off) * D;
    pts[j][0] = rj * cos(a);
    pts[j][1] = rj * sin(a);
    pts[j][2] = g->helix_pitch * ((k - off) * D) / (2 * M_PI);
  }
  double top = g->joint_contact ? 0.0 : 0.5 * s;
  for (int i = 1; i <= nh; i++, j--) {
    pts[j][0] = -rc;
    pts[j][1] = top - i * s;
    pts[j][2] = 0;
  }
  if (j != -1)
    return lp_fail(err, LP_SIM_FAILED, "multibody release: %d joints left unplaced", j + 1);
  return LP_OK;
}

double lp_mb_turn(const double a[2], const double b[2]) {
  double cross = a[0] * b[1] - a[1] * b[0];
  double dot = a[0] * b[0] + a[1] * b[1];
  return atan2(-cross, dot);
}

double lp_mb_theta_of(const double d[2], double near) {
  double th = atan2(-d[0], -d[1]);
  double k = round((near - th) / (2 * M_PI));
  return th + 2 * M_PI * k;
}

double lp_mb_theta_rate(const double r[2], const double v[2]) {
  double r2 = r[0] * r[0] + r[1] * r[1];
  if (!(r2 > 0))
    return 0;
  return -(r[0] * v[1] - r[1] * v[0]) / r2;
}

double lp_mb_friction_cap(double normal_prev, double slip_prev, double mu, double mu_static,
                          double static_speed) {
  if (!(normal_prev > 0))
    return 0;
  return (slip_prev < static_speed ? mu_static : mu) * normal_prev;
}

void lp_mb_closest_on_segment(const double a[3], const double b[3], const double p[3],
                              double out[3]) {
  double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  double t = l2 > 0 ? (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / l2 : 0;
  if (t < 0)
    t = 0;
  if (t > 1)
    t = 1;
  for (int i = 0; i < 3; i++)
    out[i] = a[i] + t * ab[i];
}

double lp_mb_polygon_mu(double mu, double turn) {
  double h = 0.5 * fabs(turn);
  if (h < 1e-6)
    return mu;
  return tanh(mu * h) / tan(h);
}

int lp_multibody_release_heavy_y(const lp_scenario *sc, double *y, lp_error *err) {
  lp_mb_geometry g;
  if (lp_mb_geometry_from(sc, &g, err) != LP_OK)
    return err->code;
  double(*pts)[3] = malloc(sizeof(double[3]) * (size_t)(g.n + 1));
  if (!pts)
    return lp_fail(err, LP_SIM_FAILED, "multibody release: out of memory");
  int rc = lp_mb_release_points(sc, &g, pts, NULL, err);
  if (rc == LP_OK)
    *y = pts[0][1];
  free(pts);
  return rc;
}
