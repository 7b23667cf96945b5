/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the commands share: their declarations, the error report with its
 * exit code, the progress line, and printing a file the command wrote. */
#ifndef LP_CLI_COMMON_H
#define LP_CLI_COMMON_H

#include <stdio.h>

#include "cli_options.h"
#include "paths.h"
#include "progress.h"
#include "run_model.h"
#include "scenario_request.h"
#include "sweep.h"

/* Prints "lp: error: ..." (or "simulation failed", "tolerance exceeded")
 * and returns the exit code. */
int lp_cli_report(const lp_error *err);

/* --model reduced|multibody, as the commands' CHOICE options give it. */
extern const char *const lp_cli_model_names[];

/* A progress line on stderr, redrawn in place, only when stderr is a
 * terminal and quiet is 0; elsewhere nothing. what names the job ("lp
 * sweep"), unit its units ("points"). */
typedef struct lp_cli_progress {
  lp_progress progress; /* what the engines call */
  const char *what, *unit;
  int shown;
} lp_cli_progress;
const lp_progress *lp_cli_progress_start(lp_cli_progress *p, const char *what, const char *unit,
                                         int quiet);
/* Ends the line if one was drawn. */
void lp_cli_progress_end(lp_cli_progress *p);

/* Copies a text file to stdout (the Markdown a command wrote). */
void lp_cli_print_file(const char *path);

/* A sweep into a file, as lp sweep runs it (and lp study its sweeps). The
 * caller sets sw's models, tolerances and random keys; the rest is built
 * here from req, vary and also. */
typedef struct lp_cli_sweep_job {
  lp_sweep sw;
  lp_scenario_request req;
  const char *vary[LP_SWEEP_MAX_AXES];
  int nvary;
  const char *also; /* --also-preset, or NULL */
  const char *out;
  long shard_k, shard_n, threads; /* shard k of n (1/1: all), threads (0: all cores) */
  int resume, quiet;
} lp_cli_sweep_job;
int lp_cli_sweep_run(lp_cli_sweep_job *job, lp_error *err);

/* The commands, one file each. */
extern const lp_command lp_cmd_reduced, lp_cmd_multibody, lp_cmd_compare, lp_cmd_validate,
    lp_cmd_paper, lp_cmd_sweep, lp_cmd_sweep_merge, lp_cmd_bench, lp_cmd_study,
    lp_cmd_study_experiment, lp_cmd_fit, lp_cmd_sensitivity, lp_cmd_uncertainty, lp_cmd_animate,
    lp_cmd_keys;

/* Runs a command on its arguments (argv[first..argc)), as lp does. */
int lp_cli_run(const lp_command *cmd, int argc, char **argv, int first);

#endif
