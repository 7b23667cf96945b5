/* SPDX-License-Identifier: GPL-3.0-or-later */
/* liblp's public API (include/lp/lp.h) over the harness's own modules: the
 * same scenario builder, runs, writer, compare and sweep engine as the CLI,
 * so that a program (and the Python package) gets the CLI's numbers, bytes
 * and messages. */

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_internal.h"
#include "data_dir.h"

struct lp_result {
  lp_table traj, nodes;
  int has_traj, has_nodes;
  char *json, *text;
};

_Static_assert((int)LP_STATUS_BAD_INPUT == (int)LP_BAD_INPUT &&
                   (int)LP_STATUS_SIM_FAILED == (int)LP_SIM_FAILED &&
                   (int)LP_STATUS_EXCEEDED == (int)LP_EXCEEDED && (int)LP_STATUS_OK == (int)LP_OK,
               "public status codes are the CLI's exit codes");
_Static_assert(sizeof(((lp_status *)0)->message) == sizeof(((lp_error *)0)->msg),
               "the public message holds the whole internal one");

int lp_api_report(lp_status *st, const lp_error *err) {
  if (st) {
    st->code = err->code;
    memcpy(st->message, err->msg, sizeof st->message);
  }
  return err->code;
}

void *lp_api_fail_null(lp_status *st, lp_error *err, int code, const char *what) {
  lp_fail(err, code, "%s", what);
  lp_api_report(st, err);
  return NULL;
}

const char *lp_version(void) { return "1.0.0"; }

void lp_free(void *p) { free(p); }

int lp_data_folder(char *buf, size_t n, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_data_dir(buf, n, &err);
  return lp_api_report(st, &err);
}

/* ---------- scenarios ---------- */

lp_config *lp_config_build(const char *model, const char *scenario_file, const char *preset,
                           const char *const *sets, size_t nsets, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  int models = !model                            ? 0
               : strcmp(model, "reduced") == 0   ? LP_SWEEP_REDUCED
               : strcmp(model, "multibody") == 0 ? LP_SWEEP_MULTIBODY
               : strcmp(model, "both") == 0      ? LP_SWEEP_BOTH
                                                 : 0;
  if (!models) {
    lp_fail(&err, LP_BAD_INPUT, "model '%s': expected reduced, multibody or both",
            model ? model : "(null)");
    lp_api_report(st, &err);
    return NULL;
  }
  lp_scenario_request *o = calloc(1, sizeof *o);
  lp_config *cfg = calloc(1, sizeof *cfg);
  if (!o || !cfg) {
    free(o), free(cfg);
    return lp_api_fail_null(st, &err, LP_BAD_INPUT, "out of memory");
  }
  const lp_scenario_args a = {
      .scenario_file = scenario_file, .preset = preset, .sets = sets, .nsets = nsets};
  if (lp_api_request(&a, (models & LP_SWEEP_MULTIBODY) != 0, o, &err) != LP_OK) {
    free(o), free(cfg);
    lp_api_report(st, &err);
    return NULL;
  }
  cfg->models = models;
  lp_base base = models & LP_SWEEP_MULTIBODY ? LP_BASE_EXPERIMENT : LP_BASE_SCRIPT;
  int rc = lp_scenario_build(o, base, &cfg->sc, cfg->desc, sizeof cfg->desc, &err);
  free(o);
  lp_api_report(st, &err);
  if (rc != LP_OK) {
    free(cfg);
    return NULL;
  }
  return cfg;
}

void lp_config_free(lp_config *cfg) { free(cfg); }

const char *lp_config_description(const lp_config *cfg) { return cfg->desc; }

int lp_config_get(const lp_config *cfg, const char *key, char *buf, size_t n, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  char section[64];
  const char *dot = strchr(key, '.');
  const lp_key_def *k = NULL;
  if (dot && (size_t)(dot - key) < sizeof section) {
    snprintf(section, sizeof section, "%.*s", (int)(dot - key), key);
    k = lp_key_find(section, dot + 1, NULL);
  }
  if (!k)
    return lp_fail(&err, LP_BAD_INPUT, "key '%s': no such scenario key (see lp keys)", key),
           lp_api_report(st, &err);
  lp_key_format(&cfg->sc, k, buf, n);
  return lp_api_report(st, &err);
}

char *lp_keys_json(void) {
  static const char *const types[] = {"double", "int", "long", "bool", "enum"};
  lp_scenario sc;
  lp_scenario_default_script(&sc);
  cJSON *arr = cJSON_CreateArray();
  for (size_t i = 0; i < lp_key_count(); i++) {
    const lp_key_def *k = lp_key_at(i);
    cJSON *o = cJSON_CreateObject();
    char key[128], value[64];
    snprintf(key, sizeof key, "%s.%s", k->section, k->name);
    lp_key_format(&sc, k, value, sizeof value);
    cJSON_AddStringToObject(o, "key", key);
    cJSON_AddStringToObject(o, "section", k->section);
    cJSON_AddStringToObject(o, "name", k->name);
    cJSON_AddStringToObject(o, "type", types[k->type]);
    cJSON_AddStringToObject(o, "default", value);
    cJSON *choices = cJSON_AddArrayToObject(o, "choices");
    for (int c = 0; k->choices && k->choices[c]; c++)
      cJSON_AddItemToArray(choices, cJSON_CreateString(k->choices[c]));
    cJSON_AddStringToObject(o, "doc", k->doc);
    cJSON_AddItemToArray(arr, o);
  }
  char *text = cJSON_Print(arr);
  cJSON_Delete(arr);
  /* cJSON's allocator is malloc (no hooks set), so lp_free frees it. */
  return text;
}

/* ---------- tables ---------- */

size_t lp_table_rows(const lp_table *t) { return t->tr.nrows; }
size_t lp_table_columns(const lp_table *t) { return t->tr.ncols; }
const char *lp_table_column_name(const lp_table *t, size_t col) {
  return col < t->tr.ncols ? t->tr.names[col] : NULL;
}
long lp_table_column_index(const lp_table *t, const char *name) {
  return lp_traj_column(&t->tr, name);
}
const double *lp_table_data(const lp_table *t) { return t->tr.data; }

static lp_table *load(const char *path, int nodes, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_table *t = calloc(1, sizeof *t);
  if (!t)
    return lp_api_fail_null(st, &err, LP_BAD_INPUT, "out of memory");
  static const char *const t_only[] = {"t"};
  int rc = nodes ? lp_table_read_csv(&t->tr, path, t_only, 1, "t", &err)
                 : lp_traj_read_csv(&t->tr, path, &err);
  if (rc != LP_OK) {
    lp_traj_free(&t->tr);
    free(t);
    lp_api_report(st, &err);
    return NULL;
  }
  lp_api_report(st, &err);
  return t;
}

lp_table *lp_table_load(const char *path, lp_status *st) { return load(path, 0, st); }
lp_table *lp_table_load_nodes(const char *path, lp_status *st) { return load(path, 1, st); }

int lp_table_save(const lp_table *t, const char *path, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_traj_write_csv(&t->tr, path, &err);
  return lp_api_report(st, &err);
}

void lp_table_free(lp_table *t) {
  if (!t)
    return;
  lp_traj_free(&t->tr);
  free(t);
}

/* ---------- runs ---------- */

char *lp_api_capture(void (*print)(const void *what, FILE *out), const void *what) {
  char *buf = NULL;
  size_t n = 0;
  FILE *f = open_memstream(&buf, &n);
  if (!f)
    return NULL;
  print(what, f);
  fclose(f);
  return buf;
}

char *lp_api_json_text(const cJSON *doc) {
  char *text = doc ? cJSON_Print(doc) : NULL;
  if (!text)
    return NULL;
  size_t n = strlen(text);
  char *out = malloc(n + 2);
  if (out) {
    memcpy(out, text, n);
    memcpy(out + n, "\n", 2);
  }
  cJSON_free(text);
  return out;
}

static void print_summary(const void *sum, FILE *out) { lp_summary_print(sum, out); }

/* The --json file's text: the same cJSON print and trailing newline. */
static char *summary_json(const lp_run_summary *sum) {
  cJSON *doc = cJSON_CreateObject();
  if (!doc)
    return NULL;
  lp_summary_to_json(sum, doc);
  char *text = lp_api_json_text(doc);
  cJSON_Delete(doc);
  return text;
}

lp_result *lp_run(const lp_config *cfg, unsigned flags, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_result *r = calloc(1, sizeof *r);
  lp_run_summary *sum = malloc(sizeof *sum);
  if (!r || !sum) {
    free(r), free(sum);
    return lp_api_fail_null(st, &err, LP_SIM_FAILED, "out of memory");
  }
  lp_model_kind kind = cfg->models == LP_SWEEP_MULTIBODY ? LP_MODEL_MULTIBODY : LP_MODEL_REDUCED;
  lp_summary_init(sum, lp_model_name(kind));
  r->has_traj = (flags & LP_RUN_TRAJECTORY) != 0;
  r->has_nodes = kind == LP_MODEL_MULTIBODY && (flags & LP_RUN_NODES);
  lp_traj *traj = r->has_traj ? &r->traj.tr : NULL;
  int rc;
  if (kind == LP_MODEL_REDUCED) {
    lp_reduced_workspace ws = {0};
    rc = lp_reduced_workspace_init(&ws, &err);
    if (rc == LP_OK)
      rc = lp_run_model(kind, &ws, &cfg->sc, traj, sum, &err);
    lp_reduced_workspace_free(&ws);
  } else {
    rc = traj ? lp_multibody_traj_init(traj, &err) : LP_OK;
    if (rc == LP_OK)
      rc = lp_multibody_run_nodes(&cfg->sc, traj, r->has_nodes ? &r->nodes.tr : NULL, sum, &err);
  }
  snprintf(sum->scenario, sizeof sum->scenario, "%s", cfg->desc);
  r->json = summary_json(sum);
  r->text = lp_api_capture(print_summary, sum);
  free(sum);
  if (!r->json || !r->text)
    lp_fail(&err, LP_SIM_FAILED, "out of memory");
  lp_api_report(st, &err);
  return r;
}

const lp_table *lp_result_trajectory(const lp_result *r) { return r->has_traj ? &r->traj : NULL; }
const lp_table *lp_result_nodes(const lp_result *r) { return r->has_nodes ? &r->nodes : NULL; }
const char *lp_result_summary_json(const lp_result *r) { return r->json; }
const char *lp_result_summary_text(const lp_result *r) { return r->text; }

void lp_result_free(lp_result *r) {
  if (!r)
    return;
  lp_traj_free(&r->traj.tr);
  lp_traj_free(&r->nodes.tr);
  free(r->json);
  free(r->text);
  free(r);
}

/* ---------- compare ---------- */

int lp_api_tolerances(lp_tolerances *tol, const char *const *tols, size_t ntols, lp_error *err) {
  lp_tolerances_default(tol);
  for (size_t k = 0; k < ntols; k++)
    if (lp_tolerances_parse(tol, tols[k], err) != LP_OK)
      return err->code;
  return LP_OK;
}

char *lp_compare_json(const lp_table *a, const lp_table *b, const char *name_a, const char *name_b,
                      const char *const *tols, size_t ntols, lp_status *st) {
  lp_error err;
  lp_error_clear(&err);
  lp_tolerances tol;
  lp_compare_report rep;
  if (lp_api_tolerances(&tol, tols, ntols, &err) != LP_OK ||
      lp_compare_trajectories(&a->tr, &b->tr, &tol, &rep, &err) != LP_OK) {
    lp_api_report(st, &err);
    return NULL;
  }
  cJSON *doc = cJSON_CreateObject();
  lp_compare_report_to_json(&rep, name_a ? name_a : "A", name_b ? name_b : "B", doc);
  char *text = cJSON_Print(doc);
  cJSON_Delete(doc);
  if (!text)
    return lp_api_fail_null(st, &err, LP_BAD_INPUT, "out of memory");
  if (rep.exceeded_any)
    lp_fail(&err, LP_EXCEEDED, "a channel exceeded its --tol tolerance");
  lp_api_report(st, &err);
  return text;
}
