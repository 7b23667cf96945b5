#include "scenario.h"

#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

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
     "preset links: K, the free string's rigid links (nodes at (j / K)^2 of the free length), 1 to 64"},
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

static int section_known(const char *section) {
  for (size_t i = 0; i < NKEYS; i++)
    if (strcmp(keys[i].section, section) == 0)
      return 1;
  return 0;
}

const char *lp_preset_name(lp_preset p) { return preset_names[p]; }
const char *lp_method_name(lp_method m) { return method_names[m]; }

int lp_preset_parse(const char *name, lp_preset *out) {
  for (int i = 0; preset_names[i]; i++) {
    if (strcmp(preset_names[i], name) == 0) {
      *out = (lp_preset)i;
      return 0;
    }
  }
  return -1;
}

static void defaults_common(lp_scenario *sc) {
  memset(sc, 0, sizeof *sc);
  sc->light_mass = 0.0039;
  sc->heavy_mass = 0.030732; /* M/m = 7.88 */
  sc->string_mass = 0.0004;
  sc->linear_density = 0.00059;
  sc->string_length = 0.67;
  sc->string_radius = 0.0005;
  sc->mu = 0.257;
  sc->mu_static = 0.257;
  sc->free_length = 0.5;
  sc->g = 9.80665;
  sc->output_dt = 0.001;
  sc->bob_density = 1700;
  sc->light_radius = 0;
  sc->heavy_radius = 0;
  sc->string_elastic = 0;
  /* Ring-spun cotton yarn: tenacity 17 cN/tex at a breaking elongation of
   * 6.4-8% (Elmogahzy and Chewning 2001; Handbook of Properties of Textile and
   * Technical Fibres, 2nd ed., 2018, table 7.3), a secant modulus of about
   * 2.4 N/tex; the string's 0.59 g/m is 590 tex: EA = 1400 N. The fibres'
   * own initial modulus (3.5-8 N/tex, Morton and Hearle) times cos^2 of a
   * 25 degree twist gives 1.7-3.9 kN; a plied string's crimp softens it at
   * the low loads here (1-3% of its ~100 N breaking load). */
  sc->axial_stiffness = 1400;
  /* A loss factor eta = 0.05 (natural cellulose fibre materials measure
   * 0.02-0.07; no measurement of a cotton string found) as a viscous
   * c = eta EA / omega at the heavy bob's spring-mass frequency at the
   * experiment's release, omega = sqrt(EA / (M h)) = 525 rad/s (M = 0.0307 kg,
   * h = 0.165 m): 0.13 N s. */
  sc->axial_damping = 0.13;
  sc->thick_wrap = 0;
  sc->bend = 0;
  sc->air_drag = 0;
  sc->air_density = 1.204;
  sc->bob_cd = 0.47;
  sc->string_cd = 1.2;
  lp_reduced_config *rc = &sc->reduced;
  rc->omega = 1.5;
  rc->rtol = 1e-8;
  rc->atol = 1e-8;
  rc->method = LP_METHOD_ARKODE_DP; /* ode45's pair: 2.8x faster than CVODE Adams here */
  rc->sw = (lp_reduced_switches){-1, -1, -1, -1, -1, -1};
  rc->wound_free_length = 1e-3;
  rc->max_steps = 500000;
  rc->links = 8; /* preset links: docs/reduced_links.md, "The default K" */
  lp_multibody_config *mb = &sc->multibody;
  mb->segments = 250;
  mb->chain = LP_MB_CHAIN_BEADS;
  mb->dt = 4e-5;
  mb->solver = LP_MB_STEP;
  mb->iterations = 100;
  mb->erp = 0.2;
  mb->cfm = 1e-9;
  mb->contact_erp = 0.2;
  mb->contact_cfm = 1e-9;
  mb->max_correcting_vel = 0.01;
  mb->surface_layer = 1e-5;
  mb->contact_margin = 1e-4;
  mb->planar = 1;
  mb->contact_point = LP_MB_CONTACT_JOINT;
  mb->spin_inertia_scale = 1.0;
  mb->rotary_inertia_scale = 10.0;
  mb->auto_substep = 1;
  mb->max_stretch = 0.002;
  mb->heavy_fixed = 0;
  mb->rod_contact = 1;
  mb->friction = LP_MB_FRICTION_LAGGED;
  mb->polygon_friction = 1;
  mb->static_speed = 1e-3;
  mb->warm_start = 0;
  mb->sor_w = 1.3;
  mb->joint_stiffness = 0;
  mb->joint_damping = 0;
}

void lp_scenario_default_script(lp_scenario *sc) {
  defaults_common(sc);
  sc->rod_radius = 0.0003;
  sc->theta0 = 1.57079632679; /* the script's literal */
  sc->t_end = 0.3;
  sc->reduced.preset = LP_PRESET_PAPER_CODE;
}

void lp_scenario_default_experiment(lp_scenario *sc) {
  defaults_common(sc);
  sc->rod_radius = 0.003;
  sc->theta0 = -M_PI / 2; /* horizontal, string over the top of the rod: wrap pi/2 */
  sc->t_end = 0.4;
  sc->reduced.preset = LP_PRESET_CORRECTED;
}

void lp_reduced_resolve(lp_reduced_config *rc) {
  lp_reduced_switches p;
  switch (rc->preset) {
  case LP_PRESET_PAPER_CODE:
    p = (lp_reduced_switches){LP_OMEGA_CONSTANT, 0, LP_GEOMETRY_PAPER, LP_FRICTION_FIXED, 0, 0};
    break;
  case LP_PRESET_PAPER:
    p = (lp_reduced_switches){LP_OMEGA_THETA_DOT, 1, LP_GEOMETRY_PAPER, LP_FRICTION_FIXED, 0, 0};
    break;
  default:
    p = (lp_reduced_switches){LP_OMEGA_THETA_DOT, 1, LP_GEOMETRY_DRAPE, LP_FRICTION_SLIP, 1, 1};
    break;
  }
  lp_reduced_switches *s = &rc->sw;
  if (s->omega_mode < 0)
    s->omega_mode = p.omega_mode;
  if (s->exact_pi < 0)
    s->exact_pi = p.exact_pi;
  if (s->wrap_geometry < 0)
    s->wrap_geometry = p.wrap_geometry;
  if (s->friction_direction < 0)
    s->friction_direction = p.friction_direction;
  if (s->sticking < 0)
    s->sticking = p.sticking;
  if (s->mu_divided_out < 0)
    s->mu_divided_out = p.mu_divided_out;
}

double lp_release_wrap(const lp_scenario *sc) { return M_PI + sc->theta0; }

double lp_release_heavy_length(const lp_scenario *sc) {
  return sc->string_length - sc->free_length - sc->rod_radius * lp_release_wrap(sc);
}

void lp_builder_init(lp_scenario_builder *b, lp_base base) {
  memset(b, 0, sizeof *b);
  if (base == LP_BASE_EXPERIMENT)
    lp_scenario_default_experiment(&b->sc);
  else
    lp_scenario_default_script(&b->sc);
}

static void describe_origin(const lp_scenario_builder *b, size_t index, char *buf, size_t n) {
  const lp_key_origin *o = &b->origin[index];
  const lp_key_def *k = &keys[index];
  if (o->from_set)
    snprintf(buf, n, "--set %s.%s (argument %d)", k->section, k->name, o->line);
  else if (o->file)
    snprintf(buf, n, "%s:%d: [%s] %s", o->file, o->line, k->section, k->name);
  else
    snprintf(buf, n, "built-in default [%s] %s", k->section, k->name);
}

static void describe_place(lp_key_origin o, const char *section, const char *name, char *buf,
                           size_t n) {
  if (o.from_set)
    snprintf(buf, n, "--set %s.%s (argument %d)", section, name, o.line);
  else
    snprintf(buf, n, "%s:%d: [%s] %s", o.file ? o.file : "?", o.line, section, name);
}

static int parse_bool(const char *v, int *out) {
  static const char *const t[] = {"1", "true", "yes", "on", NULL};
  static const char *const f[] = {"0", "false", "no", "off", NULL};
  for (int i = 0; t[i]; i++)
    if (strcasecmp(v, t[i]) == 0)
      return *out = 1, 0;
  for (int i = 0; f[i]; i++)
    if (strcasecmp(v, f[i]) == 0)
      return *out = 0, 0;
  return -1;
}

int lp_builder_set_value(lp_scenario_builder *b, const char *section, const char *name,
                         const char *value, lp_key_origin origin, lp_error *err) {
  char where[700];
  describe_place(origin, section, name, where, sizeof where);
  size_t index;
  const lp_key_def *k = lp_key_find(section, name, &index);
  if (!k) {
    if (!section_known(section))
      return lp_fail(err, LP_BAD_INPUT, "%s: unknown section [%s]", where, section);
    return lp_fail(err, LP_BAD_INPUT, "%s: unknown key '%s' in section [%s]", where, name, section);
  }
  char *field = (char *)&b->sc + k->offset;
  while (*value == ' ' || *value == '\t')
    value++;
  if (*value == '\0')
    return lp_fail(err, LP_BAD_INPUT, "%s: empty value", where);
  switch (k->type) {
  case LP_KEY_DOUBLE: {
    char *end;
    double v = strtod(value, &end);
    while (*end == ' ' || *end == '\t')
      end++;
    if (end == value || *end != '\0')
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not a number", where, value);
    if (!isfinite(v))
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not a finite number", where, value);
    memcpy(field, &v, sizeof v);
    break;
  }
  case LP_KEY_INT:
  case LP_KEY_LONG: {
    char *end;
    long long v = strtoll(value, &end, 10);
    while (*end == ' ' || *end == '\t')
      end++;
    if (end == value || *end != '\0')
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not an integer", where, value);
    if (k->type == LP_KEY_INT) {
      if (v < -1000000000LL || v > 1000000000LL)
        return lp_fail(err, LP_BAD_INPUT, "%s: %s is out of range", where, value);
      int iv = (int)v;
      memcpy(field, &iv, sizeof iv);
    } else {
      long lv = (long)v;
      memcpy(field, &lv, sizeof lv);
    }
    break;
  }
  case LP_KEY_BOOL: {
    int v;
    if (parse_bool(value, &v) != 0)
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not a boolean (true/false)", where, value);
    memcpy(field, &v, sizeof v);
    break;
  }
  case LP_KEY_ENUM: {
    int found = -1;
    for (int i = 0; k->choices[i]; i++)
      if (strcmp(k->choices[i], value) == 0)
        found = i;
    if (found < 0) {
      char list[256] = "";
      for (int i = 0; k->choices[i]; i++) {
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, k->choices[i], sizeof list - strlen(list) - 1);
      }
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not one of: %s", where, value, list);
    }
    memcpy(field, &found, sizeof found);
    break;
  }
  }
  b->origin[index] = origin;
  return LP_OK;
}

/* inih calls the reader once per line, so counting calls gives the line of the
 * key being handled without rebuilding inih with INI_HANDLER_LINENO. */
typedef struct file_reader {
  FILE *fp;
  int line;
  lp_scenario_builder *b;
  lp_error *err;
  const char *path;
} file_reader;

static char *read_line(char *str, int num, void *stream) {
  file_reader *r = stream;
  char *s = fgets(str, num, r->fp);
  if (s)
    r->line++;
  return s;
}

static int on_ini_key(void *user, const char *section, const char *name, const char *value) {
  file_reader *r = user;
  if (r->err->code != LP_OK)
    return 1; /* keep the first error only */
  lp_key_origin o = {r->b->file, r->line, 0};
  if (name == NULL) /* a section start with no keys yet (INI_CALL_HANDLER_ON_NEW_SECTION) */
    return 1;
  return lp_builder_set_value(r->b, section, name, value, o, r->err) == LP_OK;
}

int lp_builder_load_file(lp_scenario_builder *b, const char *path, lp_error *err) {
  FILE *fp = fopen(path, "r");
  if (!fp)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot read scenario file", path);
  snprintf(b->file, sizeof b->file, "%s", path);
  file_reader r = {fp, 0, b, err, path};
  int rc = ini_parse_stream(read_line, &r, on_ini_key, &r);
  fclose(fp);
  if (err->code != LP_OK)
    return err->code;
  if (rc > 0)
    return lp_fail(err, LP_BAD_INPUT, "%s:%d: malformed line (expected [section] or key = value)",
                   path, rc);
  if (rc < 0)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot parse scenario file", path);
  return LP_OK;
}

int lp_builder_set(lp_scenario_builder *b, const char *assignment, int position, lp_error *err) {
  char buf[512];
  if (strlen(assignment) >= sizeof buf)
    return lp_fail(err, LP_BAD_INPUT, "--set (argument %d): assignment too long", position);
  strcpy(buf, assignment);
  char *eq = strchr(buf, '=');
  char *dot = strchr(buf, '.');
  if (!eq || !dot || dot > eq || dot == buf || dot + 1 == eq)
    return lp_fail(err, LP_BAD_INPUT, "--set '%s' (argument %d): expected section.key=value",
                   assignment, position);
  *eq = '\0';
  *dot = '\0';
  lp_key_origin o = {NULL, position, 1};
  return lp_builder_set_value(b, buf, dot + 1, eq + 1, o, err);
}

/* Physical rules. Each names the key whose value is out of range. */
typedef struct checker {
  lp_scenario_builder *b;
  lp_error *err;
} checker;

static int reject(checker *c, const char *section, const char *name, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int reject(checker *c, const char *section, const char *name, const char *fmt, ...) {
  size_t index = 0;
  lp_key_find(section, name, &index);
  char where[700], why[512];
  describe_origin(c->b, index, where, sizeof where);
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(why, sizeof why, fmt, ap);
  va_end(ap);
  return lp_fail(c->err, LP_BAD_INPUT, "%s: %s", where, why);
}

/* 1 if the key was given (file or --set), not left at its default. */
static int key_given(const checker *c, const char *section, const char *name) {
  size_t index = 0;
  if (!lp_key_find(section, name, &index))
    return 0;
  const lp_key_origin *o = &c->b->origin[index];
  return o->from_set || o->file != NULL;
}

int lp_builder_finish(lp_scenario_builder *b, lp_scenario *out, lp_error *err) {
  lp_scenario *sc = &b->sc;
  checker c = {b, err};
  lp_reduced_resolve(&sc->reduced);
  const lp_reduced_config *rc = &sc->reduced;
  const lp_multibody_config *mb = &sc->multibody;
#define RULE(cond, sec, key, ...)                                                                  \
  do {                                                                                             \
    if (!(cond))                                                                                   \
      return reject(&c, sec, key, __VA_ARGS__);                                                    \
  } while (0)
  /* The massive preset's string carries itself: a bob may be absent (m = 0 is
   * a looping string with no light bob, M = 0 a bare rope). */
  const int massive = rc->preset == LP_PRESET_MASSIVE || rc->preset == LP_PRESET_LINKS;
  RULE(sc->light_mass > 0 || (massive && sc->light_mass == 0), "bobs", "m",
       "light bob mass must be %s 0 kg (got %g)%s", massive ? ">=" : ">", sc->light_mass,
       sc->light_mass == 0 ? "; m = 0, a string with no light bob, needs reduced.preset = massive"
                           : "");
  RULE(sc->heavy_mass > 0 || (massive && sc->heavy_mass == 0), "bobs", "M",
       "heavy bob mass must be %s 0 kg (got %g)%s", massive ? ">=" : ">", sc->heavy_mass,
       sc->heavy_mass == 0 ? "; M = 0, a rope with no heavy bob, needs reduced.preset = massive"
                           : "");
  RULE(sc->string_mass >= 0, "string", "mass", "string mass must be >= 0 kg (got %g)",
       sc->string_mass);
  RULE(sc->linear_density >= 0, "string", "linear_density",
       "linear density must be >= 0 kg/m (got %g)", sc->linear_density);
  RULE(sc->light_mass > 0 || sc->string_mass > 0 || sc->linear_density > 0, "string", "mass",
       "with bobs.m = 0 the string is the whole light side: string.mass (or linear_density) "
       "must be > 0");
  RULE(sc->string_length > 0, "string", "length", "string length must be > 0 m (got %g)",
       sc->string_length);
  RULE(sc->string_radius > 0, "string", "radius", "string radius must be > 0 m (got %g)",
       sc->string_radius);
  RULE(sc->rod_radius > 0, "rod", "radius", "rod radius must be > 0 m (got %g)", sc->rod_radius);
  RULE(sc->mu >= 0, "rod", "mu", "friction coefficient must be >= 0 (got %g)", sc->mu);
  RULE(sc->mu_static >= 0, "rod", "mu_static", "static friction coefficient must be >= 0 (got %g)",
       sc->mu_static);
  RULE(sc->free_length > 0, "release", "free_length", "free length must be > 0 m (got %g)",
       sc->free_length);
  RULE(sc->free_length <= sc->string_length, "release", "free_length",
       "free length %g m is longer than the string (%g m)", sc->free_length, sc->string_length);
  if (lp_release_wrap(sc) >= 0)
    RULE(lp_release_heavy_length(sc) >= 0, "release", "free_length",
         "free length %g m plus the wrapped %g m exceeds the string length %g m", sc->free_length,
         sc->rod_radius * lp_release_wrap(sc), sc->string_length);
  RULE(sc->t_end > 0, "run", "t_end", "t_end must be > 0 s (got %g)", sc->t_end);
  RULE(sc->output_dt > 0, "run", "output_dt", "output_dt must be > 0 s (got %g)", sc->output_dt);
  RULE(sc->output_dt <= sc->t_end, "run", "output_dt", "output_dt %g s is larger than t_end %g s",
       sc->output_dt, sc->t_end);
  RULE(sc->t_end / sc->output_dt <= 1e7, "run", "output_dt",
       "output_dt %g s gives more than 1e7 output rows over t_end %g s", sc->output_dt, sc->t_end);
  RULE(sc->g >= 0, "run", "g", "g must be >= 0 m/s^2 (got %g)", sc->g);
  RULE(rc->rtol > 0 && rc->rtol < 1, "reduced", "rtol", "rtol must be in (0, 1) (got %g)",
       rc->rtol);
  RULE(rc->atol > 0, "reduced", "atol", "atol must be > 0 (got %g)", rc->atol);
  RULE(rc->wound_free_length >= 0 && rc->wound_free_length < sc->free_length, "reduced",
       "wound_free_length", "wound_free_length must be in [0, free_length) (got %g)",
       rc->wound_free_length);
  RULE(rc->max_steps >= 1, "reduced", "max_steps", "max_steps must be >= 1 (got %ld)",
       rc->max_steps);
  RULE(rc->links >= 1 && rc->links <= 64, "reduced", "links",
       "links must be an integer from 1 to 64 (got %d)", rc->links);
  RULE(rc->preset == LP_PRESET_LINKS || !key_given(&c, "reduced", "links"), "reduced", "links",
       "reduced.links is the links preset's; set reduced.preset = links (the preset is %s)",
       lp_preset_name(rc->preset));
  RULE(b->for_multibody || rc->preset != LP_PRESET_LINKS || !sc->thick_wrap, "string", "thick_wrap",
       "the links preset has no thick wrap (one layer of radius rod.radius)");
  RULE(b->for_multibody || rc->preset != LP_PRESET_LINKS || !sc->air_drag, "air", "drag",
       "the links preset has no air drag (the chain has it: lp multibody)");
  /* (the reduced model's rule: the chain has its own geometry) */
  RULE(b->for_multibody || !sc->thick_wrap || rc->sw.wrap_geometry == LP_GEOMETRY_DRAPE, "string",
       "thick_wrap",
       "thick_wrap needs reduced.wrap_geometry = drape (the printed geometry has no wrap to "
       "thicken; preset corrected has the drape)");
  if (rc->sw.wrap_geometry == LP_GEOMETRY_DRAPE)
    RULE(lp_release_wrap(sc) >= 0, "release", "theta0",
         "theta0 %g rad < -pi puts the light bob past the heavy side: the drape has no wrap",
         sc->theta0);
  RULE(mb->segments >= 2, "multibody", "segments", "segments must be >= 2 (got %d)", mb->segments);
  RULE(mb->segments <= 100000, "multibody", "segments", "segments must be <= 100000 (got %d)",
       mb->segments);
  /* A clash of two keys names the one that was given (the chain when both). */
  const char *chain_clash = key_given(&c, "multibody", "chain") ? "chain" : NULL;
  RULE(mb->chain != LP_MB_CHAIN_BEADS || mb->contact_point == LP_MB_CONTACT_JOINT, "multibody",
       chain_clash ? chain_clash : "contact_point",
       "chain = beads needs contact_point = joint (a bead chain touches the rod at its joints; "
       "set chain = capsules for the other contact points)");
  RULE(mb->chain != LP_MB_CHAIN_BEADS || mb->planar, "multibody",
       chain_clash ? chain_clash : "planar",
       "chain = beads needs planar = true (the 3D mode's segment self-contact needs chain = "
       "capsules)");
  /* The capsule chain's bobs are bodies of their own; the bead chain's end
   * beads carry half a segment's mass besides the bob's. */
  RULE(!b->for_multibody || mb->chain == LP_MB_CHAIN_BEADS || sc->light_mass > 0, "bobs", "m",
       "bobs.m = 0 needs multibody.chain = beads (the capsule chain's light bob is a body of "
       "its own)");
  RULE(!b->for_multibody || mb->chain == LP_MB_CHAIN_BEADS || sc->heavy_mass > 0, "bobs", "M",
       "bobs.M = 0 needs multibody.chain = beads (the capsule chain's heavy bob is a body of "
       "its own)");
  RULE(mb->dt > 0, "multibody", "dt", "dt must be > 0 s (got %g)", mb->dt);
  RULE(!b->for_multibody || mb->dt <= sc->output_dt, "multibody", "dt",
       "dt %g s is larger than output_dt %g s", mb->dt, sc->output_dt);
  RULE(mb->iterations >= 1, "multibody", "iterations", "iterations must be >= 1 (got %d)",
       mb->iterations);
  RULE(mb->erp > 0 && mb->erp <= 1, "multibody", "erp", "erp must be in (0, 1] (got %g)", mb->erp);
  RULE(mb->cfm >= 0, "multibody", "cfm", "cfm must be >= 0 (got %g)", mb->cfm);
  RULE(mb->contact_erp > 0 && mb->contact_erp <= 1, "multibody", "contact_erp",
       "contact_erp must be in (0, 1] (got %g)", mb->contact_erp);
  RULE(mb->contact_cfm >= 0, "multibody", "contact_cfm", "contact_cfm must be >= 0 (got %g)",
       mb->contact_cfm);
  RULE(mb->max_correcting_vel > 0, "multibody", "max_correcting_vel",
       "max_correcting_vel must be > 0 m/s (got %g)", mb->max_correcting_vel);
  RULE(mb->surface_layer >= 0, "multibody", "surface_layer",
       "surface_layer must be >= 0 m (got %g)", mb->surface_layer);
  RULE(mb->contact_margin >= 0, "multibody", "contact_margin",
       "contact_margin must be >= 0 m (got %g)", mb->contact_margin);
  RULE(mb->spin_inertia_scale > 0, "multibody", "spin_inertia_scale",
       "spin_inertia_scale must be > 0 (got %g)", mb->spin_inertia_scale);
  RULE(mb->rotary_inertia_scale > 0, "multibody", "rotary_inertia_scale",
       "rotary_inertia_scale must be > 0 (got %g)", mb->rotary_inertia_scale);
  RULE(mb->max_stretch > 0, "multibody", "max_stretch", "max_stretch must be > 0 (got %g)",
       mb->max_stretch);
  RULE(mb->static_speed >= 0, "multibody", "static_speed", "static_speed must be >= 0 m/s (got %g)",
       mb->static_speed);
  RULE(mb->sor_w > 0 && mb->sor_w < 2, "multibody", "sor_w", "sor_w must be in (0, 2) (got %g)",
       mb->sor_w);
  RULE(mb->joint_stiffness >= 0, "multibody", "joint_stiffness",
       "joint_stiffness must be >= 0 N (got %g)", mb->joint_stiffness);
  RULE(mb->joint_damping >= 0, "multibody", "joint_damping",
       "joint_damping must be >= 0 N s (got %g)", mb->joint_damping);
  RULE(sc->bob_density > 0, "bobs", "density", "bob density must be > 0 kg/m^3 (got %g)",
       sc->bob_density);
  RULE(sc->light_radius >= 0, "bobs", "light_radius", "light_radius must be >= 0 m (got %g)",
       sc->light_radius);
  RULE(sc->heavy_radius >= 0, "bobs", "heavy_radius", "heavy_radius must be >= 0 m (got %g)",
       sc->heavy_radius);
  RULE(sc->air_density >= 0, "air", "density", "air density must be >= 0 kg/m^3 (got %g)",
       sc->air_density);
  RULE(sc->bob_cd >= 0, "air", "bob_cd", "bob_cd must be >= 0 (got %g)", sc->bob_cd);
  RULE(sc->string_cd >= 0, "air", "string_cd", "string_cd must be >= 0 (got %g)", sc->string_cd);
  RULE(sc->axial_stiffness > 0, "string", "axial_stiffness",
       "axial_stiffness must be > 0 N (got %g)", sc->axial_stiffness);
  RULE(sc->axial_damping >= 0, "string", "axial_damping", "axial_damping must be >= 0 N s (got %g)",
       sc->axial_damping);
  /* string.elastic sets the joints' softness that joint_stiffness and
   * joint_damping set by hand: one of the two, not both. */
  if (sc->string_elastic) {
    RULE(!key_given(&c, "multibody", "joint_stiffness"), "multibody", "joint_stiffness",
         "clashes with string.elastic = true, which sets the joints' stiffness from "
         "string.axial_stiffness (give one of the two)");
    RULE(!key_given(&c, "multibody", "joint_damping"), "multibody", "joint_damping",
         "clashes with string.elastic = true, which sets the joints' damping from "
         "string.axial_damping (give one of the two)");
  }
  RULE(sc->bend >= 0, "release", "bend", "bend must be >= 0 m (got %g)", sc->bend);
  RULE(sc->bend < 0.5 * sc->free_length, "release", "bend",
       "bend %g m must be below half the free length %g m (a semicircle)", sc->bend,
       sc->free_length);
  if (sc->thick_wrap) {
    RULE(mb->planar, "string", "thick_wrap",
         "thick_wrap needs multibody.planar = true (in 3D the turns lie side by side along the "
         "rod)");
    RULE(mb->contact_point == LP_MB_CONTACT_JOINT, "string", "thick_wrap",
         "thick_wrap needs multibody.contact_point = joint (the layers are the joints' radii)");
  }
#undef RULE
  *out = *sc;
  return LP_OK;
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
