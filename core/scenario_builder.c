/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Assembling a scenario: the built-in base, then an INI file (inih), then
 * section.key=value assignments, each value parsed by its key's type and
 * remembered with where it came from, so that a rejection names the file and
 * line, or the --set argument. */
#include "scenario.h"

#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "text_file.h"

void lp_builder_init(lp_scenario_builder *b, lp_base base) {
  memset(b, 0, sizeof *b);
  if (base == LP_BASE_EXPERIMENT)
    lp_scenario_default_experiment(&b->sc);
  else
    lp_scenario_default_script(&b->sc);
}

void lp_builder_describe_origin(const lp_scenario_builder *b, size_t index, char *buf, size_t n) {
  const lp_key_origin *o = &b->origin[index];
  const lp_key_def *k = lp_key_at(index);
  if (o->from_set)
    snprintf(buf, n, "--set %s.%s (argument %d)", k->section, k->name, o->line);
  else if (o->file)
    snprintf(buf, n, "%s:%d: [%s] %s", o->file, o->line, k->section, k->name);
  else
    snprintf(buf, n, "built-in default [%s] %s", k->section, k->name);
}

static void describe_place(lp_key_origin o, const char *section, const char *name, char *buf,
                           size_t n) {
  if (o.from_set)
    snprintf(buf, n, "--set %s.%s (argument %d)", section, name, o.line);
  else
    snprintf(buf, n, "%s:%d: [%s] %s", o.file ? o.file : "?", o.line, section, name);
}

static int parse_bool(const char *v, int *out) {
  static const char *const t[] = {"1", "true", "yes", "on", NULL};
  static const char *const f[] = {"0", "false", "no", "off", NULL};
  for (int i = 0; t[i]; i++)
    if (strcasecmp(v, t[i]) == 0)
      return *out = 1, 0;
  for (int i = 0; f[i]; i++)
    if (strcasecmp(v, f[i]) == 0)
      return *out = 0, 0;
  return -1;
}

int lp_builder_set_value(lp_scenario_builder *b, const char *section, const char *name,
                         const char *value, lp_key_origin origin, lp_error *err) {
  char where[700];
  describe_place(origin, section, name, where, sizeof where);
  size_t index;
  const lp_key_def *k = lp_key_find(section, name, &index);
  if (!k) {
    if (!lp_key_section_known(section))
      return lp_fail(err, LP_BAD_INPUT, "%s: unknown section [%s]", where, section);
    return lp_fail(err, LP_BAD_INPUT, "%s: unknown key '%s' in section [%s]", where, name, section);
  }
  char *field = (char *)&b->sc + k->offset;
  while (*value == ' ' || *value == '\t')
    value++;
  if (*value == '\0')
    return lp_fail(err, LP_BAD_INPUT, "%s: empty value", where);
  switch (k->type) {
  case LP_KEY_DOUBLE: {
    char *end;
    double v = strtod(value, &end);
    while (*end == ' ' || *end == '\t')
      end++;
    if (end == value || *end != '\0')
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not a number", where, value);
    if (!isfinite(v))
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not a finite number", where, value);
    memcpy(field, &v, sizeof v);
    break;
  }
  case LP_KEY_INT:
  case LP_KEY_LONG: {
    char *end;
    long long v = strtoll(value, &end, 10);
    while (*end == ' ' || *end == '\t')
      end++;
    if (end == value || *end != '\0')
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not an integer", where, value);
    if (k->type == LP_KEY_INT) {
      if (v < -1000000000LL || v > 1000000000LL)
        return lp_fail(err, LP_BAD_INPUT, "%s: %s is out of range", where, value);
      int iv = (int)v;
      memcpy(field, &iv, sizeof iv);
    } else {
      long lv = (long)v;
      memcpy(field, &lv, sizeof lv);
    }
    break;
  }
  case LP_KEY_BOOL: {
    int v;
    if (parse_bool(value, &v) != 0)
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not a boolean (true/false)", where, value);
    memcpy(field, &v, sizeof v);
    break;
  }
  case LP_KEY_ENUM: {
    int found = -1;
    for (int i = 0; k->choices[i]; i++)
      if (strcmp(k->choices[i], value) == 0)
        found = i;
    if (found < 0) {
      char list[256] = "";
      for (int i = 0; k->choices[i]; i++) {
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, k->choices[i], sizeof list - strlen(list) - 1);
      }
      return lp_fail(err, LP_BAD_INPUT, "%s: '%s' is not one of: %s", where, value, list);
    }
    memcpy(field, &found, sizeof found);
    break;
  }
  }
  b->origin[index] = origin;
  return LP_OK;
}

/* inih calls the reader once per line, so counting calls gives the line of the
 * key being handled without rebuilding inih with INI_HANDLER_LINENO. */
typedef struct file_reader {
  FILE *fp;
  int line;
  lp_scenario_builder *b;
  lp_error *err;
  const char *path;
} file_reader;

/* fgets, refusing a NUL byte (a UTF-16 file without its mark, a binary). */
static char *read_line(char *str, int num, void *stream) {
  file_reader *r = stream;
  int n = 0, c = 0;
  while (n < num - 1 && (c = getc(r->fp)) != EOF) {
    if (c == '\0') {
      lp_fail(r->err, LP_BAD_INPUT,
              "%s:%d: a NUL byte: not a text file (UTF-16 without its byte-order mark?)", r->path,
              r->line + 1);
      return NULL;
    }
    str[n++] = (char)c;
    if (c == '\n')
      break;
  }
  if (n == 0)
    return NULL;
  str[n] = '\0';
  r->line++;
  return str;
}

static int on_ini_key(void *user, const char *section, const char *name, const char *value) {
  file_reader *r = user;
  if (r->err->code != LP_OK)
    return 1; /* keep the first error only */
  lp_key_origin o = {r->b->file, r->line, 0};
  if (name == NULL) /* a section start with no keys yet (INI_CALL_HANDLER_ON_NEW_SECTION) */
    return 1;
  return lp_builder_set_value(r->b, section, name, value, o, r->err) == LP_OK;
}

int lp_builder_load_file(lp_scenario_builder *b, const char *path, lp_error *err) {
  lp_error open_err;
  lp_error_clear(&open_err);
  FILE *fp = lp_text_open(path, &open_err);
  if (!fp && strstr(open_err.msg, "cannot read"))
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot read scenario file", path);
  if (!fp)
    return lp_fail(err, LP_BAD_INPUT, "%s", open_err.msg);
  snprintf(b->file, sizeof b->file, "%s", path);
  file_reader r = {fp, 0, b, err, path};
  int rc = ini_parse_stream(read_line, &r, on_ini_key, &r);
  fclose(fp);
  if (err->code != LP_OK)
    return err->code;
  if (rc > 0)
    return lp_fail(err, LP_BAD_INPUT, "%s:%d: malformed line (expected [section] or key = value)",
                   path, rc);
  if (rc < 0)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot parse scenario file", path);
  return LP_OK;
}

int lp_builder_set(lp_scenario_builder *b, const char *assignment, int position, lp_error *err) {
  char buf[512];
  if (strlen(assignment) >= sizeof buf)
    return lp_fail(err, LP_BAD_INPUT, "--set (argument %d): assignment too long", position);
  strcpy(buf, assignment);
  char *eq = strchr(buf, '=');
  char *dot = strchr(buf, '.');
  if (!eq || !dot || dot > eq || dot == buf || dot + 1 == eq)
    return lp_fail(err, LP_BAD_INPUT, "--set '%s' (argument %d): expected section.key=value",
                   assignment, position);
  *eq = '\0';
  *dot = '\0';
  lp_key_origin o = {NULL, position, 1};
  return lp_builder_set_value(b, buf, dot + 1, eq + 1, o, err);
}
