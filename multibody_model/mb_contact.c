/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Contacts: string segments against the rod through ODE's collision detection
 * (capsule-capsule), with Coulomb friction, no bounce.
 *
 * Friction bound. ODE offers two: dContactApprox1, where the bound is mu times
 * the normal force of the same LCP (but ODE's direct solver fixes those bounds
 * from the normal forces of the frictionless sub-problem, which for a wrapped
 * string are the uniform-tension ones, not the capstan's), and a force cap
 * (plain mu, in newtons). friction = lagged sets the cap of each contact to
 * mu times that segment's normal force of the previous step (dJointFeedback),
 * with mu_static where the contact stuck in the previous step: Coulomb's law
 * with a one-step lag in the normal force, honoured exactly by either solver.
 *
 * Where the force acts (contact_point): ODE puts a capsule-capsule contact on
 * the surface, off the string's axis; the friction then spins the tiny
 * segment about the rod's axis and the string rolls instead of sliding
 * (notes/multibody-probe.md). "axis" moves the point onto the segment's axis,
 * which removes the rolling but leaves each wrapped chord free to pivot about
 * its single midpoint contact (a velocity-level mechanism through which the
 * wrap slumps into the rod). "joint" collides the capsules' end caps (sphere
 * geoms at the joints) with the rod: every wrapped chord is held at both
 * ends, the contact acts on the string's axis, and the wrap is the polygon
 * inscribed in the circle the centreline follows.
 *
 * polygon_friction: a string turning by a finite angle d at one point contact
 * passes the tension ratio (1 + mu tan(d/2)) / (1 - mu tan(d/2)) at slip,
 * more than the continuous string's e^{mu d}; with mu replaced at each joint
 * by tanh(mu d / 2) / tan(d / 2) the polygon's ratio is exactly e^{mu d}, so
 * the wrap obeys the capstan law of the continuous string at any N.
 *
 * Joint contacts are speculative within contact_margin: a joint that close
 * to the rod gets a contact that lets it close the gap in one step but not
 * pass through, so a wrap does not lose its contacts (and, with them, its
 * lagged friction bounds) to a drift of a micrometre, and an arriving joint
 * is caught at the surface instead of inside the rod. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mb_internal.h"

#define MAX_GEOM_CONTACTS 4

static void normalize3(double v[3]) {
  double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (l > 0)
    for (int i = 0; i < 3; i++)
      v[i] /= l;
}

/* Friction direction: the segment's axis, made perpendicular to the normal. */
static void friction_dir(const double axis[3], const double nrm[3], double out[3]) {
  double d = axis[0] * nrm[0] + axis[1] * nrm[1] + axis[2] * nrm[2];
  for (int i = 0; i < 3; i++)
    out[i] = axis[i] - d * nrm[i];
  normalize3(out);
}

/* One contact joint between segment seg and the rod (b2 = 0) or another
 * segment. p: the application point; axis: the string's direction there.
 * approx1: mu is a coefficient (dContactApprox1); else a force bound in N. */
static int add_contact(mb_sim *s, const dContactGeom *cg, const double p[3], const double axis[3],
                       int seg, int other, dBodyID b2, double mu, int approx1, lp_error *err) {
  if (s->ncontacts >= s->contact_cap)
    return lp_fail(err, LP_SIM_FAILED, "more than %d contacts", s->contact_cap);
  const lp_multibody_config *c = &s->cfg;
  mb_contact *mc = &s->contacts[s->ncontacts];
  for (int i = 0; i < 3; i++) {
    mc->pos[i] = p[i];
    mc->normal[i] = cg->normal[i];
  }
  if (c->planar) { /* keep the contact frame in the plane */
    mc->normal[2] = 0;
    normalize3(mc->normal);
  }
  friction_dir(axis, mc->normal, mc->fdir);
  mc->depth = cg->depth;
  mc->seg = seg;
  mc->other = other;

  dContact ct;
  memset(&ct, 0, sizeof ct);
  ct.geom = *cg;
  for (int i = 0; i < 3; i++) {
    ct.geom.pos[i] = mc->pos[i];
    ct.geom.normal[i] = mc->normal[i];
    ct.fdir1[i] = mc->fdir[i];
  }
  ct.surface.mode = dContactSoftERP | dContactSoftCFM | dContactFDir1;
  ct.surface.soft_erp = c->contact_erp;
  ct.surface.soft_cfm = c->contact_cfm;
  if (approx1)
    ct.surface.mode |= dContactApprox1;
  ct.surface.mu = mu;
  /* A contact shallower than the surface layer may close in at the ERP rate
   * (ODE only pushes deeper ones out): the first-order step lets a string
   * sliding round the rod drift outwards by (omega dt)^2 per step, and
   * without this the wrap creeps off the rod until its contacts are lost. */
  double layer = c->surface_layer, depth = cg->depth;
  if (depth < layer) {
    ct.surface.mode |= dContactMotionN;
    ct.surface.motionN = c->contact_erp / s->step * (depth < 0 ? -layer : depth - layer);
    /* A speculative contact (a gap, depth < 0) may close the whole gap in
     * one step, but not pass through the rod. */
    if (depth < 0)
      ct.surface.motionN += depth / s->step;
  }
  /* Planar: one friction direction (along the string); the second, along the
   * rod, has nothing to resist. mu2 = 0 drops its row. */
  ct.surface.mode |= dContactMu2;
  ct.surface.mu2 = c->planar ? 0 : ct.surface.mu;
  mc->joint = dJointCreateContact(s->world, s->contact_group, &ct);
  dJointAttach(mc->joint, s->cap_body[seg], b2);
  memset(&mc->fb, 0, sizeof mc->fb);
  mc->preload = 0;
  s->ncontacts++;
  return LP_OK;
}

typedef struct self_ctx {
  mb_sim *s;
  lp_error *err;
  int failed;
} self_ctx;

static void self_near(void *data, dGeomID g1, dGeomID g2) {
  self_ctx *x = data;
  if (x->failed)
    return;
  int i = (int)(size_t)dGeomGetData(g1), j = (int)(size_t)dGeomGetData(g2);
  if (abs(i - j) <= 2) /* neighbours (and theirs, whose caps overlap at bends) */
    return;
  dContactGeom cg[MAX_GEOM_CONTACTS];
  int nc = dCollide(g1, g2, MAX_GEOM_CONTACTS, cg, sizeof cg[0]);
  mb_sim *s = x->s;
  double a[3], b[3], axis[3], p[3];
  mb_segment_ends(s, i, a, b);
  mb_segment_axis(s, i, axis);
  for (int k = 0; k < nc; k++) {
    /* String on string: frictionless. With mu as a dContactApprox1
     * coefficient (no lagged history is kept for segment pairs) the 3 pi
     * helix blew up at 0.10 s; without friction it runs to the end. The
     * turns lie side by side along the rod, so these contacts carry little
     * load and their friction little force. */
    double q[3] = {cg[k].pos[0], cg[k].pos[1], cg[k].pos[2]};
    lp_mb_closest_on_segment(a, b, q, p);
    if (add_contact(s, &cg[k], p, axis, i, j, s->seg[j], 0.0, 1, x->err) != LP_OK)
      x->failed = 1;
  }
}

int mb_collide(mb_sim *s, lp_error *err) {
  dJointGroupEmpty(s->contact_group);
  s->ncontacts = 0;
  s->max_depth = 0;
  const lp_multibody_config *c = &s->cfg;
  const lp_scenario *sc = s->sc;
  const int n = s->n;
  for (int i = 0; i < n; i++)
    s->contact_count[i] = 0;
  if (c->rod_contact) {
    const int at_joint = c->contact_point == LP_MB_CONTACT_JOINT;
    const double reach =
        s->geo.r_rod + s->geo.r_string + 0.5 * s->geo.seg_len + c->contact_margin + 1e-4;
    if (mb_thick_wrap_layers(s, err) != LP_OK)
      return err->code;
    for (int i = 0; i < n; i++) {
      dGeomID gi = at_joint ? s->cap_geom[i] : s->seg_geom[i];
      const dReal *pc = dGeomGetPosition(gi); /* the sphere's or the capsule's centre */
      /* thick_wrap: the layers below thicken the rod this joint touches */
      const double reach_i = s->thick_wrap ? reach + 2 * s->geo.r_string * s->cap_layer[i] : reach;
      if (pc[0] * pc[0] + pc[1] * pc[1] > reach_i * reach_i)
        continue;
      dContactGeom cg[MAX_GEOM_CONTACTS];
      int nc = dCollide(gi, mb_rod_for_cap(s, i), MAX_GEOM_CONTACTS, cg, sizeof cg[0]);
      if (nc <= 0)
        continue;
      if (at_joint) /* the cap spheres are inflated by the speculative margin */
        for (int k = 0; k < nc; k++)
          cg[k].depth -= c->contact_margin;
      double a[3], b[3], axis[3];
      mb_segment_ends(s, i, a, b);
      mb_segment_axis(s, i, axis);
      double mu_k = sc->mu, mu_s = sc->mu_static;
      if (at_joint && i + 1 < n) { /* the string's direction at the joint */
        double next[3];
        mb_segment_axis(s, i + 1, next);
        if (c->polygon_friction) {
          double dot = axis[0] * next[0] + axis[1] * next[1] + axis[2] * next[2];
          double cr[3] = {axis[1] * next[2] - axis[2] * next[1],
                          axis[2] * next[0] - axis[0] * next[2],
                          axis[0] * next[1] - axis[1] * next[0]};
          double turn = atan2(sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]), dot);
          mu_k = lp_mb_polygon_mu(sc->mu, turn);
          mu_s = lp_mb_polygon_mu(sc->mu_static, turn);
        }
        for (int d = 0; d < 3; d++)
          axis[d] += next[d];
        normalize3(axis);
      }
      for (int k = 0; k < nc; k++) {
        double cap;
        if (c->friction == LP_MB_FRICTION_APPROX1)
          cap = s->slip_prev[i] < c->static_speed ? mu_s : mu_k;
        else
          cap =
              lp_mb_friction_cap(s->normal_prev[i], s->slip_prev[i], mu_k, mu_s, c->static_speed) /
              nc;
        double p[3];
        if (at_joint) { /* the end cap's centre: the joint, on the string's axis */
          for (int d = 0; d < 3; d++)
            p[d] = b[d];
        } else {
          double q[3] = {cg[k].pos[0], cg[k].pos[1], cg[k].pos[2]};
          if (c->contact_point == LP_MB_CONTACT_AXIS)
            lp_mb_closest_on_segment(a, b, q, p);
          else
            for (int d = 0; d < 3; d++)
              p[d] = q[d];
        }
        if (add_contact(s, &cg[k], p, axis, i, -1, 0, cap, c->friction == LP_MB_FRICTION_APPROX1,
                        err) != LP_OK)
          return err->code;
        if (s->contact_count[i] == 0) { /* kept in the segment's frame */
          dVector3 loc;
          dBodyGetPosRelPoint(s->cap_body[i], p[0], p[1], p[2], loc);
          for (int d = 0; d < 3; d++)
            s->contact_point[3 * i + d] = loc[d];
        }
        s->contact_count[i]++;
        if (cg[k].depth > s->max_depth)
          s->max_depth = cg[k].depth;
      }
    }
  }
  if (s->space) {
    self_ctx x = {s, err, 0};
    dSpaceCollide(s->space, &x, self_near);
    if (x.failed)
      return err->code;
  }
  for (int k = 0; k < s->ncontacts; k++)
    dJointSetFeedback(s->contacts[k].joint, &s->contacts[k].fb);
  return LP_OK;
}

/* Contact warm start: the previous step's normal force of each segment's rod
 * contact applied along this step's normal at the contact point; the contact
 * row then adds only what is missing (its force cannot be negative, so the
 * applied part must not exceed the true one). */
void mb_contacts_warm_start(mb_sim *s) {
  const double a = 1.0;
  for (int k = 0; k < s->ncontacts; k++) {
    mb_contact *mc = &s->contacts[k];
    if (mc->other >= 0)
      continue;
    double f = a * s->normal_prev[mc->seg] / s->contact_count[mc->seg];
    mc->preload = f;
    dBodyAddForceAtPos(s->cap_body[mc->seg], f * mc->normal[0], f * mc->normal[1],
                       f * mc->normal[2], mc->pos[0], mc->pos[1], mc->pos[2]);
  }
}

void mb_contacts_after_step(mb_sim *s, double dt) {
  const int n = s->n;
  for (int i = 0; i < n; i++) {
    s->normal_prev[i] = 0;
    s->slip_prev[i] = s->contact_count[i] ? 0 : INFINITY;
  }
  for (int k = 0; k < s->ncontacts; k++) {
    const mb_contact *mc = &s->contacts[k];
    if (mc->other >= 0)
      continue;
    const double *f = mc->fb.f1;
    double fn = f[0] * mc->normal[0] + f[1] * mc->normal[1] + f[2] * mc->normal[2] + mc->preload;
    double fr = fn - mc->preload; /* the solver's normal part */
    double ft[3] = {f[0] - fr * mc->normal[0], f[1] - fr * mc->normal[1],
                    f[2] - fr * mc->normal[2]};
    dVector3 v;
    dBodyGetPointVel(s->cap_body[mc->seg], mc->pos[0], mc->pos[1], mc->pos[2], v);
    double vn = v[0] * mc->normal[0] + v[1] * mc->normal[1] + v[2] * mc->normal[2];
    double vt[3] = {v[0] - vn * mc->normal[0], v[1] - vn * mc->normal[1],
                    v[2] - vn * mc->normal[2]};
    double slip = sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
    s->normal_prev[mc->seg] += fn > 0 ? fn : 0;
    if (slip > s->slip_prev[mc->seg])
      s->slip_prev[mc->seg] = slip;
    s->friction_work += (ft[0] * vt[0] + ft[1] * vt[1] + ft[2] * vt[2]) * dt;
  }
}
