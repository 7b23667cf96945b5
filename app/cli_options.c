/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "cli_options.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* --set records its argument's place on the command line, for messages. */
static int set_position;

int lp_cli_add_set(void *req, const char *value, lp_error *err) {
  return lp_scenario_request_add_set(req, value, set_position, err);
}

enum { NSCENARIO_OPTS = 3 };

static void *field(void *opts, size_t at) { return (char *)opts + at; }

/* The scenario options a command takes: all three, --set alone, or none. */
static size_t first_scenario_opt(const lp_command *cmd) {
  return cmd->flags & LP_CMD_SCENARIO ? 0 : cmd->flags & LP_CMD_SETS ? 2 : NSCENARIO_OPTS;
}

static const lp_opt *find(const lp_command *cmd, const char *name, int *scenario) {
  for (size_t k = 0; k < cmd->nopts; k++)
    if (strcmp(cmd->opts[k].name, name) == 0)
      return *scenario = 0, &cmd->opts[k];
  for (size_t k = first_scenario_opt(cmd); k < NSCENARIO_OPTS; k++)
    if (strcmp(lp_cli_scenario_options[k].name, name) == 0)
      return *scenario = 1, &lp_cli_scenario_options[k];
  return NULL;
}

static size_t edit_distance(const char *a, const char *b) {
  size_t n = strlen(b), row[128];
  if (n >= sizeof row / sizeof row[0])
    return (size_t)-1;
  for (size_t j = 0; j <= n; j++)
    row[j] = j;
  for (size_t i = 1; a[i - 1]; i++) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= n; j++) {
      size_t up = row[j];
      size_t best = diag + (a[i - 1] != b[j - 1]);
      if (row[j] + 1 < best)
        best = row[j] + 1;
      if (row[j - 1] + 1 < best)
        best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[n];
}

const char *lp_cli_nearest(const char *s, const char *const *names, size_t n) {
  const char *best = NULL;
  size_t best_d = (size_t)-1;
  for (size_t k = 0; k < n; k++) {
    size_t d = edit_distance(s, names[k]);
    if (d < best_d)
      best = names[k], best_d = d;
  }
  /* Near: a third of the name's letters wrong at most (a typo, not another word). */
  return best && best_d <= (strlen(best) + 2) / 3 ? best : NULL;
}

static int unknown_option(const lp_command *cmd, const char *a, lp_error *err) {
  const char *names[128];
  size_t n = 0;
  for (size_t k = 0; k < cmd->nopts && n < 120; k++)
    names[n++] = cmd->opts[k].name;
  for (size_t k = first_scenario_opt(cmd); k < NSCENARIO_OPTS; k++)
    names[n++] = lp_cli_scenario_options[k].name;
  names[n++] = "--help";
  const char *near = lp_cli_nearest(a, names, n);
  if (near)
    return lp_fail(err, LP_BAD_INPUT, "lp %s: unknown option '%s' (did you mean %s?)", cmd->name, a,
                   near);
  return lp_fail(err, LP_BAD_INPUT, "lp %s: unknown option '%s' (lp %s --help lists them)",
                 cmd->name, a, cmd->name);
}

static int parse_count(const lp_opt *o, const char *v, long *out, lp_error *err) {
  char *end;
  long n = strtol(v, &end, 10);
  if (end == v || *end || (double)n < o->lo || (double)n > o->hi)
    return lp_fail(err, LP_BAD_INPUT, "%s '%s': expected an integer from %.0f to %.0f", o->name, v,
                   o->lo, o->hi);
  *out = n;
  return LP_OK;
}

static void describe_range(const lp_opt *o, char *buf, size_t n) {
  if (isinf(o->hi) && isinf(o->lo))
    snprintf(buf, n, "a number");
  else if (isinf(o->hi))
    snprintf(buf, n, "a number %s %g", o->open_lo ? ">" : ">=", o->lo);
  else
    snprintf(buf, n, "a number in %c%g, %g%c", o->open_lo ? '(' : '[', o->lo, o->hi,
             o->open_hi ? ')' : ']');
}

static int parse_real(const lp_opt *o, const char *v, double *out, lp_error *err) {
  char *end;
  double x = strtod(v, &end);
  int in = end != v && !*end && isfinite(x) && (o->open_lo ? x > o->lo : x >= o->lo) &&
           (o->open_hi ? x < o->hi : x <= o->hi);
  if (!in) {
    char range[96];
    describe_range(o, range, sizeof range);
    return lp_fail(err, LP_BAD_INPUT, "%s '%s': expected %s%s%s", o->name, v, range,
                   o->unit ? " " : "", o->unit ? o->unit : "");
  }
  *out = x;
  return LP_OK;
}

static void join_choices(const char *const *c, char *buf, size_t n) {
  size_t len = 0;
  buf[0] = '\0';
  for (int i = 0; c[i] && len < n; i++)
    len += (size_t)snprintf(buf + len, n - len, "%s%s",
                            i == 0     ? ""
                            : c[i + 1] ? ", "
                                       : " or ",
                            c[i]);
}

static int parse_choice(const lp_opt *o, const char *v, int *out, lp_error *err) {
  for (int i = 0; o->choices[i]; i++)
    if (strcmp(o->choices[i], v) == 0)
      return *out = i, LP_OK;
  char list[256];
  join_choices(o->choices, list, sizeof list);
  return lp_fail(err, LP_BAD_INPUT, "%s '%s': expected %s", o->name, v, list);
}

static int take_value(const lp_opt *o, void *target, const char *v, lp_error *err) {
  switch (o->kind) {
  case LP_OPT_FLAG:
    *(int *)field(target, o->at) = 1;
    return LP_OK;
  case LP_OPT_TEXT:
    *(const char **)field(target, o->at) = v;
    return LP_OK;
  case LP_OPT_COUNT:
    return parse_count(o, v, field(target, o->at), err);
  case LP_OPT_REAL:
    return parse_real(o, v, field(target, o->at), err);
  case LP_OPT_CHOICE:
    return parse_choice(o, v, field(target, o->at), err);
  case LP_OPT_LIST: {
    int *count = field(target, o->count_at);
    if (*count >= o->max)
      return lp_fail(err, LP_BAD_INPUT, "%s: at most %d", o->name, o->max);
    ((const char **)field(target, o->at))[(*count)++] = v;
    return LP_OK;
  }
  case LP_OPT_CALL:
    return o->call(field(target, o->at), v, err);
  }
  return LP_OK;
}

static int positional(const lp_command *cmd, void *opts, const char *a, lp_error *err) {
  int *n = field(opts, cmd->npositional_at);
  if (*n >= cmd->max_positional)
    return cmd->max_positional == 0
               ? lp_fail(err, LP_BAD_INPUT, "lp %s: unexpected argument '%s'", cmd->name, a)
               : lp_fail(err, LP_BAD_INPUT, "lp %s: takes %s, got one more: %s", cmd->name,
                         cmd->positional_help ? cmd->positional_help : "fewer arguments", a);
  ((const char **)field(opts, cmd->positional_at))[(*n)++] = a;
  return LP_OK;
}

int lp_cli_parse(const lp_command *cmd, void *opts, int argc, char **argv, int first, int position0,
                 lp_error *err) {
  for (int i = first; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
      return LP_CLI_HELP;
    if (a[0] != '-' || a[1] == '\0') {
      if (positional(cmd, opts, a, err) != LP_OK)
        return err->code;
      continue;
    }
    int scenario = 0;
    const lp_opt *o = find(cmd, a, &scenario);
    if (!o)
      return unknown_option(cmd, a, err);
    void *target = scenario ? field(opts, cmd->request_at) : opts;
    const char *v = NULL;
    if (o->kind != LP_OPT_FLAG) {
      if (i + 1 >= argc)
        return lp_fail(err, LP_BAD_INPUT, "%s needs a value (%s)", a, o->value);
      v = argv[++i];
      set_position = position0 + (i - first);
    }
    if (take_value(o, target, v, err) != LP_OK)
      return err->code;
  }
  if (cmd->max_positional > 0 && *(int *)field(opts, cmd->npositional_at) < cmd->min_positional)
    return lp_fail(err, LP_BAD_INPUT, "usage: lp %s %s (lp %s --help)", cmd->name, cmd->synopsis,
                   cmd->name);
  return LP_OK;
}

/* "FILE" or "reduced|multibody", as usage shows an option's value. */
static void value_text(const lp_opt *o, char *buf, size_t n) {
  if (o->kind == LP_OPT_FLAG) {
    buf[0] = '\0';
  } else if (o->kind == LP_OPT_CHOICE) {
    size_t len = 0;
    for (int i = 0; o->choices[i] && len < n; i++)
      len += (size_t)snprintf(buf + len, n - len, "%s%s", i ? "|" : "", o->choices[i]);
  } else {
    snprintf(buf, n, "%s", o->value ? o->value : "VALUE");
  }
}

/* Prints text in lines of at most width columns, each after indent spaces
 * but the first, which continues from column `at`. */
static void wrap(FILE *out, const char *text, int at, int indent, int width) {
  int col = at;
  while (*text) {
    size_t word = strcspn(text, " ");
    if (col > indent && col + 1 + (int)word > width) {
      fprintf(out, "\n%*s", indent, "");
      col = indent;
    } else if (col > indent || (col == indent && at > indent)) {
      fputc(' ', out);
      col++;
    }
    fprintf(out, "%.*s", (int)word, text);
    col += (int)word;
    text += word;
    while (*text == ' ')
      text++;
  }
  fputc('\n', out);
}

enum { HELP_INDENT = 30, HELP_WIDTH = 100 };

static void print_opt(const lp_opt *o, FILE *out) {
  char value[160], head[256], text[2048];
  value_text(o, value, sizeof value);
  snprintf(head, sizeof head, "  %s%s%s", o->name, value[0] ? " " : "", value);
  size_t n = (size_t)snprintf(text, sizeof text, "%s", o->help);
  if ((o->kind == LP_OPT_LIST || o->kind == LP_OPT_CALL) && !strstr(o->help, "repeatable"))
    n += (size_t)snprintf(text + n, sizeof text - n, " (repeatable)");
  if (o->kind == LP_OPT_COUNT)
    n += (size_t)snprintf(text + n, sizeof text - n, "; %.0f to %.0f", o->lo, o->hi);
  if (o->kind == LP_OPT_REAL) {
    char range[96];
    describe_range(o, range, sizeof range);
    n += (size_t)snprintf(text + n, sizeof text - n, "; %s", range);
  }
  if (o->unit)
    n += (size_t)snprintf(text + n, sizeof text - n, ", %s", o->unit);
  if (o->fallback)
    snprintf(text + n, sizeof text - n, " [default: %s]", o->fallback);
  int at = (int)strlen(head);
  fputs(head, out);
  if (at >= HELP_INDENT) {
    fprintf(out, "\n%*s", HELP_INDENT, "");
    at = HELP_INDENT;
  } else {
    fprintf(out, "%*s", HELP_INDENT - at, "");
    at = HELP_INDENT;
  }
  wrap(out, text, at, HELP_INDENT, HELP_WIDTH);
}

void lp_cli_print_help(const lp_command *cmd, FILE *out) {
  fprintf(out, "usage: lp %s", cmd->name);
  wrap(out, cmd->synopsis, 9 + (int)strlen(cmd->name), 4, HELP_WIDTH);
  fprintf(out, "\n%s.\n", cmd->summary);
  if (cmd->about) {
    fputc('\n', out);
    wrap(out, cmd->about, 0, 0, HELP_WIDTH);
  }
  if (cmd->positional_help)
    fprintf(out, "\narguments: %s\n", cmd->positional_help);
  if (cmd->nopts)
    fprintf(out, "\noptions:\n");
  for (size_t k = 0; k < cmd->nopts; k++)
    print_opt(&cmd->opts[k], out);
  if (first_scenario_opt(cmd) < NSCENARIO_OPTS)
    fprintf(out, "\nscenario options:\n");
  for (size_t k = first_scenario_opt(cmd); k < NSCENARIO_OPTS; k++)
    print_opt(&lp_cli_scenario_options[k], out);
  fprintf(out, "\n  -h, --help                  this help\n\nExit codes: 0 success, 1 a "
               "comparison exceeded a --tol tolerance, 2 bad input,\n3 the simulation failed.\n");
}

static const char *completion_kind(const lp_opt *o) {
  if (o->kind == LP_OPT_FLAG)
    return "flag";
  if (o->kind == LP_OPT_CHOICE)
    return "choice";
  if (o->value && (strstr(o->value, "FILE") || strstr(o->value, ".csv") ||
                   strstr(o->value, ".gif") || strstr(o->value, ".png")))
    return "file";
  if (o->value && strstr(o->value, "DIR"))
    return "dir";
  return "word";
}

static void completion_line(const lp_opt *o, FILE *out) {
  fprintf(out, "%s %s", o->name, completion_kind(o));
  for (int i = 0; o->kind == LP_OPT_CHOICE && o->choices[i]; i++)
    fprintf(out, " %s", o->choices[i]);
  fputc('\n', out);
}

void lp_cli_print_completion(const lp_command *cmd, FILE *out) {
  for (size_t k = 0; k < cmd->nopts; k++)
    completion_line(&cmd->opts[k], out);
  if (cmd->flags & LP_CMD_SCENARIO) {
    completion_line(&lp_cli_scenario_options[0], out);
    const lp_key_def *preset = lp_key_find("reduced", "preset", NULL);
    fprintf(out, "--preset choice");
    for (int i = 0; preset && preset->choices[i]; i++)
      fprintf(out, " %s", preset->choices[i]);
    fputc('\n', out);
  }
  if (first_scenario_opt(cmd) < NSCENARIO_OPTS)
    fprintf(out, "--set word\n");
  fprintf(out, "--help flag\n");
}
