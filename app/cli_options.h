/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The command line's one option parser. Every command declares its options
 * once, in a table: the name, the kind of value and its bounds, where the
 * value goes in the command's options struct, its help line, its default
 * and unit. The same table parses the arguments, rejects what is wrong with
 * the option's name (and the nearest known option for a misspelt one),
 * prints `lp CMD --help`, feeds the man page and the shell completion. */
#ifndef LP_CLI_OPTIONS_H
#define LP_CLI_OPTIONS_H

#include <stddef.h>
#include <stdio.h>

#include "lp_error.h"
#include "scenario_request.h"

typedef enum {
  LP_OPT_FLAG,   /* no value: the int at offset becomes 1 */
  LP_OPT_TEXT,   /* a string (const char *) */
  LP_OPT_COUNT,  /* a whole number in [lo, hi] (long) */
  LP_OPT_REAL,   /* a finite number in lo..hi (double), each end open or closed */
  LP_OPT_CHOICE, /* one of choices (int: its index) */
  LP_OPT_LIST,   /* repeatable: strings (const char *[max]) counted in the int at count_at */
  LP_OPT_CALL    /* repeatable: each value handed to call() */
} lp_opt_kind;

typedef struct lp_opt {
  const char *name; /* "--out" */
  lp_opt_kind kind;
  const char *value;          /* what the value is, as usage shows it ("FILE"); NULL for a flag */
  const char *help;           /* one line */
  const char *fallback;       /* what holds without the option (shown as the default), or NULL */
  const char *unit;           /* the value's unit, or NULL */
  size_t at;                  /* the field in the command's options struct */
  double lo, hi;              /* COUNT and REAL bounds */
  int open_lo, open_hi;       /* REAL: lo or hi itself excluded */
  const char *const *choices; /* CHOICE: names, NULL-terminated */
  int max;                    /* LIST: capacity */
  size_t count_at;            /* LIST: the int that counts the values */
  int (*call)(void *opts, const char *value, lp_error *err); /* CALL */
} lp_opt;

/* Which options a command takes besides its own. */
enum {
  LP_CMD_SCENARIO = 1, /* --scenario, --preset, --set into the lp_scenario_request at request_at */
  LP_CMD_SETS = 2      /* --set alone, likewise */
};

typedef struct lp_command {
  const char *name;     /* "fit", "sweep merge" */
  const char *summary;  /* one line, for lp --help */
  const char *synopsis; /* the arguments, for the usage line */
  const char *about;    /* a paragraph for lp CMD --help, or NULL */
  const lp_opt *opts;
  size_t nopts;
  unsigned flags;
  size_t request_at; /* LP_CMD_SCENARIO: where the lp_scenario_request lives */
  /* Positional arguments (not starting with '-'): stored as const char *
   * in an array at positional_at, counted in the int at npositional_at. */
  int min_positional, max_positional;
  size_t positional_at, npositional_at;
  const char *positional_help; /* what they are, for --help */
  size_t size;                 /* sizeof the options struct */
  void (*init)(void *opts);    /* defaults before parsing, or NULL */
  int (*run)(void *opts, lp_error *err);
} lp_command;

/* The scenario options (--scenario, --preset, --set; in commands.c with
 * every other option), and --set's parser, which records the argument's
 * place on the command line for messages. */
extern const lp_opt lp_cli_scenario_options[3];
int lp_cli_add_set(void *request, const char *value, lp_error *err);

/* Parses argv[first..argc) into opts (already initialised). position0 is
 * argv[first]'s place on the whole command line (lp = 0), for messages that
 * name a --set argument. Returns LP_OK, LP_BAD_INPUT with err set, or
 * LP_CLI_HELP when --help or -h was given. */
enum { LP_CLI_HELP = 100 };
int lp_cli_parse(const lp_command *cmd, void *opts, int argc, char **argv, int first, int position0,
                 lp_error *err);

/* `lp CMD --help`: usage, the paragraph, every option with its default and unit. */
void lp_cli_print_help(const lp_command *cmd, FILE *out);
/* The options and the values they take, for the shell completion: one line
 * per option, "NAME KIND [CHOICE...]" (KIND: flag, file, dir, word, choice). */
void lp_cli_print_completion(const lp_command *cmd, FILE *out);

/* The nearest of n names to s by edit distance, or NULL when none is near. */
const char *lp_cli_nearest(const char *s, const char *const *names, size_t n);

#define LP_OPT_AT(type, field) offsetof(type, field)

#endif
