/* SPDX-License-Identifier: GPL-3.0-or-later */
/* d(arrest drop)/d(key) and the elasticity (key / drop) d(drop)/d(key) of a
 * scenario, for any set of real-valued keys: from CVODES' forward
 * sensitivities for the reduced model (with the jump conditions at its
 * events), from central differences, every run in parallel, for the chain.
 * The arrest time's derivative comes with it. A run that does not arrest
 * is compared by its drop at t_end (and says so). */
#ifndef LP_SENSITIVITY_H
#define LP_SENSITIVITY_H

#include <stdio.h>

#include "run_model.h"
#include "scenario_request.h"

#define LP_SENSITIVITY_MAX_KEYS 96

typedef struct lp_sensitivity {
  int nk;
  const lp_key_def *key[LP_SENSITIVITY_MAX_KEYS];
  double value[LP_SENSITIVITY_MAX_KEYS];      /* the key's value in the scenario */
  double d_drop[LP_SENSITIVITY_MAX_KEYS];     /* m per unit of the key */
  double d_time[LP_SENSITIVITY_MAX_KEYS];     /* s per unit of the key */
  double elasticity[LP_SENSITIVITY_MAX_KEYS]; /* (key / drop) d drop / d key */
  double step[LP_SENSITIVITY_MAX_KEYS];       /* differences: the step taken */
  double drop, arrest_time;
  int arrested;
  const char *method; /* "CVODES forward sensitivities" | "central differences" */
  long runs;
} lp_sensitivity;

/* The keys `lp sensitivity` takes by default: every real-valued key of the
 * physics ([bobs], [string], [rod], [release] but its y0, run.g, [air]) the
 * model reads. */
int lp_sensitivity_physical_keys(lp_model_kind model, const lp_key_def **keys, int max);

/* rel_step: the differences' step as a fraction of each key's value (keys
 * at 0 take it in their unit); method: sensitivities (reduced only) or
 * differences. threads 0: all cores. */
int lp_sensitivity_run(lp_model_kind model, const lp_scenario *sc, lp_sensitivity *s,
                       int differences, double rel_step, int threads, lp_error *err);

struct cJSON;
/* The report `lp sensitivity --json` writes; check (may be NULL) adds the
 * central differences beside each derivative. */
struct cJSON *lp_sensitivity_json(const lp_sensitivity *s, const lp_sensitivity *check,
                                  lp_model_kind model);

/* "section.key,section.key,...": real-valued keys, into s->key. */
int lp_sensitivity_parse_keys(const char *list, lp_sensitivity *s, lp_error *err);
/* What lp sensitivity prints; check (may be NULL) adds the differences. */
void lp_sensitivity_print(const lp_sensitivity *s, const lp_sensitivity *check, lp_model_kind model,
                          const lp_scenario *sc, const char *desc, FILE *out);

/* lp sensitivity as the CLI and liblp ask for it: the scenario (the report's
 * experiment by default), the keys (NULL: every physical key), --check. */
typedef struct lp_sensitivity_task_request {
  lp_scenario_request scenario;
  lp_model_kind model;
  const char *keys;
  int check;
  double step; /* relative; 0: 1e-4 (reduced), 0.01 (chain) */
  int threads;
} lp_sensitivity_task_request;

typedef struct lp_sensitivity_task {
  lp_sensitivity s, check; /* check: with --check, the central differences */
  int checked;
  lp_scenario sc;
  char description[512];
} lp_sensitivity_task;

int lp_sensitivity_task_run(const lp_sensitivity_task_request *rq, lp_sensitivity_task *t,
                            lp_error *err);

#endif
