/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "reduced_model.h"
#include "reduced_variant.h"
#include "thick_wrap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const char *const lp_reduced_extra_columns[LP_REDUCED_NEXTRA] = {"tension_light", "heavy_ay",
                                                                 "stuck"};

/* Root functions SUNDIALS watches. Inactive ones hold a constant sign. */
enum {
  ROOT_HEAVY_STOP, /* y_dot = 0 while sliding */
  ROOT_SLIP_DOWN,  /* stuck, and the weight beats T_light e^{mu_s sigma} */
  ROOT_SLIP_UP,    /* stuck, and T_light e^{-mu_s sigma} beats the weight */
  ROOT_WOUND,      /* free length reaches the wound threshold */
  ROOT_WRAP_ZERO,  /* drape geometry: the string leaves the rod */
  ROOT_MIN_LENGTH, /* dl/dt = 0 from below: a minimum of l */
  ROOT_MAX_WRAP,   /* theta_dot = 0 from above: a maximum of sigma */
  ROOT_SLACK,      /* the light side's tension falls through zero: the string goes slack */
  ROOT_LAYER,      /* thick_wrap: the departure crosses into another layer (sigma = 2 pi k) */
  NROOTS
};
static const int root_directions[NROOTS] = {0, +1, +1, -1, -1, +1, -1, -1, 0};

typedef struct run_context {
  const lp_reduced_variant *v; /* the preset's physics */
  lp_reduced_params p;
  lp_heavy_mode mode;
  double wound_length;
  int n; /* the variant's state size */
  lp_reduced_row_hook on_row;
  void *row_user;
  int rhs_failed;
  double fail_t;
  /* Sensitivity runs: CVODES perturbs sens_p in place; the rhs then takes
   * its parameters from the scenario with those values applied. */
  const lp_scenario *sc;
  const lp_reduced_sens *sens;
  double sens_p[LP_SENS_MAX];
  lp_links_memo links_memo; /* preset links: its last solve, for the root functions */
} run_context;

/* The run's parameters with the sensitivity parameters set to p. */
static void params_at(const run_context *c, const double *p, lp_reduced_params *out) {
  lp_scenario scratch = *c->sc;
  c->sens->apply(&scratch, p, c->sens->user);
  c->v->params_from(&scratch, out);
  out->layer = c->p.layer;
}

static int rhs(double t, const double *y, double *dy, void *user) {
  run_context *c = user;
  const lp_reduced_params *p = &c->p;
  lp_reduced_params perturbed;
  if (c->sens && memcmp(c->sens_p, c->sens->p, sizeof(double) * (size_t)c->sens->ns) != 0) {
    params_at(c, c->sens_p, &perturbed);
    p = &perturbed;
  }
  if (c->v->rhs(p, c->mode, y, dy) != 0) {
    /* Recoverable (> 0): a trial step that overshoots into a non-finite
     * region (an explicit stage past l = 0 near a wound string) is retried
     * smaller by SUNDIALS; only if it cannot recover does the run fail. */
    c->fail_t = t;
    c->rhs_failed = 1;
    return 1;
  }
  return 0;
}

static double hold_mu(const lp_reduced_params *p) { return p->sw.sticking ? p->mu_static : p->mu; }

static void roots_with(const run_context *c, const lp_reduced_params *p, const double *y,
                       double *g) {
  int stuck = c->mode == LP_HEAVY_STUCK;
  double y_dot = stuck ? 0.0 : y[LP_Y_DOT];
  double l = lp_free_length(p, y[LP_THETA], y[LP_Y]);
  g[ROOT_HEAVY_STOP] = stuck ? 1.0 : y[LP_Y_DOT];
  if (stuck && !p->heavy_fixed) {
    c->v->hold_margins(p, y, hold_mu(p), &g[ROOT_SLIP_DOWN], &g[ROOT_SLIP_UP]);
  } else {
    g[ROOT_SLIP_DOWN] = -1.0;
    g[ROOT_SLIP_UP] = -1.0;
  }
  g[ROOT_WOUND] = l - c->wound_length;
  g[ROOT_WRAP_ZERO] = p->sw.wrap_geometry == LP_GEOMETRY_DRAPE ? lp_wrap_angle(y[LP_THETA]) : 1.0;
  g[ROOT_MIN_LENGTH] = lp_free_length_rate(p, y[LP_THETA], y[LP_THETA_DOT], y_dot);
  g[ROOT_MAX_WRAP] = y[LP_THETA_DOT];
  double tension_light;
  c->v->heavy_accel(p, p->heavy_fixed ? LP_HEAVY_STUCK : c->mode, y, &tension_light, NULL);
  g[ROOT_SLACK] = tension_light;
  /* sin(sigma / 2) is 0 at sigma = 2 pi k and meets the constant 1 at pi
   * continuously, so sigma = 0 (ROOT_WRAP_ZERO's) is left out */
  double sigma = lp_wrap_angle(y[LP_THETA]);
  g[ROOT_LAYER] = p->thick_wrap && sigma > M_PI ? sin(0.5 * sigma) : 1.0;
}

static int roots(double t, const double *y, double *g, void *user) {
  (void)t;
  const run_context *c = user;
  roots_with(c, &c->p, y, g);
  return 0;
}

int lp_reduced_workspace_init(lp_reduced_workspace *ws, lp_error *err) {
  ws->on_row = NULL;
  ws->row_user = NULL;
  return lp_integrator_create(&ws->ig, LP_REDUCED_NSTATE, err);
}

void lp_reduced_workspace_free(lp_reduced_workspace *ws) { lp_integrator_destroy(&ws->ig); }

int lp_reduced_traj_init(lp_traj *traj, lp_error *err) {
  return lp_traj_init(traj, lp_reduced_extra_columns, LP_REDUCED_NEXTRA, err);
}

/* Figures tracked over the run, from events and output samples. */
typedef struct tracker {
  lp_run_summary *sum;
  double y0;
  double min_tension_light;
  int stopped_once;
  double rise_after_arrest;
  int mode_switches;
  double slack_time; /* first time the light side went slack; NaN if never */
} tracker;

static void track_sample(tracker *tk, const run_context *c, double t, const double *s) {
  lp_run_summary *sum = tk->sum;
  double drop = -(s[LP_Y] - tk->y0);
  double l = lp_free_length(&c->p, s[LP_THETA], s[LP_Y]);
  double sigma = lp_wrap_angle(s[LP_THETA]);
  if (drop > sum->max_drop || t == 0) {
    sum->max_drop = drop;
    sum->max_drop_time = t;
  }
  if (sigma > sum->max_wrap) {
    sum->max_wrap = sigma;
    sum->max_wrap_time = t;
  }
  if (l < sum->min_free_length) {
    sum->min_free_length = l;
    sum->min_free_length_time = t;
  }
  double tr;
  c->v->heavy_accel(&c->p, c->p.heavy_fixed ? LP_HEAVY_STUCK : c->mode, s, &tr, NULL);
  if (tr < tk->min_tension_light)
    tk->min_tension_light = tr;
  if (tk->stopped_once && -drop + sum->arrest_drop > tk->rise_after_arrest)
    tk->rise_after_arrest = -drop + sum->arrest_drop;
}

#define NCOLS (LP_NREQUIRED + LP_REDUCED_NEXTRA)

static void compute_row(const run_context *c, const lp_reduced_params *p, double t, const double *s,
                        double *out) {
  lp_heavy_mode mode = p->heavy_fixed ? LP_HEAVY_STUCK : c->mode;
  double tl, th;
  double a = c->v->heavy_accel(p, mode, s, &tl, &th);
  double l = lp_free_length(p, s[LP_THETA], s[LP_Y]);
  double x, y, theta, theta_dot;
  c->v->light_bob(p, s, l, &x, &y, &theta, &theta_dot);
  double row[NCOLS] = {
      t,
      s[LP_Y] - p->y0,
      mode == LP_HEAVY_STUCK ? 0.0 : s[LP_Y_DOT],
      x,
      y,
      theta,
      theta_dot,
      l,
      lp_wrap_angle(s[LP_THETA]),
      th,
      tl,
      a,
      mode == LP_HEAVY_STUCK ? 1.0 : 0.0,
  };
  memcpy(out, row, sizeof row);
}

static int record_row(lp_traj *traj, const run_context *c, double t, const double *s,
                      lp_error *err) {
  double row[NCOLS];
  compute_row(c, &c->p, t, s, row);
  if (c->on_row)
    c->on_row(c->row_user, t, s, c->n, c->p.heavy_fixed ? LP_HEAVY_STUCK : c->mode);
  return lp_traj_append(traj, row, err);
}

/* ---------- forward sensitivities (lp_reduced_run_sens) ---------- */

enum { NS = LP_REDUCED_NSTATE };

typedef struct sens_state {
  lp_reduced_sens *r;
  lp_integrator_sens is;      /* what the integrator gets */
  double s[LP_SENS_MAX * NS]; /* d(state)/d(p_i), row i */
  double dy0[LP_SENS_MAX];    /* d(release y0)/d(p_i): heavy_y and drops are from it */
  size_t cap_rows;
} sens_state;

static void release_state(const lp_scenario *sc, double *y) {
  y[LP_THETA] = sc->theta0;
  y[LP_THETA_DOT] = sc->theta_dot0;
  y[LP_Y] = sc->y0;
  y[LP_Y_DOT] = sc->y_dot0;
}

/* The step of parameter i for the difference quotients taken here (the
 * output columns and root functions, which are smooth in state and p):
 * small against the parameter's scale, large against rounding. */
static double sens_step(const lp_reduced_sens *r, int i) { return 1e-6 * r->pbar[i]; }

/* The release state's derivatives: central differences through apply (the
 * release state is linear in the parameters, so these are exact to rounding). */
static void sens_release(const run_context *c, sens_state *ss) {
  const lp_reduced_sens *r = ss->r;
  for (int i = 0; i < r->ns; i++) {
    double pp[LP_SENS_MAX], pm[LP_SENS_MAX];
    memcpy(pp, r->p, sizeof pp);
    memcpy(pm, r->p, sizeof pm);
    double h = sens_step(r, i);
    pp[i] += h;
    pm[i] -= h;
    lp_scenario a = *c->sc, b = *c->sc;
    r->apply(&a, pp, r->user);
    r->apply(&b, pm, r->user);
    double ya[NS], yb[NS];
    release_state(&a, ya);
    release_state(&b, yb);
    for (int k = 0; k < NS; k++)
      ss->s[i * NS + k] = (ya[k] - yb[k]) / (2 * h);
    ss->dy0[i] = (a.y0 - b.y0) / (2 * h);
  }
}

/* The state and parameters moved by +-h along parameter i's direction. */
static void sens_perturb(const run_context *c, const sens_state *ss, int i, double sign,
                         const double *y, double *y_out, lp_reduced_params *p_out) {
  const lp_reduced_sens *r = ss->r;
  double h = sign * sens_step(r, i);
  double pq[LP_SENS_MAX];
  memcpy(pq, r->p, sizeof pq);
  pq[i] += h;
  params_at(c, pq, p_out);
  for (int k = 0; k < NS; k++)
    y_out[k] = y[k] + h * ss->s[i * NS + k];
}

/* d(column)/d(p_i) at one row, by central differences of the row along the
 * state's sensitivity direction (the columns are smooth functions of the
 * state and the parameters). */
static int sens_row(const run_context *c, sens_state *ss, double t, const double *y,
                    lp_error *err) {
  lp_reduced_sens *r = ss->r;
  if (r->nrows == ss->cap_rows) {
    size_t cap = ss->cap_rows ? 2 * ss->cap_rows : 512;
    double *grown = realloc(r->d_rows, cap * NCOLS * (size_t)r->ns * sizeof *grown);
    if (!grown)
      return lp_fail(err, LP_SIM_FAILED, "reduced model: out of memory for sensitivities");
    r->d_rows = grown;
    ss->cap_rows = cap;
  }
  double *out = r->d_rows + r->nrows * NCOLS * (size_t)r->ns;
  for (int i = 0; i < r->ns; i++) {
    double yp[NS], ym[NS], rp[NCOLS], rm[NCOLS];
    lp_reduced_params pp, pm;
    sens_perturb(c, ss, i, +1, y, yp, &pp);
    sens_perturb(c, ss, i, -1, y, ym, &pm);
    compute_row(c, &pp, t, yp, rp);
    compute_row(c, &pm, t, ym, rm);
    double h = sens_step(r, i);
    for (int k = 0; k < NCOLS; k++)
      out[k * (size_t)r->ns + (size_t)i] = (rp[k] - rm[k]) / (2 * h);
  }
  r->nrows++;
  r->ncols = NCOLS;
  return LP_OK;
}

/* d(t*)/dp_i of the event whose root function `root` crossed zero at state y:
 * -(dg/dp + dg/dy s_i) / (dg/dy f), f the rhs of the mode before the event. */
static void sens_event_time(const run_context *c, const sens_state *ss, int root, const double *y,
                            const double *f, double *tau) {
  const lp_reduced_sens *r = ss->r;
  double gp[NROOTS], gm[NROOTS];
  double ht = 1e-7; /* s: the root functions vary on the motion's time scale */
  double yp[NS], ym[NS];
  for (int k = 0; k < NS; k++) {
    yp[k] = y[k] + ht * f[k];
    ym[k] = y[k] - ht * f[k];
  }
  roots_with(c, &c->p, yp, gp);
  roots_with(c, &c->p, ym, gm);
  double g_dot = (gp[root] - gm[root]) / (2 * ht);
  for (int i = 0; i < r->ns; i++) {
    lp_reduced_params pp, pm;
    sens_perturb(c, ss, i, +1, y, yp, &pp);
    sens_perturb(c, ss, i, -1, y, ym, &pm);
    roots_with(c, &pp, yp, gp);
    roots_with(c, &pm, ym, gm);
    double dg = (gp[root] - gm[root]) / (2 * sens_step(r, i));
    tau[i] = g_dot != 0 ? -dg / g_dot : 0;
  }
}

/* The sensitivities across a switch of equations at an event: where the heavy
 * bob's velocity is reset to 0 (reset_y_dot; H zeroes its row), and f- and f+
 * the rhs before and after. */
static void sens_jump(sens_state *ss, const double *tau, const double *f_before,
                      const double *f_after, int reset_y_dot) {
  const lp_reduced_sens *r = ss->r;
  for (int i = 0; i < r->ns; i++) {
    double *si = ss->s + i * NS;
    for (int k = 0; k < NS; k++) {
      double hf = k == LP_Y_DOT && reset_y_dot ? 0.0 : f_before[k];
      double hs = k == LP_Y_DOT && reset_y_dot ? 0.0 : si[k];
      si[k] = hs + (hf - f_after[k]) * tau[i];
    }
  }
}

void lp_reduced_sens_free(lp_reduced_sens *sens) {
  free(sens->d_rows);
  sens->d_rows = NULL;
  sens->nrows = sens->ncols = 0;
}

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *mode_name(lp_heavy_mode m) {
  return m == LP_HEAVY_SLIP_DOWN ? "sliding down" : m == LP_HEAVY_SLIP_UP ? "sliding up" : "stuck";
}

int lp_reduced_run(lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                   lp_run_summary *sum, lp_error *err) {
  return lp_reduced_run_sens(ws, sc, traj, NULL, sum, err);
}

/* One run's mutable state, shared by the pieces of lp_reduced_run_sens: set-up,
 * the advance to the next output time or root, the events, the summary. */
typedef struct run {
  lp_reduced_workspace *ws;
  const lp_scenario *sc;
  lp_traj *traj;
  lp_reduced_sens *sens;
  lp_run_summary *sum;
  lp_error *err;
  run_context c;
  sens_state ss;
  tracker tk;
  lp_method method;
  lp_integrator_problem prob;
  int n; /* the variant's state size */
  double t, s[LP_REDUCED_MAXSTATE];
  double atol_each[LP_REDUCED_MAXSTATE]; /* the variant's, where it has its own */
  long steps_total, rhs_total;
  int finished;
} run;

/* What the loop does after an advance or an event. */
enum { STEP_ON, STEP_RESTARTED, STEP_END, STEP_FAILED };

static void add_stats(run *r) {
  long st, nf;
  r->ws->ig.ops->stats(&r->ws->ig, &st, &nf);
  r->steps_total += st;
  r->rhs_total += nf;
}

/* The workspace's integrator holds vectors of the variant's state size. */
static int fit_workspace(lp_reduced_workspace *ws, int n, lp_error *err) {
  if (ws->ig.y && N_VGetLength(ws->ig.y) == n)
    return LP_OK;
  lp_integrator_destroy(&ws->ig);
  return lp_integrator_create(&ws->ig, n, err);
}

/* The context, the sensitivities' set-up, the summary's head and the release
 * state with the heavy bob's first mode. */
static int run_setup(run *r) {
  const lp_scenario *sc = r->sc;
  run_context *c = &r->c;
  c->v = lp_reduced_variant_of(sc->reduced.preset);
  c->v->params_from(sc, &c->p);
  if (c->v == &lp_variant_links) {
    c->links_memo.count = c->links_memo.next = 0;
    c->p.links_memo = &c->links_memo;
  }
  c->wound_length = sc->reduced.wound_free_length;
  c->sc = sc;
  if (c->p.thick_wrap)
    c->p.layer = lp_wrap_layer(lp_wrap_angle(sc->theta0));
  const lp_reduced_params *p = &c->p;
  r->n = c->n = c->v->state_size(p);
  c->on_row = r->ws->on_row;
  c->row_user = r->ws->row_user;
  /* Sensitivities come from CVODES: CVODE Adams unless BDF was asked for. */
  r->method = sc->reduced.method;
  lp_reduced_sens *sens = r->sens;
  if (sens && c->v->has_sensitivities) {
    if (r->method != LP_METHOD_CVODE_BDF)
      r->method = LP_METHOD_CVODE;
    c->sens = sens;
    memcpy(c->sens_p, sens->p, sizeof c->sens_p);
    r->ss.r = sens;
    r->ss.is = (lp_integrator_sens){sens->ns, c->sens_p, sens->pbar, r->ss.s};
    lp_reduced_sens_free(sens);
    for (int i = 0; i < LP_SENS_MAX; i++)
      sens->d_arrest_drop[i] = sens->d_arrest_time[i] = sens->d_final_drop[i] = NAN;
    sens_release(c, &r->ss);
  }

  lp_run_summary *sum = r->sum;
  lp_summary_init(sum, "reduced");
  snprintf(sum->variant, sizeof sum->variant, "%s, %s%s", lp_preset_name(sc->reduced.preset),
           lp_method_name(r->method), sens ? " with forward sensitivities" : "");
  sum->t_end = sc->t_end;
  if (c->v == &lp_variant_links) { /* the K it ran at (reduced.links = 0: by Ms / M) */
    lp_summary_add(sum, "links", p->links, "");
    lp_summary_add(sum, "links_atol", p->links_atol, "rad, rad/s");
  }

  c->v->release_state(sc, p, r->s);
  if (p->heavy_fixed)
    c->mode = LP_HEAVY_STUCK;
  else if (sc->y_dot0 < 0)
    c->mode = LP_HEAVY_SLIP_DOWN;
  else if (sc->y_dot0 > 0)
    c->mode = p->sw.friction_direction == LP_FRICTION_SLIP ? LP_HEAVY_SLIP_UP : LP_HEAVY_SLIP_DOWN;
  else
    c->mode = c->v->mode_from_rest(p, r->s);
  r->tk = (tracker){sum, sc->y0, INFINITY, 0, 0, 0, NAN};

  if (sens && !c->v->has_sensitivities)
    return lp_fail(r->err, LP_BAD_INPUT,
                   "forward sensitivities: the %s preset has none (its state is not the "
                   "four-number state their jump conditions are written for); use "
                   "--jacobian differences, or the corrected or massive preset",
                   lp_preset_name(sc->reduced.preset));
  if (!p->sw.mu_divided_out && p->mu == 0)
    return lp_fail(r->err, LP_SIM_FAILED,
                   "reduced model failed at t = 0 s: eq. 21 as printed is 0/0 at mu = 0 "
                   "(set reduced.mu_divided_out = true)");
  double l0 = lp_free_length(p, r->s[LP_THETA], r->s[LP_Y]);
  if (l0 <= c->wound_length)
    return lp_fail(r->err, LP_SIM_FAILED,
                   "reduced model failed at t = 0 s: the free length at release, %.6g m, is "
                   "already below the wound threshold %.6g m",
                   l0, c->wound_length);
  return LP_OK;
}

/* The integrator at release, and the first sample and rows. */
static int run_start(run *r) {
  const lp_scenario *sc = r->sc;
  int fail = fit_workspace(r->ws, r->n, r->err);
  if (fail != LP_OK)
    return fail;
  if (r->c.v->abs_tolerances)
    r->c.v->abs_tolerances(&r->c.p, sc->reduced.atol, r->atol_each);
  r->prob = (lp_integrator_problem){r->n,
                                    rhs,
                                    roots,
                                    NROOTS,
                                    root_directions,
                                    &r->c,
                                    sc->reduced.rtol,
                                    sc->reduced.atol,
                                    r->c.v->abs_tolerances ? r->atol_each : NULL,
                                    sc->reduced.max_steps,
                                    sc->t_end,
                                    r->c.sens ? &r->ss.is : NULL};
  if (lp_integrator_start(&r->ws->ig, r->method, &r->prob, 0.0, r->s, r->err) != LP_OK)
    return r->err->code;
  r->c.rhs_failed = 0; /* a starting-step probe is not the run failing */
  track_sample(&r->tk, &r->c, 0.0, r->s);
  if (r->traj && (fail = record_row(r->traj, &r->c, 0.0, r->s, r->err)) != LP_OK)
    return fail;
  if (r->c.sens && r->traj && (fail = sens_row(&r->c, &r->ss, 0.0, r->s, r->err)) != LP_OK)
    return fail;
  return LP_OK;
}

static int state_finite(const double *y, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(y[i]))
      return 0;
  return 1;
}

/* Integrates to tout or the next root. An explicit pair cannot take back a
 * stage that overshoots into the non-finite region (l < 0 as the string winds
 * fully; preset links, a trial stage of a large first step after an event):
 * ARKODE's ERK has no recovery from a failed rhs. The run then goes on with
 * CVODE, which has (STEP_RESTARTED), from the last state the loop holds
 * (t_held, r->s: the last output time or event), not from the state ERK
 * returns with its failure: that one can lie past tout, so that tout's row
 * would hold a later state than its time says, and going on from it put the
 * light bob's winding 0.2 to 0.3 ms late against a CVODE run at 1e-12
 * (ctest sim.dp_fallback_winds_as_cvode), where going on from t_held agrees
 * to 1 us. */
static int run_advance(run *r, double tout, int *status, int *found) {
  lp_integrator *ig = &r->ws->ig;
  lp_error *err = r->err;
  double *y = lp_integrator_state(ig);
  if (!(tout - r->t > 1e-12 * fmax(1.0, fabs(r->t)))) {
    r->t = tout;
    return STEP_ON;
  }
  const double t_held = r->t;
  int adv = ig->ops->advance(ig, tout, &r->t, status, found, err);
  if (adv == LP_OK && r->c.sens)
    adv = ig->ops->get_sens(ig, r->ss.s, err);
  if (adv == LP_OK) {
    r->c.rhs_failed = 0; /* a recovered trial step is no failure */
    return STEP_ON;
  }
  if (r->c.rhs_failed && r->method == LP_METHOD_ARKODE_DP && !r->c.sens && isfinite(r->t) &&
      state_finite(y, r->n)) {
    add_stats(r);
    lp_error_clear(err);
    r->c.rhs_failed = 0;
    r->method = LP_METHOD_CVODE;
    r->t = t_held;
    lp_summary_add(r->sum, "cvode_from", r->t, "s");
    if (lp_integrator_start(ig, r->method, &r->prob, r->t, r->s, err) != LP_OK)
      return STEP_FAILED;
    return STEP_RESTARTED;
  }
  if (r->c.rhs_failed) {
    err->code = LP_OK;
    double l = lp_free_length(&r->c.p, y[LP_THETA], y[LP_Y]);
    lp_fail(err, LP_SIM_FAILED,
            "reduced model failed at t = %.9g s: non-finite derivative (theta = %.6g rad, "
            "free length = %.6g m)",
            r->c.fail_t, y[LP_THETA], l);
  }
  return STEP_FAILED;
}

/* The root functions that end the run: the light bob wound on (a stop, or in
 * the printed geometry a failure) and the wrap reaching zero (a failure). */
static int run_end_events(run *r, const int *found) {
  const lp_reduced_params *p = &r->c.p;
  lp_run_summary *sum = r->sum;
  lp_reduced_sens *sens = r->ss.r; /* NULL without sensitivities */
  double t = r->t, *s = r->s;
  if (found[ROOT_WOUND]) {
    sum->wound = 1;
    sum->wound_time = t;
    if (p->sw.wrap_geometry == LP_GEOMETRY_PAPER) {
      lp_fail(r->err, LP_SIM_FAILED,
              "reduced model failed at t = %.9g s: the light bob is fully wound (free "
              "length %.3g m); eqs. 6 and 21 are singular at l = 0",
              t, lp_free_length(p, s[LP_THETA], s[LP_Y]));
      return STEP_FAILED;
    }
    snprintf(sum->status, sizeof sum->status, "wound");
    snprintf(sum->status_detail, sizeof sum->status_detail,
             "the light bob reached the rod (free length %.3g m) at t = %.6f s", r->c.wound_length,
             t);
    r->finished = 1;
    if (sens) { /* the run's end moves with the parameters */
      double f[NS], tau[LP_SENS_MAX];
      r->c.v->rhs(p, r->c.mode, s, f);
      sens_event_time(&r->c, &r->ss, ROOT_WOUND, s, f, tau);
      for (int i = 0; i < sens->ns; i++)
        sens->d_final_drop[i] = -(r->ss.s[i * NS + LP_Y] + f[LP_Y] * tau[i] - r->ss.dy0[i]);
    }
  }
  if (found[ROOT_WRAP_ZERO] && !r->finished) {
    lp_fail(r->err, LP_SIM_FAILED,
            "reduced model failed at t = %.9g s: the wrap angle reached 0, the string "
            "left the rod (the reduced model has no free-string phase)",
            t);
    return STEP_FAILED;
  }
  return r->finished ? STEP_END : STEP_ON;
}

/* The heavy bob stopping: the first stop is the arrest; the mode from rest
 * decides whether the equations change. */
static int heavy_stop(run *r, const int *found, const double *tau) {
  const lp_scenario *sc = r->sc;
  lp_run_summary *sum = r->sum;
  lp_reduced_sens *sens = r->ss.r; /* NULL without sensitivities */
  run_context *c = &r->c;
  if (found[ROOT_HEAVY_STOP] > 0 && !r->tk.stopped_once) {
    r->tk.stopped_once = 1;
    sum->arrested = 1;
    sum->arrest_time = r->t;
    sum->arrest_drop = -(r->s[LP_Y] - sc->y0);
    if (sens) /* the bob is at rest: no term from the moving arrest time */
      for (int i = 0; i < sens->ns; i++) {
        sens->d_arrest_time[i] = tau[i];
        sens->d_arrest_drop[i] = -(r->ss.s[i * NS + LP_Y] - r->ss.dy0[i]);
      }
  }
  r->s[LP_Y_DOT] = 0.0;
  if (sum->arrested && sc->stop_at_arrest) {
    c->mode = c->v->mode_from_rest(&c->p, r->s);
    return STEP_END;
  }
  lp_heavy_mode next = c->v->mode_from_rest(&c->p, r->s);
  if (next == c->mode)
    return STEP_ON; /* the printed model: same equations, the bob turns round */
  c->mode = next;
  r->tk.mode_switches++;
  return STEP_RESTARTED;
}

/* A root that changes the equations (the heavy bob stopping, sticking or
 * breaking free, a layer edge): the new mode, the sensitivities' jump, and the
 * integrator restarted at this point. Extremes change nothing. */
static int run_switch_events(run *r, const int *found) {
  run_context *c = &r->c;
  const lp_reduced_params *p = &c->p;
  double *s = r->s;
  /* Sensitivities across the event: its time's derivative from the root
   * that fired, then the jump where the equations change. */
  double f_before[NS], tau[LP_SENS_MAX];
  lp_heavy_mode before = c->mode;
  int event_root = -1;
  if (found[ROOT_HEAVY_STOP] && c->mode != LP_HEAVY_STUCK)
    event_root = ROOT_HEAVY_STOP;
  else if (c->mode == LP_HEAVY_STUCK && (found[ROOT_SLIP_DOWN] || found[ROOT_SLIP_UP]))
    event_root = found[ROOT_SLIP_DOWN] ? ROOT_SLIP_DOWN : ROOT_SLIP_UP;
  else if (found[ROOT_LAYER])
    event_root = ROOT_LAYER;
  if (c->sens && event_root >= 0) {
    c->v->rhs(p, before, s, f_before);
    sens_event_time(c, &r->ss, event_root, s, f_before, tau);
  }
  if (event_root == ROOT_HEAVY_STOP) {
    int step = heavy_stop(r, found, tau);
    if (step != STEP_RESTARTED)
      return step;
  } else if (event_root == ROOT_LAYER) {
    /* the free side leaves another layer: the equations change, the state does not */
    c->p.layer += s[LP_THETA_DOT] >= 0 ? 1 : -1;
    if (c->p.layer < 0)
      c->p.layer = 0;
  } else if (event_root >= 0) {
    c->mode = found[ROOT_SLIP_DOWN]                          ? LP_HEAVY_SLIP_DOWN
              : p->sw.friction_direction == LP_FRICTION_SLIP ? LP_HEAVY_SLIP_UP
                                                             : LP_HEAVY_SLIP_DOWN;
    s[LP_Y_DOT] = 0.0;
    r->tk.mode_switches++;
  } else {
    return STEP_ON; /* an extremum: nothing changes in the equations */
  }
  if (c->sens) {
    double f_after[NS];
    c->v->rhs(p, c->mode, s, f_after);
    sens_jump(&r->ss, tau, f_before, f_after, event_root != ROOT_LAYER);
  }
  /* The right-hand side changed: restart the integrator at this point. */
  add_stats(r);
  if (lp_integrator_start(&r->ws->ig, r->method, &r->prob, r->t, s, r->err) != LP_OK)
    return STEP_FAILED;
  c->rhs_failed = 0;
  return STEP_RESTARTED;
}

static int run_root(run *r, const int *found) {
  track_sample(&r->tk, &r->c, r->t, r->s);
  if (found[ROOT_SLACK] && isnan(r->tk.slack_time))
    r->tk.slack_time = r->t;
  int step = run_end_events(r, found);
  return step != STEP_ON ? step : run_switch_events(r, found);
}

/* Output times and events until t_end, the arrest (stop_at_arrest) or the
 * wound stop. LP_OK or the failure's code. */
static int run_loop(run *r) {
  const lp_scenario *sc = r->sc;
  long k_out = 1;
  long n_out = (long)floor(sc->t_end / sc->output_dt * (1 + 1e-12));
  while (!r->finished) {
    double tout;
    if (!r->traj)
      tout = sc->t_end;
    else if (k_out <= n_out)
      tout = fmin((double)k_out * sc->output_dt, sc->t_end);
    else
      tout = sc->t_end;
    int status = LP_ADVANCE_REACHED;
    int found[NROOTS] = {0};
    int step = run_advance(r, tout, &status, found);
    if (step == STEP_FAILED)
      return r->err->code;
    if (step == STEP_RESTARTED)
      continue;
    const double *y = lp_integrator_state(&r->ws->ig);
    for (int i = 0; i < r->n; i++)
      r->s[i] = y[i];
    if (status == LP_ADVANCE_ROOT) {
      step = run_root(r, found);
      if (step == STEP_FAILED)
        return r->err->code;
      if (step == STEP_END)
        break;
      continue;
    }
    /* Reached tout. */
    int fail;
    track_sample(&r->tk, &r->c, r->t, r->s);
    if (r->traj && (fail = record_row(r->traj, &r->c, r->t, r->s, r->err)) != LP_OK)
      return fail;
    if (r->c.sens && r->traj && (fail = sens_row(&r->c, &r->ss, r->t, r->s, r->err)) != LP_OK)
      return fail;
    k_out++;
    if (r->t >= sc->t_end * (1 - 1e-15))
      r->finished = 1;
  }
  lp_reduced_sens *sens = r->ss.r; /* NULL without sensitivities */
  if (sens && !r->sum->wound)
    for (int i = 0; i < sens->ns; i++)
      sens->d_final_drop[i] = -(r->ss.s[i * NS + LP_Y] - r->ss.dy0[i]);
  return LP_OK;
}

/* The summary's figures and status at the end (or failure) of the run. */
static void run_summary(run *r, int fail, double wall0) {
  const lp_scenario *sc = r->sc;
  const lp_reduced_params *p = &r->c.p;
  lp_run_summary *sum = r->sum;
  const tracker *tk = &r->tk;
  if (r->ws->ig.mem)
    add_stats(r);
  sum->steps = r->steps_total;
  sum->rhs_evals = r->rhs_total;
  sum->t_stop = r->t;
  sum->final_drop = -(r->s[LP_Y] - sc->y0);
  if (!isfinite(sum->max_wrap))
    sum->max_wrap = lp_wrap_angle(sc->theta0);
  if (!isfinite(sum->min_free_length))
    sum->min_free_length = lp_free_length(p, sc->theta0, sc->y0);
  lp_summary_add(sum, "min_tension_light",
                 isfinite(tk->min_tension_light) ? tk->min_tension_light : 0, "N");
  lp_summary_add(sum, "stuck_at_end", r->c.mode == LP_HEAVY_STUCK ? 1 : 0, "");
  lp_summary_add(sum, "mode_switches", tk->mode_switches, "");
  if (tk->stopped_once)
    lp_summary_add(sum, "rise_after_arrest", tk->rise_after_arrest, "m");
  if (!isnan(tk->slack_time))
    lp_summary_add(sum, "slack_from", tk->slack_time, "s"); /* T_light < 0: not taut */
  if (fail != LP_OK) {
    snprintf(sum->status, sizeof sum->status, "failed");
    snprintf(sum->status_detail, sizeof sum->status_detail, "%s", r->err->msg);
    sum->exit_code = r->err->code == LP_BAD_INPUT ? LP_BAD_INPUT : LP_SIM_FAILED;
  } else if (!sum->wound && r->c.mode == LP_HEAVY_STUCK && sum->arrested && !p->heavy_fixed) {
    snprintf(sum->status, sizeof sum->status, "arrested");
    snprintf(sum->status_detail, sizeof sum->status_detail, "heavy bob %s at t_end",
             mode_name(r->c.mode));
  }
  sum->wall_seconds = now_seconds() - wall0;
}

int lp_reduced_run_sens(lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                        lp_reduced_sens *sens, lp_run_summary *sum, lp_error *err) {
  double wall0 = now_seconds();
  run r;
  memset(&r, 0, sizeof r);
  r.ws = ws;
  r.sc = sc;
  r.traj = traj;
  r.sens = sens;
  r.sum = sum;
  r.err = err;
  int fail = run_setup(&r);
  if (fail == LP_OK)
    fail = run_start(&r);
  if (fail == LP_OK)
    fail = run_loop(&r);
  run_summary(&r, fail, wall0);
  return fail;
}
