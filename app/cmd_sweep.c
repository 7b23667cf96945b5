/* lp sweep: a parameter grid in parallel, deterministic (rows in point
 * order whatever the thread count), shardable (--shard K/N, joined by lp
 * sweep merge) and resumable (runner/sweep_shard.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "commands.h"
#include "sweep.h"

/* The base scenario (built and checked once, then copied for each point),
 * and that of --also-preset: the same base, file and --set, the other preset. */
static int build_bases(lp_cli_sweep_job *o, lp_error *err) {
  lp_sweep *sw = &o->sw;
  lp_scenario check;
  char desc[512];
  lp_base base = sw->models & LP_SWEEP_MULTIBODY ? LP_BASE_EXPERIMENT : LP_BASE_SCRIPT;
  o->req.runs_multibody = (sw->models & LP_SWEEP_MULTIBODY) != 0;
  if (lp_scenario_build(&o->req, base, &check, desc, sizeof desc, err) != LP_OK)
    return err->code;
  lp_builder_init(&sw->base, LP_BASE_SCRIPT);
  sw->base.sc = check;
  sw->base.for_multibody = o->req.runs_multibody;
  if (o->also) {
    sw->also = 1;
    snprintf(sw->also_name, sizeof sw->also_name, "%s", o->also);
    lp_scenario_request *also_req = malloc(sizeof *also_req);
    if (!also_req)
      return lp_fail(err, LP_BAD_INPUT, "out of memory");
    *also_req = o->req;
    also_req->preset = sw->also_name;
    also_req->runs_multibody = 0;
    lp_scenario also_check;
    int rc = lp_scenario_build(also_req, base, &also_check, desc, sizeof desc, err);
    free(also_req);
    if (rc != LP_OK)
      return rc;
    lp_builder_init(&sw->also_base, LP_BASE_SCRIPT);
    sw->also_base.sc = also_check;
  }
  return LP_OK;
}

int lp_cli_sweep_run(lp_cli_sweep_job *o, lp_error *err) {
  lp_sweep *sw = &o->sw;
  if (!o->out)
    return lp_fail(err, LP_BAD_INPUT, "lp sweep: --out FILE is required");
  if (lp_output_probe(o->out, err) != LP_OK || build_bases(o, err) != LP_OK)
    return err->code;
  for (int k = 0; k < o->nvary; k++)
    if (lp_sweep_add_axis(sw, o->vary[k], err) != LP_OK)
      return err->code;
  if (lp_sweep_prepare(sw, err) != LP_OK)
    return err->code;
  lp_shard sh = lp_sweep_shard(sw, (size_t)o->shard_k, (size_t)o->shard_n);
  lp_cli_progress progress;
  lp_shard_run r = {o->resume,
                    (int)o->threads,
                    lp_cli_progress_start(&progress, "lp sweep", "points", o->quiet),
                    0,
                    0,
                    0};
  int rc = lp_sweep_run_shard(sw, &sh, o->out, &r, err);
  lp_cli_progress_end(&progress);
  if (rc == LP_OK)
    printf("lp sweep: %zu point%s (%zu run now, %zu resumed) of %zu in shard %ld/%ld, %zu failed, "
           "%.3g s; wrote %s\n",
           sh.count, sh.count == 1 ? "" : "s", r.ran, sh.count - r.ran, sw->npoints, o->shard_k,
           o->shard_n, r.failed, r.seconds, o->out);
  lp_sweep_free(sw);
  return rc;
}

int lp_cli_cmd_sweep(void *opts, lp_error *err) {
  sweep_opts *o = opts;
  o->job.sw.models = o->model + 1; /* LP_SWEEP_REDUCED, _MULTIBODY, _BOTH */
  o->job.sw.samples = (size_t)o->samples;
  o->job.sw.seed = (unsigned long)o->seed;
  return lp_cli_sweep_run(&o->job, err);
}

int lp_cli_cmd_sweep_merge(void *opts, lp_error *err) {
  merge_opts *o = opts;
  if (!o->out)
    return lp_fail(err, LP_BAD_INPUT, "usage: lp sweep merge --out OUT.csv SHARD.csv...");
  if (lp_output_probe(o->out, err) != LP_OK)
    return err->code;
  size_t written, added[MAX_SHARDS];
  int rc = lp_sweep_merge(o->shards, (size_t)o->nshards, o->out, &written, added, err);
  if (rc != LP_OK)
    return rc;
  for (int k = 0; k < o->nshards; k++)
    if (added[k] == 0)
      fprintf(stderr, "lp sweep merge: %s adds no new points\n", o->shards[k]);
  printf("merged %zu points from %d file%s into %s\n", written, o->nshards,
         o->nshards == 1 ? "" : "s", o->out);
  return LP_OK;
}
