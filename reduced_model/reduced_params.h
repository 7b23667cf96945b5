/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What every variant of the reduced model shares (reduced_variant.h): the
 * state's first four numbers, the heavy bob's modes, the run's constants and
 * the drape's geometry, as small pure functions. SI units.
 *
 * State: theta (rad, report convention), theta_dot (rad/s), y (m, heavy bob,
 * up positive, falling makes it negative), y_dot (m/s); a variant may carry
 * more after them (preset links: its other links, reduced_links.h). */
#ifndef LP_REDUCED_PARAMS_H
#define LP_REDUCED_PARAMS_H

#include "scenario.h"

enum { LP_THETA, LP_THETA_DOT, LP_Y, LP_Y_DOT, LP_REDUCED_NSTATE };
/* The largest state a variant has (preset links at its 64 links). */
enum { LP_REDUCED_MAXSTATE = 130 };

/* How the heavy bob moves, which decides the sign of the capstan friction. */
typedef enum {
  LP_HEAVY_SLIP_DOWN, /* falling: string slides towards the heavy bob, T_heavy = T_light e^{+mu
                         sigma} */
  LP_HEAVY_SLIP_UP,   /* rising: slides away, e^{-mu sigma} (with friction_direction = slip) */
  LP_HEAVY_STUCK,     /* held by static friction (or by hand: heavy_fixed) */
} lp_heavy_mode;

/* Constants of one run, derived once from the scenario. */
typedef struct lp_reduced_params {
  double m, M;           /* bob masses, kg */
  double string_mass;    /* Ms, kg */
  double lambda;         /* kg/m */
  double r;              /* rod radius, m */
  double mu, mu_static;  /* friction coefficients */
  double g;              /* m/s^2 */
  double L;              /* free length at release, m */
  double theta0, y0;     /* release state */
  double omega;          /* rad/s, constant omega of the script */
  double pi_in_length;   /* 3.14159 (script) or pi */
  double angular_factor; /* (3/2)(Ms + 2m)/(Ms + 3m), eq. 6 */
  lp_reduced_switches sw;
  int heavy_fixed;
  /* Air drag on the bobs (air.drag), F = -k |v| v with k = rho Cd pi r^2 / 2
   * (core/drag.h), kg/m; 0 without it. The string's own drag needs its shape
   * and is the chain's alone. */
  double k_heavy, k_light;
  double light_inertia; /* m + Ms/3, kg: eq. 6's moment of inertia over l^2 */
  /* The wound string's thickness (string.thick_wrap, core/thick_wrap.h): the
   * free side leaves the wrap's outer layer; 0 without it (radius r). */
  int thick_wrap;
  double r_string; /* m */
  double wound0;   /* m, string wound at release (the wound-length function at sigma0) */
  int layer;       /* the layer the free side leaves: a discrete state the run holds through
                      each stretch of integration and changes at the layer's edge (an event),
                      so that no difference quotient straddles the edge; -1: from sigma */
  /* Presets massive and links only (reduced_massive.c fills them; 0 for the others). */
  double string_length; /* S, total, m */
  double lambda_string; /* string mass / S, kg/m: the string's mass as the chain spreads it */
  int links;            /* preset links: K, the free string's links (0 for the others) */
  double links_atol;    /* preset links: the links' angles' and rates' absolute tolerance */
  struct lp_links_memo *links_memo; /* preset links: the run's last solve (NULL: none) */
} lp_reduced_params;

void lp_reduced_params_from(const lp_scenario *sc, lp_reduced_params *p);

/* Preset links: the last few states its equations were solved at, and the
 * solutions (reduced_links.c), so that the run's root functions and its
 * output do not solve again at a state the integrator or the loop has just
 * solved at: the step's last stage, the output time's interpolated state
 * (asked by the root check, the tracker and the row in turn) and the hold
 * margins while the heavy bob is stuck. The run loop owns one a run; mutable
 * through the parameters' pointer. A solution is kept with its mode and
 * layer, the discrete state it was solved in. */
#define LP_LINKS_MEMO_SIZE 4
typedef struct lp_links_memo {
  int count, next; /* entries held, the one to overwrite next */
  struct lp_links_solution {
    lp_heavy_mode mode;
    int layer;
    double state[LP_REDUCED_MAXSTATE];
    double acc[LP_REDUCED_MAXSTATE / 2];
    double tension_light;
  } entry[LP_LINKS_MEMO_SIZE];
} lp_links_memo;

/* sigma = pi + theta (eq. 20). */
double lp_wrap_angle(double theta);
/* Free length l: eq. 22 (paper geometry) or L + (y - y0) - r (theta - theta0);
 * with thick_wrap, L + (y - y0) - (W(sigma) - W(sigma0)), W the wound length
 * of core/thick_wrap.h. */
double lp_free_length(const lp_reduced_params *p, double theta, double y);
/* The radius the free side leaves the wrap at: r, or with thick_wrap the
 * centreline radius of the layer at the departure, r + r_s (2 k + 1). */
double lp_departure_radius(const lp_reduced_params *p, double theta);
/* dl/dt = y_dot - r_d theta_dot, r_d the departure radius (both geometries). */
double lp_free_length_rate(const lp_reduced_params *p, double theta, double theta_dot,
                           double y_dot);
/* expm1(x)/x, 1 at x = 0: the string-inertia factor (e^{mu sigma} - 1)/(mu sigma). */
double lp_expm1_ratio(double x);
/* Signed friction coefficient for a mode: +mu falling, -mu rising (slip direction on). */
double lp_effective_mu(const lp_reduced_params *p, lp_heavy_mode mode);
/* omega in eq. 21: the script's constant or theta_dot. */
double lp_eq21_omega(const lp_reduced_params *p, double theta_dot);

/* Light bob position in DESIGN.md's frame (x towards the light bob's release
 * side for theta0 < 0, i.e. mirrored from the report's figure). */
void lp_light_position(const lp_reduced_params *p, double theta, double l, double *x, double *y);

#endif
