/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One time step: contacts, the joint warm start, the ODE solver, the planar
 * projection, and the blow-up checks. */
#include <math.h>
#include <string.h>

#include "mb_internal.h"

/* Warm start for QuickStep (ODE 0.16 is built without WARM_STARTING): each
 * ball joint's force of the previous step is applied to its two bodies as an
 * external force at the joint's current anchor points, so the iterations
 * solve only for this step's change of the string tension. The joint
 * constraint itself is unchanged; the joint's total force is the applied part
 * plus what the solver returns in dJointFeedback. (Applying the previous
 * step's feedback torques instead would keep the previous lever arms, a
 * spurious torque that spins the light segments.) */
static void apply_warm_start(mb_sim *s) {
  for (int k = 0; k < s->njoints; k++) {
    const double *f = s->joint_total[k];
    dBodyID b1 = dJointGetBody(s->joint[k], 0), b2 = dJointGetBody(s->joint[k], 1);
    double a1[3], a2[3];
    mb_joint_anchors(s, k, a1, a2);
    if (b1 && !dBodyIsKinematic(b1))
      dBodyAddForceAtPos(b1, f[0], f[1], f[2], a1[0], a1[1], a1[2]);
    if (b2 && !dBodyIsKinematic(b2))
      dBodyAddForceAtPos(b2, f[6], f[7], f[8], a2[0], a2[1], a2[2]);
  }
}

static void update_joint_totals(mb_sim *s) {
  int warm = s->cfg.warm_start;
  for (int k = 0; k < s->njoints; k++) {
    const dJointFeedback *fb = &s->jfb[k];
    double *t = s->joint_total[k];
    const dReal *src[4] = {fb->f1, fb->t1, fb->f2, fb->t2};
    for (int q = 0; q < 4; q++)
      for (int i = 0; i < 3; i++)
        t[3 * q + i] = (warm ? t[3 * q + i] : 0) + src[q][i];
  }
}

/* Planar mode without Plane2D joints: after each step the out-of-plane
 * components (z, v_z, omega_x, omega_y, and any tilt of the rotation) are
 * removed; every force here lies in the plane, so they are round-off. */
static void project_planar(dBodyID b) {
  const dReal *p = dBodyGetPosition(b);
  const dReal *v = dBodyGetLinearVel(b);
  const dReal *w = dBodyGetAngularVel(b);
  const dReal *q = dBodyGetQuaternion(b);
  dBodySetPosition(b, p[0], p[1], 0);
  dBodySetLinearVel(b, v[0], v[1], 0);
  dBodySetAngularVel(b, 0, 0, w[2]);
  double qn = sqrt(q[0] * q[0] + q[3] * q[3]);
  if (qn > 0) {
    dQuaternion qq = {q[0] / qn, 0, 0, q[3] / qn};
    dBodySetQuaternion(b, qq);
  }
}

int mb_step(mb_sim *s, double t, double h, lp_error *err) {
  const lp_multibody_config *c = &s->cfg;
  if (h != s->step) /* the contacts' and joints' rates are per step taken */
    mb_joints_set_softness(s, h);
  s->step = h;
  if (mb_collide(s, err) != LP_OK) {
    char why[sizeof err->msg];
    memcpy(why, err->msg, sizeof why);
    lp_error_clear(err);
    return lp_fail(err, LP_SIM_FAILED, "multibody model failed at t = %.9g s: %s", t, why);
  }
  /* thick_wrap: a joint that slides onto the next layer (the string sliding
   * towards the light side, as in a rebound after the catch) starts one
   * string diameter inside its new layer's cylinder and climbs out at the
   * contacts' correcting velocity; deeper than that is a blow-up. */
  const double max_depth = s->thick_wrap ? 3 * s->geo.r_string : s->geo.r_string;
  if (s->max_depth > max_depth)
    return lp_fail(err, LP_SIM_FAILED,
                   "multibody model failed at t = %.9g s: a segment penetrates the rod by %.3g "
                   "m, beyond %s %.3g m (the chain blew up)",
                   t, s->max_depth,
                   s->thick_wrap ? "a layer step and the string radius" : "the string radius",
                   max_depth);
  if (c->warm_start) {
    apply_warm_start(s);
    mb_contacts_warm_start(s);
  }
  mb_drag_apply(s, h);
  int ok = c->solver == LP_MB_STEP ? dWorldStep(s->world, h) : dWorldQuickStep(s->world, h);
  if (!ok)
    return lp_fail(err, LP_SIM_FAILED,
                   "multibody model failed at t = %.9g s: the ODE step could not allocate its "
                   "working memory",
                   t);
  update_joint_totals(s);
  for (int i = 0; i < 3; i++) {
    s->impulse.heavy[i] += s->joint_total[0][i] * h;
    s->impulse.light[i] += s->joint_total[s->njoints - 1][6 + i] * h;
  }
  s->impulse.time += h;
  if (c->planar) {
    for (int i = 0; i < s->nbodies; i++)
      if (!(c->heavy_fixed && s->body[i] == s->heavy))
        project_planar(s->body[i]);
  }
  mb_contacts_after_step(s, h);
  double t1 = t + h;
  if (mb_state_nonfinite(s))
    return lp_fail(err, LP_SIM_FAILED,
                   "multibody model failed at t = %.9g s: the chain's state is not finite "
                   "(NaN or infinity)",
                   t1);
  /* Rigid joints: every gap is an error. Elastic ones (joint_stiffness,
   * string.elastic): the gaps beyond what the links' tensions explain. */
  double st = mb_unexplained_stretch(s);
  if (st > c->max_stretch * s->sc->string_length) {
    if (c->joint_stiffness > 0)
      return lp_fail(err, LP_SIM_FAILED,
                     "multibody model failed at t = %.9g s: the joints' gaps (%.3g m in total) "
                     "differ from the elastic stretch their tensions explain by %.3g m, beyond "
                     "max_stretch %.3g of the string length (the chain blew up)",
                     t1, mb_stretch(s), st, c->max_stretch);
    return lp_fail(err, LP_SIM_FAILED,
                   "multibody model failed at t = %.9g s: the joints have come apart by %.3g m "
                   "in total, beyond max_stretch %.3g of the string length (the chain blew up)",
                   t1, st, c->max_stretch);
  }
  return LP_OK;
}

double mb_peak_tension(const mb_sim *s) {
  double peak = 0;
  for (int k = 0; k < s->njoints; k++) {
    const dReal *f = s->jfb[k].f1;
    peak = fmax(peak, mb_norm3(f));
  }
  return peak;
}

/* 0.5 sqrt(m s / T): the measured limit is 0.56 of it (4e-5 s at 1.3 N for
 * the default chain, 1.5e-5 s at ~7 N); the rest is margin. */
double lp_mb_stable_dt(double seg_mass, double seg_len, double tension) {
  return 0.5 * sqrt(seg_mass * seg_len / fmax(tension, 1e-12));
}

int lp_mb_substeps(double dt, double seg_mass, double seg_len, double tension) {
  double k = ceil(dt / lp_mb_stable_dt(seg_mass, seg_len, tension) - 1e-9);
  return k < 1 ? 1 : k > 256 ? 256 : (int)k;
}
