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

/* A label from what the file holds: the models append their own columns. */
static void default_label(const lp_traj *tr, const char *path, char *buf, size_t n) {
  if (lp_traj_column(tr, "stuck") >= 0)
    snprintf(buf, n, "reduced");
  else if (lp_traj_column(tr, "stretch") >= 0)
    snprintf(buf, n, "chain");
  else {
    const char *base = strrchr(path, '/');
    snprintf(buf, n, "%s", base ? base + 1 : path);
  }
}

int lp_cli_cmd_animate(void *opts, lp_error *err) {
  animate_opts *ao = opts;
  if (!ao->out)
    return lp_fail(err, LP_BAD_INPUT, "usage: lp animate %s", lp_cmd_animate.synopsis);
  const int nfiles = ao->nfiles, nlabels = ao->nlabels;
  const char *const *files = ao->files, *const *nodes_path = ao->nodes, *const *labels = ao->labels;
  const char *out = ao->out, *still = ao->still;
  const double fps = ao->fps, slow = ao->slow, t_start = ao->t_start, t_end = ao->t_end,
               still_time = ao->still_time;
  const int width = ao->width, height = ao->height;
  lp_scenario sc;
  char desc[512];
  if (lp_scenario_build(&ao->req, LP_BASE_EXPERIMENT, &sc, desc, sizeof desc, err) != LP_OK)
    return err->code;
  lp_anim_options o;
  lp_anim_options_default(&o, &sc);
  if (!isnan(fps))
    o.fps = fps;
  if (!isnan(slow))
    o.slow = slow;
  if (width)
    o.width = width, o.height = height;
  o.t_start = t_start;
  o.t_end = t_end;

  lp_traj tr[LP_ANIM_MAX_RUNS] = {{0}}, nd[LP_ANIM_MAX_RUNS] = {{0}};
  lp_anim_run runs[LP_ANIM_MAX_RUNS];
  memset(runs, 0, sizeof runs);
  static const char *const node_cols[] = {"t"};
  int rc = LP_OK;
  for (int k = 0; k < nfiles && rc == LP_OK; k++) {
    rc = lp_traj_read_csv(&tr[k], files[k], err);
    if (rc == LP_OK && nodes_path[k])
      rc = lp_table_read_csv(&nd[k], nodes_path[k], node_cols, 1, "t", err);
    runs[k].traj = &tr[k];
    runs[k].nodes = nodes_path[k] ? &nd[k] : NULL;
    if (k < nlabels)
      snprintf(runs[k].label, sizeof runs[k].label, "%s", labels[k]);
    else
      default_label(&tr[k], files[k], runs[k].label, sizeof runs[k].label);
  }
  static lp_anim anim;
  if (rc == LP_OK)
    rc = lp_anim_prepare(&anim, runs, (size_t)nfiles, &o, err);
  if (rc == LP_OK)
    rc = lp_anim_write_gif(&anim, out, err);
  if (rc == LP_OK && still)
    rc = lp_anim_write_png(&anim, isnan(still_time) ? INFINITY : still_time, still, err);
  if (rc == LP_OK)
    printf("wrote %s: %zu frames of %dx%d px, t = %g .. %g s at %g frames/s, %gx slow motion%s%s\n",
           out, anim.nframes, o.width, o.height, anim.t0,
           lp_anim_frame_time(&anim, anim.nframes - 1), o.fps, o.slow, still ? "; " : "",
           still ? still : "");
  for (int k = 0; k < LP_ANIM_MAX_RUNS; k++) {
    lp_traj_free(&tr[k]);
    lp_traj_free(&nd[k]);
  }
  return rc;
}
