/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The string seen winding: one run or two overlaid, drawn with libgd frame by
 * frame and written as an animated GIF (lp animate, lp validate). Each frame
 * shows the rod to scale (with an inset that zooms on the wound turns when
 * the rod is a few pixels wide), each run's string, both bobs, the light
 * bob's trace so far and the time.
 *
 * A run's string is the chain's node positions when it has them (lp
 * multibody --nodes); otherwise it is built from the trajectory's columns as
 * the reduced model sees it: the heavy bob hanging straight from the rod at
 * x = -r, the wrap arc of angle wrap_angle over the rod, and the straight free
 * part from its tangent point to the light bob. Lengths in m, times in s. */
#ifndef LP_ANIMATE_H
#define LP_ANIMATE_H

#include <gd.h>
#include <stddef.h>

#include "lp_error.h"
#include "scenario.h"
#include "scenario_request.h"
#include "traj.h"

#define LP_ANIM_MAX_RUNS 2

typedef struct lp_anim_run {
  const lp_traj *traj;  /* docs/design.md's columns */
  const lp_traj *nodes; /* t, x_0, y_0 .. x_N, y_N (node 0 the heavy bob), or NULL */
  char label[64];
} lp_anim_run;

typedef struct lp_anim_options {
  int width, height;     /* px */
  double fps;            /* frames per second of playback */
  double slow;           /* playback seconds per simulated second (slow motion) */
  double t_start, t_end; /* s; NaN: the runs' common time span */
  double rod_radius;     /* m */
  double string_radius;  /* m, the string's thickness in the inset */
  double heavy_length0;  /* m, the heavy side's hanging string at release */
} lp_anim_options;

/* Defaults (520 x 520 px, 25 frames/s, 10x slow motion, the whole run) and
 * the rod and string of the scenario. */
void lp_anim_options_default(lp_anim_options *o, const lp_scenario *sc);

/* World (m) to pixels: px = left + (x - xmin) scale, py = top + (ymax - y) scale. */
typedef struct lp_anim_view {
  double xmin, ymax, scale; /* m, m, px/m */
  int left, top, width, height;
} lp_anim_view;

typedef struct lp_anim {
  lp_anim_options o;
  lp_anim_run runs[LP_ANIM_MAX_RUNS];
  size_t nruns;
  size_t nframes;
  double t0, frame_dt; /* frame k shows t0 + k frame_dt */
  lp_anim_view main;
  int has_inset; /* the rod is too small to see in the main view */
  lp_anim_view inset;
} lp_anim;

/* Checks the runs (columns, node files that belong to their trajectory, the
 * time window) and lays out the frames. Code 2 with a message on bad input. */
int lp_anim_prepare(lp_anim *a, const lp_anim_run *runs, size_t nruns, const lp_anim_options *o,
                    lp_error *err);

/* Simulated time of frame k. */
double lp_anim_frame_time(const lp_anim *a, size_t k);
void lp_anim_to_pixel(const lp_anim_view *v, double x, double y, int *px, int *py);

/* A run's bobs at time t (linear interpolation between output rows). */
void lp_anim_bobs(const lp_anim *a, size_t run, double t, double light[2], double heavy[2]);

/* The string built from the reduced model's columns at rod radius r: heavy
 * bob (-r, heavy_y_abs), up to the tangent point (-r, 0), clockwise over the
 * rod through the wrap angle sigma, then straight to the light bob. Fills at
 * most max points (x, y) and returns how many. */
size_t lp_anim_reduced_string(double r, double sigma, const double light[2], const double heavy[2],
                              double (*pts)[2], size_t max);

/* Palette indices shared by every frame (the GIF has one colour map). */
enum {
  LP_ANIM_BACKGROUND,
  LP_ANIM_TEXT,
  LP_ANIM_ROD,
  LP_ANIM_ROD_EDGE,
  LP_ANIM_INSET_BACKGROUND,
  LP_ANIM_FRAME,
  LP_ANIM_RUN0_STRING,
  LP_ANIM_RUN0_TRACE,
  LP_ANIM_RUN0_BOB,
  LP_ANIM_RUN1_STRING,
  LP_ANIM_RUN1_TRACE,
  LP_ANIM_RUN1_BOB,
  LP_ANIM_NCOLORS
};

/* Frame k as a palette image (gdImageDestroy it). NULL when out of memory. */
gdImagePtr lp_anim_render(const lp_anim *a, size_t k);
/* Every frame as an animated GIF, written atomically. */
int lp_anim_write_gif(const lp_anim *a, const char *path, lp_error *err);
/* The frame nearest time t as a PNG, written atomically. */
int lp_anim_write_png(const lp_anim *a, double t, const char *path, lp_error *err);

/* lp animate as the CLI and liblp ask for it: the runs (their
 * trajectories, and the chain's nodes where there are some), the scenario
 * that gives the rod and the string they ran with (the report's experiment
 * by default), and the options; NaN and 0 take the defaults. */
typedef struct lp_anim_request {
  lp_scenario_request scenario;
  const lp_traj *traj[LP_ANIM_MAX_RUNS];
  const lp_traj *nodes[LP_ANIM_MAX_RUNS]; /* NULL: a straight string from the rod */
  const char *labels[LP_ANIM_MAX_RUNS]; /* NULL: "reduced" or "chain" from the columns, else name */
  const char *names[LP_ANIM_MAX_RUNS];  /* where each trajectory came from */
  int nruns;
  double fps, slow;        /* frames per second, slow-motion factor; NaN: default */
  double t_start, t_end;   /* s; NaN: the trajectories' span */
  double still_time;       /* s, the still's time; NaN: the last frame */
  int width, height;       /* px; 0: default */
  const char *out, *still; /* the GIF, and a PNG still (or NULL) */
} lp_anim_request;

/* Sets every option to its default. */
void lp_anim_request_init(lp_anim_request *rq);
/* Lays out, draws and writes the GIF (and the still); anim holds the frames' layout. */
int lp_anim_request_render(const lp_anim_request *rq, lp_anim *anim, lp_error *err);

#endif
