/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a run found, in the terms both models share: the events docs/design.md names
 * (arrest, final drop, maximum wrap, free length reaching zero) and the cost. */
#ifndef LP_SUMMARY_H
#define LP_SUMMARY_H

#include <stdio.h>

#include "lp_error.h"

#define LP_SUMMARY_MAX_EXTRA 48

typedef struct lp_summary_value {
  char name[48];
  double value;
  char unit[16];
} lp_summary_value;

typedef struct lp_run_summary {
  char model[32];     /* "reduced" or "multibody" */
  char variant[64];   /* preset / method, solver */
  char scenario[512]; /* where the scenario came from */
  char status[32];    /* completed | arrested | wound | failed */
  char status_detail[1024];
  int exit_code;               /* 0 or 3 */
  double t_end;                /* s, requested */
  double t_stop;               /* s, reached */
  int arrested;                /* 1: the heavy bob came to rest and stayed */
  double arrest_time;          /* s */
  double arrest_drop;          /* m, drop of the heavy bob at arrest */
  double final_drop;           /* m, -heavy_y at t_stop */
  double max_drop;             /* m */
  double max_drop_time;        /* s */
  double max_wrap;             /* rad */
  double max_wrap_time;        /* s */
  double min_free_length;      /* m */
  double min_free_length_time; /* s */
  int wound;                   /* 1: the free length reached the wound threshold */
  double wound_time;           /* s */
  long steps;                  /* integrator or time steps */
  long rhs_evals;              /* right-hand side evaluations (reduced) */
  double wall_seconds;
  size_t nextra; /* model-specific figures */
  lp_summary_value extra[LP_SUMMARY_MAX_EXTRA];
} lp_run_summary;

void lp_summary_init(lp_run_summary *s, const char *model);
void lp_summary_add(lp_run_summary *s, const char *name, double value, const char *unit);
/* The named model-specific figure, or fallback when the model did not report it. */
double lp_summary_get(const lp_run_summary *s, const char *name, double fallback);
/* One screen of text. */
void lp_summary_print(const lp_run_summary *s, FILE *out);
/* The summary as JSON (cJSON), written atomically. */
int lp_summary_write_json(const lp_run_summary *s, const char *path, lp_error *err);
/* Adds the summary's fields to a cJSON object (for composite reports). */
struct cJSON;
void lp_summary_to_json(const lp_run_summary *s, struct cJSON *obj);
/* Adds name: v to a JSON object, or null where v is not finite (JSON has no NaN). */
void lp_json_number(struct cJSON *obj, const char *name, double v);
/* Writes any cJSON document atomically. */
int lp_json_write_file(struct cJSON *doc, const char *path, lp_error *err);

#endif
