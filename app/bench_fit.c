/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp bench fit: what a fit and a Monte Carlo cost, in one invocation, so that
 * the ratios hold on a noisy machine: the reduced model's trajectory fit with
 * 1, 2 and 3 free parameters (its cost per parameter), CVODES sensitivities
 * against differences for its Jacobian, the report's drop table, the chain's
 * model evaluation and Jacobian for that table, and lp uncertainty's samples
 * on 1 and 2 threads. Written to results/bench/fit.md. */
#include <stdio.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "atomic_file.h"
#include "bench.h"
#include "cli_common.h"
#include "data_dir.h"
#include "fit_task.h"
#include "sweep.h"

typedef struct timing {
  double wall; /* s, median of the repeats */
  long runs;   /* model runs of one fit */
  double value[LP_FIT_MAX_PARAMS];
  int ok;
} timing;

/* A fit of one data file as lp fit would set it up, on the experiment with
 * the chain's N segments, the free keys given. */
static int prepare_fit(const char *file, lp_model_kind model, const char *const *free, int np,
                       lp_jac_method jac, int starts, int segments, lp_fit_task_request *rq,
                       lp_fit_task *task, lp_error *err) {
  memset(rq, 0, sizeof *rq);
  static char set[64];
  snprintf(set, sizeof set, "multibody.segments=%d", segments);
  if (lp_scenario_request_add_set(&rq->scenario, set, 0, err) != LP_OK)
    return err->code;
  rq->model = model;
  rq->files[rq->nfiles++] = file;
  for (int j = 0; j < np; j++)
    rq->free[rq->nfree++] = free[j];
  rq->data.reading = LP_MEASURE_DROP;
  rq->jacobian = jac;
  rq->starts = starts;
  return lp_fit_task_prepare(rq, task, err);
}

/* Times `repeats` fits of a dataset, from `starts` starts. */
static timing time_fit(const char *file, lp_model_kind model, const char *const *free, int np,
                       lp_jac_method jac, int starts, int repeats, int segments) {
  timing t = {0, 0, {0}, 0};
  static lp_fit_task_request rq;
  static lp_fit_task task;
  lp_error err;
  lp_error_clear(&err);
  double walls[16];
  int n = 0;
  for (; n < repeats && n < 16; n++) {
    if (prepare_fit(file, model, free, np, jac, starts, segments, &rq, &task, &err) != LP_OK)
      break;
    double t0 = lp_bench_now();
    int rc = lp_fit_task_run(&rq, &task, &err);
    walls[n] = lp_bench_now() - t0;
    t.ok = rc == LP_OK;
    t.runs = task.fm.runs;
    memcpy(t.value, task.res.value, sizeof t.value);
    lp_fit_task_free(&task);
    if (!t.ok)
      break;
  }
  if (t.ok)
    t.wall = lp_bench_summarize(walls, n).median;
  return t;
}

/* Seconds for the chain's model values and Jacobian of the report's table. */
static int time_chain_eval(const char *table, int segments, double *t_values, double *t_jac,
                           lp_error *err) {
  static lp_fit_task_request rq;
  static lp_fit_task task;
  const char *free[] = {"rod.mu=0.02:1.2"};
  int rc = prepare_fit(table, LP_MODEL_MULTIBODY, free, 1, LP_JAC_FINITE_DIFFERENCES, 1, segments,
                       &rq, &task, err);
  double theta = 0.257, v[64], J[64];
  double t0 = lp_bench_now();
  if (rc == LP_OK)
    rc = lp_fit_model_eval(&task.fm, &theta, v, NULL, err);
  *t_values = lp_bench_now() - t0;
  t0 = lp_bench_now();
  if (rc == LP_OK)
    rc = lp_fit_model_eval(&task.fm, &theta, NULL, J, err);
  *t_jac = lp_bench_now() - t0;
  lp_fit_task_free(&task);
  return rc;
}

/* Seconds for n Monte Carlo samples of the reduced model through the sweep
 * engine on `threads` threads. */
static double time_mc(int n, int threads) {
  static lp_sweep sw;
  memset(&sw, 0, sizeof sw);
  lp_error err;
  lp_error_clear(&err);
  lp_builder_init(&sw.base, LP_BASE_EXPERIMENT);
  sw.models = LP_SWEEP_REDUCED;
  sw.samples = (size_t)n;
  sw.seed = 1;
  lp_sweep_add_random(&sw, "rod.mu=0.01", &err);
  lp_sweep_add_random(&sw, "release.free_length=0.005", &err);
  lp_sweep_prepare(&sw, &err);
  double t0 = lp_bench_now();
#ifdef _OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
#pragma omp parallel
  {
    lp_reduced_workspace ws;
    lp_error e;
    lp_error_clear(&e);
    lp_reduced_workspace_init(&ws, &e);
#pragma omp for schedule(dynamic, 16)
    for (int i = 0; i < n; i++) {
      lp_scenario sc;
      lp_run_summary sum;
      lp_traj tr = {0};
      lp_error ei;
      lp_error_clear(&ei);
      if (lp_sweep_scenario(&sw, (size_t)i, &sc, &ei) == LP_OK)
        lp_run_model(LP_MODEL_REDUCED, &ws, &sc, &tr, &sum, &ei);
      lp_traj_free(&tr);
    }
    lp_reduced_workspace_free(&ws);
  }
  double t = lp_bench_now() - t0;
  lp_sweep_free(&sw);
  return t;
}

int lp_bench_fit(const char *out_dir, int quick, lp_error *err) {
  char traj[4200], table[4200];
  if (lp_data_path(traj, sizeof traj, "examples/fit_trajectory.csv", err) != LP_OK ||
      lp_data_path(table, sizeof table, "reference/paper_table.csv", err) != LP_OK)
    return err->code;
  lp_atomic_file f;
  if (lp_bench_report_open(&f, out_dir, "fit.md", err) != LP_OK)
    return err->code;
  FILE *o = f.fp;
  const int rep = quick ? 3 : 9;
  static const char *const fr[3] = {"rod.mu=0.05:0.6", "release.free_length=0.3:0.6",
                                    "bobs.m=0.002:0.008"};
  fprintf(o,
          "# What fits and Monte Carlo cost\n\n`lp bench fit%s` (medians of %d repeats, all in "
          "one invocation; 2 cores).\n\n",
          quick ? " --quick" : "", rep);
  fprintf(o, "## Reduced model, trajectory CSV (tests/fixtures/fit_trajectory.csv, 123 values), "
             "one start\n\n| free parameters | Jacobian | wall (ms) | model runs | ms per "
             "parameter | ms per run |\n|---|---|---|---|---|---|\n");
  timing sens[3];
  for (int np = 1; np <= 3; np++) {
    for (int jac = 0; jac < 2; jac++) {
      timing t = time_fit(traj, LP_MODEL_REDUCED, fr, np,
                          jac ? LP_JAC_FINITE_DIFFERENCES : LP_JAC_SENSITIVITIES, 1, rep, 250);
      if (!jac)
        sens[np - 1] = t;
      if (!t.ok) {
        fprintf(o, "| %d | %s | failed | | | |\n", np, jac ? "differences" : "CVODES");
        continue;
      }
      fprintf(o, "| %d | %s | %.1f | %ld | %.1f | %.3f |\n", np,
              jac ? "central differences" : "CVODES sensitivities", 1e3 * t.wall, t.runs,
              1e3 * t.wall / np, 1e3 * t.wall / (double)t.runs);
    }
  }
  if (sens[0].ok && sens[1].ok && sens[2].ok)
    fprintf(o,
            "\nA 2-parameter fit: %.0f ms (target: well under a second). Cost per added "
            "parameter: %.1f ms (1 to 2), %.1f ms (2 to 3).\n",
            1e3 * sens[1].wall, 1e3 * (sens[1].wall - sens[0].wall),
            1e3 * (sens[2].wall - sens[1].wall));
  timing tab = time_fit(table, LP_MODEL_REDUCED, fr, 2, LP_JAC_SENSITIVITIES, 6, rep, 250);
  fprintf(o, "\n## The report's table (24 trials), reduced model, rod.mu and L, 6 starts\n\n");
  if (tab.ok)
    fprintf(o, "%.0f ms, %ld model runs (%.2f ms per run).\n", 1e3 * tab.wall, tab.runs,
            1e3 * tab.wall / (double)tab.runs);
  if (!quick) {
    double tv = 0, tj = 0;
    lp_error e;
    lp_error_clear(&e);
    if (time_chain_eval(table, 150, &tv, &tj, &e) == LP_OK)
      fprintf(o,
              "\n## The chain on the report's table (N = 150, 4 rows run to their arrest, 2 "
              "threads)\n\nModel values: %.1f s; Jacobian for one parameter (8 runs): %.1f s. A "
              "1-parameter fit takes about 5 iterations of values and Jacobian: %.1f "
              "minutes.\n",
              tv, tj, 5 * (tv + tj) / 60);
    else
      fprintf(o, "\nThe chain's evaluation failed: %s\n", e.msg);
  }
  int n = quick ? 1000 : 4000;
  double t1 = time_mc(n, 1), t2 = time_mc(n, 2);
  fprintf(o,
          "\n## Monte Carlo (lp uncertainty's samples through the sweep engine), reduced "
          "model, trajectories kept\n\n| threads | %d samples (s) | samples per second | "
          "speed-up |\n|---|---|---|---|\n| 1 | %.3f | %.0f | 1 |\n| 2 | %.3f | %.0f | %.2f |\n",
          n, t1, n / t1, t2, n / t2, t1 / t2);
  if (lp_atomic_commit(&f, err) != LP_OK)
    return err->code;
  lp_cli_print_file(f.path);
  return LP_OK;
}
