/* SPDX-License-Identifier: GPL-3.0-or-later */
/* chain = beads: each capsule segment's mass lumped half at each of its two
 * joints, the joints held s apart by ODE's double-ball joint (a massless
 * rigid link with a ball joint at each end; one constraint row, where a ball
 * joint between two capsule bodies needs three). The bobs are the end joints.
 *
 * Why: dWorldStep factors the constraint matrix densely, a cost cubic in its
 * rows, and a ball-joint chain of N capsules has 3 (N + 1) of them against
 * the bead chain's N. The string has no bending stiffness and the contacts act
 * at the joints in either chain, so the two differ only in how the segment's
 * mass is spread: a segment's inertia about its centre is m s^2 / 4 here,
 * against m s^2 / 12 for a uniform capsule (rotary_inertia_scale = 3). */
#include "mb_internal.h"

int mb_build_beads(mb_sim *s, double (*pts)[3], lp_error *err) {
  const lp_scenario *sc = s->sc;
  const lp_multibody_config *c = &s->cfg;
  const int n = s->n;
  const double m_seg = s->geo.seg_mass, rs = s->geo.r_string;
  s->heavy = mb_make_bob(s->world, pts[0], sc->heavy_mass + 0.5 * m_seg);
  s->light = mb_make_bob(s->world, pts[n], sc->light_mass + 0.5 * m_seg);
  if (c->heavy_fixed)
    dBodySetKinematic(s->heavy);
  s->node[0] = s->heavy;
  s->node[n] = s->light;
  for (int k = 1; k < n; k++) {
    dBodyID b = dBodyCreate(s->world);
    dMass m;
    /* No torque ever reaches a bead (links and contacts act at its centre),
     * so this inertia is never excited. */
    dMassSetSphereTotal(&m, m_seg, rs);
    dBodySetMass(b, &m);
    dBodySetPosition(b, pts[k][0], pts[k][1], pts[k][2]);
    s->node[k] = b;
  }
  for (int k = 0; k <= n; k++)
    s->body[k] = s->node[k];
  for (int i = 0; i < n; i++) {
    dJointID j = dJointCreateDBall(s->world, 0);
    dJointAttach(j, s->node[i], s->node[i + 1]);
    dJointSetDBallAnchor1(j, pts[i][0], pts[i][1], pts[i][2]);
    dJointSetDBallAnchor2(j, pts[i + 1][0], pts[i + 1][1], pts[i + 1][2]);
    dJointSetDBallDistance(j, s->geo.seg_len);
    dJointSetFeedback(j, &s->jfb[i]);
    s->joint[i] = j;
    /* segment i's contact sphere sits on its joint i + 1 */
    dGeomID cap = dCreateSphere(0, rs + c->contact_margin);
    if (!cap)
      return lp_fail(err, LP_SIM_FAILED, "multibody model: ODE could not create a geom");
    dGeomSetBody(cap, s->node[i + 1]);
    s->cap_geom[i] = cap;
    s->cap_body[i] = s->node[i + 1];
  }
  return LP_OK;
}
