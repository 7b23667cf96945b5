/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The chain's free light-side string against the straight string the reduced
 * massive preset assumes (reduced_model/reduced_massive.c, A4). Runs the chain
 * on a scenario (the experiment, then "section.key=value" overrides) and
 * measures, every `every` output intervals:
 *   lead       how far the string's direction where it leaves the rod (its
 *              first free link) is ahead of the chord from the tangent point
 *              to the light bob, rad: the wrap the capstan sees against the
 *              one a straight string would have (positive: more wrap);
 *   bow        the largest distance of a free joint from that chord, over l;
 *   lag        the signed distance of the free string's centre of mass from
 *              the chord, over l: positive where it trails the turning chord;
 *   I_ratio    the free side's moment of inertia about the tangent point
 *              over the straight string's m l^2 + lambda l^3 / 3;
 *   B_ratio    its first moment along the chord over m l + lambda l^2 / 2.
 * Output: CSV rows (default); with --row LABEL one markdown row, the extremes
 * of these up to the heavy bob's arrest; with --plot FILE.png the free
 * string's joints at the sampled times beside the chords (the node shapes).
 * Not a test: `mb_free_string [--every K] [--row LABEL] [--plot FILE.png]
 * [section.key=value]...`; scripts/free_string_shape.sh runs it for
 * results/sweeps/massive_string/free_string.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mb_cases.h"
#include "mb_internal.h"
#include "plot.h"

#define MAX_SHAPES 12
#define FALL_SPEED 1e-3 /* as multibody_model.c: falling, then arrested at v = 0 */

typedef struct shape {
  double *x, *y; /* the free joints, tangent point first */
  size_t n;
  double cx[2], cy[2]; /* the chord */
  char label[32];
} shape;

/* Sums over the free side: joints from the tangent point (the last joint in
 * contact, half of whose bead is free) to the light bob. */
typedef struct free_side {
  double lead, bow, lag, I_ratio, B_ratio, theta, l;
} free_side;

static int measure(const mb_sim *s, const lp_scenario *sc, const mb_obs *o, free_side *f,
                   shape *sh) {
  const int n = s->n;
  int last = -1;
  for (int q = 0; q < n; q++)
    if (s->contact_count[q] > 0)
      last = q;
  if (last < 0 || last + 2 > n)
    return -1;
  double p0[3], pl[3], p1[3];
  mb_joint_point(s, last + 1, p0);
  mb_joint_point(s, last + 2, p1);
  mb_joint_point(s, n, pl);
  double ch[2] = {pl[0] - p0[0], pl[1] - p0[1]}, len = hypot(ch[0], ch[1]);
  double e[2] = {ch[0] / len, ch[1] / len}, nrm[2] = {-e[1], e[0]};
  /* theta grows clockwise in this (mirrored) frame, so the side behind a
   * chord turning with theta_dot > 0 is +nrm. */
  double turn = o->theta_dot >= 0 ? 1 : -1;
  double lam = s->geo.seg_mass / s->geo.seg_len, m = sc->light_mass, l = o->free_length;
  double bow = 0, mass = 0, side = 0, I = 0, B = 0;
  if (sh) {
    sh->n = 0;
    sh->x = malloc(sizeof(double) * (size_t)(n - last));
    sh->y = malloc(sizeof(double) * (size_t)(n - last));
  }
  for (int q = last + 1; q <= n; q++) {
    double p[3];
    mb_joint_point(s, q, p);
    double dx = p[0] - p0[0], dy = p[1] - p0[1];
    double along = dx * e[0] + dy * e[1], across = dx * nrm[0] + dy * nrm[1];
    bow = fmax(bow, fabs(across));
    dMass dm;
    dBodyGetMass(s->node[q], &dm);
    double mq = q == n ? dm.mass : q == last + 1 ? 0.5 * s->geo.seg_mass : s->geo.seg_mass;
    mass += mq;
    side += mq * across;
    I += mq * (dx * dx + dy * dy);
    B += mq * along;
    if (sh && sh->x && sh->y) {
      sh->x[sh->n] = p[0];
      sh->y[sh->n++] = p[1];
    }
  }
  if (sh) {
    sh->cx[0] = p0[0];
    sh->cy[0] = p0[1];
    sh->cx[1] = pl[0];
    sh->cy[1] = pl[1];
  }
  double d1[2] = {p1[0] - p0[0], p1[1] - p0[1]};
  f->theta = o->theta;
  f->l = l;
  f->lead = turn * (lp_mb_theta_of(d1, o->theta) - o->theta);
  f->bow = bow / l;
  f->lag = turn * side / (mass * l);
  f->I_ratio = I / (m * l * l + lam * l * l * l / 3);
  f->B_ratio = B / (m * l + 0.5 * lam * l * l);
  return 0;
}

/* The command line: the options, then the scenario's overrides. */
typedef struct options {
  int every;
  const char *row, *plot_path;
  const char *sets[64];
  int nsets;
} options;

static void parse_args(int argc, char **argv, options *op) {
  op->every = 10;
  op->row = op->plot_path = NULL;
  op->nsets = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--every") == 0 && i + 1 < argc)
      op->every = atoi(argv[++i]);
    else if (strcmp(argv[i], "--row") == 0 && i + 1 < argc)
      op->row = argv[++i];
    else if (strcmp(argv[i], "--plot") == 0 && i + 1 < argc)
      op->plot_path = argv[++i];
    else if (op->nsets < 64)
      op->sets[op->nsets++] = argv[i];
  }
}

/* The markdown row's figures: the free side at the arrest, and its extremes
 * up to it (the lead's with its time). */
typedef struct extremes {
  free_side worst, at_arrest;
  double lead_t, arrest_t, arrest_drop;
} extremes;

/* Step i as multibody_model.c takes it, split where the tension asks; 3 on a
 * solver failure (err set). */
static int step_chain(mb_sim *s, const lp_multibody_config *c, long i, lp_error *err) {
  int k = c->auto_substep
              ? lp_mb_substeps(c->dt, s->geo.seg_mass, s->geo.seg_len, 1.25 * mb_peak_tension(s))
              : 1;
  for (int j = 0; j < k; j++)
    if (mb_step(s, (double)(i - 1) * c->dt + j * (c->dt / k), c->dt / k, err) != LP_OK)
      return 3;
  return 0;
}

static void note_extremes(extremes *x, const free_side *f, double t) {
  if (f->lead > x->worst.lead) {
    x->worst.lead = f->lead;
    x->lead_t = t;
  }
  x->worst.bow = fmax(x->worst.bow, f->bow);
  x->worst.I_ratio = fmin(x->worst.I_ratio, f->I_ratio);
  x->worst.B_ratio = fmin(x->worst.B_ratio, f->B_ratio);
}

/* Runs the chain to t_end (with --row, to the arrest), measuring the free
 * side at the output rows, the plot's shape times and the arrest. */
static int sample_run(mb_sim *s, const lp_scenario *sc, const options *op, extremes *x,
                      shape *shapes, int *nshapes, lp_error *err) {
  const lp_multibody_config *c = &sc->multibody;
  const long nsteps = (long)ceil(sc->t_end / c->dt - 1e-9);
  const long per_out = (long)llround(sc->output_dt / c->dt) * op->every;
  const long per_shape = (long)llround(0.05 / c->dt); /* the plot's shapes, every 0.05 s */
  double theta = sc->theta0, prev_vy = 0;
  int falling = 0;
  mb_obs o;
  int rc = 0;
  for (long i = 1; i <= nsteps && !(op->row && !isnan(x->arrest_t)); i++) {
    if ((rc = step_chain(s, c, i, err)) != 0) {
      fprintf(stderr, "mb_free_string: %s\n", err->msg);
      break;
    }
    double t = (double)i * c->dt, vy = dBodyGetLinearVel(s->heavy)[1];
    falling |= vy < -FALL_SPEED;
    int arrested = falling && isnan(x->arrest_t) && vy >= 0 && prev_vy < 0;
    prev_vy = vy;
    if (i % per_out && i % per_shape && !arrested)
      continue;
    mb_observe(s, theta, &o);
    theta = o.theta;
    free_side f;
    int keep = op->plot_path && *nshapes < MAX_SHAPES && isnan(x->arrest_t) && i % per_shape == 0;
    if (measure(s, sc, &o, &f, keep ? &shapes[*nshapes] : NULL) != 0)
      continue;
    if (keep)
      snprintf(shapes[(*nshapes)++].label, sizeof shapes[0].label, "t = %.2f s", t);
    if (arrested) {
      x->arrest_t = t;
      x->arrest_drop = -o.heavy_y;
      x->at_arrest = f;
    }
    if ((isnan(x->arrest_t) || arrested) && (i % per_out == 0 || arrested))
      note_extremes(x, &f, t);
    if (!op->row && i % per_out == 0)
      printf("%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.4g,%.4g,%.4g,%.4g,%.4g\n", t, o.heavy_y, o.theta,
             o.theta_dot, o.free_length, o.wrap, f.lead, f.bow, f.lag, f.I_ratio, f.B_ratio);
  }
  return rc;
}

static void print_row(const char *row, const lp_scenario *sc, const extremes *x) {
  if (isnan(x->arrest_t))
    printf("| %s | no arrest by %.2f s | | %.2f at %.2f s | | %.2f | %.2f | %.2f |\n", row,
           sc->t_end, x->worst.lead, x->lead_t, x->worst.bow, x->worst.I_ratio, x->worst.B_ratio);
  else
    printf("| %s | %.3f s, %.5f m | %.2f | %.2f at %.2f s | %.2f | %.2f | %.2f | %.2f |\n", row,
           x->arrest_t, x->arrest_drop, x->at_arrest.lead, x->worst.lead, x->lead_t,
           x->at_arrest.bow, x->worst.bow, x->worst.I_ratio, x->worst.B_ratio);
}

/* Each sampled string solid beside its chord dashed, in one colour a time. */
static int plot_shapes(const char *path, const shape *shapes, int nshapes, lp_error *err) {
  lp_series series[2 * MAX_SHAPES];
  for (int q = 0; q < nshapes; q++) {
    series[2 * q] = (lp_series){shapes[q].x,     shapes[q].y,    NULL,     shapes[q].n,
                                shapes[q].label, LP_SERIES_LINE, 1 + q % 9};
    series[2 * q + 1] =
        (lp_series){shapes[q].cx, shapes[q].cy, NULL, 2, NULL, LP_SERIES_DASHED, 1 + q % 9};
  }
  lp_panel panel = {"The chain's free string (solid) and its chord (dashed), every 0.05 s",
                    "x (m)",
                    "y (m)",
                    series,
                    (size_t)(2 * nshapes),
                    1,
                    0,
                    3,
                    0};
  return lp_plot_write(path, &panel, 1, 1, 1000, 800, err);
}

int main(int argc, char **argv) {
  options op;
  parse_args(argc, argv, &op);
  lp_scenario sc;
  lp_error err;
  mbc_config none = {NULL, 0};
  if (op.every < 1 || mbc_scenario(&sc, op.sets, op.nsets, &none, &err) != LP_OK) {
    fprintf(stderr, "mb_free_string: %s\n", op.every < 1 ? "--every must be >= 1" : err.msg);
    return 2;
  }
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  static mb_sim s;
  if (mb_sim_create(&s, &sc, &err) != LP_OK || mb_collide(&s, &err) != LP_OK) {
    fprintf(stderr, "mb_free_string: %s\n", err.msg);
    return 3;
  }
  if (!op.row)
    printf("t,heavy_y,theta,theta_dot,free_length,wrap,lead,bow,lag,I_ratio,B_ratio\n");
  extremes x = {
      .worst = {-INFINITY, 0, 0, INFINITY, INFINITY, 0, 0}, .arrest_t = NAN, .arrest_drop = NAN};
  static shape shapes[MAX_SHAPES];
  int nshapes = 0;
  int rc = sample_run(&s, &sc, &op, &x, shapes, &nshapes, &err);
  if (op.row)
    print_row(op.row, &sc, &x);
  if (op.plot_path && nshapes > 0 && plot_shapes(op.plot_path, shapes, nshapes, &err) != LP_OK) {
    fprintf(stderr, "mb_free_string: %s\n", err.msg);
    rc = 2;
  }
  for (int q = 0; q < nshapes; q++) {
    free(shapes[q].x);
    free(shapes[q].y);
  }
  mb_sim_destroy(&s);
  dCloseODE();
  return rc;
}
