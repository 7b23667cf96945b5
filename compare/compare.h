/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Divergence between two trajectories (any two runs of either model): both
 * are linearly interpolated onto one uniform time grid over their overlap,
 * then compared channel by channel, by the light bob's path, and by events. */
#ifndef LP_COMPARE_H
#define LP_COMPARE_H

#include <stddef.h>
#include <stdio.h>

#include "lp_error.h"
#include "traj.h"

enum {
  LP_CH_HEAVY_Y,
  LP_CH_LIGHT_POSITION, /* |p_a(t) - p_b(t)|, m */
  LP_CH_THETA,
  LP_CH_FREE_LENGTH,
  LP_CH_WRAP_ANGLE,
  LP_CH_TENSION_HEAVY,
  LP_NCHANNELS
};

extern const char *const lp_channel_names[LP_NCHANNELS];
extern const char *const lp_channel_units[LP_NCHANNELS];
/* Default tolerances: they set the divergence times; only --tol ones can fail a run. */
extern const double lp_channel_default_tol[LP_NCHANNELS];

typedef struct lp_channel_report {
  double rms, max_abs, t_max, end_diff; /* end_diff: b - a at the last common time */
  double tol;
  int tol_explicit;       /* set by the user: exceeding it fails the comparison */
  double divergence_time; /* first time |diff| > tol; NaN if never */
  int exceeded;
} lp_channel_report;

typedef struct lp_events {
  double arrest_time; /* first stop after falling; NaN if none */
  double arrest_drop;
  double final_drop; /* -heavy_y at the file's last row */
  double max_wrap;
} lp_events;

typedef struct lp_compare_report {
  double t0, t1, dt;
  size_t npoints;
  lp_channel_report ch[LP_NCHANNELS];
  double path_max, path_rms; /* geometric distance between the light bob's paths */
  lp_events ev_a, ev_b;
  int exceeded_any;
} lp_compare_report;

typedef struct lp_tolerances {
  double value[LP_NCHANNELS];
  int explicit_[LP_NCHANNELS];
} lp_tolerances;

void lp_tolerances_default(lp_tolerances *tol);
/* "channel=value"; code 2 on an unknown channel or a bad value. */
int lp_tolerances_parse(lp_tolerances *tol, const char *text, lp_error *err);

/* Events read off one trajectory. */
void lp_trajectory_events(const lp_traj *tr, lp_events *ev);

int lp_compare_trajectories(const lp_traj *a, const lp_traj *b, const lp_tolerances *tol,
                            lp_compare_report *rep, lp_error *err);

/* Interpolated differences on the report's grid, for plots: t, heavy_y of a
 * and b, and the channel differences (b - a; light position as a distance). */
typedef struct lp_compare_series {
  size_t n;
  double *t, *heavy_a, *heavy_b, *diff[LP_NCHANNELS];
} lp_compare_series;
int lp_compare_series_make(const lp_traj *a, const lp_traj *b, const lp_compare_report *rep,
                           lp_compare_series *s, lp_error *err);
void lp_compare_series_free(lp_compare_series *s);

struct cJSON;
void lp_compare_report_to_json(const lp_compare_report *rep, const char *name_a, const char *name_b,
                               struct cJSON *obj);
void lp_compare_report_print(const lp_compare_report *rep, const char *name_a, const char *name_b,
                             FILE *out);
/* heavy_y(t) of both, the light bob's paths, the differences over time. */
int lp_compare_plot(const lp_traj *a, const lp_traj *b, const lp_compare_report *rep,
                    const char *label_a, const char *label_b, const char *path, lp_error *err);

#endif
