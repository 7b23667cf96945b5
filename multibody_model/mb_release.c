/* The release state: segment sizes and the drape of the chain over the rod. */
#include <math.h>

#include "mb_internal.h"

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
  /* Wrapped chords touch the rod at their midpoints, sunk by half the surface
   * layer so that the release contacts are resting ones. */
  g->r_contact = g->r_rod + g->r_string - 0.5 * mb->surface_layer;
  g->r_joint = sqrt(g->r_contact * g->r_contact + 0.25 * g->seg_len * g->seg_len);
  g->helix_pitch = (!mb->planar && g->sigma0 > 2 * M_PI) ? 2.2 * g->r_string : 0.0;
  if (g->seg_len <= 2 * g->r_string)
    return lp_fail(err, LP_BAD_INPUT,
                   "[multibody] segments: %d segments of %.3g m are not longer than the string's "
                   "diameter %.3g m",
                   g->n, g->seg_len, 2 * g->r_string);
  return LP_OK;
}

/* The drape as a path from the light bob (u = 0): the free string, the arc at
 * the joint radius, then the vertical heavy side. */
typedef struct drape_path {
  double L, rj, sigma0, phi_e, pitch;
  double bob[3], d[2];
} drape_path;

static void path_point(const drape_path *p, double u, double out[3]) {
  double arc = p->rj * p->sigma0;
  double z_dep = p->pitch * p->sigma0 / (2 * M_PI);
  if (u <= p->L) {
    out[0] = p->bob[0] - u * p->d[0];
    out[1] = p->bob[1] - u * p->d[1];
    out[2] = z_dep;
  } else if (u <= p->L + arc) {
    double phi = p->phi_e + (u - p->L) / p->rj;
    out[0] = p->rj * cos(phi);
    out[1] = p->rj * sin(phi);
    out[2] = p->pitch * (M_PI - phi) / (2 * M_PI);
  } else {
    out[0] = -p->rj;
    out[1] = -(u - p->L - arc);
    out[2] = 0;
  }
}

static double dist3(const double a[3], const double b[3]) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return sqrt(dx * dx + dy * dy + dz * dz);
}

int lp_mb_release_points(const lp_scenario *sc, const lp_mb_geometry *g, double (*pts)[3],
                         double *heavy_length, lp_error *err) {
  drape_path p;
  p.L = sc->free_length;
  p.rj = g->r_joint;
  p.sigma0 = g->sigma0;
  p.phi_e = M_PI - g->sigma0;
  p.pitch = g->helix_pitch;
  p.d[0] = -sin(sc->theta0);
  p.d[1] = -cos(sc->theta0);
  double dep[2] = {p.rj * cos(p.phi_e), p.rj * sin(p.phi_e)};
  p.bob[0] = dep[0] + p.L * p.d[0];
  p.bob[1] = dep[1] + p.L * p.d[1];
  p.bob[2] = p.pitch * p.sigma0 / (2 * M_PI);

  const int n = g->n;
  const double s = g->seg_len;
  double u = 0;
  path_point(&p, 0, pts[n]);
  for (int i = 1; i <= n; i++) {
    const double *from = pts[n - i + 1];
    /* The chord to the next joint: |P(u') - P(u)| = s, u' in (u + s, ...]. */
    double lo = u + s, hi = u + 2 * s, q[3];
    path_point(&p, hi, q);
    for (int k = 0; k < 60 && dist3(q, from) < s; k++) {
      lo = hi;
      hi = u + (hi - u) * 2;
      path_point(&p, hi, q);
    }
    path_point(&p, lo, q);
    if (dist3(q, from) < s) {
      for (int k = 0; k < 200; k++) {
        double mid = 0.5 * (lo + hi);
        path_point(&p, mid, q);
        if (dist3(q, from) < s)
          lo = mid;
        else
          hi = mid;
      }
      u = 0.5 * (lo + hi);
    } else {
      u = lo;
    }
    path_point(&p, u, pts[n - i]);
  }
  double start_heavy = p.L + p.rj * p.sigma0;
  double h = u - start_heavy;
  if (heavy_length)
    *heavy_length = h;
  if (h < s)
    return lp_fail(err, LP_BAD_INPUT,
                   "[string] length: %.6g m of string in %d segments does not reach past the "
                   "drape (free length %.6g m plus a wrap of %.6g rad leaves %.3g m for the heavy "
                   "side, less than one segment)",
                   sc->string_length, n, sc->free_length, g->sigma0, h);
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
