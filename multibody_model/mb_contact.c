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
 * Where the force acts: ODE puts a capsule-capsule contact on the surface, off
 * the string's axis; the friction then spins the tiny segment about the rod's
 * axis and the string rolls instead of sliding (notes/multibody-probe.md).
 * contact_on_axis moves the application point onto the segment's axis. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mb_internal.h"

#define MAX_GEOM_CONTACTS 4

static void body_point(dBodyID b, double lx, double out[3]) {
  dVector3 r;
  dBodyGetRelPointPos(b, lx, 0, 0, r);
  out[0] = r[0];
  out[1] = r[1];
  out[2] = r[2];
}

static void segment_ends(const mb_sim *s, int i, double a[3], double b[3]) {
  double h = 0.5 * s->geo.seg_len;
  body_point(s->seg[i], -h, a);
  body_point(s->seg[i], +h, b);
}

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

/* approx1: mu is a coefficient (dContactApprox1); else a force bound in N. */
static int add_contact(mb_sim *s, const dContactGeom *cg, int seg, int other, dBodyID b2,
                       double mu, int approx1, lp_error *err) {
  if (s->ncontacts >= s->contact_cap)
    return lp_fail(err, LP_SIM_FAILED, "more than %d contacts", s->contact_cap);
  const lp_multibody_config *c = &s->cfg;
  mb_contact *mc = &s->contacts[s->ncontacts];
  double a[3], b[3], axis[3];
  segment_ends(s, seg, a, b);
  for (int i = 0; i < 3; i++)
    axis[i] = b[i] - a[i];
  normalize3(axis);
  double p[3] = {cg->pos[0], cg->pos[1], cg->pos[2]};
  if (c->contact_on_axis)
    lp_mb_closest_on_segment(a, b, p, mc->pos);
  else
    for (int i = 0; i < 3; i++)
      mc->pos[i] = p[i];
  for (int i = 0; i < 3; i++)
    mc->normal[i] = cg->normal[i];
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
  /* Planar: one friction direction (along the string); the second, along the
   * rod, has nothing to resist. mu2 = 0 drops its row. */
  ct.surface.mode |= dContactMu2;
  ct.surface.mu2 = c->planar ? 0 : ct.surface.mu;
  mc->joint = dJointCreateContact(s->world, s->contact_group, &ct);
  dJointAttach(mc->joint, s->seg[seg], b2);
  memset(&mc->fb, 0, sizeof mc->fb);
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
  for (int k = 0; k < nc; k++) {
    /* String on string: the kinetic coefficient as a plain Coulomb
     * coefficient (no lagged history is kept for segment pairs). */
    if (add_contact(s, &cg[k], i, j, s->seg[j], s->sc->mu, 1, x->err) != LP_OK)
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
    const double reach = s->geo.r_rod + s->geo.r_string + 0.5 * s->geo.seg_len + 1e-4;
    for (int i = 0; i < n; i++) {
      const dReal *p = dBodyGetPosition(s->seg[i]);
      if (p[0] * p[0] + p[1] * p[1] > reach * reach)
        continue;
      dContactGeom cg[MAX_GEOM_CONTACTS];
      int nc = dCollide(s->seg_geom[i], s->rod, MAX_GEOM_CONTACTS, cg, sizeof cg[0]);
      for (int k = 0; k < nc; k++) {
        double cap;
        if (c->friction == LP_MB_FRICTION_APPROX1)
          cap = s->slip_prev[i] < c->static_speed ? sc->mu_static : sc->mu;
        else
          cap = lp_mb_friction_cap(s->normal_prev[i], s->slip_prev[i], sc->mu, sc->mu_static,
                                   c->static_speed) /
                nc;
        if (add_contact(s, &cg[k], i, -1, 0, cap, c->friction == LP_MB_FRICTION_APPROX1, err) !=
            LP_OK)
          return err->code;
        if (s->contact_count[i] == 0)
          for (int d = 0; d < 3; d++)
            s->contact_point[3 * i + d] = s->contacts[s->ncontacts - 1].pos[d];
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
    double fn = f[0] * mc->normal[0] + f[1] * mc->normal[1] + f[2] * mc->normal[2];
    double ft[3] = {f[0] - fn * mc->normal[0], f[1] - fn * mc->normal[1],
                    f[2] - fn * mc->normal[2]};
    dVector3 v;
    dBodyGetPointVel(s->seg[mc->seg], mc->pos[0], mc->pos[1], mc->pos[2], v);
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
