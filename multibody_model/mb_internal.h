/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals of the multibody model, shared by its files:
 *   mb_release.c  the release drape (pure geometry: joint points of the chain)
 *   mb_chain.c    the ODE world: bobs, rod, the chain's accessors; capsule
 *                 segments and ball joints (chain = capsules)
 *   mb_chain_beads.c  chain = beads: the segments' mass at the joints, held
 *                 apart by double-ball links
 *   mb_contact.c  string-rod (and, in 3D, string-string) contacts, Coulomb caps
 *   mb_step.c     one time step: warm start, solver, planar projection, checks
 *   mb_observe.c  observables: theta, wrap angle, free length, energy, stretch
 *   mb_drag.c     air.drag: quadratic air drag on the bobs and the string
 *   mb_elastic.c  string.elastic: the string's EA and damping through the
 *                 joints' softness; the stretch the tensions explain
 *   mb_thick_wrap.c  string.thick_wrap: each turn wound on the last (the
 *                 joints' layers and the rod's cylinder per layer)
 *   multibody_model.c  the run: output rows, events, summary
 * Frame (docs/design.md): rod along z through the origin, x towards the light bob's
 * release side, y up. The chain is numbered from the heavy bob: joint 0 joins
 * the heavy bob to segment 0, joint k joins segment k-1 to segment k, joint n
 * joins segment n-1 to the light bob. */
#ifndef LP_MB_INTERNAL_H
#define LP_MB_INTERNAL_H

#include <math.h>
#include <ode/ode.h>

#include "scenario.h"

/* ---------- pure geometry and physics helpers (no ODE state) ---------- */

typedef struct lp_mb_geometry {
  int n;              /* segments */
  double seg_len;     /* s, joint to joint */
  double seg_mass;    /* kg */
  double r_string;    /* capsule radius */
  double r_rod;       /* rod radius */
  int joint_contact;  /* contacts at the joints: the wrap is an inscribed polygon */
  double r_contact;   /* rod + string radius: the centreline radius of a wrap */
  double r_joint;     /* radius of the joints of a wrapped chord */
  double chord_angle; /* turning of the string at each wrapped joint */
  double helix_pitch; /* z advance per turn of the release wrap (3D, > 1 turn) */
  double sigma0;      /* release wrap angle, pi + theta0 */
} lp_mb_geometry;

/* Segment count, length and mass, and the drape radii, from the scenario.
 * Returns 2 (err set) for a scenario the chain cannot represent. */
int lp_mb_geometry_from(const lp_scenario *sc, lp_mb_geometry *g, lp_error *err);

/* The string's total mass: string.mass, or linear_density x length when the
 * mass is 0. */
double lp_mb_string_mass(const lp_scenario *sc);

/* Release drape: the n+1 joint points (x, y, z), pts[0] the heavy bob,
 * pts[n] the light bob: the light bob near free length L along
 * d = (-sin theta0, -cos theta0) from the departure point, the string wrapped
 * over the top of the rod through sigma0 as a polygon of chords of length s
 * (touching r_contact at their midpoints, or at their joints in joint-contact
 * mode), then hanging vertically on the -x side. *heavy_length receives the
 * length of the vertical part from its tangent point. Returns 2 (err set)
 * when the string is too short for the drape. */
int lp_mb_release_points(const lp_scenario *sc, const lp_mb_geometry *g, double (*pts)[3],
                         double *heavy_length, lp_error *err);

/* release.bend: the free side bowed as a circular arc below the chord from
 * the departure corner c to the hand's point p, nf chords of length s (the
 * whole number whose arc ends nearest p), the circle's radius solved so that
 * the joints' greatest distance below the chord (the sagitta) is exactly
 * `bend`. Fills *nf, *turn_out (the clockwise turning from `incoming`, the
 * string's direction arriving at c, to the first chord) and, when pts is not
 * NULL and cap > nf, pts[0..nf] (pts[0] = c). Returns 0, or -1 when the
 * chord is vertical (no side is below it), the arc would need fewer than 2
 * chords or no circle of them has that sagitta. */
int lp_mb_bend_arc(const double c[2], const double p[2], double bend, double s,
                   const double incoming[2], int *nf, double *turn_out, double (*pts)[2], int cap);

/* Signed clockwise turning angle from direction a to direction b, in the x-y
 * plane (positive when b is rotated clockwise from a, the winding sense). */
double lp_mb_turn(const double a[2], const double b[2]);

/* Report-convention angle of the direction d (d = (-sin theta, -cos theta)),
 * on the branch closest to `near`. */
double lp_mb_theta_of(const double d[2], double near);

/* Angular rate of the direction from a fixed point to the light bob, r the
 * offset and v the bob's velocity: theta_dot = -(r x v)_z / |r|^2. */
double lp_mb_theta_rate(const double r[2], const double v[2]);

/* Friction force bound of one contact: mu (static or kinetic by the previous
 * step's slip speed) times the previous step's normal force. */
double lp_mb_friction_cap(double normal_prev, double slip_prev, double mu, double mu_static,
                          double static_speed);

/* Friction coefficient at a point contact where the string turns by `turn`
 * (rad) that passes the continuous string's tension ratio e^{mu turn}:
 * tanh(mu turn / 2) / tan(turn / 2); mu as turn -> 0. */
double lp_mb_polygon_mu(double mu, double turn);

/* The largest stable step of the taut chain's zig-zag mode (ODE integrates
 * the geometry explicitly): a safety fraction of sqrt(m_seg s / T), measured
 * (study_timestep.md) at 4e-5 s for 2e-6 kg, 3.35 mm segments at 1.3 N. */
double lp_mb_stable_dt(double seg_mass, double seg_len, double tension);
/* Substeps that keep dt / k under the stable step (1 when the string is slack). */
int lp_mb_substeps(double dt, double seg_mass, double seg_len, double tension);

/* string.elastic: the gap of a link that the spring-damper law explains,
 * T = EA e + c de/dt with e = gap / s: gap = (s T - c rate) / EA, T the
 * link's tension (N, positive pulling), rate its length's rate (m/s). */
double lp_mb_elastic_gap(double tension, double rate, double ea, double damping, double seg_len);

/* string.thick_wrap: each joint's cumulative wrap phi (rad), the clockwise
 * angle about the rod axis from the heavy side's tangent point, unwrapped
 * along the chain. pts: the n + 1 joints (x, y); the heavy side's tangent
 * point is where the line of the segment arriving at the first joint within
 * `reach` of the axis touches the rod (the string's wrap is clockwise, so at
 * the angle of (-e_y, e_x), e that segment's direction); the joints up to
 * that first one get phi of their own angle from it (< 0 on the heavy side's
 * line), the later ones add their angular steps. */
void lp_mb_wrap_phi(const double (*pts)[2], int n, double reach, double *phi);

/* Closest point to p on the segment from a to b (3D). */
void lp_mb_closest_on_segment(const double a[3], const double b[3], const double p[3],
                              double out[3]);

/* ---------- the simulation ---------- */

typedef struct mb_contact {
  dJointID joint;
  int seg;          /* segment index; -1 for none */
  int other;        /* other segment (3D self-contact), -1 for the rod */
  double pos[3];    /* application point */
  double normal[3]; /* from the rod (or the other segment) into the segment */
  double fdir[3];
  double depth;
  double preload; /* normal force applied before the step (warm start) */
  dJointFeedback fb;
} mb_contact;

typedef struct mb_sim {
  const lp_scenario *sc;
  lp_multibody_config cfg;
  lp_mb_geometry geo;
  int n;
  dWorldID world;
  double step; /* s: the step being taken, dt or a substep of it */
  /* The world's own step threading: ODE's default one is shared by every
   * world in the process, and sweeps step worlds on several threads. */
  dThreadingImplementationID threading;
  dBodyID heavy, light;
  dBodyID *seg;      /* capsules: n segment bodies */
  dBodyID *node;     /* beads: n + 1 joint bodies, node[0] heavy, node[n] light */
  dBodyID *cap_body; /* n: the body carrying segment i's contact sphere at joint i+1 */
  dBodyID *body;     /* every body, bobs included */
  int nbodies;
  dGeomID *seg_geom; /* capsules: n */
  dGeomID *cap_geom; /* n, joint-contact mode: sphere at segment i's joint i+1 */
  dJointID *joint;   /* capsules: n + 1 ball joints; beads: n double-ball links */
  int njoints;
  dJointFeedback *jfb;
  double (*joint_total)[12]; /* f1 t1 f2 t2 of each joint, last step (warm start) */
  dGeomID rod;
  dSpaceID space; /* 3D mode: segment self-collision */
  dJointGroupID contact_group;
  mb_contact *contacts;
  int ncontacts, contact_cap;
  /* lagged Coulomb bookkeeping, per segment */
  double *normal_prev;   /* normal force on the segment from the rod, last step */
  double *slip_prev;     /* slip speed at its rod contact, last step */
  int *contact_count;    /* rod contacts of the segment this step */
  double *contact_point; /* 3 per segment: first rod contact's point, segment frame */
  /* per-step figures */
  double max_depth;     /* deepest rod contact this step */
  double friction_work; /* accumulated, J (<= 0) */
  /* Constraint impulse through the heavy and light end joints since the last
   * output row (N s), and the time it spans (s): their ratio is the mean
   * tension over the row's interval, without the segments' fast oscillation,
   * which the instantaneous joint force carries. Zeroed after each row. */
  struct {
    double heavy[3], light[3], time;
  } impulse;
  long lcp_messages;
  double heavy_y0;
  /* air.drag: F = -k |v| v on each bob, -c s |v_n| v_n on each segment */
  int drag;
  double drag_k_heavy, drag_k_light; /* kg/m */
  double drag_c_string;              /* kg/m^2, per unit length */
  double drag_work;                  /* J (<= 0), accumulated */
  /* string.thick_wrap: per cap (segment i's joint i + 1) its layer this
   * step, and the rod's cylinder of each layer's radius (created on demand) */
  int thick_wrap;
  int *cap_layer;
  double *joint_phi; /* n + 1 */
  double (*joint_xy)[2];
  dGeomID *rod_layer;
  int nlayers;
} mb_sim;

static inline double mb_norm3(const double *v) {
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* mb_chain.c */
int mb_sim_create(mb_sim *s, const lp_scenario *sc, lp_error *err);
void mb_sim_destroy(mb_sim *s);
/* Joint k's point (0: the heavy bob, n: the light bob), segment i's ends
 * (joints i and i + 1) and unit direction, whichever the chain. */
void mb_joint_point(const mb_sim *s, int k, double out[3]);
void mb_segment_ends(const mb_sim *s, int i, double a[3], double b[3]);
void mb_segment_axis(const mb_sim *s, int i, double out[3]);
/* Joint j's anchor on each of its bodies (a ball joint's two coinciding
 * points; a link's two ends). */
void mb_joint_anchors(const mb_sim *s, int j, double a1[3], double a2[3]);
/* A sphere bob of this mass at p, attached at its centre. */
dBodyID mb_make_bob(dWorldID w, const double p[3], double mass);
/* mb_chain_beads.c: the bead chain's bodies and links at the release points. */
int mb_build_beads(mb_sim *s, double (*pts)[3], lp_error *err);

/* mb_contact.c: collides and creates this step's contact joints. */
int mb_collide(mb_sim *s, lp_error *err);
/* Before the step: the contacts' warm start (warm_start). */
void mb_contacts_warm_start(mb_sim *s);
/* After the step: lagged normals, slip speeds, friction work. */
void mb_contacts_after_step(mb_sim *s, double dt);

/* mb_chain.c: the joints' ERP and CFM from the string's stiffness for a step h
 * (nothing when multibody.joint_stiffness is 0, rigid joints). */
void mb_joints_set_softness(mb_sim *s, double h);

/* mb_drag.c: air.drag's constants from the scenario (nothing when off). */
void mb_drag_setup(mb_sim *s);
/* The drag force on every body from its velocity now, added as an external
 * force for the step h; the work it does over h is added to drag_work. */
void mb_drag_apply(mb_sim *s, double h);
/* The power of the drag forces at the current velocities (W, <= 0). */
double mb_drag_power(const mb_sim *s);

/* mb_elastic.c: string.elastic sets the joints' EA and damping
 * (cfg.joint_stiffness and joint_damping) from the string's keys. */
void mb_elastic_setup(mb_sim *s);
/* The stretch the joints' tensions do not explain (m, summed over joints):
 * mb_stretch with rigid joints; with elastic ones each gap less the
 * spring-damper law's (lp_mb_elastic_gap). */
double mb_unexplained_stretch(const mb_sim *s);

/* mb_thick_wrap.c: each cap's layer from the chain's cumulative wrap (call
 * before colliding); the rod geom a cap collides with (s->rod when off). */
int mb_thick_wrap_layers(mb_sim *s, lp_error *err);
dGeomID mb_rod_for_cap(const mb_sim *s, int i);
/* The centreline radius of the rod contact a cap of layer k rests on. */
double mb_layer_contact_radius(const mb_sim *s, int k);
int mb_thick_wrap_setup(mb_sim *s, lp_error *err);
void mb_thick_wrap_destroy(mb_sim *s);

/* mb_step.c: one step of h; 3 (err set) on a solver failure or blow-up. */
int mb_step(mb_sim *s, double t, double h, lp_error *err);
/* The largest joint force of the last step (the string's peak tension), N. */
double mb_peak_tension(const mb_sim *s);

/* mb_observe.c */
typedef struct mb_obs {
  double heavy_y, heavy_vy;
  double light[3], light_v[3];
  double theta, theta_dot; /* theta unwrapped near the previous value */
  double free_length;
  double wrap;
  double tension_heavy;
  double energy;
  double stretch;   /* sum of joint gaps, m */
  int contacts;     /* rod contacts */
  double max_depth; /* m */
} mb_obs;

/* Fills o; theta_near is the branch to unwrap onto. */
void mb_observe(const mb_sim *s, double theta_near, mb_obs *o);
double mb_total_energy(const mb_sim *s);
double mb_stretch(const mb_sim *s);
/* 0, or 1 if any body's state is not finite. */
int mb_state_nonfinite(const mb_sim *s);

#endif
