#include "cli_common.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *lp_cli_value(int argc, char **argv, int *i, lp_error *err) {
  if (*i + 1 >= argc) {
    lp_fail(err, LP_BAD_INPUT, "%s needs a value", argv[*i]);
    return NULL;
  }
  return argv[++*i];
}

int lp_cli_scenario_option(lp_cli_scenario *o, int argc, char **argv, int *i, lp_error *err) {
  const char *a = argv[*i];
  if (strcmp(a, "--scenario") == 0) {
    if (!(o->scenario_path = lp_cli_value(argc, argv, i, err)))
      return -1;
    return 1;
  }
  if (strcmp(a, "--preset") == 0) {
    if (!(o->preset = lp_cli_value(argc, argv, i, err)))
      return -1;
    return 1;
  }
  if (strcmp(a, "--set") == 0) {
    int pos = *i + 2; /* position on the full command line, lp = 0 */
    const char *v = lp_cli_value(argc, argv, i, err);
    if (!v)
      return -1;
    if (o->nsets >= LP_CLI_MAX_SETS) {
      lp_fail(err, LP_BAD_INPUT, "too many --set options (at most %d)", LP_CLI_MAX_SETS);
      return -1;
    }
    o->set_position[o->nsets] = pos;
    o->sets[o->nsets++] = v;
    return 1;
  }
  return 0;
}

/* The preset the user asked for, if any, decides the built-in base. */
static int requested_preset(const lp_cli_scenario *o, lp_preset *out) {
  int found = 0;
  if (o->preset && lp_preset_parse(o->preset, out) == 0)
    found = 1;
  for (int k = 0; k < o->nsets; k++) {
    const char *prefix = "reduced.preset=";
    if (strncmp(o->sets[k], prefix, strlen(prefix)) == 0 &&
        lp_preset_parse(o->sets[k] + strlen(prefix), out) == 0)
      found = 1;
  }
  return found;
}

/* b is large, so it lives on the heap: the library builds scenarios on
 * several threads at once (the Python package's threads). */
static int build(const lp_cli_scenario *o, lp_base default_base, lp_scenario_builder *b,
                 lp_scenario *out, char *desc, size_t desc_size, lp_error *err) {
  lp_base base = default_base;
  lp_preset preset;
  if (!o->scenario_path && requested_preset(o, &preset))
    base = preset == LP_PRESET_CORRECTED || preset == LP_PRESET_MASSIVE || preset == LP_PRESET_LINKS
               ? LP_BASE_EXPERIMENT
               : LP_BASE_SCRIPT;
  if (o->scenario_path)
    base = LP_BASE_SCRIPT;
  lp_builder_init(b, base);
  b->for_multibody = o->runs_multibody;
  if (o->scenario_path) {
    if (lp_builder_load_file(b, o->scenario_path, err) != LP_OK)
      return err->code;
    snprintf(desc, desc_size, "%s", o->scenario_path);
  } else {
    snprintf(desc, desc_size, "built-in %s",
             base == LP_BASE_EXPERIMENT ? "experiment (scenarios/experiment.ini)"
                                        : "published script (M/m 7.88)");
  }
  if (o->preset) {
    lp_key_origin origin = {NULL, 0, 1};
    if (lp_builder_set_value(b, "reduced", "preset", o->preset, origin, err) != LP_OK) {
      /* name the option, not a --set */
      char msg[sizeof err->msg];
      snprintf(msg, sizeof msg, "%s", err->msg);
      const char *why = strstr(msg, ": '");
      snprintf(err->msg, sizeof err->msg, "--preset%.900s", why ? why + 1 : msg);
      return err->code;
    }
  }
  for (int k = 0; k < o->nsets; k++)
    if (lp_builder_set(b, o->sets[k], o->set_position[k], err) != LP_OK)
      return err->code;
  if (o->nsets > 0) {
    size_t len = strlen(desc);
    snprintf(desc + len, desc_size - len, " with %d --set override%s", o->nsets,
             o->nsets == 1 ? "" : "s");
  }
  return lp_builder_finish(b, out, err);
}

int lp_cli_build_scenario(const lp_cli_scenario *o, lp_base default_base, lp_scenario *out,
                          char *desc, size_t desc_size, lp_error *err) {
  lp_scenario_builder *b = malloc(sizeof *b);
  if (!b)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  int rc = build(o, default_base, b, out, desc, desc_size, err);
  free(b);
  return rc;
}

int lp_cli_report(const lp_error *err) {
  if (err->code != LP_OK)
    fprintf(stderr, "lp: %s: %s\n",
            err->code == LP_BAD_INPUT    ? "error"
            : err->code == LP_SIM_FAILED ? "simulation failed"
                                         : "tolerance exceeded",
            err->msg);
  return err->code;
}

int lp_cli_count(const char *opt, const char *v, long lo, long hi, long *out, lp_error *err) {
  char *end;
  long n = strtol(v, &end, 10);
  if (end == v || *end || n < lo || n > hi)
    return lp_fail(err, LP_BAD_INPUT, "%s '%s': expected an integer from %ld to %ld", opt, v, lo,
                   hi);
  *out = n;
  return LP_OK;
}

int lp_cli_model(const char *v, lp_model_kind *out, lp_error *err) {
  if (strcmp(v, "reduced") == 0)
    *out = LP_MODEL_REDUCED;
  else if (strcmp(v, "multibody") == 0)
    *out = LP_MODEL_MULTIBODY;
  else
    return lp_fail(err, LP_BAD_INPUT, "--model '%s': expected reduced or multibody", v);
  return LP_OK;
}
