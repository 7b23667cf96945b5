/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multibody run: steps the chain at a fixed dt, writes docs/design.md's rows at
 * output_dt, detects the heavy bob's arrest, fills the summary. */
#include "multibody_model.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mb_internal.h"

/* tension_heavy and tension_light are the impulse through the end joint over
 * each output interval divided by it: what a force sensor averaging over
 * output_dt reads. The joint force of the row's last step (the *_instant
 * columns) carries the chain's chordal jerks over the rod: in the Atwood case
 * its samples scatter by 100-130% of the tension (rms) and their means over
 * 0.08 s miss it by 5-11%, where the interval means are within 2% (tests
 * multibody.atwood_tension, capstan_tension_ratio). */
static const char *const extra_columns[] = {"energy",
                                            "friction_work",
                                            "stretch",
                                            "rod_contacts",
                                            "max_penetration",
                                            "tension_light",
                                            "tension_heavy_instant",
                                            "tension_light_instant"};
#define NEXTRA (sizeof extra_columns / sizeof extra_columns[0])

/* The heavy bob counts as falling once it moves down faster than this, and
 * as arrested when its velocity then returns to zero (the reduced model's
 * y_dot = 0 event). */
#define FALL_SPEED 1e-3

int lp_multibody_traj_init(lp_traj *traj, lp_error *err) {
  return lp_traj_init(traj, extra_columns, NEXTRA, err);
}

static pthread_once_t ode_once = PTHREAD_ONCE_INIT;
static int ode_init_ok;
static _Thread_local long ode_messages;

/* ODE reports solver trouble ("LCP internal error", ...) through dMessage;
 * the run counts them into its summary instead of printing them. */
static void count_message(int num, const char *msg, va_list ap) {
  (void)num;
  (void)msg;
  (void)ap;
  ode_messages++;
}

static void ode_init(void) {
  ode_init_ok = dInitODE2(0) != 0;
  dSetMessageHandler(count_message);
}

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Impulse over time since the last row; at release, the force itself. */
static double mean_force(const double impulse[3], double time, double instant) {
  return time > 0 ? mb_norm3(impulse) / time : instant;
}

static int record(lp_traj *traj, const mb_sim *s, double t, const mb_obs *o, lp_error *err) {
  double tl = mb_norm3(&s->joint_total[s->njoints - 1][6]);
  double row[LP_NREQUIRED + NEXTRA] = {
      t,
      o->heavy_y,
      o->heavy_vy,
      o->light[0],
      o->light[1],
      o->theta,
      o->theta_dot,
      o->free_length,
      o->wrap,
      mean_force(s->impulse.heavy, s->impulse.time, o->tension_heavy),
      o->energy,
      s->friction_work,
      o->stretch,
      (double)o->contacts,
      o->max_depth,
      mean_force(s->impulse.light, s->impulse.time, tl),
      o->tension_heavy,
      tl,
  };
  return lp_traj_append(traj, row, err);
}

/* The nodes' columns: t, x_0, y_0, ..., x_n, y_n. */
static int nodes_init(lp_traj *nodes, int n, lp_error *err) {
  size_t ncols = 1 + 2 * ((size_t)n + 1);
  char **names = calloc(ncols, sizeof *names);
  char(*buf)[24] = calloc(ncols, sizeof *buf);
  int rc = LP_OK;
  if (!names || !buf)
    rc = lp_fail(err, LP_SIM_FAILED, "out of memory for the node columns");
  for (size_t c = 0; rc == LP_OK && c < ncols; c++) {
    if (c == 0)
      snprintf(buf[c], sizeof buf[c], "t");
    else
      snprintf(buf[c], sizeof buf[c], "%c_%zu", c % 2 ? 'x' : 'y', (c - 1) / 2);
    names[c] = buf[c];
  }
  if (rc == LP_OK)
    rc = lp_traj_init_named(nodes, (const char *const *)names, ncols, err);
  free(names);
  free(buf);
  return rc;
}

static int record_nodes(lp_traj *nodes, const mb_sim *s, double t, lp_error *err) {
  double *row = malloc(nodes->ncols * sizeof *row);
  if (!row)
    return lp_fail(err, LP_SIM_FAILED, "out of memory for the node positions");
  row[0] = t;
  for (int k = 0; k <= s->n; k++) {
    double p[3];
    mb_joint_point(s, k, p);
    row[1 + 2 * k] = p[0];
    row[2 + 2 * k] = p[1];
  }
  int rc = lp_traj_append(nodes, row, err);
  free(row);
  return rc;
}

typedef struct tracker {
  lp_run_summary *sum;
  int falling;
  double max_stretch, max_depth;
  double max_unexplained; /* elastic joints: the largest stretch their tensions do not explain */
  int max_contacts;
  double contacts_sum;
  long samples;
} tracker;

static void track(tracker *tk, double t, const mb_obs *o) {
  lp_run_summary *sum = tk->sum;
  double drop = -o->heavy_y;
  if (drop > sum->max_drop || t == 0) {
    sum->max_drop = drop;
    sum->max_drop_time = t;
  }
  if (o->wrap > sum->max_wrap) {
    sum->max_wrap = o->wrap;
    sum->max_wrap_time = t;
  }
  if (o->free_length < sum->min_free_length) {
    sum->min_free_length = o->free_length;
    sum->min_free_length_time = t;
  }
  if (o->stretch > tk->max_stretch)
    tk->max_stretch = o->stretch;
  if (o->max_depth > tk->max_depth)
    tk->max_depth = o->max_depth;
  if (o->contacts > tk->max_contacts)
    tk->max_contacts = o->contacts;
  tk->contacts_sum += o->contacts;
  tk->samples++;
}

int lp_multibody_run(const lp_scenario *sc, lp_traj *traj, lp_run_summary *sum, lp_error *err) {
  return lp_multibody_run_nodes(sc, traj, NULL, sum, err);
}

/* What the stepping leaves for the summary, and the rows' writers. */
typedef struct chain_run {
  const lp_scenario *sc;
  mb_sim *s;
  lp_traj *traj, *nodes;
  tracker tk;
  mb_obs o;
  double t, e0, theta;
  long steps, ode_steps;
  int max_substeps;
} chain_run;

/* The release state's contacts (for the observables at t = 0), and its rows. */
static int record_release(chain_run *r, lp_error *err) {
  int rc;
  if ((rc = mb_collide(r->s, err)) != LP_OK)
    return rc;
  mb_observe(r->s, r->theta, &r->o);
  r->theta = r->o.theta;
  r->e0 = r->o.energy;
  track(&r->tk, 0, &r->o);
  if (r->traj && (rc = record(r->traj, r->s, 0, &r->o, err)) != LP_OK)
    return rc;
  if (r->nodes && ((rc = nodes_init(r->nodes, r->s->n, err)) != LP_OK ||
                   (rc = record_nodes(r->nodes, r->s, 0, err)) != LP_OK))
    return rc;
  return LP_OK;
}

/* Step i, split into substeps where the chain's tension would make dt unstable. */
static int take_step(chain_run *r, long i, lp_error *err) {
  const lp_multibody_config *c = &r->sc->multibody;
  mb_sim *s = r->s;
  /* The tension of the last step (with a quarter's margin for its rise)
   * decides whether this step must be split to stay stable. */
  int k = c->auto_substep
              ? lp_mb_substeps(c->dt, s->geo.seg_mass, s->geo.seg_len, 1.25 * mb_peak_tension(s))
              : 1;
  r->max_substeps = k > r->max_substeps ? k : r->max_substeps;
  for (int j = 0; j < k; j++) {
    double tj = (double)(i - 1) * c->dt + j * (c->dt / k);
    int rc;
    if ((rc = mb_step(s, tj, c->dt / k, err)) != LP_OK)
      return rc;
    r->ode_steps++;
  }
  return LP_OK;
}

/* 1 at the step where the falling heavy bob's velocity returns to zero; the
 * arrest is placed within the step by linear interpolation of vy. */
static int detect_arrest(chain_run *r, double vy, double y, double prev_vy, double prev_y) {
  lp_run_summary *sum = r->tk.sum;
  const double dt = r->sc->multibody.dt;
  if (vy < -FALL_SPEED)
    r->tk.falling = 1;
  if (!(r->tk.falling && !sum->arrested && vy >= 0 && prev_vy < 0))
    return 0;
  double f = -prev_vy / (vy - prev_vy);
  sum->arrested = 1;
  sum->arrest_time = r->t - dt + f * dt;
  sum->arrest_drop = -(prev_y + f * (y - prev_y));
  return 1;
}

/* An output row: the observables, the summary's extremes, both files; the
 * impulse sums restart so that the next row's mean tension is its own. */
static int write_output_row(chain_run *r, long *k_out, lp_error *err) {
  const lp_scenario *sc = r->sc;
  mb_sim *s = r->s;
  int rc;
  mb_observe(s, r->theta, &r->o);
  r->theta = r->o.theta;
  track(&r->tk, r->t, &r->o);
  if (s->cfg.joint_stiffness > 0)
    r->tk.max_unexplained = fmax(r->tk.max_unexplained, mb_unexplained_stretch(s));
  if (r->traj && (rc = record(r->traj, s, r->t, &r->o, err)) != LP_OK)
    return rc;
  if (r->nodes && (rc = record_nodes(r->nodes, s, r->t, err)) != LP_OK)
    return rc;
  memset(&s->impulse, 0, sizeof s->impulse);
  while ((double)*k_out * sc->output_dt <= r->t + 1e-9 * sc->multibody.dt)
    (*k_out)++;
  return LP_OK;
}

/* The light bob within a segment of the rod: the string is wound up and the
 * chain has no free side left to resolve, so the run ends there. */
static int check_wound(chain_run *r) {
  lp_run_summary *sum = r->tk.sum;
  if (!(r->o.contacts > 0 && r->o.free_length < r->s->geo.seg_len))
    return 0;
  sum->wound = 1;
  sum->wound_time = r->t;
  snprintf(sum->status, sizeof sum->status, "wound");
  snprintf(sum->status_detail, sizeof sum->status_detail,
           "the light bob reached the rod (free length %.3g m) at t = %.6f s", r->o.free_length,
           r->t);
  return 1;
}

/* From the release to t_end, the arrest (sc->stop_at_arrest) or the wound. */
static int run_chain(chain_run *r, lp_error *err) {
  const lp_scenario *sc = r->sc;
  const lp_multibody_config *c = &sc->multibody;
  mb_sim *s = r->s;
  int rc;
  if ((rc = record_release(r, err)) != LP_OK)
    return rc;
  const long nsteps = (long)ceil(sc->t_end / c->dt - 1e-9);
  long k_out = 1;
  double prev_vy = r->o.heavy_vy, prev_y = r->o.heavy_y;
  for (long i = 1; i <= nsteps; i++) {
    if ((rc = take_step(r, i, err)) != LP_OK)
      return rc;
    r->steps = i;
    r->t = (double)i * c->dt;
    const dReal *hv = dBodyGetLinearVel(s->heavy);
    const dReal *hp = dBodyGetPosition(s->heavy);
    double vy = hv[1], y = hp[1] - s->heavy_y0;
    if (!c->heavy_fixed && detect_arrest(r, vy, y, prev_vy, prev_y) && sc->stop_at_arrest) {
      if (!r->traj)
        return LP_OK;
      mb_observe(s, r->theta, &r->o);
      return record(r->traj, s, r->t, &r->o, err);
    }
    prev_vy = vy;
    prev_y = y;
    int out_now = r->t >= (double)k_out * sc->output_dt - 1e-9 * c->dt || i == nsteps;
    if (out_now) {
      if ((rc = write_output_row(r, &k_out, err)) != LP_OK)
        return rc;
      if (check_wound(r))
        break;
    }
  }
  return LP_OK;
}

/* The end state: arrested only if the bob still rests where it stopped, and
 * the energy balance from the release. */
static void summarise_end_state(const chain_run *r, int rc) {
  const mb_sim *s = r->s;
  const lp_multibody_config *c = &r->sc->multibody;
  lp_run_summary *sum = r->tk.sum;
  const dReal *hp = dBodyGetPosition(s->heavy);
  const dReal *hv = dBodyGetLinearVel(s->heavy);
  sum->final_drop = -(hp[1] - s->heavy_y0);
  if (rc == LP_OK && !sum->wound && sum->arrested && !c->heavy_fixed &&
      fabs(hv[1]) < 10 * FALL_SPEED && fabs(sum->final_drop - sum->arrest_drop) < 1e-3) {
    snprintf(sum->status, sizeof sum->status, "arrested");
    snprintf(sum->status_detail, sizeof sum->status_detail,
             "heavy bob at rest from t = %.6f s to t_end", sum->arrest_time);
  }
  double e1 = mb_total_energy(s);
  lp_summary_add(sum, "energy_start", r->e0, "J");
  lp_summary_add(sum, "energy_change", e1 - r->e0, "J");
  lp_summary_add(sum, "friction_work", s->friction_work, "J");
  if (s->drag)
    lp_summary_add(sum, "drag_work", s->drag_work, "J");
  lp_summary_add(sum, "energy_unaccounted", e1 - r->e0 - s->friction_work - s->drag_work, "J");
}

/* The chain's own health over the run: stretch, penetration, rod contacts,
 * drift after the arrest, ODE's messages. */
static void summarise_chain(const chain_run *r, long messages0) {
  const lp_scenario *sc = r->sc;
  const tracker *tk = &r->tk;
  lp_run_summary *sum = tk->sum;
  if (!isfinite(sum->max_wrap))
    sum->max_wrap = lp_release_wrap(sc);
  if (!isfinite(sum->min_free_length))
    sum->min_free_length = sc->free_length;
  lp_summary_add(sum, "max_stretch", tk->max_stretch, "m");
  if (sc->multibody.joint_stiffness > 0 || sc->string_elastic)
    lp_summary_add(sum, "max_unexplained_stretch", tk->max_unexplained, "m");
  lp_summary_add(sum, "max_penetration", tk->max_depth, "m");
  lp_summary_add(sum, "max_rod_contacts", tk->max_contacts, "");
  lp_summary_add(sum, "mean_rod_contacts", tk->samples ? tk->contacts_sum / (double)tk->samples : 0,
                 "");
  if (sum->arrested)
    lp_summary_add(sum, "drift_after_arrest", sum->final_drop - sum->arrest_drop, "m");
  lp_summary_add(sum, "ode_messages", (double)(ode_messages - messages0), "");
}

int lp_multibody_run_nodes(const lp_scenario *sc, lp_traj *traj, lp_traj *nodes,
                           lp_run_summary *sum, lp_error *err) {
  double wall0 = now_seconds();
  if (nodes)
    memset(nodes, 0, sizeof *nodes);
  const lp_multibody_config *c = &sc->multibody;
  lp_summary_init(sum, "multibody");
  snprintf(sum->variant, sizeof sum->variant, "%s%s, N = %d, dt = %.3g s",
           c->solver == LP_MB_STEP ? "dWorldStep" : "QuickStep",
           c->solver == LP_MB_STEP ? "" : (c->warm_start ? " warm" : " cold"), c->segments, c->dt);
  sum->t_end = sc->t_end;
  pthread_once(&ode_once, ode_init);
  if (!ode_init_ok || !dAllocateODEDataForThread(dAllocateMaskAll)) {
    snprintf(sum->status, sizeof sum->status, "failed");
    sum->exit_code = LP_SIM_FAILED;
    return lp_fail(err, LP_SIM_FAILED, "multibody model failed at t = 0 s: ODE did not initialise");
  }
  long messages0 = ode_messages;
  if (c->solver == LP_MB_QUICKSTEP)
    dRandSetSeed(1); /* QuickStep's row reordering (ODE-global): reproducible runs */

  mb_sim s;
  chain_run r = {.sc = sc,
                 .s = &s,
                 .traj = traj,
                 .nodes = nodes,
                 .tk = {sum, 0, 0, 0, 0, 0, 0, 0},
                 .theta = sc->theta0,
                 .max_substeps = 1};
  memset(&r.o, 0, sizeof r.o);
  int rc = mb_sim_create(&s, sc, err);
  if (rc == LP_OK)
    rc = run_chain(&r, err);

  sum->steps = r.steps;
  sum->t_stop = r.t;
  lp_summary_add(sum, "ode_steps", (double)r.ode_steps, "");
  lp_summary_add(sum, "max_substeps", r.max_substeps, "");
  if (s.world)
    summarise_end_state(&r, rc);
  summarise_chain(&r, messages0);
  mb_sim_destroy(&s);
  if (rc != LP_OK) {
    snprintf(sum->status, sizeof sum->status, "failed");
    snprintf(sum->status_detail, sizeof sum->status_detail, "%s", err->msg);
    sum->exit_code = rc == LP_BAD_INPUT ? LP_BAD_INPUT : LP_SIM_FAILED;
  }
  sum->wall_seconds = now_seconds() - wall0;
  if (r.steps > 0)
    lp_summary_add(sum, "wall_per_step", sum->wall_seconds / (double)r.steps, "s");
  return rc;
}
