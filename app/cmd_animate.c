/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp animate: one trajectory or two overlaid (reduced and chain) as an
 * animated GIF. The files do not say which rod and string they ran with, so
 * the scenario options (the run's --scenario and --set) give the rod radius,
 * the string's thickness and the heavy side's length at release. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "animate.h"
#include "commands.h"

int lp_cli_cmd_animate(void *opts, lp_error *err) {
  animate_opts *ao = opts;
  if (!ao->out)
    return lp_fail(err, LP_BAD_INPUT, "usage: lp animate %s", lp_cmd_animate.synopsis);
  lp_anim_request rq;
  lp_anim_request_init(&rq);
  rq.scenario = ao->req;
  rq.fps = ao->fps, rq.slow = ao->slow, rq.t_start = ao->t_start, rq.t_end = ao->t_end;
  rq.still_time = ao->still_time, rq.width = ao->width, rq.height = ao->height;
  rq.out = ao->out, rq.still = ao->still;
  lp_traj tr[LP_ANIM_MAX_RUNS] = {{0}}, nd[LP_ANIM_MAX_RUNS] = {{0}};
  static const char *const node_cols[] = {"t"};
  int rc = LP_OK;
  for (int k = 0; k < ao->nfiles && rc == LP_OK; k++) {
    rc = lp_traj_read_csv(&tr[k], ao->files[k], err);
    if (rc == LP_OK && ao->nodes[k])
      rc = lp_table_read_csv(&nd[k], ao->nodes[k], node_cols, 1, "t", err);
    rq.traj[k] = &tr[k];
    rq.nodes[k] = ao->nodes[k] ? &nd[k] : NULL;
    rq.labels[k] = k < ao->nlabels ? ao->labels[k] : NULL;
    rq.names[k] = ao->files[k];
    rq.nruns = k + 1;
  }
  static lp_anim anim;
  if (rc == LP_OK)
    rc = lp_anim_request_render(&rq, &anim, err);
  if (rc == LP_OK)
    printf("wrote %s: %zu frames of %dx%d px, t = %g .. %g s at %g frames/s, %gx slow motion%s%s\n",
           rq.out, anim.nframes, anim.o.width, anim.o.height, anim.t0,
           lp_anim_frame_time(&anim, anim.nframes - 1), anim.o.fps, anim.o.slow,
           rq.still ? "; " : "", rq.still ? rq.still : "");
  for (int k = 0; k < LP_ANIM_MAX_RUNS; k++) {
    lp_traj_free(&tr[k]);
    lp_traj_free(&nd[k]);
  }
  return rc;
}
