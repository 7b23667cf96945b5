/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A whole animation from a request: the scenario's rod and string, the
 * options, the runs' labels; shared by lp animate and liblp's lp_animate. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "animate.h"

void lp_anim_request_init(lp_anim_request *rq) {
  memset(rq, 0, sizeof *rq);
  rq->fps = rq->slow = rq->t_start = rq->t_end = rq->still_time = NAN;
}

/* A label from what the trajectory holds: the models append their own columns. */
static void default_label(const lp_traj *tr, const char *name, char *buf, size_t n) {
  if (lp_traj_column(tr, "stuck") >= 0)
    snprintf(buf, n, "reduced");
  else if (lp_traj_column(tr, "stretch") >= 0)
    snprintf(buf, n, "chain");
  else {
    const char *base = name ? strrchr(name, '/') : NULL;
    snprintf(buf, n, "%s", base ? base + 1 : name ? name : "run");
  }
}

int lp_anim_request_render(const lp_anim_request *rq, lp_anim *anim, lp_error *err) {
  lp_scenario sc;
  char desc[512];
  if (lp_scenario_build(&rq->scenario, LP_BASE_EXPERIMENT, &sc, desc, sizeof desc, err) != LP_OK)
    return err->code;
  lp_anim_options o;
  lp_anim_options_default(&o, &sc);
  if (!isnan(rq->fps))
    o.fps = rq->fps;
  if (!isnan(rq->slow))
    o.slow = rq->slow;
  if (rq->width)
    o.width = rq->width, o.height = rq->height;
  o.t_start = rq->t_start;
  o.t_end = rq->t_end;
  lp_anim_run runs[LP_ANIM_MAX_RUNS];
  memset(runs, 0, sizeof runs);
  for (int k = 0; k < rq->nruns && k < LP_ANIM_MAX_RUNS; k++) {
    runs[k].traj = rq->traj[k];
    runs[k].nodes = rq->nodes[k];
    if (rq->labels[k])
      snprintf(runs[k].label, sizeof runs[k].label, "%s", rq->labels[k]);
    else
      default_label(rq->traj[k], rq->names[k], runs[k].label, sizeof runs[k].label);
  }
  if (lp_anim_prepare(anim, runs, (size_t)rq->nruns, &o, err) != LP_OK ||
      lp_anim_write_gif(anim, rq->out, err) != LP_OK)
    return err->code;
  if (rq->still)
    return lp_anim_write_png(anim, isnan(rq->still_time) ? INFINITY : rq->still_time, rq->still,
                             err);
  return LP_OK;
}
