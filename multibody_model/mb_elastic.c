/* SPDX-License-Identifier: GPL-3.0-or-later */
/* string.elastic: the string's axial elasticity and damping, T = EA e +
 * c de/dt (e the strain, EA in N, c in N s), through the joints' softness
 * (mb_joints_set_softness: ERP = h k / (h k + d), CFM = 1 / (h k + d) with
 * k = EA / s and d = c / s per segment of length s, which is ODE's implicit
 * spring-damper: a link's force is k gap + d rate at the end of the step).
 * multibody.joint_stiffness and joint_damping are the same mechanism set by
 * hand; the scenario rejects giving both.
 *
 * The blow-up guard (multibody.max_stretch) was written for rigid joints,
 * where any gap is an error. An elastic string stretches by sum T_k s / EA
 * (21 mm at EA = 300 N and M/m 29.03), so the guard compares the gaps with
 * what the links' forces explain instead: a blow-up tears the chain apart
 * beyond its tension. */
#include <math.h>

#include "mb_internal.h"

void mb_elastic_setup(mb_sim *s) {
  const lp_scenario *sc = s->sc;
  if (!sc->string_elastic)
    return;
  s->cfg.joint_stiffness = sc->axial_stiffness;
  s->cfg.joint_damping = sc->axial_damping;
}

double lp_mb_elastic_gap(double tension, double rate, double ea, double damping, double seg_len) {
  return (seg_len * tension - damping * rate) / ea;
}

static void body_point_vel(dBodyID b, const double p[3], double v[3]) {
  dVector3 w;
  dBodyGetPointVel(b, p[0], p[1], p[2], w);
  for (int i = 0; i < 3; i++)
    v[i] = w[i];
}

double mb_unexplained_stretch(const mb_sim *s) {
  const lp_multibody_config *c = &s->cfg;
  if (!(c->joint_stiffness > 0))
    return mb_stretch(s);
  const double ea = c->joint_stiffness, damp = c->joint_damping, len = s->geo.seg_len;
  double sum = 0;
  for (int k = 0; k < s->njoints; k++) {
    double a1[3], a2[3], v1[3], v2[3];
    mb_joint_anchors(s, k, a1, a2);
    dBodyID b1 = dJointGetBody(s->joint[k], 0), b2 = dJointGetBody(s->joint[k], 1);
    body_point_vel(b1, a1, v1);
    body_point_vel(b2, a2, v2);
    const double *f1 = s->joint_total[k]; /* the link's force on body 1 */
    double d[3] = {a2[0] - a1[0], a2[1] - a1[1], a2[2] - a1[2]};
    double dv[3] = {v2[0] - v1[0], v2[1] - v1[1], v2[2] - v1[2]};
    if (s->node) { /* a link: its length's gap, along it */
      double l = mb_norm3(d);
      if (!(l > 0))
        return INFINITY;
      double e[3] = {d[0] / l, d[1] / l, d[2] / l};
      double tension = f1[0] * e[0] + f1[1] * e[1] + f1[2] * e[2];
      double rate = dv[0] * e[0] + dv[1] * e[1] + dv[2] * e[2];
      sum += fabs((l - len) - lp_mb_elastic_gap(tension, rate, ea, damp, len));
    } else { /* a ball joint: the anchors' separation, each direction a row */
      double r[3];
      for (int i = 0; i < 3; i++)
        r[i] = d[i] - lp_mb_elastic_gap(f1[i], dv[i], ea, damp, len);
      sum += mb_norm3(r);
    }
  }
  return sum;
}
