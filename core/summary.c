/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "summary.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"

void lp_summary_init(lp_run_summary *s, const char *model) {
  memset(s, 0, sizeof *s);
  snprintf(s->model, sizeof s->model, "%s", model);
  snprintf(s->status, sizeof s->status, "completed");
  s->min_free_length = INFINITY;
  s->max_wrap = -INFINITY;
}

/* Index of the named figure, or nextra when there is none. */
static size_t find_extra(const lp_run_summary *s, const char *name) {
  size_t i = 0;
  while (i < s->nextra && strcmp(s->extra[i].name, name) != 0)
    i++;
  return i;
}

double lp_summary_get(const lp_run_summary *s, const char *name, double fallback) {
  size_t i = find_extra(s, name);
  return i < s->nextra ? s->extra[i].value : fallback;
}

void lp_summary_add(lp_run_summary *s, const char *name, double value, const char *unit) {
  size_t i = find_extra(s, name);
  if (i < s->nextra) {
    s->extra[i].value = value;
    return;
  }
  if (s->nextra >= LP_SUMMARY_MAX_EXTRA)
    return;
  lp_summary_value *v = &s->extra[s->nextra++];
  snprintf(v->name, sizeof v->name, "%s", name);
  snprintf(v->unit, sizeof v->unit, "%s", unit ? unit : "");
  v->value = value;
}

void lp_summary_print(const lp_run_summary *s, FILE *out) {
  fprintf(out, "model            %s (%s)\n", s->model, s->variant);
  if (s->scenario[0])
    fprintf(out, "scenario         %s\n", s->scenario);
  fprintf(out, "status           %s%s%s\n", s->status, s->status_detail[0] ? ": " : "",
          s->status_detail);
  fprintf(out, "simulated        %.6g s of %.6g s\n", s->t_stop, s->t_end);
  if (s->arrested)
    fprintf(out, "heavy bob        arrested at t = %.6f s after a drop of %.6f m\n", s->arrest_time,
            s->arrest_drop);
  else
    fprintf(out, "heavy bob        not arrested\n");
  fprintf(out, "final drop       %.6f m at t = %.6g s\n", s->final_drop, s->t_stop);
  fprintf(out, "maximum drop     %.6f m at t = %.6f s\n", s->max_drop, s->max_drop_time);
  fprintf(out, "maximum wrap     %.6f rad (%.3f turns) at t = %.6f s\n", s->max_wrap,
          s->max_wrap / (2 * M_PI), s->max_wrap_time);
  fprintf(out, "min free length  %.6f m at t = %.6f s%s\n", s->min_free_length,
          s->min_free_length_time, s->wound ? "  (light bob wound onto the rod)" : "");
  fprintf(out, "cost             %ld steps, %ld rhs evaluations, %.3g s wall\n", s->steps,
          s->rhs_evals, s->wall_seconds);
  for (size_t i = 0; i < s->nextra; i++)
    fprintf(out, "%-16s %.6g %s\n", s->extra[i].name, s->extra[i].value, s->extra[i].unit);
}

static void add_number(cJSON *obj, const char *name, double v) {
  if (isfinite(v))
    cJSON_AddNumberToObject(obj, name, v);
  else
    cJSON_AddNullToObject(obj, name);
}

void lp_summary_to_json(const lp_run_summary *s, cJSON *obj) {
  cJSON_AddStringToObject(obj, "model", s->model);
  cJSON_AddStringToObject(obj, "variant", s->variant);
  cJSON_AddStringToObject(obj, "scenario", s->scenario);
  cJSON_AddStringToObject(obj, "status", s->status);
  cJSON_AddStringToObject(obj, "status_detail", s->status_detail);
  cJSON_AddNumberToObject(obj, "exit_code", s->exit_code);
  add_number(obj, "t_end", s->t_end);
  add_number(obj, "t_stop", s->t_stop);
  cJSON_AddBoolToObject(obj, "arrested", s->arrested);
  if (s->arrested) {
    add_number(obj, "arrest_time", s->arrest_time);
    add_number(obj, "arrest_drop", s->arrest_drop);
  } else {
    cJSON_AddNullToObject(obj, "arrest_time");
    cJSON_AddNullToObject(obj, "arrest_drop");
  }
  add_number(obj, "final_drop", s->final_drop);
  add_number(obj, "max_drop", s->max_drop);
  add_number(obj, "max_drop_time", s->max_drop_time);
  add_number(obj, "max_wrap", s->max_wrap);
  add_number(obj, "max_wrap_time", s->max_wrap_time);
  add_number(obj, "min_free_length", s->min_free_length);
  add_number(obj, "min_free_length_time", s->min_free_length_time);
  cJSON_AddBoolToObject(obj, "wound", s->wound);
  if (s->wound)
    add_number(obj, "wound_time", s->wound_time);
  cJSON_AddNumberToObject(obj, "steps", (double)s->steps);
  cJSON_AddNumberToObject(obj, "rhs_evals", (double)s->rhs_evals);
  add_number(obj, "wall_seconds", s->wall_seconds);
  cJSON *extra = cJSON_AddObjectToObject(obj, "extra");
  for (size_t i = 0; i < s->nextra; i++)
    add_number(extra, s->extra[i].name, s->extra[i].value);
}

static void put_line(const void *text, FILE *fp) {
  fputs(text, fp);
  fputc('\n', fp);
}

int lp_json_write_file(cJSON *doc, const char *path, lp_error *err) {
  char *text = cJSON_Print(doc);
  if (!text)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot format JSON", path);
  int rc = lp_atomic_write(path, put_line, text, err);
  cJSON_free(text);
  return rc;
}

int lp_summary_write_json(const lp_run_summary *s, const char *path, lp_error *err) {
  cJSON *doc = cJSON_CreateObject();
  if (!doc)
    return lp_fail(err, LP_BAD_INPUT, "%s: out of memory", path);
  lp_summary_to_json(s, doc);
  int rc = lp_json_write_file(doc, path, err);
  cJSON_Delete(doc);
  return rc;
}

void lp_json_number(cJSON *obj, const char *name, double v) {
  if (isfinite(v))
    cJSON_AddNumberToObject(obj, name, v);
  else
    cJSON_AddNullToObject(obj, name);
}
