/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The ODE world: N capsules joined end to end by ball joints, a sphere bob at
 * each end, a static capsule rod along z. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mb_internal.h"

/* Bobs are attached at their centres and never collide, so their radius sets
 * only a rotational inertia that no joint or contact can excite. */
#define BOB_INERTIA_RADIUS 0.005
/* The rod is a capsule (capsule-capsule collision is analytic in ODE). */
#define ROD_LENGTH 1.0

/* Body rotation taking the body's x axis to the unit direction e. */
static void rotation_x_to(const double e[3], dMatrix3 R) {
  double y[3] = {-e[1], e[0], 0}; /* z x e */
  double ny = sqrt(y[0] * y[0] + y[1] * y[1]);
  if (ny < 1e-12) { /* e along z: any perpendicular */
    y[0] = 0;
    y[1] = 1;
    ny = 1;
  }
  for (int i = 0; i < 3; i++)
    y[i] /= ny;
  double z[3] = {e[1] * y[2] - e[2] * y[1], e[2] * y[0] - e[0] * y[2], e[0] * y[1] - e[1] * y[0]};
  for (int i = 0; i < 3; i++) {
    R[4 * i + 0] = e[i];
    R[4 * i + 1] = y[i];
    R[4 * i + 2] = z[i];
    R[4 * i + 3] = 0;
  }
}

dBodyID mb_make_bob(dWorldID w, const double p[3], double mass) {
  dBodyID b = dBodyCreate(w);
  dMass m;
  dMassSetSphereTotal(&m, mass, BOB_INERTIA_RADIUS);
  dBodySetMass(b, &m);
  dBodySetPosition(b, p[0], p[1], p[2]);
  return b;
}

/* chain = capsules: n capsule bodies along the release points, a sphere bob
 * at each end, n + 1 ball joints. */
static int build_capsules(mb_sim *s, double (*pts)[3], lp_error *err) {
  (void)err;
  const lp_scenario *sc = s->sc;
  const lp_multibody_config *c = &s->cfg;
  const int n = s->n;
  const double len = s->geo.seg_len, rs = s->geo.r_string;
  dMatrix3 geom_offset; /* capsule geoms lie along local z; the segment along body x */
  dRFromAxisAndAngle(geom_offset, 0, 1, 0, M_PI / 2);
  if (!c->planar) {
    s->space = dHashSpaceCreate(0);
    dHashSpaceSetLevels(s->space, (int)floor(log2(rs)), (int)ceil(log2(4 * len)));
  }
  for (int i = 0; i < n; i++) {
    const double *a = pts[i], *b = pts[i + 1];
    double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double le = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    for (int k = 0; k < 3; k++)
      e[k] /= le;
    dBodyID body = dBodyCreate(s->world);
    dMass m;
    /* direction 1: the capsule's axis along body x; length is the cylinder's */
    dMassSetCapsuleTotal(&m, s->geo.seg_mass, 1, rs, len);
    /* Spin about the segment's own axis: a regularisation, no physics here
     * depends on it (the string has no torsion). */
    m.I[0] *= c->spin_inertia_scale;
    /* Rotary inertia of a segment about its centre (bending): a chain
     * artefact, O(s^2) per unit length. ODE's step treats the geometry
     * explicitly, so a taut chain's zig-zag mode is stable only for dt below
     * about rg sqrt(2 lambda / T) / 2, rg the segments' radius of gyration;
     * rotary_inertia_scale k raises rg to s sqrt(k / 12) (results/multibody/
     * measures what it costs: the wrapped segments spin at v / r). */
    m.I[5] *= c->rotary_inertia_scale;
    m.I[10] *= c->rotary_inertia_scale;
    dBodySetMass(body, &m);
    dBodySetPosition(body, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
    dMatrix3 R;
    rotation_x_to(e, R);
    dBodySetRotation(body, R);
    dGeomID g = dCreateCapsule(s->space, rs, len);
    dGeomSetBody(g, body);
    dGeomSetOffsetRotation(g, geom_offset);
    dGeomSetData(g, (void *)(size_t)i);
    s->seg[i] = body;
    s->seg_geom[i] = g;
    if (s->geo.joint_contact) { /* the end cap at joint i + 1 */
      dGeomID cap = dCreateSphere(0, rs + c->contact_margin);
      dGeomSetBody(cap, body);
      dGeomSetOffsetPosition(cap, 0.5 * len, 0, 0);
      s->cap_geom[i] = cap;
    }
  }
  s->heavy = mb_make_bob(s->world, pts[0], sc->heavy_mass);
  s->light = mb_make_bob(s->world, pts[n], sc->light_mass);
  if (c->heavy_fixed)
    dBodySetKinematic(s->heavy);
  for (int i = 0; i < n; i++) {
    s->cap_body[i] = s->seg[i];
    s->body[i] = s->seg[i];
  }
  s->body[n] = s->light;
  s->body[n + 1] = s->heavy;
  for (int k = 0; k <= n; k++) {
    dJointID j = dJointCreateBall(s->world, 0);
    dBodyID b1 = k == 0 ? s->heavy : s->seg[k - 1];
    dBodyID b2 = k == n ? s->light : s->seg[k];
    dJointAttach(j, b1, b2);
    dJointSetBallAnchor(j, pts[k][0], pts[k][1], pts[k][2]);
    dJointSetFeedback(j, &s->jfb[k]);
    s->joint[k] = j;
  }
  return LP_OK;
}

int mb_sim_create(mb_sim *s, const lp_scenario *sc, lp_error *err) {
  memset(s, 0, sizeof *s);
  s->sc = sc;
  s->cfg = sc->multibody;
  const lp_multibody_config *c = &s->cfg;
  if (lp_mb_geometry_from(sc, &s->geo, err) != LP_OK)
    return err->code;
  const int n = s->n = s->geo.n;
  double(*pts)[3] = malloc(sizeof(double[3]) * (size_t)(n + 1));
  const int beads = c->chain == LP_MB_CHAIN_BEADS;
  s->njoints = beads ? n : n + 1;
  s->nbodies = beads ? n + 1 : n + 2;
  s->seg = beads ? NULL : calloc((size_t)n, sizeof *s->seg);
  s->node = beads ? calloc((size_t)n + 1, sizeof *s->node) : NULL;
  s->cap_body = calloc((size_t)n, sizeof *s->cap_body);
  s->body = calloc((size_t)s->nbodies, sizeof *s->body);
  s->seg_geom = calloc((size_t)n, sizeof *s->seg_geom);
  s->cap_geom = calloc((size_t)n, sizeof *s->cap_geom);
  s->joint = calloc((size_t)s->njoints, sizeof *s->joint);
  s->jfb = calloc((size_t)s->njoints, sizeof *s->jfb);
  s->joint_total = calloc((size_t)s->njoints, sizeof *s->joint_total);
  s->normal_prev = calloc((size_t)n, sizeof *s->normal_prev);
  s->slip_prev = calloc((size_t)n, sizeof *s->slip_prev);
  s->contact_count = calloc((size_t)n, sizeof *s->contact_count);
  s->contact_point = calloc((size_t)n * 3, sizeof *s->contact_point);
  s->contact_cap = 4 * n + 16;
  s->contacts = calloc((size_t)s->contact_cap, sizeof *s->contacts);
  if (!pts || (!beads && !s->seg) || (beads && !s->node) || !s->cap_body || !s->body ||
      !s->seg_geom || !s->cap_geom || !s->joint || !s->jfb || !s->joint_total || !s->normal_prev ||
      !s->slip_prev || !s->contact_count || !s->contact_point || !s->contacts) {
    free(pts);
    return lp_fail(err, LP_SIM_FAILED, "multibody model failed at t = 0 s: out of memory");
  }
  double heavy_len;
  if (lp_mb_release_points(sc, &s->geo, pts, &heavy_len, err) != LP_OK) {
    free(pts);
    return err->code;
  }

  s->world = dWorldCreate();
  s->threading = dThreadingAllocateSelfThreadedImplementation();
  if (!s->threading) {
    free(pts);
    return lp_fail(err, LP_SIM_FAILED,
                   "multibody model: ODE could not allocate the world's threading implementation");
  }
  dWorldSetStepThreadingImplementation(s->world, dThreadingImplementationGetFunctions(s->threading),
                                       s->threading);
  dWorldSetGravity(s->world, 0, -sc->g, 0);
  dWorldSetERP(s->world, c->erp);
  dWorldSetCFM(s->world, c->cfm);
  dWorldSetContactMaxCorrectingVel(s->world, c->max_correcting_vel);
  dWorldSetContactSurfaceLayer(s->world, c->surface_layer);
  dWorldSetQuickStepNumIterations(s->world, c->iterations);
  dWorldSetQuickStepW(s->world, c->sor_w);
  dWorldSetAutoDisableFlag(s->world, 0);
  dWorldSetDamping(s->world, 0, 0);

  int rc = beads ? mb_build_beads(s, pts, err) : build_capsules(s, pts, err);
  if (rc != LP_OK) {
    free(pts);
    return rc;
  }
  s->step = c->dt;
  mb_elastic_setup(s);
  mb_joints_set_softness(s, c->dt);
  s->rod = dCreateCapsule(0, sc->rod_radius, ROD_LENGTH);
  mb_drag_setup(s);
  if (mb_thick_wrap_setup(s, err) != LP_OK) {
    free(pts);
    return err->code;
  }
  s->contact_group = dJointGroupCreate(0);
  s->heavy_y0 = pts[0][1];
  free(pts);
  return LP_OK;
}

void mb_joints_set_softness(mb_sim *s, double h) {
  const lp_multibody_config *c = &s->cfg;
  if (!(c->joint_stiffness > 0))
    return;
  /* A real string's axial stiffness EA and damping per joint:
   * ERP = h k / (h k + c), CFM = 1 / (h k + c), k = EA / s; both depend on
   * the step, so a substep sets them again. */
  double k_s = c->joint_stiffness / s->geo.seg_len, c_s = c->joint_damping / s->geo.seg_len;
  const double erp = h * k_s / (h * k_s + c_s), cfm = 1.0 / (h * k_s + c_s);
  for (int k = 0; k < s->njoints; k++) {
    if (s->node) {
      dJointSetDBallParam(s->joint[k], dParamERP, erp);
      dJointSetDBallParam(s->joint[k], dParamCFM, cfm);
    } else {
      dJointSetBallParam(s->joint[k], dParamERP, erp);
      dJointSetBallParam(s->joint[k], dParamCFM, cfm);
    }
  }
}

void mb_sim_destroy(mb_sim *s) {
  mb_thick_wrap_destroy(s);
  if (s->contact_group)
    dJointGroupDestroy(s->contact_group);
  if (s->seg_geom)
    for (int i = 0; i < s->n; i++)
      if (s->seg_geom[i])
        dGeomDestroy(s->seg_geom[i]);
  if (s->cap_geom)
    for (int i = 0; i < s->n; i++)
      if (s->cap_geom[i])
        dGeomDestroy(s->cap_geom[i]);
  if (s->space)
    dSpaceDestroy(s->space);
  if (s->rod)
    dGeomDestroy(s->rod);
  if (s->world) {
    dWorldSetStepThreadingImplementation(s->world, NULL, NULL);
    dWorldDestroy(s->world); /* destroys bodies and joints */
  }
  if (s->threading)
    dThreadingFreeImplementation(s->threading);
  free(s->seg);
  free(s->node);
  free(s->cap_body);
  free(s->body);
  free(s->seg_geom);
  free(s->cap_geom);
  free(s->joint);
  free(s->jfb);
  free(s->joint_total);
  free(s->normal_prev);
  free(s->slip_prev);
  free(s->contact_count);
  free(s->contact_point);
  free(s->contacts);
  memset(s, 0, sizeof *s);
}

static void copy3(const dReal *v, double out[3]) {
  for (int i = 0; i < 3; i++)
    out[i] = v[i];
}

void mb_joint_point(const mb_sim *s, int k, double out[3]) {
  if (s->node) {
    copy3(dBodyGetPosition(s->node[k]), out);
    return;
  }
  dVector3 a;
  dJointGetBallAnchor(s->joint[k], a);
  copy3(a, out);
}

void mb_segment_ends(const mb_sim *s, int i, double a[3], double b[3]) {
  if (s->node) {
    copy3(dBodyGetPosition(s->node[i]), a);
    copy3(dBodyGetPosition(s->node[i + 1]), b);
    return;
  }
  /* the capsule's own axis ends: the joints may be apart by their error */
  double h = 0.5 * s->geo.seg_len;
  dVector3 r;
  dBodyGetRelPointPos(s->seg[i], -h, 0, 0, r);
  copy3(r, a);
  dBodyGetRelPointPos(s->seg[i], +h, 0, 0, r);
  copy3(r, b);
}

void mb_segment_axis(const mb_sim *s, int i, double out[3]) {
  if (s->node) {
    double a[3], b[3];
    mb_segment_ends(s, i, a, b);
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, l = mb_norm3(d);
    for (int k = 0; k < 3; k++)
      out[k] = l > 0 ? d[k] / l : 0;
    return;
  }
  const dReal *R = dBodyGetRotation(s->seg[i]);
  out[0] = R[0];
  out[1] = R[4];
  out[2] = R[8];
}

void mb_joint_anchors(const mb_sim *s, int j, double a1[3], double a2[3]) {
  dVector3 p, q;
  if (s->node) {
    dJointGetDBallAnchor1(s->joint[j], p);
    dJointGetDBallAnchor2(s->joint[j], q);
  } else {
    dJointGetBallAnchor(s->joint[j], p);
    dJointGetBallAnchor2(s->joint[j], q);
  }
  copy3(p, a1);
  copy3(q, a2);
}
