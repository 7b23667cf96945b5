/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp: the looping-pendulum harness. One executable, one command per job;
 * every command's options live in its own table (cli_options.h). */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "cli_common.h"
#include "lp/lp.h"

static const lp_command *const commands[] = {
    &lp_cmd_reduced,     &lp_cmd_multibody,   &lp_cmd_compare,
    &lp_cmd_validate,    &lp_cmd_paper,       &lp_cmd_sweep,
    &lp_cmd_sweep_merge, &lp_cmd_study,       &lp_cmd_study_experiment,
    &lp_cmd_fit,         &lp_cmd_sensitivity, &lp_cmd_uncertainty,
    &lp_cmd_animate,     &lp_cmd_bench,       &lp_cmd_keys,
};
enum { NCOMMANDS = sizeof commands / sizeof commands[0] };

static void usage(FILE *out) {
  fprintf(out, "usage: lp COMMAND [options]\n\n"
               "The looping-pendulum harness: the report's reduced model (SUNDIALS) and a\n"
               "multibody chain (Open Dynamics Engine) of the same scenario, and how far apart\n"
               "they are.\n\ncommands:\n");
  for (size_t k = 0; k < NCOMMANDS; k++)
    fprintf(out, "  %-18s %s\n", commands[k]->name, commands[k]->summary);
  fprintf(out, "\n  lp COMMAND --help and lp help COMMAND print a command's options, with their\n"
               "  defaults and units; lp --version prints the version.\n\n"
               "Exit codes: 0 success, 1 a comparison exceeded a --tol tolerance, 2 bad input,\n"
               "3 the simulation failed.\n");
}

/* The command argv names: two words ("sweep merge") before one. */
static const lp_command *lookup(int argc, char **argv, int at, int *words) {
  for (size_t k = 0; k < NCOMMANDS; k++) {
    const char *name = commands[k]->name, *space = strchr(name, ' ');
    if (space && at + 1 < argc && strncmp(argv[at], name, (size_t)(space - name)) == 0 &&
        argv[at][space - name] == '\0' && strcmp(argv[at + 1], space + 1) == 0)
      return *words = 2, commands[k];
  }
  for (size_t k = 0; k < NCOMMANDS; k++)
    if (strcmp(argv[at], commands[k]->name) == 0)
      return *words = 1, commands[k];
  return NULL;
}

static int unknown_command(const char *name) {
  const char *names[NCOMMANDS];
  for (size_t k = 0; k < NCOMMANDS; k++)
    names[k] = commands[k]->name;
  const char *near = lp_cli_nearest(name, names, NCOMMANDS);
  fprintf(stderr, "lp: error: unknown command '%s'%s%s%s\n", name, near ? " (did you mean " : "",
          near ? near : "", near ? "?)" : " (lp --help lists them)");
  return 2;
}

/* lp help [COMMAND...] */
static int help(int argc, char **argv) {
  if (argc < 3) {
    usage(stdout);
    return 0;
  }
  int words;
  const lp_command *cmd = lookup(argc, argv, 2, &words);
  if (!cmd)
    return unknown_command(argv[2]);
  lp_cli_print_help(cmd, stdout);
  return 0;
}

/* lp __complete [COMMAND]: what the bash completion offers. */
static int complete(int argc, char **argv) {
  int words;
  const lp_command *cmd = argc > 2 ? lookup(argc, argv, 2, &words) : NULL;
  if (!cmd) {
    for (size_t k = 0; k < NCOMMANDS; k++)
      if (!strchr(commands[k]->name, ' '))
        printf("%s\n", commands[k]->name);
    printf("help\n");
    return 0;
  }
  lp_cli_print_completion(cmd, stdout);
  return 0;
}

static void on_signal(int sig) {
  lp_atomic_abort_all();
  signal(sig, SIG_DFL);
  raise(sig);
}

int main(int argc, char **argv) {
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const char *a = argv[1];
  if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0 || strcmp(a, "help") == 0)
    return help(argc, argv);
  if (strcmp(a, "--version") == 0 || strcmp(a, "-V") == 0) {
    printf("lp (looping-pendulum harness) %d.%d.%d\n", LP_VERSION_MAJOR, LP_VERSION_MINOR,
           LP_VERSION_PATCH);
    return 0;
  }
  if (strcmp(a, "__complete") == 0)
    return complete(argc, argv);
  int words;
  const lp_command *cmd = lookup(argc, argv, 1, &words);
  if (!cmd)
    return unknown_command(a);
  return lp_cli_run(cmd, argc, argv, 1 + words);
}
