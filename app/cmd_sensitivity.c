/* lp sensitivity: how the heavy bob's drop at arrest answers each input:
 * d(drop)/d(key), the elasticity (key / drop) d(drop)/d(key) and d(arrest
 * time)/d(key), for every physical key or those given; --check adds the
 * reduced model's central differences beside its CVODES sensitivities. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "commands.h"
#include "sensitivity.h"
#include "summary.h"

static int parse_keys(const char *list, lp_sensitivity *s, lp_error *err) {
  char buf[4096];
  snprintf(buf, sizeof buf, "%s", list);
  for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    char *dot = strchr(tok, '.');
    if (!dot)
      return lp_fail(err, LP_BAD_INPUT, "--keys '%s': expected section.key", tok);
    *dot = '\0';
    const lp_key_def *k = lp_key_find(tok, dot + 1, NULL);
    if (!k)
      return lp_fail(err, LP_BAD_INPUT, "--keys %s.%s: unknown key", tok, dot + 1);
    if (k->type != LP_KEY_DOUBLE)
      return lp_fail(err, LP_BAD_INPUT, "--keys %s.%s: not a real-valued key", tok, dot + 1);
    if (s->nk == LP_SENSITIVITY_MAX_KEYS)
      return lp_fail(err, LP_BAD_INPUT, "--keys: at most %d", LP_SENSITIVITY_MAX_KEYS);
    s->key[s->nk++] = k;
  }
  if (s->nk == 0)
    return lp_fail(err, LP_BAD_INPUT, "--keys: no key given");
  return LP_OK;
}

static void print_table(const lp_sensitivity *s, const lp_sensitivity *check, lp_model_kind model,
                        const lp_scenario *sc, const char *desc) {
  printf("sensitivity      %s model (%s), scenario %s\n", lp_model_name(model),
         model == LP_MODEL_REDUCED ? lp_preset_name(sc->reduced.preset) : "ODE chain", desc);
  printf("output           heavy bob's drop %s: %.6f m at t = %.6f s\n",
         s->arrested ? "at arrest" : "at t_end (not arrested)", s->drop, s->arrest_time);
  printf("method           %s%s\n", s->method,
         check ? ", beside central differences (--check)" : "");
  printf("%-24s %13s %13s %11s %13s%s\n", "key", "value", "d drop/d key", "elasticity",
         "d t_arr/d key", check ? "   differences  rel. diff" : "");
  for (int i = 0; i < s->nk; i++) {
    char name[96];
    snprintf(name, sizeof name, "%s.%s", s->key[i]->section, s->key[i]->name);
    /* + 0.0: an exact zero prints as 0, not -0 */
    printf("%-24s %13.6g %13.6g %11.4g %13.6g", name, s->value[i], s->d_drop[i] + 0.0,
           s->elasticity[i] + 0.0, s->d_time[i] + 0.0);
    if (check) {
      double rel = fabs(s->d_drop[i] - check->d_drop[i]) / fmax(fabs(check->d_drop[i]), 1e-300);
      printf("  %13.6g  %9.2g", check->d_drop[i],
             check->d_drop[i] == 0 && s->d_drop[i] == 0 ? 0 : rel);
    }
    putchar('\n');
  }
}

int lp_cli_cmd_sensitivity(void *opts, lp_error *err) {
  sensitivity_opts *o = opts;
  lp_model_kind model = o->model ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED;
  static lp_sensitivity s, check;
  memset(&s, 0, sizeof s);
  if (o->keys ? parse_keys(o->keys, &s, err) != LP_OK
              : (s.nk = lp_sensitivity_physical_keys(model, s.key, LP_SENSITIVITY_MAX_KEYS)) < 0)
    return err->code;
  if (o->json && lp_output_probe(o->json, err) != LP_OK)
    return err->code;
  o->req.runs_multibody = model == LP_MODEL_MULTIBODY;
  lp_scenario sc;
  char desc[512];
  if (lp_scenario_build(&o->req, LP_BASE_EXPERIMENT, &sc, desc, sizeof desc, err) != LP_OK)
    return err->code;
  double step = o->step > 0 ? o->step : model == LP_MODEL_MULTIBODY ? 1e-2 : 1e-4;
  if (lp_sensitivity_run(model, &sc, &s, 0, step, (int)o->threads, err) != LP_OK)
    return err->code;
  if (o->check) {
    check = s;
    if (lp_sensitivity_run(model, &sc, &check, 1, step, (int)o->threads, err) != LP_OK)
      return err->code;
  }
  print_table(&s, o->check ? &check : NULL, model, &sc, desc);
  printf("cost             %ld model runs\n", s.runs + (o->check ? check.runs : 0));
  if (o->json) {
    cJSON *doc = lp_sensitivity_json(&s, o->check ? &check : NULL, model);
    lp_json_write_file(doc, o->json, err);
    cJSON_Delete(doc);
  }
  return err->code;
}
