/* SPDX-License-Identifier: GPL-3.0-or-later */
/* air.drag: quadratic air drag (core/drag.h) on both bobs and on the string,
 * as external forces from the velocities at the start of each (sub)step.
 *
 * The string: each segment's drag from its centre's velocity, the component
 * normal to its chord, -c s |v_n| v_n. For the bead chain the centre's
 * velocity is the mean of its two joints' and the force goes half to each;
 * a capsule takes it at its centre. Over a straight string rotating at omega
 * about one end the midpoint rule sums c omega^3 s^4 (N^4/4 - N^2/8) against
 * the integral's c omega^3 L^4 / 4: the chain's drag is short by 1/(2 N^2) of
 * the free side's N segments. Explicit in time: a segment's drag relaxes its
 * velocity at the rate c s |v| / m_seg = 12 1/s at 10 m/s (string_cd 1.2 on
 * the 1 mm string, 2.7 mm segments of 1.6e-6 kg), 5e-4 of 1/dt at 4e-5 s. */
#include <string.h>

#include "drag.h"
#include "mb_internal.h"

void mb_drag_setup(mb_sim *s) {
  const lp_scenario *sc = s->sc;
  s->drag = sc->air_drag;
  s->drag_work = 0;
  if (!s->drag)
    return;
  double r_heavy = lp_bob_radius(sc->heavy_mass, sc->heavy_radius, sc->bob_density);
  double r_light = lp_bob_radius(sc->light_mass, sc->light_radius, sc->bob_density);
  s->drag_k_heavy = lp_drag_sphere_k(sc->air_density, sc->bob_cd, r_heavy);
  s->drag_k_light = lp_drag_sphere_k(sc->air_density, sc->bob_cd, r_light);
  s->drag_c_string = lp_drag_cylinder_c(sc->air_density, sc->string_cd, 2 * sc->string_radius);
}

static void velocity(dBodyID b, double v[3]) {
  const dReal *w = dBodyGetLinearVel(b);
  for (int i = 0; i < 3; i++)
    v[i] = w[i];
}

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Visits every drag force with the body it acts on and that body's
 * velocity; apply != 0 adds it to the body. Returns the total power. */
static double drag_forces(const mb_sim *s, int apply) {
  double power = 0, v[3], f[3];
  const int held = s->cfg.heavy_fixed;
  /* The bobs: in the bead chain they are its end joints, whose bodies also
   * carry half an end segment; the bob's cross-section is what the air sees. */
  if (!held) {
    velocity(s->heavy, v);
    lp_drag_sphere_force(s->drag_k_heavy, v, f);
    power += dot3(f, v);
    if (apply)
      dBodyAddForce(s->heavy, f[0], f[1], f[2]);
  }
  velocity(s->light, v);
  lp_drag_sphere_force(s->drag_k_light, v, f);
  power += dot3(f, v);
  if (apply)
    dBodyAddForce(s->light, f[0], f[1], f[2]);
  if (!(s->drag_c_string > 0))
    return power;
  const double len = s->geo.seg_len;
  for (int i = 0; i < s->n; i++) {
    double axis[3];
    mb_segment_axis(s, i, axis);
    if (s->node) {
      double va[3], vb[3], vm[3];
      velocity(s->node[i], va);
      velocity(s->node[i + 1], vb);
      for (int d = 0; d < 3; d++)
        vm[d] = 0.5 * (va[d] + vb[d]);
      lp_drag_cylinder_force(s->drag_c_string, len, axis, vm, f);
      power += dot3(f, vm);
      if (apply) {
        for (int e = 0; e < 2; e++) {
          dBodyID b = s->node[i + e];
          if (!(held && b == s->heavy))
            dBodyAddForce(b, 0.5 * f[0], 0.5 * f[1], 0.5 * f[2]);
        }
      }
    } else {
      velocity(s->seg[i], v);
      lp_drag_cylinder_force(s->drag_c_string, len, axis, v, f);
      power += dot3(f, v);
      if (apply)
        dBodyAddForce(s->seg[i], f[0], f[1], f[2]);
    }
  }
  return power;
}

void mb_drag_apply(mb_sim *s, double h) {
  if (!s->drag)
    return;
  s->drag_work += drag_forces(s, 1) * h;
}

double mb_drag_power(const mb_sim *s) { return s->drag ? drag_forces(s, 0) : 0; }
