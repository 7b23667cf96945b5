/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "mb_cases.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* The report's light bob; every case keeps it. */
#define LIGHT_MASS 0.0039
#define G_STD 9.80665

int mbc_scenario(lp_scenario *sc, const char *const *a, int na, const mbc_config *b,
                 lp_error *err) {
  static lp_scenario_builder bld;
  lp_error_clear(err);
  lp_builder_init(&bld, LP_BASE_EXPERIMENT);
  int pos = 1;
  for (int i = 0; i < na; i++)
    if (lp_builder_set(&bld, a[i], pos++, err) != LP_OK)
      return err->code;
  if (b)
    for (int i = 0; i < b->n; i++)
      if (lp_builder_set(&bld, b->sets[i], pos++, err) != LP_OK)
        return err->code;
  return lp_builder_finish(&bld, sc, err);
}

int mbc_fit_quadratic(const lp_traj *tr, const char *column, double t1, double t2, double c[3]) {
  int ct = lp_traj_column(tr, "t"), cy = lp_traj_column(tr, column);
  if (ct < 0 || cy < 0)
    return 0;
  /* Normal equations in u = t - t1 (better conditioned). */
  double S[5] = {0}, B[3] = {0};
  int n = 0;
  for (size_t i = 0; i < tr->nrows; i++) {
    double t = lp_traj_at(tr, i, (size_t)ct);
    if (t < t1 - 1e-12 || t > t2 + 1e-12)
      continue;
    double u = t - t1, y = lp_traj_at(tr, i, (size_t)cy), p = 1;
    for (int k = 0; k < 5; k++, p *= u)
      S[k] += p;
    B[0] += y;
    B[1] += y * u;
    B[2] += y * u * u;
    n++;
  }
  if (n < 4)
    return 0;
  double M[3][4] = {{S[0], S[1], S[2], B[0]}, {S[1], S[2], S[3], B[1]}, {S[2], S[3], S[4], B[2]}};
  for (int i = 0; i < 3; i++) { /* Gaussian elimination, partial pivoting */
    int p = i;
    for (int r = i + 1; r < 3; r++)
      if (fabs(M[r][i]) > fabs(M[p][i]))
        p = r;
    for (int k = 0; k < 4; k++) {
      double tmp = M[i][k];
      M[i][k] = M[p][k];
      M[p][k] = tmp;
    }
    for (int r = 0; r < 3; r++) {
      if (r == i)
        continue;
      double f = M[r][i] / M[i][i];
      for (int k = 0; k < 4; k++)
        M[r][k] -= f * M[i][k];
    }
  }
  double d[3] = {M[0][3] / M[0][0], M[1][3] / M[1][1], M[2][3] / M[2][2]};
  /* back from u to t */
  c[2] = d[2];
  c[1] = d[1] - 2 * d[2] * t1;
  c[0] = d[0] - d[1] * t1 + d[2] * t1 * t1;
  return n;
}

double mbc_period(const lp_traj *tr, const char *column, double level, int *crossings) {
  int ct = lp_traj_column(tr, "t"), cy = lp_traj_column(tr, column);
  int k = 0;
  double first = 0, last = 0;
  for (size_t i = 1; ct >= 0 && cy >= 0 && i < tr->nrows; i++) {
    double y0 = lp_traj_at(tr, i - 1, (size_t)cy) - level,
           y1 = lp_traj_at(tr, i, (size_t)cy) - level;
    if ((y0 < 0) != (y1 < 0)) {
      double t0 = lp_traj_at(tr, i - 1, (size_t)ct), t1 = lp_traj_at(tr, i, (size_t)ct);
      double tc = t0 + (t1 - t0) * (-y0) / (y1 - y0);
      if (k == 0)
        first = tc;
      last = tc;
      k++;
    }
  }
  if (crossings)
    *crossings = k;
  return k >= 2 ? 2 * (last - first) / (k - 1) : 0;
}

/* The frequency equation: with U = A J0(z) + B Y0(z), z = 2 w sqrt(xi / g),
 * the bob's equation m U'' = T U' at xi0 = m / lambda gives
 * A (J1 - z0/2 J0) + B (Y1 - z0/2 Y0) = 0 at z0, and U = 0 at the top z1. */
static double string_det(double w, double L, double lambda, double m, double g) {
  double xi0 = m / lambda, z0 = 2 * w * sqrt(xi0 / g), z1 = 2 * w * sqrt((xi0 + L) / g);
  double a = j1(z0) - 0.5 * z0 * j0(z0), b = y1(z0) - 0.5 * z0 * y0(z0);
  return a * y0(z1) - b * j0(z1);
}

double mbc_hanging_string_omega(double L, double lambda, double m, double g) {
  double w0 = sqrt(g / L);
  if (!(lambda > 0))
    return w0;
  /* The string's mass raises the frequency above sqrt(g/L); bracket the
   * lowest root from below and bisect. */
  double lo = 0.5 * w0, step = 0.01 * w0, flo = string_det(lo, L, lambda, m, g);
  for (double hi = lo + step; hi < 3 * w0; hi += step) {
    double fhi = string_det(hi, L, lambda, m, g);
    if ((flo < 0) != (fhi < 0)) {
      for (int k = 0; k < 100; k++) {
        double mid = 0.5 * (lo + hi), fm = string_det(mid, L, lambda, m, g);
        if ((flo < 0) == (fm < 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      return 0.5 * (lo + hi);
    }
    lo = hi;
    flo = fhi;
  }
  return NAN;
}

double mbc_capstan_accel(double M, double m, double mu, double sigma, double g) {
  double e = exp(mu * sigma);
  return g * (M - m * e) / (M + m * e);
}

static double now_wall(const lp_run_summary *s) { return s->wall_seconds; }

int mbc_run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum, lp_error *err) {
  lp_error_clear(err);
  int rc = lp_multibody_traj_init(tr, err);
  return rc == LP_OK ? lp_multibody_run(sc, tr, sum, err) : rc;
}

/* Runs a scenario with a trajectory; r gets rc, wall, steps, N, dt. */
static int run_case(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum, mbc_result *r) {
  lp_error err;
  int rc = mbc_run(sc, tr, sum, &err);
  r->rc = rc;
  r->wall += now_wall(sum);
  r->steps += sum->steps;
  r->segments = sc->multibody.segments;
  r->dt = sc->multibody.dt;
  if (rc != LP_OK)
    snprintf(r->note, sizeof r->note, "run failed (exit %d): %s", rc, err.msg);
  return rc;
}

static void begin(mbc_result *r, const char *name, double tol) {
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", name);
  r->tol = tol;
  r->measured = NAN;
  r->error = NAN;
}

static int finish_rel(mbc_result *r) {
  r->error = fabs(r->measured / r->expected - 1);
  r->pass = r->rc == LP_OK && r->error <= r->tol;
  return r->pass;
}

/* A case whose expected value is 0: the measured value is the absolute
 * error, and must not exceed the bound. */
static int finish_abs(mbc_result *r, double measured) {
  r->expected = 0;
  r->measured = measured;
  r->error = measured;
  r->pass = r->rc == LP_OK && r->measured <= r->tol;
  return r->pass;
}

/* Appends to the case's note, after what a failed run already put there. */
static void add_note(mbc_result *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void add_note(mbc_result *r, const char *fmt, ...) {
  size_t used = strlen(r->note);
  if (used > 0 && used + 2 < sizeof r->note) {
    memcpy(r->note + used, "; ", 3);
    used += 2;
  }
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->note + used, sizeof r->note - used, fmt, ap);
  va_end(ap);
}

/* One run of a case: its scenario, trajectory and summary. */
typedef struct case_run {
  lp_scenario sc;
  lp_traj tr;
  lp_run_summary sum;
} case_run;

/* Builds the case's scenario (the experiment, sets, then cfg) and runs it
 * with a trajectory (run_case). Returns LP_OK when the run completed, -1
 * when the scenario was rejected (c->sc unset), else the run's exit code;
 * r->rc and r->note say why. c->tr is to be freed either way. */
static int run_sets(case_run *c, const mbc_config *cfg, const char *const *sets, int nsets,
                    mbc_result *r) {
  lp_error err;
  memset(&c->tr, 0, sizeof c->tr);
  if (mbc_scenario(&c->sc, sets, nsets, cfg, &err) != LP_OK) {
    r->rc = err.code;
    snprintf(r->note, sizeof r->note, "%s", err.msg);
    return -1;
  }
  return run_case(&c->sc, &c->tr, &c->sum, r);
}

/* The capstan geometry shared by the sliding cases: a 0.3 m light string
 * (2e-5 kg, 0.5% of the light bob) over the experiment's 3 mm rod, 0.2 m on
 * the light side; N = 90 gives segments of 3.3 mm as at the default N. */
#define DRAPE_SETS                                                                                 \
  "string.length=0.3", "release.free_length=0.2", "string.mass=2e-5", "multibody.segments=90"

static int accel_case(const mbc_config *cfg, const char *const *sets, int nsets, double expected,
                      double t1, double t2, mbc_result *r) {
  case_run run;
  int rc = run_sets(&run, cfg, sets, nsets, r);
  double c[3];
  if (rc == LP_OK && mbc_fit_quadratic(&run.tr, "heavy_y", t1, t2, c) > 0)
    r->measured = -2 * c[2];
  lp_traj_free(&run.tr);
  if (rc < 0)
    return 0;
  r->expected = expected;
  return finish_rel(r);
}

int mbc_atwood(const mbc_config *cfg, mbc_result *r) {
  begin(r, "atwood", 0.01);
  const double M = 0.030732, m = LIGHT_MASS;
  const char *sets[] = {DRAPE_SETS, "release.theta0=0", "rod.mu=0", "rod.mu_static=0",
                        "run.t_end=0.1"};
  snprintf(r->note, sizeof r->note,
           "g (M - m)/(M + m), M/m = 7.88, wrap pi, mu = 0; fit of heavy_y over 0.02-0.1 s");
  return accel_case(cfg, sets, MBC_COUNT(sets), G_STD * (M - m) / (M + m), 0.02, 0.1, r);
}

int mbc_capstan(const mbc_config *cfg, int turns_extra, mbc_result *r) {
  begin(r, turns_extra ? "capstan_3pi" : "capstan_pi", 0.03);
  const double mu = 0.257, m = LIGHT_MASS;
  const double M = turns_extra ? 0.08 : 0.030732; /* M/m 20.5 > e^{3 pi mu} = 11.3; 7.88 > 2.24 */
  const double sigma = turns_extra ? 3 * M_PI : M_PI;
  char mass[64];
  snprintf(mass, sizeof mass, "bobs.M=%.17g", M);
  const char *sets[] = {
      DRAPE_SETS,     turns_extra ? "release.theta0=6.283185307179586" : "release.theta0=0",
      "rod.mu=0.257", "rod.mu_static=0.257",
      mass,           "run.t_end=0.12"};
  snprintf(r->note, sizeof r->note,
           "g (M - m e^{mu sigma})/(M + m e^{mu sigma}), mu = 0.257, sigma = %s, M/m = %.3g; "
           "fit of heavy_y over 0.03-0.12 s",
           turns_extra ? "3 pi" : "pi", M / m);
  return accel_case(cfg, sets, MBC_COUNT(sets), mbc_capstan_accel(M, m, mu, sigma, G_STD), 0.03,
                    0.12, r);
}

/* Hann-weighted mean of a column over the rows with t in (t1, t2]; NAN
 * without rows. The tension columns are impulse over each row's interval, and
 * their plain mean over a window is M (g - (v(t2) - v(t1)) / (t2 - t1)) for
 * the heavy bob: it carries the bob's velocity ripple (the chordal jerks,
 * 3 mm/s rms in the Atwood case) at the two ends of the window, up to 6% of
 * the tension there. A weight that falls to zero at both ends turns those two
 * samples into a weighted mean of the whole velocity record. */
static double window_mean(const lp_traj *tr, const char *column, double t1, double t2) {
  int ct = lp_traj_column(tr, "t"), cy = lp_traj_column(tr, column);
  double sum = 0, wsum = 0;
  for (size_t i = 0; ct >= 0 && cy >= 0 && i < tr->nrows; i++) {
    double t = lp_traj_at(tr, i, (size_t)ct);
    if (t > t1 + 1e-12 && t <= t2 + 1e-12) {
      double w = sin(M_PI * (t - t1) / (t2 - t1));
      w *= w;
      sum += w * lp_traj_at(tr, i, (size_t)cy);
      wsum += w;
    }
  }
  return wsum > 0 ? sum / wsum : NAN;
}

/* Runs a drape case and returns the window means of the two end tensions. */
static int tension_case(const mbc_config *cfg, const char *const *sets, int nsets, double t1,
                        double t2, double *heavy, double *light, mbc_result *r) {
  case_run run;
  *heavy = *light = NAN;
  int rc = run_sets(&run, cfg, sets, nsets, r);
  if (rc == LP_OK) {
    *heavy = window_mean(&run.tr, "tension_heavy", t1, t2);
    *light = window_mean(&run.tr, "tension_light", t1, t2);
  }
  lp_traj_free(&run.tr);
  return rc;
}

int mbc_atwood_tension(const mbc_config *cfg, mbc_result *r) {
  begin(r, "atwood_tension", 0.03);
  const double M = 0.030732, m = LIGHT_MASS;
  const char *sets[] = {DRAPE_SETS, "release.theta0=0", "rod.mu=0", "rod.mu_static=0",
                        "run.t_end=0.1"};
  double th, tl;
  tension_case(cfg, sets, MBC_COUNT(sets), 0.02, 0.1, &th, &tl, r);
  r->expected = 2 * m * M * G_STD / (m + M);
  r->measured = th;
  snprintf(r->note, sizeof r->note,
           "2 m M g/(m + M), M/m = 7.88, wrap pi, mu = 0: tension_heavy (interval means, "
           "Hann-weighted) over 0.02-0.1 s "
           "(light end %.6g N). The tension is M (g - a), a difference that turns the "
           "acceleration's error into 3.4 times as much here, hence 3%%.",
           tl);
  return finish_rel(r);
}

int mbc_capstan_tension_ratio(const mbc_config *cfg, mbc_result *r) {
  begin(r, "capstan_tension_ratio", 0.04);
  const double mu = 0.257;
  const char *sets[] = {DRAPE_SETS, "release.theta0=0", "rod.mu=0.257", "rod.mu_static=0.257",
                        "run.t_end=0.12"};
  double th, tl;
  tension_case(cfg, sets, MBC_COUNT(sets), 0.03, 0.12, &th, &tl, r);
  r->expected = exp(mu * M_PI);
  r->measured = th / tl;
  snprintf(r->note, sizeof r->note,
           "the capstan equation T_heavy / T_light = e^{mu sigma}, mu = 0.257, sigma = pi, "
           "sliding, M/m = 7.88: ratio of tension_heavy (%.6g N) to tension_light "
           "(%.6g N) over 0.03-0.12 s",
           th, tl);
  return finish_rel(r);
}

/* Holding: mu = 0.257 sliding, mu_static = 0.3 sticking, wrap pi. */
static int hold_case(const mbc_config *cfg, double factor, mbc_result *r) {
  const double mu_s = 0.3, m = LIGHT_MASS, e = exp(mu_s * M_PI);
  char mass[64];
  snprintf(mass, sizeof mass, "bobs.M=%.17g", factor * e * m);
  const char *sets[] = {DRAPE_SETS, "release.theta0=0", "rod.mu=0.257", "rod.mu_static=0.3",
                        mass,       "run.t_end=0.5"};
  case_run run;
  int rc = run_sets(&run, cfg, sets, MBC_COUNT(sets), r);
  if (rc == LP_OK)
    r->measured = run.sum.max_drop > run.sum.final_drop ? run.sum.max_drop : run.sum.final_drop;
  lp_traj_free(&run.tr);
  return rc == LP_OK;
}

int mbc_hold(const mbc_config *cfg, mbc_result *r) {
  begin(r, "hold_below_static", 1e-3);
  hold_case(cfg, 0.95, r);
  r->expected = 0;
  r->error = r->measured; /* absolute, m */
  r->pass = r->rc == LP_OK && r->measured < r->tol;
  add_note(r, "M/m = 0.95 e^{mu_s pi} (mu_s = 0.3, mu = 0.257): the static capstan holds; drop "
              "over 0.5 s must stay below 1 mm");
  return r->pass;
}

int mbc_slip(const mbc_config *cfg, mbc_result *r) {
  begin(r, "slip_above_static", 0.5);
  hold_case(cfg, 1.1, r);
  /* Once slipping, the kinetic capstan: drop = a t^2 / 2 over 0.5 s. */
  const double m = LIGHT_MASS, M = 1.1 * exp(0.3 * M_PI) * m;
  double a = mbc_capstan_accel(M, m, 0.257, M_PI, G_STD);
  r->expected = 0.5 * a * 0.25;
  r->error = fabs(r->measured / r->expected - 1);
  /* It must slip (drop > 1 cm); the drop is compared with the kinetic
   * capstan only loosely: the slip starts from rest through static friction. */
  r->pass = r->rc == LP_OK && r->measured > 0.01 && r->error <= r->tol;
  add_note(r, "M/m = 1.1 e^{mu_s pi}: slips; drop over 0.5 s > 1 cm, expected value the kinetic "
              "capstan's a t^2/2 (tolerance 50%%)");
  return r->pass;
}

/* The pendulum's geometry: segments as long as the wrap's centreline radius
 * rc (chord angle pi/3), so that in the hanging drape (wrap pi + amp) the
 * string leaves the rod from the joint at the rod's rightmost point, and a
 * free side of exactly 50 segments: the pendulum's length is 50 s. */
static void pendulum_geometry(double *s, double *L, double *len, double amp) {
  const double rc = 0.003 + 0.0005 - 1e-5; /* rod + string radius - surface layer */
  *s = rc;
  *L = 50 * rc;
  *len = (50 + 3 + 6) * rc; /* free side, wrap, heavy side */
  (void)amp;
}

int mbc_pendulum(const mbc_config *cfg, mbc_result *r) {
  begin(r, "pendulum_period", 0.01);
  /* Heavy bob held; the light bob swings 0.05 rad on 0.17 m of the real
   * string (5.97e-4 kg/m) hanging from the rod's right side. */
  const double lambda = 5.97e-4, amp = 0.05;
  double s, L, len;
  pendulum_geometry(&s, &L, &len, amp);
  char mass[64], th[64], slen[64], free_len[64];
  snprintf(mass, sizeof mass, "string.mass=%.17g", lambda * len);
  snprintf(th, sizeof th, "release.theta0=%.17g", amp);
  snprintf(slen, sizeof slen, "string.length=%.17g", len);
  /* free_length is measured from the tangent point of the free side's line,
   * the foot of the perpendicular from the rod axis: the joint at (rc, 0)
   * lies rc sin(amp) before it along the line d = (-sin amp, -cos amp). */
  snprintf(free_len, sizeof free_len, "release.free_length=%.17g", L - s * sin(amp));
  const char *sets[] = {slen,
                        free_len,
                        mass,
                        th,
                        "multibody.heavy_fixed=true",
                        "multibody.segments=59",
                        "multibody.dt=2.5e-4",
                        "run.t_end=1.2",
                        "run.output_dt=0.001"};
  case_run run;
  int k = 0, rc = run_sets(&run, cfg, sets, MBC_COUNT(sets), r);
  if (rc == LP_OK)
    r->measured = mbc_period(&run.tr, "theta", 0.0, &k);
  lp_traj_free(&run.tr);
  if (rc < 0)
    return 0;
  double w = mbc_hanging_string_omega(L, lambda, LIGHT_MASS, G_STD);
  r->expected = 2 * M_PI / w * (1 + amp * amp / 16);
  add_note(r,
           "heavy bob held; period of the continuous string (%.4g kg/m, %.5g m from the joint "
           "it leaves the rod at) with the bob (Bessel frequency equation) times 1 + amp^2/16, "
           "amp %.3g rad; massless 2 pi sqrt(L/g) = %.6g s; %d zero crossings of theta",
           lambda, L, amp, 2 * M_PI * sqrt(L / G_STD), k);
  return finish_rel(r);
}

/* Runs an energy case; *worst gets the largest |E(t) - E(0)| over the run
 * (NAN when it failed). Returns run_sets's code (-1: c->sc unset). */
static int energy_case(case_run *c, const mbc_config *cfg, const char *const *sets, int nsets,
                       double *worst, mbc_result *r) {
  int rc = run_sets(c, cfg, sets, nsets, r);
  *worst = NAN;
  if (rc == LP_OK) {
    int ce = lp_traj_column(&c->tr, "energy");
    double e0 = lp_traj_at(&c->tr, 0, (size_t)ce);
    *worst = 0;
    for (size_t i = 0; i < c->tr.nrows; i++)
      *worst = fmax(*worst, fabs(lp_traj_at(&c->tr, i, (size_t)ce) - e0));
  }
  lp_traj_free(&c->tr);
  return rc;
}

int mbc_energy(const mbc_config *cfg, mbc_result *r) {
  begin(r, "energy_drift", 0.01);
  /* mu = 0, heavy bob held: the light bob swings 0.5 rad on 0.3 m. The rod
   * contacts stay on but do no work (the held string cannot slide and the
   * frictionless joint it leaves from does not move); with rod contact off
   * the release drape collapses and the string snaps taut, an inelastic event
   * of any string (the study records that variant too). Drift of the total
   * energy over 1 s relative to the swing's energy m g L (1 - cos 0.5). */
  const double amp = 0.5, L = 0.3;
  const char *sets[] = {MBC_SWING_SETS, "run.output_dt=0.001"};
  case_run run;
  double worst;
  if (energy_case(&run, cfg, sets, MBC_COUNT(sets), &worst, r) < 0)
    return 0;
  double scale = LIGHT_MASS * run.sc.g * L * (1 - cos(amp));
  finish_abs(r, worst / scale);
  add_note(r,
           "mu = 0, heavy bob held (no sliding contact), 0.5 rad swing on 0.3 m; max |E(t) - "
           "E(0)| over 1 s / (m g L (1 - cos 0.5) = %.4g J)",
           scale);
  return r->pass;
}

/* The literal variant: rod contact off (the drape collapses, see above). */
int mbc_energy_no_rod(const mbc_config *cfg, mbc_result *r) {
  begin(r, "energy_drift_no_rod", 0.01);
  const char *sets[] = {"string.length=0.32",
                        "release.free_length=0.3",
                        "release.theta0=-1.5707963267948966",
                        "rod.mu=0",
                        "rod.mu_static=0",
                        "multibody.rod_contact=false",
                        "multibody.heavy_fixed=true",
                        "multibody.segments=60",
                        "multibody.dt=2.5e-4",
                        "run.t_end=1.0",
                        "run.output_dt=0.001"};
  case_run run;
  double worst;
  if (energy_case(&run, cfg, sets, MBC_COUNT(sets), &worst, r) < 0)
    return 0;
  finish_abs(r, worst / (LIGHT_MASS * run.sc.g * run.sc.free_length));
  add_note(r, "mu = 0, rod contact off, heavy bob held, horizontal release on 0.3 m: the drape "
              "collapses and the string snaps taut after a 0.1 m fall; max |E - E0| / (m g L)");
  return r->pass;
}

static int capstan_pi(const mbc_config *cfg, mbc_result *r) { return mbc_capstan(cfg, 0, r); }
static int capstan_3pi(const mbc_config *cfg, mbc_result *r) { return mbc_capstan(cfg, 1, r); }

int mbc_run_named(const char *name, const mbc_config *cfg, mbc_result *r) {
  static const struct {
    const char *name;
    int (*run)(const mbc_config *, mbc_result *);
  } cases[] = {{"atwood", mbc_atwood},
               {"atwood_tension", mbc_atwood_tension},
               {"capstan_tension_ratio", mbc_capstan_tension_ratio},
               {"capstan_pi", capstan_pi},
               {"capstan_3pi", capstan_3pi},
               {"hold", mbc_hold},
               {"slip", mbc_slip},
               {"pendulum", mbc_pendulum},
               {"energy", mbc_energy},
               {"energy_no_rod", mbc_energy_no_rod}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    if (strcmp(name, cases[i].name) == 0)
      return cases[i].run(cfg, r);
  return -1;
}

int mbc_convergence(const mbc_config *cfg, const char *const *base, int nbase, char which,
                    double tol, mbc_result *r) {
  begin(r, which == 'N' ? "convergence_N" : "convergence_dt", tol);
  lp_scenario sc;
  lp_error err;
  double drop[2] = {NAN, NAN}, dt0 = 0;
  int segs0 = 0;
  for (int k = 0; k < 2; k++) {
    if (mbc_scenario(&sc, base, nbase, cfg, &err) != LP_OK) {
      r->rc = err.code;
      snprintf(r->note, sizeof r->note, "%s", err.msg);
      return 0;
    }
    if (k == 1) { /* refine from the first run's values */
      static lp_scenario_builder b;
      char set[64];
      lp_builder_init(&b, LP_BASE_EXPERIMENT);
      b.sc = sc;
      if (which == 'N')
        snprintf(set, sizeof set, "multibody.segments=%d", 2 * sc.multibody.segments);
      else
        snprintf(set, sizeof set, "multibody.dt=%.17g", 0.5 * sc.multibody.dt);
      if (lp_builder_set(&b, set, 1, &err) != LP_OK || lp_builder_finish(&b, &sc, &err) != LP_OK) {
        r->rc = err.code;
        snprintf(r->note, sizeof r->note, "%s", err.msg);
        return 0;
      }
    }
    lp_traj tr = {0};
    lp_run_summary sum;
    int segs = sc.multibody.segments;
    double dt = sc.multibody.dt;
    if (run_case(&sc, &tr, &sum, r) == LP_OK)
      drop[k] = sum.final_drop;
    lp_traj_free(&tr);
    if (k == 0) {
      segs0 = segs;
      dt0 = dt;
    }
    if (r->rc != LP_OK)
      return 0;
  }
  r->segments = segs0;
  r->dt = dt0;
  r->expected = drop[1]; /* the refined run */
  r->measured = drop[0];
  snprintf(r->note, sizeof r->note, "final drop %.6g m vs %.6g m with %s", drop[0], drop[1],
           which == 'N' ? "2N segments" : "dt/2");
  return finish_rel(r);
}

int mbc_looping(const mbc_config *cfg, double mass_ratio, lp_run_summary *sum, lp_traj *traj,
                lp_error *err) {
  char mass[64];
  snprintf(mass, sizeof mass, "bobs.M=%.17g", mass_ratio * LIGHT_MASS);
  const char *sets[] = {mass};
  lp_scenario sc;
  if (mbc_scenario(&sc, sets, 1, cfg, err) != LP_OK)
    return err->code;
  if (traj) {
    int rc = lp_multibody_traj_init(traj, err);
    if (rc != LP_OK)
      return rc;
  }
  return lp_multibody_run(&sc, traj, sum, err);
}
