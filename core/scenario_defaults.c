/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The two built-in setups (the published script's and the report's
 * experiment) and the presets' switch values. */
#include "scenario.h"

#include <math.h>
#include <string.h>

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
  rc->links = 0; /* preset links: K by Ms / M, docs/reduced_links.md, "The default K" */
  /* preset links: the links' angles and rates need not follow their fastest
   * modes to 1e-8 for the drop to 1e-5 m (docs/reduced_links.md, "Cost") */
  rc->links_atol = 1e-3;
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

lp_base lp_preset_base(lp_preset preset) {
  return preset == LP_PRESET_PAPER_CODE || preset == LP_PRESET_PAPER ? LP_BASE_SCRIPT
                                                                     : LP_BASE_EXPERIMENT;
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
  int *own[] = {&s->omega_mode,         &s->exact_pi, &s->wrap_geometry,
                &s->friction_direction, &s->sticking, &s->mu_divided_out};
  const int preset[] = {p.omega_mode,         p.exact_pi, p.wrap_geometry,
                        p.friction_direction, p.sticking, p.mu_divided_out};
  for (size_t k = 0; k < sizeof own / sizeof own[0]; k++)
    if (*own[k] < 0) /* not set by the user */
      *own[k] = preset[k];
}

double lp_release_wrap(const lp_scenario *sc) { return M_PI + sc->theta0; }

double lp_release_heavy_length(const lp_scenario *sc) {
  return sc->string_length - sc->free_length - sc->rod_radius * lp_release_wrap(sc);
}
