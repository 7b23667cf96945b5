/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The physical rules a finished scenario obeys. Each names the key whose
 * value breaks it, with where that value came from. */
#include "scenario.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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
  lp_builder_describe_origin(c->b, index, where, sizeof where);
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

#define RULE(cond, sec, key, ...)                                                                  \
  do {                                                                                             \
    if (!(cond))                                                                                   \
      return reject(c, sec, key, __VA_ARGS__);                                                     \
  } while (0)

/* The bobs, the string and the rod. */
static int masses_and_rod(checker *c) {
  const lp_scenario *sc = &c->b->sc;
  const lp_reduced_config *rc = &sc->reduced;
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
  return LP_OK;
}

/* The release and the run. */
static int release_and_run(checker *c) {
  const lp_scenario *sc = &c->b->sc;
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
  return LP_OK;
}

/* The reduced model's settings. */
static int reduced_settings(checker *c) {
  const lp_scenario *sc = &c->b->sc;
  const lp_reduced_config *rc = &sc->reduced;
  RULE(rc->rtol > 0 && rc->rtol < 1, "reduced", "rtol", "rtol must be in (0, 1) (got %g)",
       rc->rtol);
  RULE(rc->atol > 0, "reduced", "atol", "atol must be > 0 (got %g)", rc->atol);
  RULE(rc->wound_free_length >= 0 && rc->wound_free_length < sc->free_length, "reduced",
       "wound_free_length", "wound_free_length must be in [0, free_length) (got %g)",
       rc->wound_free_length);
  RULE(rc->max_steps >= 1, "reduced", "max_steps", "max_steps must be >= 1 (got %ld)",
       rc->max_steps);
  RULE(rc->links >= 0 && rc->links <= 64, "reduced", "links",
       "links must be an integer from 1 to 64, or 0 for the default by Ms / M (got %d)", rc->links);
  RULE(rc->links_atol >= 0 && rc->links_atol < 1, "reduced", "links_atol",
       "links_atol must be in [0, 1) (got %g; 0: atol)", rc->links_atol);
  for (size_t i = 0; i < lp_key_count(); i++) {
    const lp_key_def *k = lp_key_at(i);
    const char *owner = lp_key_owner_preset(k->section, k->name);
    RULE(!owner || strcmp(owner, lp_preset_name(rc->preset)) == 0 ||
             !key_given(c, k->section, k->name),
         k->section, k->name,
         "%s.%s is the %s preset's; set reduced.preset = %s (the preset is %s)", k->section,
         k->name, owner, owner, lp_preset_name(rc->preset));
  }
  RULE(c->b->for_multibody || rc->preset != LP_PRESET_LINKS || !sc->thick_wrap, "string",
       "thick_wrap", "the links preset has no thick wrap (one layer of radius rod.radius)");
  RULE(c->b->for_multibody || rc->preset != LP_PRESET_LINKS || !sc->air_drag, "air", "drag",
       "the links preset has no air drag (the chain has it: lp multibody)");
  /* (the reduced model's rule: the chain has its own geometry) */
  RULE(c->b->for_multibody || !sc->thick_wrap || rc->sw.wrap_geometry == LP_GEOMETRY_DRAPE,
       "string", "thick_wrap",
       "thick_wrap needs reduced.wrap_geometry = drape (the printed geometry has no wrap to "
       "thicken; preset corrected has the drape)");
  if (rc->sw.wrap_geometry == LP_GEOMETRY_DRAPE)
    RULE(lp_release_wrap(sc) >= 0, "release", "theta0",
         "theta0 %g rad < -pi puts the light bob past the heavy side: the drape has no wrap",
         sc->theta0);
  return LP_OK;
}

/* The chain's settings. */
static int multibody_settings(checker *c) {
  const lp_scenario *sc = &c->b->sc;
  const lp_multibody_config *mb = &sc->multibody;
  RULE(mb->segments >= 2, "multibody", "segments", "segments must be >= 2 (got %d)", mb->segments);
  RULE(mb->segments <= 100000, "multibody", "segments", "segments must be <= 100000 (got %d)",
       mb->segments);
  /* A clash of two keys names the one that was given (the chain when both). */
  const char *chain_clash = key_given(c, "multibody", "chain") ? "chain" : NULL;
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
  RULE(!c->b->for_multibody || mb->chain == LP_MB_CHAIN_BEADS || sc->light_mass > 0, "bobs", "m",
       "bobs.m = 0 needs multibody.chain = beads (the capsule chain's light bob is a body of "
       "its own)");
  RULE(!c->b->for_multibody || mb->chain == LP_MB_CHAIN_BEADS || sc->heavy_mass > 0, "bobs", "M",
       "bobs.M = 0 needs multibody.chain = beads (the capsule chain's heavy bob is a body of "
       "its own)");
  RULE(mb->dt > 0, "multibody", "dt", "dt must be > 0 s (got %g)", mb->dt);
  RULE(!c->b->for_multibody || mb->dt <= sc->output_dt, "multibody", "dt",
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
  return LP_OK;
}

/* The hypotheses' switches: air drag, elasticity, the bend, the thick wrap. */
static int hypotheses(checker *c) {
  const lp_scenario *sc = &c->b->sc;
  const lp_multibody_config *mb = &sc->multibody;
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
    RULE(!key_given(c, "multibody", "joint_stiffness"), "multibody", "joint_stiffness",
         "clashes with string.elastic = true, which sets the joints' stiffness from "
         "string.axial_stiffness (give one of the two)");
    RULE(!key_given(c, "multibody", "joint_damping"), "multibody", "joint_damping",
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
  return LP_OK;
}
#undef RULE

int lp_builder_finish(lp_scenario_builder *b, lp_scenario *out, lp_error *err) {
  checker c = {b, err};
  lp_reduced_resolve(&b->sc.reduced);
  int rc = masses_and_rod(&c);
  if (rc == LP_OK)
    rc = release_and_run(&c);
  if (rc == LP_OK)
    rc = reduced_settings(&c);
  if (rc == LP_OK)
    rc = multibody_settings(&c);
  if (rc == LP_OK)
    rc = hypotheses(&c);
  if (rc == LP_OK)
    *out = b->sc;
  return rc;
}
