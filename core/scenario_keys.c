/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The scenario's keys: one table gives every key's section, name, type,
 * place in lp_scenario and one-line doc, and everything that reads, writes or
 * lists keys (the INI loader, --set, lp keys, the fits) goes through it. */
#include "scenario.h"

#include <stdio.h>
#include <string.h>

static const char *const preset_names[] = {"paper-code", "paper", "corrected",
                                           "massive",    "links", NULL};
static const char *const method_names[] = {"cvode", "cvode-bdf", "arkode-dp", NULL};
static const char *const omega_names[] = {"constant", "theta_dot", NULL};
static const char *const geometry_names[] = {"paper", "drape", NULL};
static const char *const friction_names[] = {"fixed", "slip", NULL};
static const char *const solver_names[] = {"quick", "step", NULL};
static const char *const mb_friction_names[] = {"lagged", "approx1", NULL};
static const char *const mb_contact_names[] = {"surface", "axis", "joint", NULL};
static const char *const mb_chain_names[] = {"capsules", "beads", NULL};

#define OFF(field) offsetof(lp_scenario, field)

static const lp_key_def keys[] = {
    {"bobs", "m", LP_KEY_DOUBLE, OFF(light_mass), NULL, "light bob mass, kg"},
    {"bobs", "M", LP_KEY_DOUBLE, OFF(heavy_mass), NULL, "heavy bob mass, kg"},
    {"bobs", "density", LP_KEY_DOUBLE, OFF(bob_density), NULL,
     "kg/m^3, sets a bob's radius from its mass where its radius is 0 (air drag); 1700: "
     "modelling clay"},
    {"bobs", "light_radius", LP_KEY_DOUBLE, OFF(light_radius), NULL,
     "m, light bob radius for air drag; 0: (3 m / (4 pi density))^(1/3)"},
    {"bobs", "heavy_radius", LP_KEY_DOUBLE, OFF(heavy_radius), NULL,
     "m, heavy bob radius for air drag; 0: from bobs.density"},
    {"string", "mass", LP_KEY_DOUBLE, OFF(string_mass), NULL, "total string mass Ms, kg"},
    {"string", "linear_density", LP_KEY_DOUBLE, OFF(linear_density), NULL,
     "lambda, kg/m (report eq. 21; the multibody chain uses mass)"},
    {"string", "length", LP_KEY_DOUBLE, OFF(string_length), NULL, "total length, m"},
    {"string", "radius", LP_KEY_DOUBLE, OFF(string_radius), NULL, "thickness radius, m"},
    {"string", "elastic", LP_KEY_BOOL, OFF(string_elastic), NULL,
     "switch: the string stretches, T = EA e + c de/dt (multibody, through the joints' ERP/CFM)"},
    {"string", "axial_stiffness", LP_KEY_DOUBLE, OFF(axial_stiffness), NULL,
     "EA, N (string.elastic): ring-spun cotton yarn's 17 cN/tex at 7% elongation at break "
     "(Elmogahzy and Chewning 2001) = 2.4 N/tex, times the string's 590 tex"},
    {"string", "axial_damping", LP_KEY_DOUBLE, OFF(axial_damping), NULL,
     "N s, axial force per unit strain rate (string.elastic): an assumed loss factor 0.05 "
     "(cellulose-fibre materials: 0.02-0.07) times EA / omega, omega = sqrt(EA / (M h)) = 525 "
     "rad/s at the experiment's release"},
    {"string", "thick_wrap", LP_KEY_BOOL, OFF(thick_wrap), NULL,
     "switch: a wrapped point at cumulative wrap phi lies at r_rod + r_string (2 "
     "floor(phi / 2 pi) + 1)"},
    {"rod", "radius", LP_KEY_DOUBLE, OFF(rod_radius), NULL, "rod radius r_r, m"},
    {"rod", "mu", LP_KEY_DOUBLE, OFF(mu), NULL, "kinetic friction coefficient"},
    {"rod", "mu_static", LP_KEY_DOUBLE, OFF(mu_static), NULL, "static friction coefficient"},
    {"release", "free_length", LP_KEY_DOUBLE, OFF(free_length), NULL,
     "L, rod to light bob at release, m"},
    {"release", "theta0", LP_KEY_DOUBLE, OFF(theta0), NULL,
     "rad, from -y anticlockwise; wrap = pi + theta0"},
    {"release", "theta_dot0", LP_KEY_DOUBLE, OFF(theta_dot0), NULL, "rad/s"},
    {"release", "y0", LP_KEY_DOUBLE, OFF(y0), NULL, "heavy bob coordinate at release, m"},
    {"release", "y_dot0", LP_KEY_DOUBLE, OFF(y_dot0), NULL, "heavy bob velocity at release, m/s"},
    {"release", "bend", LP_KEY_DOUBLE, OFF(bend), NULL,
     "m, the free string's bow at release (report Fig. 19): sagitta of a circular arc below the "
     "line from the rod to the light bob, the bob where the hand held it; 0: straight"},
    {"run", "t_end", LP_KEY_DOUBLE, OFF(t_end), NULL, "simulated time, s"},
    {"run", "output_dt", LP_KEY_DOUBLE, OFF(output_dt), NULL, "output interval, s"},
    {"run", "g", LP_KEY_DOUBLE, OFF(g), NULL, "gravity, m/s^2"},
    {"run", "stop_at_arrest", LP_KEY_BOOL, OFF(stop_at_arrest), NULL,
     "end the run when the heavy bob first comes to rest (drop tables need no more)"},
    {"air", "drag", LP_KEY_BOOL, OFF(air_drag), NULL,
     "switch: quadratic air drag on both bobs and the string (multibody)"},
    {"air", "density", LP_KEY_DOUBLE, OFF(air_density), NULL,
     "kg/m^3, 1.204: dry air at 20 C and 101.325 kPa"},
    {"air", "bob_cd", LP_KEY_DOUBLE, OFF(bob_cd), NULL,
     "drag coefficient of a bob, 0.47: a sphere at Re 1e3-2e5"},
    {"air", "string_cd", LP_KEY_DOUBLE, OFF(string_cd), NULL,
     "drag coefficient of the string per unit length on the normal velocity, diameter 2 "
     "string.radius; 1.2: a cylinder in cross-flow at Re 1e2-1e4"},
    {"reduced", "preset", LP_KEY_ENUM, OFF(reduced.preset), preset_names,
     "paper-code | paper | corrected | massive | links"},
    {"reduced", "omega", LP_KEY_DOUBLE, OFF(reduced.omega), NULL,
     "rad/s, constant omega of the script (omega_mode = constant)"},
    {"reduced", "rtol", LP_KEY_DOUBLE, OFF(reduced.rtol), NULL, "relative tolerance"},
    {"reduced", "atol", LP_KEY_DOUBLE, OFF(reduced.atol), NULL, "absolute tolerance"},
    {"reduced", "method", LP_KEY_ENUM, OFF(reduced.method), method_names,
     "cvode (Adams) | cvode-bdf | arkode-dp (Dormand-Prince 5(4), ode45's pair)"},
    {"reduced", "omega_mode", LP_KEY_ENUM, OFF(reduced.sw.omega_mode), omega_names,
     "switch: omega in eq. 21 is the constant omega or theta_dot"},
    {"reduced", "exact_pi", LP_KEY_BOOL, OFF(reduced.sw.exact_pi), NULL,
     "switch: pi in l (false: the script's 3.14159)"},
    {"reduced", "wrap_geometry", LP_KEY_ENUM, OFF(reduced.sw.wrap_geometry), geometry_names,
     "switch: paper (l = L + y - r(pi + theta)) | drape (l = L at release)"},
    {"reduced", "friction_direction", LP_KEY_ENUM, OFF(reduced.sw.friction_direction),
     friction_names, "switch: fixed (always e^{+mu sigma}) | slip (follows the slip)"},
    {"reduced", "sticking", LP_KEY_BOOL, OFF(reduced.sw.sticking), NULL,
     "switch: the heavy bob sticks when the static capstan holds it"},
    {"reduced", "mu_divided_out", LP_KEY_BOOL, OFF(reduced.sw.mu_divided_out), NULL,
     "switch: eq. 21 with mu divided out (finite at mu = 0)"},
    {"reduced", "wound_free_length", LP_KEY_DOUBLE, OFF(reduced.wound_free_length), NULL,
     "m, free length at which the light bob counts as wound onto the rod"},
    {"reduced", "heavy_fixed", LP_KEY_BOOL, OFF(reduced.heavy_fixed), NULL,
     "hold the heavy bob still (pendulum checks)"},
    {"reduced", "max_steps", LP_KEY_LONG, OFF(reduced.max_steps), NULL,
     "integrator step budget per output interval"},
    {"reduced", "links", LP_KEY_INT, OFF(reduced.links), NULL,
     "preset links: K, the free string's rigid links (nodes at (j / K)^2 of the free length), 1 "
     "to 64; 0: by the string's mass against the heavy bob's, 1 where Ms / M < 0.04 (the bend "
     "moves the drop by under 0.4% there), else 8"},
    {"reduced", "links_atol", LP_KEY_DOUBLE, OFF(reduced.links_atol), NULL,
     "preset links: absolute tolerance of the links' angles (rad) and rates (rad/s), in place of "
     "atol, which keeps the heavy bob's y and y_dot; 0: atol"},
    {"multibody", "segments", LP_KEY_INT, OFF(multibody.segments), NULL, "capsules in the string"},
    {"multibody", "chain", LP_KEY_ENUM, OFF(multibody.chain), mb_chain_names,
     "capsules (capsule bodies, ball joints) | beads (their mass at the joints, double-ball "
     "links)"},
    {"multibody", "dt", LP_KEY_DOUBLE, OFF(multibody.dt), NULL, "fixed step, s"},
    {"multibody", "solver", LP_KEY_ENUM, OFF(multibody.solver), solver_names,
     "quick (dWorldQuickStep) | step (dWorldStep)"},
    {"multibody", "iterations", LP_KEY_INT, OFF(multibody.iterations), NULL,
     "QuickStep iterations"},
    {"multibody", "erp", LP_KEY_DOUBLE, OFF(multibody.erp), NULL, "joint error reduction"},
    {"multibody", "cfm", LP_KEY_DOUBLE, OFF(multibody.cfm), NULL, "joint constraint force mixing"},
    {"multibody", "contact_erp", LP_KEY_DOUBLE, OFF(multibody.contact_erp), NULL,
     "contact error reduction"},
    {"multibody", "contact_cfm", LP_KEY_DOUBLE, OFF(multibody.contact_cfm), NULL,
     "contact constraint force mixing"},
    {"multibody", "max_correcting_vel", LP_KEY_DOUBLE, OFF(multibody.max_correcting_vel), NULL,
     "contact correcting velocity cap, m/s"},
    {"multibody", "surface_layer", LP_KEY_DOUBLE, OFF(multibody.surface_layer), NULL,
     "allowed contact penetration, m"},
    {"multibody", "contact_margin", LP_KEY_DOUBLE, OFF(multibody.contact_margin), NULL,
     "m: joint contacts are made (speculatively) within this gap of the rod"},
    {"multibody", "planar", LP_KEY_BOOL, OFF(multibody.planar), NULL,
     "keep the string in the x-y plane (wraps lie on each other)"},
    {"multibody", "contact_point", LP_KEY_ENUM, OFF(multibody.contact_point), mb_contact_names,
     "surface (ODE's capsule contact) | axis (moved onto the segment axis) | joint (end caps)"},
    {"multibody", "spin_inertia_scale", LP_KEY_DOUBLE, OFF(multibody.spin_inertia_scale), NULL,
     "factor on the segments' rotational inertia (chain = capsules)"},
    {"multibody", "rotary_inertia_scale", LP_KEY_DOUBLE, OFF(multibody.rotary_inertia_scale), NULL,
     "factor on the segments' inertia about their centre (bending; chain = capsules)"},
    {"multibody", "auto_substep", LP_KEY_BOOL, OFF(multibody.auto_substep), NULL,
     "split a step into substeps where the tension puts dt past the zig-zag limit"},
    {"multibody", "max_stretch", LP_KEY_DOUBLE, OFF(multibody.max_stretch), NULL,
     "fail when the joint gaps exceed this fraction of the string length"},
    {"multibody", "heavy_fixed", LP_KEY_BOOL, OFF(multibody.heavy_fixed), NULL,
     "hold the heavy bob still (pendulum checks)"},
    {"multibody", "rod_contact", LP_KEY_BOOL, OFF(multibody.rod_contact), NULL,
     "collide the string with the rod"},
    {"multibody", "friction", LP_KEY_ENUM, OFF(multibody.friction), mb_friction_names,
     "lagged (bound mu x previous step's normal force) | approx1 (dContactApprox1)"},
    {"multibody", "polygon_friction", LP_KEY_BOOL, OFF(multibody.polygon_friction), NULL,
     "joint contacts: mu corrected so each corner passes e^{mu angle} (exact capstan)"},
    {"multibody", "static_speed", LP_KEY_DOUBLE, OFF(multibody.static_speed), NULL,
     "m/s: a contact slipping slower than this last step uses mu_static"},
    {"multibody", "warm_start", LP_KEY_BOOL, OFF(multibody.warm_start), NULL,
     "apply each joint's and contact's previous force before solving (QuickStep)"},
    {"multibody", "sor_w", LP_KEY_DOUBLE, OFF(multibody.sor_w), NULL,
     "QuickStep successive over-relaxation factor"},
    {"multibody", "joint_stiffness", LP_KEY_DOUBLE, OFF(multibody.joint_stiffness), NULL,
     "N: string axial stiffness EA setting joint ERP/CFM (0: erp and cfm keys)"},
    {"multibody", "joint_damping", LP_KEY_DOUBLE, OFF(multibody.joint_damping), NULL,
     "N s: string axial damping, with joint_stiffness"},
};

#define NKEYS (sizeof keys / sizeof keys[0])
_Static_assert(NKEYS <= LP_MAX_KEYS, "raise LP_MAX_KEYS");

size_t lp_key_count(void) { return NKEYS; }
const lp_key_def *lp_key_at(size_t i) { return i < NKEYS ? &keys[i] : NULL; }

const lp_key_def *lp_key_find(const char *section, const char *name, size_t *index) {
  for (size_t i = 0; i < NKEYS; i++) {
    if (strcmp(keys[i].section, section) == 0 && strcmp(keys[i].name, name) == 0) {
      if (index)
        *index = i;
      return &keys[i];
    }
  }
  return NULL;
}

int lp_key_section_known(const char *section) {
  for (size_t i = 0; i < NKEYS; i++)
    if (strcmp(keys[i].section, section) == 0)
      return 1;
  return 0;
}

const char *lp_preset_name(lp_preset p) { return preset_names[p]; }
const char *lp_method_name(lp_method m) { return method_names[m]; }

const char *lp_key_owner_preset(const char *section, const char *name) {
  static const char *const links_keys[] = {"links", "links_atol"};
  if (strcmp(section, "reduced") == 0)
    for (size_t i = 0; i < sizeof links_keys / sizeof links_keys[0]; i++)
      if (strcmp(name, links_keys[i]) == 0)
        return "links";
  return NULL;
}

int lp_preset_parse(const char *name, lp_preset *out) {
  for (int i = 0; preset_names[i]; i++) {
    if (strcmp(preset_names[i], name) == 0) {
      *out = (lp_preset)i;
      return 0;
    }
  }
  return -1;
}

void lp_key_format(const lp_scenario *sc, const lp_key_def *k, char *buf, size_t n) {
  const char *field = (const char *)sc + k->offset;
  switch (k->type) {
  case LP_KEY_DOUBLE: {
    double v;
    memcpy(&v, field, sizeof v);
    snprintf(buf, n, "%.12g", v);
    break;
  }
  case LP_KEY_INT: {
    int v;
    memcpy(&v, field, sizeof v);
    snprintf(buf, n, "%d", v);
    break;
  }
  case LP_KEY_LONG: {
    long v;
    memcpy(&v, field, sizeof v);
    snprintf(buf, n, "%ld", v);
    break;
  }
  case LP_KEY_BOOL: {
    int v;
    memcpy(&v, field, sizeof v);
    snprintf(buf, n, "%s", v < 0 ? "(preset)" : v ? "true" : "false");
    break;
  }
  case LP_KEY_ENUM: {
    int v;
    memcpy(&v, field, sizeof v);
    snprintf(buf, n, "%s", v < 0 ? "(preset)" : k->choices[v]);
    break;
  }
  }
}

double lp_key_get_number(const lp_scenario *sc, const lp_key_def *k) {
  const char *field = (const char *)sc + k->offset;
  switch (k->type) {
  case LP_KEY_DOUBLE: {
    double v;
    memcpy(&v, field, sizeof v);
    return v;
  }
  case LP_KEY_LONG: {
    long v;
    memcpy(&v, field, sizeof v);
    return (double)v;
  }
  default: {
    int v;
    memcpy(&v, field, sizeof v);
    return v;
  }
  }
}

void lp_key_set_number(lp_scenario *sc, const lp_key_def *k, double v) {
  if (k->type == LP_KEY_DOUBLE)
    memcpy((char *)sc + k->offset, &v, sizeof v);
}
