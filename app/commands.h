/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The commands' option structs (what each command's option table fills)
 * and the functions that do each command's work. One struct per command;
 * commands.c holds the tables and the definitions, cmd_*.c the work. */
#ifndef LP_COMMANDS_H
#define LP_COMMANDS_H

#include "animate.h"
#include "cli_common.h"
#include "compare.h"
#include "data.h"
#include "fit_task.h"
#include "study.h"
#include "sweep.h"
#include "uncertainty.h"

typedef struct run_opts {
  lp_scenario_request req;
  const char *out, *json, *nodes;
} run_opts;

typedef struct compare_opts {
  const char *files[2];
  int nfiles;
  const char *json, *plot;
  lp_tolerances tol;
} compare_opts;

typedef struct validate_opts {
  lp_scenario_request req;
  const char *out_dir;
  const char *ablation_dir;
  const char *reference; /* an existing trajectory instead of running the multibody model */
  int ablate;
  lp_tolerances tol;
} validate_opts;

typedef struct paper_opts {
  lp_scenario_request req;
  const char *out_dir, *table;
  int no_multibody;
} paper_opts;

typedef struct sweep_opts {
  lp_cli_sweep_job job;
  int model;
  long samples, seed;
} sweep_opts;

/* lp sweep merge --out OUT SHARD... */
enum { MAX_SHARDS = 1024 };

typedef struct merge_opts {
  const char *out;
  const char *shards[MAX_SHARDS];
  int nshards;
} merge_opts;

/* lp study experiment */
typedef struct experiment_opts {
  const char *out_dir, *data_path;
  int models; /* 0 reduced, 1 multibody, 2 both */
  long segments;
} experiment_opts;

typedef struct fit_opts {
  lp_fit_task_request rq; /* the data, the scenario, the free keys, sigma, fd_step */
  const char *out_dir, *json;
  int model, reading, jacobian, quiet;
  long starts, threads;
} fit_opts;

typedef struct sensitivity_opts {
  lp_scenario_request req;
  const char *json, *keys;
  int model, check;
  long threads;
  double step;
} sensitivity_opts;

typedef struct uncertainty_opts {
  lp_uncertainty_task_request rq; /* the scenario, the samples, the data and its tracks */
  lp_sweep sw;                    /* the random keys */
  const char *out_dir, *json;
  int model, quiet;
  long seed, threads;
} uncertainty_opts;

typedef struct animate_opts {
  lp_scenario_request req;
  const char *files[LP_ANIM_MAX_RUNS], *nodes[LP_ANIM_MAX_RUNS], *labels[LP_ANIM_MAX_RUNS];
  int nfiles, nlabels;
  const char *out, *still, *size;
  double fps, slow, t_start, t_end, still_time;
  int width, height;
} animate_opts;

typedef struct bench_opts {
  const char *names[1];
  int nnames;
  const char *out_dir;
  int quick, quiet;
} bench_opts;

/* --model of lp sweep and lp study experiment: reduced, multibody or both. */
extern const char *const lp_cli_model_sets[];

int lp_cli_cmd_reduced(void *opts, lp_error *err);
int lp_cli_cmd_multibody(void *opts, lp_error *err);
int lp_cli_cmd_compare(void *opts, lp_error *err);
int lp_cli_cmd_validate(void *opts, lp_error *err);
int lp_cli_cmd_paper(void *opts, lp_error *err);
int lp_cli_cmd_sweep(void *opts, lp_error *err);
int lp_cli_cmd_sweep_merge(void *opts, lp_error *err);
int lp_cli_cmd_study(void *opts, lp_error *err);
int lp_cli_cmd_study_experiment(void *opts, lp_error *err);
int lp_cli_cmd_fit(void *opts, lp_error *err);
int lp_cli_cmd_sensitivity(void *opts, lp_error *err);
int lp_cli_cmd_uncertainty(void *opts, lp_error *err);
int lp_cli_cmd_animate(void *opts, lp_error *err);
int lp_cli_cmd_bench(void *opts, lp_error *err);
int lp_cli_cmd_keys(void *opts, lp_error *err);

#endif
