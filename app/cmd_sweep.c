/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp sweep: a parameter grid in parallel, deterministic (rows in point
 * order whatever the thread count), shardable (--shard K/N, joined by lp
 * sweep merge) and resumable (runner/sweep_shard.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "commands.h"
#include "sweep.h"

/* The preset a --set's key belongs to (lp_key_owner_preset), or NULL. */
static const char *set_owner(const char *assignment) {
  char section[64], name[64];
  const char *dot = strchr(assignment, '.'), *eq = strchr(assignment, '=');
  if (!dot || !eq || dot > eq || dot - assignment >= (long)sizeof section ||
      eq - dot - 1 >= (long)sizeof name)
    return NULL;
  snprintf(section, sizeof section, "%.*s", (int)(dot - assignment), assignment);
  snprintf(name, sizeof name, "%.*s", (int)(eq - dot - 1), dot + 1);
  return lp_key_owner_preset(section, name);
}

static int among_also(const lp_sweep *sw, const char *preset) {
  for (size_t a = 0; a < sw->nalso; a++)
    if (strcmp(sw->also_name[a], preset) == 0)
      return 1;
  return 0;
}

/* The request of one run: every --set but those of keys that belong to
 * another preset's runs. run_preset NULL: the main run before its preset is
 * known (no preset's keys at all); main: the main run, which also keeps a
 * preset's key that no run of that preset would take, for its rules to refuse
 * (exit 2 naming the argument). */
static void request_for(const lp_scenario_request *all, const lp_sweep *sw, const char *run_preset,
                        int main, lp_scenario_request *out) {
  *out = *all;
  out->nsets = 0;
  for (int k = 0; k < all->nsets; k++) {
    const char *owner = set_owner(all->sets[k]);
    int keep = !owner || (run_preset && strcmp(owner, run_preset) == 0) ||
               (run_preset && main && !among_also(sw, owner));
    if (keep) {
      out->sets[out->nsets] = all->sets[k];
      out->set_position[out->nsets++] = all->set_position[k];
    }
  }
}

/* The base scenario (built and checked once, then copied for each point),
 * and those of the --also-presets: the same base, file and --set, each other
 * preset. A --set of a key that belongs to one preset (reduced.links: links)
 * goes to the runs of that preset alone, the main one's or an
 * --also-preset's, so that `--preset corrected --also-preset links --set
 * reduced.links=16` sets the links runs' K. */
static int build_bases(lp_cli_sweep_job *o, lp_error *err) {
  lp_sweep *sw = &o->sw;
  if (o->also && lp_sweep_add_also(sw, o->also, err) != LP_OK)
    return err->code;
  lp_scenario check;
  char desc[512];
  lp_base base = sw->models & LP_SWEEP_MULTIBODY ? LP_BASE_EXPERIMENT : LP_BASE_SCRIPT;
  o->req.runs_multibody = (sw->models & LP_SWEEP_MULTIBODY) != 0;
  lp_scenario_request *req = malloc(sizeof *req);
  if (!req)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  request_for(&o->req, sw, NULL, 1, req); /* the main run's preset, from everything else */
  int rc = lp_scenario_build(req, base, &check, desc, sizeof desc, err);
  if (rc == LP_OK) {
    request_for(&o->req, sw, lp_preset_name(check.reduced.preset), 1, req);
    rc = lp_scenario_build(req, base, &check, desc, sizeof desc, err);
  }
  if (rc == LP_OK) {
    lp_builder_init(&sw->base, LP_BASE_SCRIPT);
    sw->base.sc = check;
    sw->base.for_multibody = o->req.runs_multibody;
  }
  for (size_t a = 0; a < sw->nalso && rc == LP_OK; a++) {
    request_for(&o->req, sw, sw->also_name[a], 0, req);
    req->preset = sw->also_name[a];
    req->runs_multibody = 0;
    lp_scenario also_check;
    rc = lp_scenario_build(req, base, &also_check, desc, sizeof desc, err);
    if (rc == LP_OK) {
      lp_builder_init(&sw->also_base[a], LP_BASE_SCRIPT);
      sw->also_base[a].sc = also_check;
    }
  }
  free(req);
  return rc;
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
