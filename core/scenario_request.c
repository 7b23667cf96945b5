/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "scenario_request.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lp_scenario_request_add_set(lp_scenario_request *r, const char *assignment, int position,
                                lp_error *err) {
  if (r->nsets >= LP_REQUEST_MAX_SETS)
    return lp_fail(err, LP_BAD_INPUT, "too many --set options (at most %d)", LP_REQUEST_MAX_SETS);
  r->set_position[r->nsets] = position;
  r->sets[r->nsets++] = assignment;
  return LP_OK;
}

/* The preset the request asks for, if any, decides the built-in base. */
static int requested_preset(const lp_scenario_request *r, lp_preset *out) {
  int found = 0;
  if (r->preset && lp_preset_parse(r->preset, out) == 0)
    found = 1;
  for (int k = 0; k < r->nsets; k++) {
    const char *prefix = "reduced.preset=";
    if (strncmp(r->sets[k], prefix, strlen(prefix)) == 0 &&
        lp_preset_parse(r->sets[k] + strlen(prefix), out) == 0)
      found = 1;
  }
  return found;
}

static int build(const lp_scenario_request *r, lp_base default_base, lp_scenario_builder *b,
                 lp_scenario *out, char *desc, size_t desc_size, lp_error *err) {
  lp_base base = default_base;
  lp_preset preset;
  if (!r->scenario_path && requested_preset(r, &preset))
    base = lp_preset_base(preset);
  if (r->scenario_path)
    base = LP_BASE_SCRIPT;
  lp_builder_init(b, base);
  b->for_multibody = r->runs_multibody;
  if (r->scenario_path) {
    if (lp_builder_load_file(b, r->scenario_path, err) != LP_OK)
      return err->code;
    snprintf(desc, desc_size, "%s", r->scenario_path);
  } else {
    snprintf(desc, desc_size, "built-in %s",
             base == LP_BASE_EXPERIMENT ? "experiment (scenarios/experiment.ini)"
                                        : "published script (M/m 7.88)");
  }
  if (r->preset) {
    lp_key_origin origin = {NULL, 0, 1};
    if (lp_builder_set_value(b, "reduced", "preset", r->preset, origin, err) != LP_OK) {
      /* name the option, not a --set */
      char msg[sizeof err->msg];
      snprintf(msg, sizeof msg, "%s", err->msg);
      const char *why = strstr(msg, ": '");
      snprintf(err->msg, sizeof err->msg, "--preset%.900s", why ? why + 1 : msg);
      return err->code;
    }
  }
  for (int k = 0; k < r->nsets; k++)
    if (lp_builder_set(b, r->sets[k], r->set_position[k], err) != LP_OK)
      return err->code;
  if (r->nsets > 0) {
    size_t len = strlen(desc);
    snprintf(desc + len, desc_size - len, " with %d --set override%s", r->nsets,
             r->nsets == 1 ? "" : "s");
  }
  return lp_builder_finish(b, out, err);
}

/* The builder is large, so it lives on the heap: the library builds
 * scenarios on several threads at once (the Python package's threads). */
int lp_scenario_build(const lp_scenario_request *r, lp_base default_base, lp_scenario *out,
                      char *desc, size_t desc_size, lp_error *err) {
  lp_scenario_builder *b = malloc(sizeof *b);
  if (!b)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  int rc = build(r, default_base, b, out, desc, desc_size, err);
  free(b);
  return rc;
}
