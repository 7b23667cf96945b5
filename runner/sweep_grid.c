/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sweep.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *text(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static char *text(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  char *s = malloc((size_t)n + 1);
  if (!s)
    return NULL;
  va_start(ap, fmt);
  vsnprintf(s, (size_t)n + 1, fmt, ap);
  va_end(ap);
  return s;
}

static char *number(double v) { return isfinite(v) ? text("%.10g", v) : text("%s", ""); }

static int parse_double(const char *s, double *out) {
  char *end;
  *out = strtod(s, &end);
  return end != s && *end == '\0' && isfinite(*out) ? 0 : -1;
}

/* "section.key=value": the section and key into their buffers, and the '='
 * (NULL when the spec has not that form). */
static const char *split_key(const char *spec, char *section, size_t nsection, char *name,
                             size_t nname) {
  const char *eq = strchr(spec, '=');
  const char *dot = strchr(spec, '.');
  if (!eq || !dot || dot > eq || dot == spec || eq == dot + 1 || eq[1] == '\0')
    return NULL;
  snprintf(section, nsection, "%.*s", (int)(dot - spec), spec);
  snprintf(name, nname, "%.*s", (int)(eq - dot - 1), dot + 1);
  return eq;
}

int lp_sweep_add_axis(lp_sweep *sw, const char *spec, lp_error *err) {
  if (sw->naxes >= LP_SWEEP_MAX_AXES)
    return lp_fail(err, LP_BAD_INPUT, "--vary: at most %d axes", LP_SWEEP_MAX_AXES);
  lp_sweep_axis *ax = &sw->axes[sw->naxes];
  memset(ax, 0, sizeof *ax);
  const char *eq = split_key(spec, ax->section, sizeof ax->section, ax->name, sizeof ax->name);
  if (!eq)
    return lp_fail(
        err, LP_BAD_INPUT,
        "--vary '%s': expected section.key=start:stop:count[:log] or section.key=v1,v2,...", spec);
  if (strcmp(ax->section, "bobs") == 0 && strcmp(ax->name, "mass_ratio") == 0)
    ax->kind = LP_AXIS_MASS_RATIO;
  else if (strcmp(ax->section, "string") == 0 && strcmp(ax->name, "mass_ratio") == 0)
    ax->kind = LP_AXIS_STRING_MASS_RATIO;
  else {
    const lp_key_def *k = lp_key_find(ax->section, ax->name, NULL);
    if (!k)
      return lp_fail(err, LP_BAD_INPUT, "--vary %s.%s: unknown key", ax->section, ax->name);
    if (k->type == LP_KEY_ENUM || k->type == LP_KEY_BOOL)
      return lp_fail(err, LP_BAD_INPUT,
                     "--vary %s.%s: only numeric keys can be swept (run one sweep per choice)",
                     ax->section, ax->name);
  }
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", eq + 1);
  if (strchr(buf, ',') || !strchr(buf, ':')) {
    size_t cap = 8;
    ax->values = malloc(cap * sizeof *ax->values);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
      if (ax->n == cap)
        ax->values = realloc(ax->values, (cap *= 2) * sizeof *ax->values);
      if (parse_double(tok, &ax->values[ax->n]) != 0)
        return lp_fail(err, LP_BAD_INPUT, "--vary %s.%s: '%s' is not a number", ax->section,
                       ax->name, tok);
      ax->n++;
    }
  } else {
    char *parts[5] = {0};
    int np = 0;
    for (char *save = NULL, *tok = strtok_r(buf, ":", &save); tok && np < 5;
         tok = strtok_r(NULL, ":", &save))
      parts[np++] = tok;
    double start, stop, count;
    int log_scale = np == 4 && strcmp(parts[3], "log") == 0;
    if (!(np == 3 || log_scale) || parse_double(parts[0], &start) ||
        parse_double(parts[1], &stop) || parse_double(parts[2], &count) || count < 1 ||
        count != floor(count) || count > 1e7)
      return lp_fail(err, LP_BAD_INPUT,
                     "--vary %s.%s: expected start:stop:count[:log] with an integer count >= 1",
                     ax->section, ax->name);
    if (log_scale && !(start > 0 && stop > 0))
      return lp_fail(err, LP_BAD_INPUT, "--vary %s.%s: a log range needs start and stop > 0",
                     ax->section, ax->name);
    ax->n = (size_t)count;
    ax->values = malloc(ax->n * sizeof *ax->values);
    for (size_t k = 0; k < ax->n; k++) {
      double f = ax->n == 1 ? 0 : (double)k / (double)(ax->n - 1);
      ax->values[k] =
          log_scale ? exp(log(start) + f * (log(stop) - log(start))) : start + f * (stop - start);
    }
  }
  if (ax->n == 0)
    return lp_fail(err, LP_BAD_INPUT, "--vary %s.%s: no values", ax->section, ax->name);
  sw->naxes++;
  return LP_OK;
}

int lp_sweep_add_also(lp_sweep *sw, const char *presets, lp_error *err) {
  char buf[256];
  snprintf(buf, sizeof buf, "%s", presets);
  for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    lp_preset preset;
    if (lp_preset_parse(tok, &preset) != 0)
      return lp_fail(err, LP_BAD_INPUT, "--also-preset '%s': not a preset", tok);
    for (size_t a = 0; a < sw->nalso; a++)
      if (strcmp(sw->also_name[a], tok) == 0)
        return lp_fail(err, LP_BAD_INPUT, "--also-preset %s: given twice", tok);
    if (sw->nalso >= LP_SWEEP_MAX_ALSO)
      return lp_fail(err, LP_BAD_INPUT, "--also-preset: at most %d presets", LP_SWEEP_MAX_ALSO);
    snprintf(sw->also_name[sw->nalso++], sizeof sw->also_name[0], "%s", tok);
  }
  return LP_OK;
}

int lp_sweep_add_random(lp_sweep *sw, const char *spec, lp_error *err) {
  if (sw->nrandom >= LP_SWEEP_MAX_RANDOM)
    return lp_fail(err, LP_BAD_INPUT, "--uncertain: at most %d keys", LP_SWEEP_MAX_RANDOM);
  lp_sweep_random *r = &sw->random[sw->nrandom];
  memset(r, 0, sizeof *r);
  const char *eq = split_key(spec, r->section, sizeof r->section, r->name, sizeof r->name);
  if (!eq)
    return lp_fail(err, LP_BAD_INPUT,
                   "--uncertain '%s': expected section.key=SIGMA[:normal|uniform]", spec);
  const lp_key_def *k = lp_key_find(r->section, r->name, NULL);
  if (!k)
    return lp_fail(err, LP_BAD_INPUT, "--uncertain %s.%s: unknown key", r->section, r->name);
  if (k->type != LP_KEY_DOUBLE)
    return lp_fail(err, LP_BAD_INPUT, "--uncertain %s.%s: only real-valued keys can be drawn",
                   r->section, r->name);
  for (size_t a = 0; a < sw->nrandom; a++)
    if (strcmp(sw->random[a].section, r->section) == 0 && strcmp(sw->random[a].name, r->name) == 0)
      return lp_fail(err, LP_BAD_INPUT, "--uncertain %s.%s: given twice", r->section, r->name);
  char buf[128];
  snprintf(buf, sizeof buf, "%s", eq + 1);
  char *colon = strchr(buf, ':');
  r->dist = LP_DRAW_NORMAL;
  if (colon) {
    *colon = '\0';
    if (strcmp(colon + 1, "normal") == 0)
      r->dist = LP_DRAW_NORMAL;
    else if (strcmp(colon + 1, "uniform") == 0)
      r->dist = LP_DRAW_UNIFORM;
    else
      return lp_fail(err, LP_BAD_INPUT,
                     "--uncertain %s.%s: distribution '%s' is not normal or uniform", r->section,
                     r->name, colon + 1);
  }
  if (parse_double(buf, &r->sigma) != 0 || !(r->sigma > 0))
    return lp_fail(err, LP_BAD_INPUT, "--uncertain %s.%s: sigma '%s' is not a number > 0",
                   r->section, r->name, buf);
  sw->nrandom++;
  return LP_OK;
}

/* splitmix64: a sample's seed from the run's seed and the sample's index, so
 * that neighbouring samples' Mersenne Twisters start far apart. */
static unsigned long long mix64(unsigned long long x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

void lp_sweep_draws(const lp_sweep *sw, size_t sample, double *delta) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, (unsigned long)mix64(mix64(sw->seed) ^ (unsigned long long)sample));
  for (size_t a = 0; a < sw->nrandom; a++) {
    const lp_sweep_random *r = &sw->random[a];
    delta[a] = r->dist == LP_DRAW_NORMAL ? gsl_ran_gaussian_ziggurat(rng, r->sigma)
                                         : gsl_ran_flat(rng, -sqrt(3.0), sqrt(3.0)) * r->sigma;
  }
  gsl_rng_free(rng);
}

static size_t sample_count(const lp_sweep *sw) { return sw->samples > 1 ? sw->samples : 1; }

static const char *const figure_names[] = {
    "status", "final_drop", "arrest_time", "arrest_drop", "max_wrap", "min_free_length", "message"};
#define NFIG (sizeof figure_names / sizeof figure_names[0])
static const char *const divergence_names[] = {
    "heavy_y_rms", "heavy_y_max", "heavy_y_divergence_time", "light_path_max", "drop_difference"};
#define NDIV (sizeof divergence_names / sizeof divergence_names[0])

int lp_sweep_prepare(lp_sweep *sw, lp_error *err) {
  if (sw->naxes == 0 && sw->nrandom == 0)
    return lp_fail(err, LP_BAD_INPUT, "lp sweep: give at least one --vary (or --uncertain)");
  if (sw->nrandom > 0 && sw->samples < 1)
    return lp_fail(err, LP_BAD_INPUT, "--uncertain needs --samples N (N >= 1)");
  for (size_t r = 0; r < sw->nrandom; r++)
    for (size_t a = 0; a < sw->naxes; a++)
      if (strcmp(sw->random[r].section, sw->axes[a].section) == 0 &&
          strcmp(sw->random[r].name, sw->axes[a].name) == 0)
        return lp_fail(err, LP_BAD_INPUT, "--uncertain %s.%s: the key is also a --vary axis",
                       sw->random[r].section, sw->random[r].name);
  sw->npoints = sample_count(sw);
  for (size_t a = 0; a < sw->naxes; a++) {
    if (sw->npoints > (size_t)1e8 / sw->axes[a].n)
      return lp_fail(err, LP_BAD_INPUT, "lp sweep: more than 1e8 points");
    sw->npoints *= sw->axes[a].n;
  }
  size_t nmodels = sw->models == LP_SWEEP_BOTH ? 2 : 1;
  size_t nsample = sw->nrandom ? 1 + sw->nrandom : 0;
  sw->ncols = 2 + sw->naxes + nsample + nmodels * NFIG + (sw->models == LP_SWEEP_BOTH ? NDIV : 0);
  sw->ncols += sw->nalso * (NFIG + (sw->models == LP_SWEEP_BOTH ? NDIV : 0));
  sw->header = calloc(sw->ncols, sizeof *sw->header);
  size_t c = 0;
  sw->header[c++] = text("point");
  sw->header[c++] = text("points");
  for (size_t a = 0; a < sw->naxes; a++)
    sw->header[c++] = text("%s.%s", sw->axes[a].section, sw->axes[a].name);
  if (sw->nrandom) {
    sw->header[c++] = text("sample");
    for (size_t r = 0; r < sw->nrandom; r++)
      sw->header[c++] = text("%s.%s", sw->random[r].section, sw->random[r].name);
  }
  for (int m = 0; m < 2; m++) {
    if (!(sw->models & (1 << m)))
      continue;
    for (size_t f = 0; f < NFIG; f++)
      sw->header[c++] = text("%s_%s", m == 0 ? "reduced" : "multibody", figure_names[f]);
  }
  if (sw->models == LP_SWEEP_BOTH)
    for (size_t f = 0; f < NDIV; f++)
      sw->header[c++] = text("%s", divergence_names[f]);
  for (size_t a = 0; a < sw->nalso; a++) {
    for (size_t f = 0; f < NFIG; f++)
      sw->header[c++] = text("%s_%s", sw->also_name[a], figure_names[f]);
    if (sw->models == LP_SWEEP_BOTH)
      for (size_t f = 0; f < NDIV; f++)
        sw->header[c++] = text("%s_%s", sw->also_name[a], divergence_names[f]);
  }
  return LP_OK;
}

void lp_sweep_free(lp_sweep *sw) {
  for (size_t a = 0; a < sw->naxes; a++)
    free(sw->axes[a].values);
  for (size_t c = 0; c < sw->ncols && sw->header; c++)
    free(sw->header[c]);
  free(sw->header);
  sw->header = NULL;
  sw->naxes = 0;
}

/* Axis values of point i: the last axis varies fastest (after the samples). */
static void point_values(const lp_sweep *sw, size_t i, double *v) {
  i /= sample_count(sw);
  for (size_t a = sw->naxes; a-- > 0;) {
    v[a] = sw->axes[a].values[i % sw->axes[a].n];
    i /= sw->axes[a].n;
  }
}

static int point_scenario(const lp_sweep *sw, const lp_scenario_builder *base, size_t i,
                          lp_scenario *sc, lp_error *err) {
  lp_scenario_builder *b = malloc(sizeof *b);
  if (!b)
    return lp_fail(err, LP_BAD_INPUT, "out of memory");
  *b = *base;
  double v[LP_SWEEP_MAX_AXES];
  point_values(sw, i, v);
  int rc = LP_OK;
  for (size_t a = 0; a < sw->naxes && rc == LP_OK; a++) {
    const lp_sweep_axis *ax = &sw->axes[a];
    if (ax->kind != LP_AXIS_KEY)
      continue;
    char value[64];
    snprintf(value, sizeof value, "%.17g", v[a]);
    lp_key_origin o = {"--vary point", (int)i, 0}; /* names the point in messages */
    rc = lp_builder_set_value(b, ax->section, ax->name, value, o, err);
  }
  /* Ratios after the keys they multiply, whatever the axis order. */
  for (size_t a = 0; a < sw->naxes && rc == LP_OK; a++) {
    const lp_sweep_axis *ax = &sw->axes[a];
    if (ax->kind == LP_AXIS_KEY)
      continue;
    if (!(v[a] > 0) && ax->kind == LP_AXIS_MASS_RATIO)
      rc = lp_fail(err, LP_BAD_INPUT, "--vary bobs.mass_ratio: %g must be > 0", v[a]);
    else if (!(v[a] >= 0))
      rc = lp_fail(err, LP_BAD_INPUT, "--vary string.mass_ratio: %g must be >= 0", v[a]);
    else if (ax->kind == LP_AXIS_MASS_RATIO)
      b->sc.heavy_mass = v[a] * b->sc.light_mass;
    else {
      b->sc.string_mass = v[a] * b->sc.light_mass;
      b->sc.linear_density = b->sc.string_mass / b->sc.string_length;
    }
  }
  /* The sample's draws, about the point's values (the builder's rules then
   * reject a draw outside a key's range: a mass below zero is a bad-input row). */
  if (rc == LP_OK && sw->nrandom) {
    double delta[LP_SWEEP_MAX_RANDOM];
    lp_sweep_draws(sw, i % sample_count(sw), delta);
    for (size_t r = 0; r < sw->nrandom && rc == LP_OK; r++) {
      const lp_key_def *k = lp_key_find(sw->random[r].section, sw->random[r].name, NULL);
      char value[64];
      snprintf(value, sizeof value, "%.17g", lp_key_get_number(&b->sc, k) + delta[r]);
      lp_key_origin o = {"--uncertain sample", (int)(i % sample_count(sw)), 0};
      rc = lp_builder_set_value(b, sw->random[r].section, sw->random[r].name, value, o, err);
    }
  }
  if (rc == LP_OK)
    rc = lp_builder_finish(b, sc, err);
  free(b);
  return rc;
}

int lp_sweep_scenario(const lp_sweep *sw, size_t i, lp_scenario *sc, lp_error *err) {
  return point_scenario(sw, &sw->base, i, sc, err);
}

/* Cells of one model's figures. */
static double drop_of(const lp_run_summary *s) {
  return s->arrested ? s->arrest_drop : s->final_drop;
}

/* The divergence cells of a reduced run against the chain's. */
static void divergence_cells(char **cells, const lp_sweep *sw, const lp_traj *reduced,
                             const lp_run_summary *rs, int rc_reduced, const lp_traj *chain,
                             const lp_run_summary *ms, int rc_chain) {
  lp_compare_report rep;
  lp_error e;
  lp_error_clear(&e);
  size_t c = 0;
  if (rc_reduced == LP_OK && rc_chain == LP_OK &&
      lp_compare_trajectories(reduced, chain, &sw->tol, &rep, &e) == LP_OK) {
    cells[c++] = number(rep.ch[LP_CH_HEAVY_Y].rms);
    cells[c++] = number(rep.ch[LP_CH_HEAVY_Y].max_abs);
    cells[c++] = number(rep.ch[LP_CH_HEAVY_Y].divergence_time);
    cells[c++] = number(rep.path_max);
    cells[c++] = number(drop_of(ms) - drop_of(rs));
  } else {
    for (size_t f = 0; f < NDIV; f++)
      cells[c++] = text("%s", "");
  }
}

static void model_cells(char **cells, const lp_run_summary *s, int rc, const lp_error *err) {
  const char *status = rc == LP_BAD_INPUT ? "bad-input" : rc ? "failed" : s->status;
  cells[0] = text("%s", status);
  if (rc == LP_BAD_INPUT) {
    for (size_t f = 1; f + 1 < NFIG; f++)
      cells[f] = text("%s", "");
  } else {
    cells[1] = number(s->final_drop);
    cells[2] = number(s->arrested ? s->arrest_time : NAN);
    cells[3] = number(s->arrested ? s->arrest_drop : NAN);
    cells[4] = number(s->max_wrap);
    cells[5] = number(s->min_free_length);
  }
  cells[NFIG - 1] = text("%s", rc ? err->msg : s->status_detail);
}

int lp_sweep_point(const lp_sweep *sw, size_t i, lp_reduced_workspace *ws, char **cells) {
  size_t c = 0;
  cells[c++] = text("%zu", i);
  cells[c++] = text("%zu", sw->npoints);
  double v[LP_SWEEP_MAX_AXES];
  point_values(sw, i, v);
  for (size_t a = 0; a < sw->naxes; a++)
    cells[c++] = text("%.10g", v[a]);
  lp_scenario sc;
  lp_error err;
  lp_error_clear(&err);
  int bad = lp_sweep_scenario(sw, i, &sc, &err);
  if (sw->nrandom) {
    cells[c++] = text("%zu", i % sample_count(sw));
    for (size_t r = 0; r < sw->nrandom; r++) {
      const lp_key_def *k = lp_key_find(sw->random[r].section, sw->random[r].name, NULL);
      cells[c++] = bad == LP_OK ? text("%.10g", lp_key_get_number(&sc, k)) : text("%s", "");
    }
  }
  int failed = bad != LP_OK;
  int both = sw->models == LP_SWEEP_BOTH;
  lp_traj tr[2] = {{0}, {0}};
  lp_run_summary sum[2];
  int rc[2] = {bad, bad};
  for (int m = 0; m < 2; m++) {
    if (!(sw->models & (1 << m)))
      continue;
    lp_error e;
    lp_error_clear(&e);
    if (bad != LP_OK) {
      e = err;
      lp_summary_init(&sum[m], "");
    } else {
      rc[m] = lp_run_model(m == 0 ? LP_MODEL_REDUCED : LP_MODEL_MULTIBODY, ws, &sc,
                           both ? &tr[m] : NULL, &sum[m], &e);
    }
    failed |= rc[m] != LP_OK;
    model_cells(cells + c, &sum[m], rc[m], &e);
    c += NFIG;
  }
  if (both) {
    divergence_cells(cells + c, sw, &tr[0], &sum[0], rc[0], &tr[1], &sum[1], rc[1]);
    c += NDIV;
  }
  for (size_t a = 0; a < sw->nalso; a++) {
    lp_traj ta = {0};
    lp_run_summary sa;
    lp_error e;
    lp_error_clear(&e);
    lp_scenario sca;
    int ra = point_scenario(sw, &sw->also_base[a], i, &sca, &e);
    if (ra == LP_OK)
      ra = lp_run_model(LP_MODEL_REDUCED, ws, &sca, both ? &ta : NULL, &sa, &e);
    else
      lp_summary_init(&sa, "");
    failed |= ra != LP_OK;
    model_cells(cells + c, &sa, ra, &e);
    c += NFIG;
    if (both) {
      divergence_cells(cells + c, sw, &ta, &sa, ra, &tr[1], &sum[1], rc[1]);
      c += NDIV;
    }
    lp_traj_free(&ta);
  }
  lp_traj_free(&tr[0]);
  lp_traj_free(&tr[1]);
  return failed;
}
