/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sensitivity.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "summary.h"

int lp_sensitivity_physical_keys(lp_model_kind model, const lp_key_def **keys, int max) {
  (void)model;
  static const char *const sections[] = {"bobs", "string", "rod", "release", "air"};
  int n = 0;
  for (size_t i = 0; i < lp_key_count() && n < max; i++) {
    const lp_key_def *k = lp_key_at(i);
    if (k->type != LP_KEY_DOUBLE)
      continue;
    int take = strcmp(k->section, "run") == 0 && strcmp(k->name, "g") == 0;
    for (size_t s = 0; s < sizeof sections / sizeof *sections; s++)
      take |= strcmp(k->section, sections[s]) == 0;
    /* y0 only moves the frame's origin; a bob's radius at 0 means "from its
     * mass and density" (no derivative there: bobs.density stands for it) */
    if (strcmp(k->section, "release") == 0 && strcmp(k->name, "y0") == 0)
      take = 0;
    if (strcmp(k->section, "bobs") == 0 && strstr(k->name, "_radius"))
      take = 0;
    if (take)
      keys[n++] = k;
  }
  return n;
}

typedef struct keys_ctx {
  const lp_key_def *const *key;
} keys_ctx;

static void apply(lp_scenario *sc, const double *p, void *user) {
  const lp_key_def *const *key = user;
  for (int i = 0; key[i]; i++)
    lp_key_set_number(sc, key[i], p[i]);
}

static double drop_of(const lp_run_summary *s) {
  return s->arrested ? s->arrest_drop : s->final_drop;
}

int lp_sensitivity_run(lp_model_kind model, const lp_scenario *scenario, lp_sensitivity *s,
                       int differences, double rel_step, int threads, lp_error *err) {
  lp_scenario stop = *scenario; /* the drop and its time need nothing after the arrest */
  stop.stop_at_arrest = 1;
  const lp_scenario *sc = &stop;
  s->runs = 0;
  for (int i = 0; i < s->nk; i++)
    s->value[i] = lp_key_get_number(sc, s->key[i]);
  lp_reduced_workspace ws = {0};
  int rc = lp_reduced_workspace_init(&ws, err);
  lp_run_summary sum;
  if (rc == LP_OK)
    rc = lp_run_model(model, &ws, sc, NULL, &sum, err);
  s->runs++;
  if (rc != LP_OK) {
    lp_reduced_workspace_free(&ws);
    return rc;
  }
  s->drop = drop_of(&sum);
  s->arrested = sum.arrested;
  s->arrest_time = sum.arrested ? sum.arrest_time : sum.t_stop;
  if (model == LP_MODEL_REDUCED && !differences) {
    s->method = "CVODES forward sensitivities";
    /* In batches of as many parameters as CVODES is given at once. */
    for (int b = 0; b < s->nk && rc == LP_OK; b += LP_SENS_MAX) {
      int nb = s->nk - b < LP_SENS_MAX ? s->nk - b : LP_SENS_MAX;
      const lp_key_def *batch[LP_SENS_MAX + 1] = {0};
      lp_reduced_sens sens;
      memset(&sens, 0, sizeof sens);
      sens.ns = nb;
      sens.apply = apply;
      sens.user = batch;
      for (int i = 0; i < nb; i++) {
        batch[i] = s->key[b + i];
        sens.p[i] = s->value[b + i];
        sens.pbar[i] = fabs(sens.p[i]) > 0 ? fabs(sens.p[i]) : 1.0;
      }
      lp_run_summary ss;
      rc = lp_reduced_run_sens(&ws, sc, NULL, &sens, &ss, err);
      s->runs++;
      for (int i = 0; i < nb && rc == LP_OK; i++) {
        s->d_drop[b + i] = ss.arrested ? sens.d_arrest_drop[i] : sens.d_final_drop[i];
        s->d_time[b + i] = ss.arrested ? sens.d_arrest_time[i] : 0;
        s->step[b + i] = 0;
      }
      lp_reduced_sens_free(&sens);
    }
    lp_reduced_workspace_free(&ws);
  } else {
    lp_reduced_workspace_free(&ws);
    s->method = "central differences";
    int ntask = 2 * s->nk;
    double *drop = calloc((size_t)ntask, sizeof *drop), *tarr = calloc((size_t)ntask, sizeof *tarr);
    int *fail = calloc((size_t)ntask, sizeof *fail);
    lp_error *errs = calloc((size_t)ntask, sizeof *errs);
    if (!drop || !tarr || !fail || !errs) {
      free(drop), free(tarr), free(fail), free(errs);
      return lp_fail(err, LP_SIM_FAILED, "out of memory");
    }
    for (int i = 0; i < s->nk; i++)
      s->step[i] = rel_step * (fabs(s->value[i]) > 0 ? fabs(s->value[i]) : 1.0);
#ifdef _OPENMP
    if (threads <= 0)
      threads = omp_get_max_threads();
#endif
#pragma omp parallel num_threads(threads)
    {
      lp_reduced_workspace tws;
      lp_error werr;
      lp_error_clear(&werr);
      int ok = lp_reduced_workspace_init(&tws, &werr) == LP_OK;
#pragma omp for schedule(dynamic, 1)
      for (int t = 0; t < ntask; t++) {
        int i = t / 2;
        lp_scenario p = *sc;
        lp_key_set_number(&p, s->key[i], s->value[i] + (t % 2 ? -1 : 1) * s->step[i]);
        lp_run_summary rs;
        lp_error_clear(&errs[t]);
        fail[t] = ok ? lp_run_model(model, &tws, &p, NULL, &rs, &errs[t]) : werr.code;
        if (!ok)
          errs[t] = werr;
        if (fail[t] == LP_OK) {
          drop[t] = drop_of(&rs);
          tarr[t] = rs.arrested ? rs.arrest_time : rs.t_stop;
        }
      }
      if (ok)
        lp_reduced_workspace_free(&tws);
    }
    s->runs += ntask;
    for (int t = 0; t < ntask && rc == LP_OK; t++)
      if (fail[t])
        rc = lp_fail(err, fail[t], "%s.%s = %.8g: %s", s->key[t / 2]->section, s->key[t / 2]->name,
                     s->value[t / 2] + (t % 2 ? -1 : 1) * s->step[t / 2], errs[t].msg);
    for (int i = 0; i < s->nk && rc == LP_OK; i++) {
      s->d_drop[i] = (drop[2 * i] - drop[2 * i + 1]) / (2 * s->step[i]);
      s->d_time[i] = (tarr[2 * i] - tarr[2 * i + 1]) / (2 * s->step[i]);
    }
    free(drop), free(tarr), free(fail), free(errs);
  }
  for (int i = 0; i < s->nk; i++)
    s->elasticity[i] = s->drop != 0 ? s->value[i] / s->drop * s->d_drop[i] : NAN;
  return rc;
}

cJSON *lp_sensitivity_json(const lp_sensitivity *s, const lp_sensitivity *check,
                           lp_model_kind model) {
  cJSON *doc = cJSON_CreateObject();
  cJSON_AddStringToObject(doc, "model", lp_model_name(model));
  cJSON_AddStringToObject(doc, "output", s->arrested ? "arrest_drop" : "final_drop");
  lp_json_number(doc, "drop", s->drop);
  lp_json_number(doc, "arrest_time", s->arrest_time);
  cJSON_AddStringToObject(doc, "method", s->method);
  cJSON *arr = cJSON_AddArrayToObject(doc, "sensitivities");
  for (int i = 0; i < s->nk; i++) {
    char name[96];
    snprintf(name, sizeof name, "%s.%s", s->key[i]->section, s->key[i]->name);
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "key", name);
    lp_json_number(o, "value", s->value[i]);
    lp_json_number(o, "derivative", s->d_drop[i]);
    lp_json_number(o, "elasticity", s->elasticity[i]);
    lp_json_number(o, "d_arrest_time", s->d_time[i]);
    if (check)
      lp_json_number(o, "derivative_differences", check->d_drop[i]);
    cJSON_AddItemToArray(arr, o);
  }
  return doc;
}

int lp_sensitivity_parse_keys(const char *list, lp_sensitivity *s, lp_error *err) {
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

void lp_sensitivity_print(const lp_sensitivity *s, const lp_sensitivity *check, lp_model_kind model,
                          const lp_scenario *sc, const char *desc, FILE *out) {
  fprintf(out, "sensitivity      %s model (%s), scenario %s\n", lp_model_name(model),
          model == LP_MODEL_REDUCED ? lp_preset_name(sc->reduced.preset) : "ODE chain", desc);
  fprintf(out, "output           heavy bob's drop %s: %.6f m at t = %.6f s\n",
          s->arrested ? "at arrest" : "at t_end (not arrested)", s->drop, s->arrest_time);
  fprintf(out, "method           %s%s\n", s->method,
          check ? ", beside central differences (--check)" : "");
  fprintf(out, "%-24s %13s %13s %11s %13s%s\n", "key", "value", "d drop/d key", "elasticity",
          "d t_arr/d key", check ? "   differences  rel. diff" : "");
  for (int i = 0; i < s->nk; i++) {
    char name[96];
    snprintf(name, sizeof name, "%s.%s", s->key[i]->section, s->key[i]->name);
    /* + 0.0: an exact zero prints as 0, not -0 */
    fprintf(out, "%-24s %13.6g %13.6g %11.4g %13.6g", name, s->value[i], s->d_drop[i] + 0.0,
            s->elasticity[i] + 0.0, s->d_time[i] + 0.0);
    if (check) {
      double rel = fabs(s->d_drop[i] - check->d_drop[i]) / fmax(fabs(check->d_drop[i]), 1e-300);
      fprintf(out, "  %13.6g  %9.2g", check->d_drop[i],
              check->d_drop[i] == 0 && s->d_drop[i] == 0 ? 0 : rel);
    }
    fputc('\n', out);
  }
}

int lp_sensitivity_task_run(const lp_sensitivity_task_request *rq, lp_sensitivity_task *t,
                            lp_error *err) {
  memset(t, 0, sizeof *t);
  lp_sensitivity *s = &t->s;
  if (rq->keys
          ? lp_sensitivity_parse_keys(rq->keys, s, err) != LP_OK
          : (s->nk = lp_sensitivity_physical_keys(rq->model, s->key, LP_SENSITIVITY_MAX_KEYS)) < 0)
    return err->code;
  lp_scenario_request scenario = rq->scenario;
  scenario.runs_multibody = rq->model == LP_MODEL_MULTIBODY;
  if (lp_scenario_build(&scenario, LP_BASE_EXPERIMENT, &t->sc, t->description,
                        sizeof t->description, err) != LP_OK)
    return err->code;
  double step = rq->step > 0 ? rq->step : rq->model == LP_MODEL_MULTIBODY ? 1e-2 : 1e-4;
  if (lp_sensitivity_run(rq->model, &t->sc, s, 0, step, rq->threads, err) != LP_OK)
    return err->code;
  t->checked = rq->check;
  if (rq->check) {
    t->check = *s;
    if (lp_sensitivity_run(rq->model, &t->sc, &t->check, 1, step, rq->threads, err) != LP_OK)
      return err->code;
  }
  return LP_OK;
}
