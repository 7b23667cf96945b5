/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The scenario: everything a run needs to know, fixed before the run starts and
 * never changed by it (the model, in MuJoCo's sense). SI units throughout:
 * kg, m, s, rad, N. Angles follow the report: theta is the light bob's string
 * angle from the -y axis, anticlockwise positive; the wrap angle of the string
 * on the rod is sigma = pi + theta (report eq. 20). */
#ifndef LP_SCENARIO_H
#define LP_SCENARIO_H

#include <stddef.h>

#include "lp_error.h"

typedef enum {
  LP_PRESET_PAPER_CODE,
  LP_PRESET_PAPER,
  LP_PRESET_CORRECTED,
  LP_PRESET_MASSIVE, /* corrected with the string's own mass carried through */
  LP_PRESET_LINKS    /* massive with the free string a chain of reduced.links rigid links */
} lp_preset;

typedef enum { LP_METHOD_CVODE, LP_METHOD_CVODE_BDF, LP_METHOD_ARKODE_DP } lp_method;

typedef enum { LP_OMEGA_CONSTANT, LP_OMEGA_THETA_DOT } lp_omega_mode;
typedef enum { LP_GEOMETRY_PAPER, LP_GEOMETRY_DRAPE } lp_wrap_geometry;
typedef enum { LP_FRICTION_FIXED, LP_FRICTION_SLIP } lp_friction_direction;

/* Assumption switches of the reduced model. Each is -1 until resolved: the
 * preset supplies every switch the user did not set (lp_reduced_resolve). */
typedef struct lp_reduced_switches {
  int omega_mode;         /* lp_omega_mode: constant omega in eq. 21, or theta_dot */
  int exact_pi;           /* 0: the script's 3.14159 in l; 1: pi */
  int wrap_geometry;      /* lp_wrap_geometry: l = L + y - r(pi+theta), or from the release drape */
  int friction_direction; /* lp_friction_direction: always e^{+mu sigma}, or following the slip */
  int sticking;           /* 1: the heavy bob sticks when the static capstan holds it */
  int mu_divided_out;     /* 1: eq. 21 with mu divided out, finite at mu = 0 */
} lp_reduced_switches;

typedef struct lp_reduced_config {
  lp_preset preset;
  lp_reduced_switches sw;
  double omega;      /* rad/s, the script's constant in eq. 21 */
  double rtol, atol; /* integrator tolerances */
  lp_method method;
  double wound_free_length; /* m: free length at which the light bob counts as wound on */
  int heavy_fixed;          /* 1: the heavy bob is held (pendulum checks) */
  long max_steps;           /* integrator step budget per output interval */
  int links;                /* preset links: K, the rigid links of the free string; 0: by Ms / M */
  double links_atol;        /* preset links: absolute tolerance of the links' angles and rates */
} lp_reduced_config;

typedef enum { LP_MB_QUICKSTEP, LP_MB_STEP } lp_mb_solver;
/* How a contact's friction bound is set: mu times the previous step's normal
 * force of that contact (lagged), or ODE's dContactApprox1. */
typedef enum { LP_MB_FRICTION_LAGGED, LP_MB_FRICTION_APPROX1 } lp_mb_friction;
/* Where the rod touches the string: ODE's capsule contact point on the
 * surface, that point moved onto the segment's axis, or the segments' joints
 * (the capsules' end-cap centres, a polygon inscribed in the wrap). */
typedef enum { LP_MB_CONTACT_SURFACE, LP_MB_CONTACT_AXIS, LP_MB_CONTACT_JOINT } lp_mb_contact_point;
/* How the string's mass is carried: capsule bodies joined by ball joints, or
 * the capsules' mass lumped at their joints (beads) held apart by ODE's
 * double-ball joints (a massless rigid link with a ball joint at each end). */
typedef enum { LP_MB_CHAIN_CAPSULES, LP_MB_CHAIN_BEADS } lp_mb_chain;

/* Multibody settings; see multibody_model/ for what each one does. */
typedef struct lp_multibody_config {
  int segments;        /* N capsules in the string */
  lp_mb_chain chain;   /* capsule bodies, or their mass lumped at the joints */
  double dt;           /* s, fixed step */
  lp_mb_solver solver; /* dWorldQuickStep or dWorldStep */
  int iterations;      /* QuickStep iterations */
  double erp, cfm;     /* joint error reduction / constraint force mixing */
  double contact_erp, contact_cfm;
  double max_correcting_vel;         /* m/s, contact correcting velocity cap */
  double surface_layer;              /* m, allowed contact penetration */
  double contact_margin;             /* m, joint contacts: speculative contact within this gap */
  int planar;                        /* 1: motion kept in the x-y plane */
  lp_mb_contact_point contact_point; /* where a rod contact acts on the string */
  double spin_inertia_scale;         /* multiplies the segments' inertia about their own axis */
  double rotary_inertia_scale; /* multiplies the segments' inertia about their centre (bending) */
  int auto_substep;            /* 1: split a step where the string's tension makes dt unstable */
  double max_stretch;          /* fail when joint gaps sum beyond this fraction of length */
  int heavy_fixed;             /* 1: the heavy bob is held (pendulum checks) */
  int rod_contact;             /* 0: no string-rod collision (energy checks) */
  lp_mb_friction friction;     /* friction bound: lagged normal force, or dContactApprox1 */
  int polygon_friction;        /* 1: joint contacts' mu corrected for the polygon's corner angle */
  double static_speed;         /* m/s: slip below this in the previous step uses mu_static */
  int warm_start;              /* 1: previous step's joint and contact forces applied first */
  double sor_w;                /* QuickStep over-relaxation */
  double joint_stiffness;      /* N, string EA for joint ERP/CFM (0: use erp and cfm) */
  double joint_damping;        /* N s, string axial damping with joint_stiffness */
} lp_multibody_config;

typedef struct lp_scenario {
  /* [bobs] */
  double light_mass; /* m, kg */
  double heavy_mass; /* M, kg */
  /* the bobs' size, for air drag */
  double bob_density;  /* kg/m^3: a bob's radius from its mass where its radius is 0 (clay) */
  double light_radius; /* m, the light bob's radius for air drag; 0: from bob_density */
  double heavy_radius; /* m, the heavy bob's; 0: from bob_density */
  /* [string] */
  double string_mass;    /* Ms, kg (report eq. 6) */
  double linear_density; /* lambda, kg/m (report eq. 21) */
  double string_length;  /* m, total */
  double string_radius;  /* m, thickness radius */
  /* the string's elasticity and its thickness in the wrap (multibody) */
  int string_elastic;     /* switch: the string stretches (axial_stiffness, axial_damping) */
  double axial_stiffness; /* EA, N: axial force per unit strain */
  double axial_damping;   /* N s: axial force per unit strain rate, T = EA e + c de/dt */
  int thick_wrap;         /* switch: each turn wound on the last (core/thick_wrap.h) */
  /* [rod] */
  double rod_radius; /* r_r, m */
  double mu;         /* kinetic friction string-rod */
  double mu_static;  /* static friction string-rod */
  /* [release] */
  double free_length; /* L, rod to light bob at release, m */
  double theta0;      /* rad, report convention */
  double theta_dot0;  /* rad/s */
  double y0;          /* m, heavy bob coordinate at release */
  double y_dot0;      /* m/s */
  /* the bow of the free string at release (multibody) */
  double bend; /* m, sagitta below the line from the rod to the light bob; 0: straight */
  /* [run] */
  double t_end;       /* s */
  double output_dt;   /* s */
  int stop_at_arrest; /* 1: the run ends when the heavy bob first comes to rest */
  double g;           /* m/s^2 */
  /* [air] quadratic drag on both bobs and the string (core/drag.h) */
  int air_drag;       /* switch */
  double air_density; /* kg/m^3 */
  double bob_cd;      /* sphere drag coefficient */
  double string_cd;   /* cylinder drag coefficient, cross-flow, diameter 2 string_radius */
  lp_reduced_config reduced;
  lp_multibody_config multibody;
} lp_scenario;

/* Which built-in scenario to start from when no file is given. */
typedef enum { LP_BASE_SCRIPT, LP_BASE_EXPERIMENT } lp_base;

/* The setup a preset is made for: the script's for paper-code and paper, the
 * experiment's for the corrected presets. */
lp_base lp_preset_base(lp_preset preset);

/* The published MATLAB script's mass-ratio 7.88 setup (rod radius 0.0003 m,
 * theta0 = +pi/2, preset paper-code). */
void lp_scenario_default_script(lp_scenario *sc);
/* The report's physical experiment (rod 0.003 m, theta0 = -pi/2, corrected). */
void lp_scenario_default_experiment(lp_scenario *sc);

/* Where a key's value came from, so that a rejection can name file, line, key. */
typedef struct lp_key_origin {
  const char *file; /* NULL: built-in default */
  int line;         /* file line, or the --set argument's position */
  int from_set;     /* 1: a --set argument */
} lp_key_origin;

typedef enum { LP_KEY_DOUBLE, LP_KEY_INT, LP_KEY_LONG, LP_KEY_BOOL, LP_KEY_ENUM } lp_key_type;

typedef struct lp_key_def {
  const char *section;
  const char *name;
  lp_key_type type;
  size_t offset;              /* into lp_scenario */
  const char *const *choices; /* LP_KEY_ENUM: names, NULL-terminated */
  const char *doc;            /* unit and meaning, one line */
} lp_key_def;

size_t lp_key_count(void);
const lp_key_def *lp_key_at(size_t i);
/* NULL when there is no such key. */
const lp_key_def *lp_key_find(const char *section, const char *name, size_t *index);
/* 1 if some key lives in [section]. */
int lp_key_section_known(const char *section);
/* The preset a key belongs to (its name, as reduced.preset takes it), or NULL
 * for a key every preset reads: such a key given with another preset is bad
 * input, and lp sweep gives it to the --also-preset it belongs to. */
const char *lp_key_owner_preset(const char *section, const char *name);

#define LP_MAX_KEYS 96

/* A scenario being assembled from defaults, a file and --set overrides. */
typedef struct lp_scenario_builder {
  lp_scenario sc;
  lp_key_origin origin[LP_MAX_KEYS];
  char file[512];    /* the scenario file, kept for messages */
  int for_multibody; /* 1: the multibody model will run (its time step must fit output_dt) */
} lp_scenario_builder;

void lp_builder_init(lp_scenario_builder *b, lp_base base);
/* Reads an INI file over the current values. Exit code 2 on any problem. */
int lp_builder_load_file(lp_scenario_builder *b, const char *path, lp_error *err);
/* Applies "section.key=value"; position is the argument's index for messages. */
int lp_builder_set(lp_scenario_builder *b, const char *assignment, int position, lp_error *err);
/* Sets one key from text; origin names where it came from. */
int lp_builder_set_value(lp_scenario_builder *b, const char *section, const char *name,
                         const char *value, lp_key_origin origin, lp_error *err);
/* Resolves preset switches and checks every physical rule; fills *out. */
int lp_builder_finish(lp_scenario_builder *b, lp_scenario *out, lp_error *err);
/* Where key `index`'s value came from, for messages: "FILE:LINE: [section] key",
 * "--set section.key (argument N)" or "built-in default [section] key". */
void lp_builder_describe_origin(const lp_scenario_builder *b, size_t index, char *buf, size_t n);

/* Fills switches the user left unset from the preset. */
void lp_reduced_resolve(lp_reduced_config *rc);
const char *lp_preset_name(lp_preset p);
int lp_preset_parse(const char *name, lp_preset *out);
const char *lp_method_name(lp_method m);

/* Formats one key's value as the INI text that would set it. */
void lp_key_format(const lp_scenario *sc, const lp_key_def *k, char *buf, size_t n);
/* Reads a key's value as a number (enums and bools as their index). */
double lp_key_get_number(const lp_scenario *sc, const lp_key_def *k);
/* Writes a number into a LP_KEY_DOUBLE key (fits, sensitivities: no checks). */
void lp_key_set_number(lp_scenario *sc, const lp_key_def *k, double v);

/* Wrap angle of the release drape, pi + theta0 (report eq. 20). */
double lp_release_wrap(const lp_scenario *sc);
/* String on the heavy bob's side at release: length - L - r sigma0. */
double lp_release_heavy_length(const lp_scenario *sc);

#endif
