/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Observables in docs/design.md's terms, read from the chain's state. */
#include <math.h>
#include <stdlib.h>

#include "mb_internal.h"

static double body_energy(dBodyID b, double g) {
  dMass m;
  dBodyGetMass(b, &m);
  const dReal *v = dBodyGetLinearVel(b);
  const dReal *w = dBodyGetAngularVel(b);
  const dReal *R = dBodyGetRotation(b);
  const dReal *p = dBodyGetPosition(b);
  double wb[3]; /* body-frame angular velocity, R^T w */
  for (int j = 0; j < 3; j++)
    wb[j] = R[0 * 4 + j] * w[0] + R[1 * 4 + j] * w[1] + R[2 * 4 + j] * w[2];
  double rot = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      rot += wb[i] * m.I[4 * i + j] * wb[j];
  double lin = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  return 0.5 * m.mass * lin + 0.5 * rot + m.mass * g * p[1];
}

double mb_total_energy(const mb_sim *s) {
  double g = s->sc->g, e = 0;
  for (int i = 0; i < s->nbodies; i++)
    if (!(s->cfg.heavy_fixed && s->body[i] == s->heavy))
      e += body_energy(s->body[i], g);
  return e;
}

double mb_stretch(const mb_sim *s) {
  /* A ball joint's gap is the distance between its two anchors; a link's,
   * how far its length is from the segment's. */
  double sum = 0;
  for (int k = 0; k < s->njoints; k++) {
    double a[3], b[3];
    mb_joint_anchors(s, k, a, b);
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    sum += s->node ? fabs(mb_norm3(d) - s->geo.seg_len) : mb_norm3(d);
  }
  return sum;
}

static int body_nonfinite(dBodyID b) {
  const dReal *p = dBodyGetPosition(b), *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b);
  for (int i = 0; i < 3; i++)
    if (!isfinite(p[i]) || !isfinite(v[i]) || !isfinite(w[i]))
      return 1;
  return 0;
}

int mb_state_nonfinite(const mb_sim *s) {
  for (int i = 0; i < s->nbodies; i++)
    if (body_nonfinite(s->body[i]))
      return 1;
  return 0;
}

static void joint_point(const mb_sim *s, int k, double out[2]) {
  double a[3];
  mb_joint_point(s, k, a);
  out[0] = a[0];
  out[1] = a[1];
}

/* Turning of the polyline through pts (x, y), clockwise positive; points
 * closer than eps to the previous kept one are dropped first. */
static void push_point(double (*poly)[2], int *np, const double *p) {
  poly[*np][0] = p[0];
  poly[*np][1] = p[1];
  (*np)++;
}

static double polyline_turn(double (*pts)[2], int np, double eps) {
  int m = 0;
  for (int i = 0; i < np; i++) {
    if (m > 0 && hypot(pts[i][0] - pts[m - 1][0], pts[i][1] - pts[m - 1][1]) <= eps)
      continue;
    pts[m][0] = pts[i][0];
    pts[m][1] = pts[i][1];
    m++;
  }
  double sum = 0;
  for (int i = 1; i + 1 < m; i++) {
    double a[2] = {pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]};
    double b[2] = {pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1]};
    sum += lp_mb_turn(a, b);
  }
  return sum;
}

/* Segment i's contact point now (it was recorded in the segment's frame). */
static void contact_point_now(const mb_sim *s, int i, double out[3]) {
  const double *l = &s->contact_point[3 * i];
  dVector3 w;
  dBodyGetRelPointPos(s->cap_body[i], l[0], l[1], l[2], w);
  for (int d = 0; d < 3; d++)
    out[d] = w[d];
}

void mb_observe(const mb_sim *s, double theta_near, mb_obs *o) {
  const int n = s->n;
  const dReal *hp = dBodyGetPosition(s->heavy), *hv = dBodyGetLinearVel(s->heavy);
  const dReal *lp = dBodyGetPosition(s->light), *lv = dBodyGetLinearVel(s->light);
  o->heavy_y = hp[1] - s->heavy_y0;
  o->heavy_vy = hv[1];
  for (int i = 0; i < 3; i++) {
    o->light[i] = lp[i];
    o->light_v[i] = lv[i];
  }
  int first = -1, last = -1, count = 0;
  for (int i = 0; i < n; i++) {
    if (s->contact_count[i] > 0) {
      if (first < 0)
        first = i;
      last = i;
    }
    count += s->contact_count[i];
  }
  o->contacts = count;
  o->max_depth = s->max_depth;
  if (last >= 0) {
    double pc[3], pf[3];
    contact_point_now(s, last, pc);
    contact_point_now(s, first, pf);
    double r[2] = {lp[0] - pc[0], lp[1] - pc[1]};
    double v[2] = {lv[0], lv[1]};
    o->theta = lp_mb_theta_of(r, theta_near);
    o->theta_dot = lp_mb_theta_rate(r, v);
    /* Along the chain: from the contact point to the segment's light end,
     * then the whole segments beyond it. */
    double e[3];
    mb_joint_point(s, last + 1, e);
    double dx = e[0] - pc[0], dy = e[1] - pc[1], dz = e[2] - pc[2];
    o->free_length = sqrt(dx * dx + dy * dy + dz * dz) + s->geo.seg_len * (n - 1 - last);
    /* Wrap: turning of the string from the heavy bob to the light bob through
     * the first contact point, the joints in contact, the last contact point. */
    int np = 0;
    int cap = last - first + 4;
    double stack_pts[64][2];
    double(*poly)[2] = cap <= 64 ? stack_pts : NULL;
    double(*heap)[2] = NULL;
    if (!poly) {
      heap = malloc(sizeof(double[2]) * (size_t)cap);
      poly = heap;
    }
    if (poly) {
      push_point(poly, &np, hp);
      push_point(poly, &np, pf);
      for (int k = first + 1; k <= last; k++)
        joint_point(s, k, poly[np++]);
      push_point(poly, &np, pc);
      push_point(poly, &np, lp);
      o->wrap = polyline_turn(poly, np, 1e-3 * s->geo.seg_len);
    } else {
      o->wrap = NAN;
    }
    free(heap);
  } else {
    /* No rod contact: the string is off the rod (or contact is off); measure
     * from the rod axis, along the whole string. */
    double r[2] = {lp[0], lp[1]};
    double v[2] = {lv[0], lv[1]};
    o->theta = lp_mb_theta_of(r, theta_near);
    o->theta_dot = lp_mb_theta_rate(r, v);
    o->free_length = s->sc->string_length;
    o->wrap = 0;
  }
  o->tension_heavy = mb_norm3(s->joint_total[0]);
  o->energy = mb_total_energy(s);
  o->stretch = mb_stretch(s);
}
