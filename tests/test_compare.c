/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp compare on trajectories with known answers: identical files, a constant
 * offset, a phase shift of a sine (RMS sqrt(2)|sin(phi/2)|, max 2|sin(phi/2)|),
 * the same circular path at a time delay (time-matched distance 2R sin(phi/2),
 * path distance 0), a quadratic divergence (t_div = sqrt(tol/c)), different
 * grids, and an arrest read off the velocity. */
#include <string.h>

#include "compare.h"
#include "test_util.h"

typedef void (*fill_fn)(double t, double *row, double p);

static void make(lp_traj *tr, double dt, double t_end, fill_fn f, double p) {
  lp_error err;
  lp_error_clear(&err);
  lp_traj_init(tr, NULL, 0, &err);
  long n = (long)floor(t_end / dt + 1e-9);
  for (long i = 0; i <= n; i++) {
    double row[LP_NREQUIRED] = {0};
    row[LP_COL_T] = i * dt;
    f(i * dt, row, p);
    lp_traj_append(tr, row, &err);
  }
}

static const double omega = 2 * M_PI * 2; /* 2 Hz */
static void sine(double t, double *r, double phase) {
  r[LP_COL_HEAVY_Y] = sin(omega * t + phase);
  r[LP_COL_LIGHT_X] = 0.3 * cos(omega * t + phase);
  r[LP_COL_LIGHT_Y] = 0.3 * sin(omega * t + phase);
  r[LP_COL_THETA] = omega * t + phase;
  r[LP_COL_WRAP_ANGLE] = M_PI + omega * t + phase;
  r[LP_COL_FREE_LENGTH] = 0.3;
}
static void offset(double t, double *r, double dy) {
  sine(t, r, 0);
  r[LP_COL_HEAVY_Y] += dy;
}
static void quadratic(double t, double *r, double c) { r[LP_COL_HEAVY_Y] = -c * t * t; }
static void linear(double t, double *r, double c) {
  r[LP_COL_HEAVY_Y] = 2 * t + c;
  r[LP_COL_TENSION_HEAVY] = 0.5 - t;
}
static void stopping(double t, double *r, double t_stop) {
  r[LP_COL_HEAVY_VY] = t - t_stop; /* falls, then comes to rest at t_stop */
  r[LP_COL_HEAVY_Y] = 0.5 * t * t - t_stop * t;
}

static lp_compare_report compare(const lp_traj *a, const lp_traj *b, const char *tol) {
  lp_tolerances tl;
  lp_tolerances_default(&tl);
  lp_error err;
  lp_error_clear(&err);
  if (tol)
    lp_tolerances_parse(&tl, tol, &err);
  lp_compare_report rep;
  if (lp_compare_trajectories(a, b, &tl, &rep, &err))
    EXPECT(0, "compare failed: %s", err.msg);
  return rep;
}

int main(void) {
  lp_traj a, b;
  make(&a, 1e-4, 1.0, sine, 0);
  lp_compare_report rep = compare(&a, &a, NULL);
  for (int ch = 0; ch < LP_NCHANNELS; ch++) {
    EXPECT(rep.ch[ch].rms == 0 && rep.ch[ch].max_abs == 0, "identical: %s rms %g max %g",
           lp_channel_names[ch], rep.ch[ch].rms, rep.ch[ch].max_abs);
    EXPECT(isnan(rep.ch[ch].divergence_time), "identical: %s diverges", lp_channel_names[ch]);
  }
  EXPECT_NEAR(rep.path_max, 0, 0, "identical: path distance");

  make(&b, 1e-4, 1.0, offset, 0.01);
  rep = compare(&a, &b, NULL);
  EXPECT_NEAR(rep.ch[LP_CH_HEAVY_Y].rms, 0.01, 1e-12, "offset 0.01 m: heavy_y rms");
  EXPECT_NEAR(rep.ch[LP_CH_HEAVY_Y].max_abs, 0.01, 1e-12, "offset 0.01 m: heavy_y max");
  EXPECT_NEAR(rep.ch[LP_CH_HEAVY_Y].end_diff, 0.01, 1e-12, "offset 0.01 m: heavy_y at end");
  EXPECT_NEAR(rep.ch[LP_CH_THETA].max_abs, 0, 0, "offset: theta untouched");
  lp_traj_free(&b);

  const double phi = 0.3; /* a time delay of phi/omega */
  make(&b, 1e-4, 1.0, sine, phi);
  rep = compare(&a, &b, NULL);
  EXPECT_REL(rep.ch[LP_CH_HEAVY_Y].rms, sqrt(2) * sin(phi / 2), 1e-3, "phase 0.3: heavy_y rms");
  EXPECT_REL(rep.ch[LP_CH_HEAVY_Y].max_abs, 2 * sin(phi / 2), 1e-6, "phase 0.3: heavy_y max");
  EXPECT_REL(rep.ch[LP_CH_LIGHT_POSITION].rms, 2 * 0.3 * sin(phi / 2), 1e-9,
             "phase 0.3: light bob distance (chord)");
  EXPECT_NEAR(rep.ch[LP_CH_THETA].rms, phi, 1e-12, "phase 0.3: theta offset");
  /* Only the chord sag R (d theta)^2 / 8 of the polyline, at the 2000-point sampling. */
  double sag = 0.3 * pow(omega * 1.0 / 2000, 2) / 8;
  EXPECT_NEAR(rep.path_max, 0, 1.05 * sag, "same circle, delayed: path distance");
  lp_traj_free(&b);
  lp_traj_free(&a);

  const double c1 = 2.0, c2 = 2.5, tol = 0.01;
  make(&a, 1e-4, 0.5, quadratic, c1);
  make(&b, 1e-4, 0.5, quadratic, c2);
  rep = compare(&a, &b, "heavy_y=0.01");
  EXPECT_NEAR(rep.ch[LP_CH_HEAVY_Y].divergence_time, sqrt(tol / (c2 - c1)), 1e-4,
              "quadratic: divergence time sqrt(tol/c) [s]");
  EXPECT(rep.exceeded_any && rep.ch[LP_CH_HEAVY_Y].exceeded, "explicit tolerance exceeded");
  EXPECT_NEAR(rep.ch[LP_CH_HEAVY_Y].max_abs, (c2 - c1) * 0.25, 1e-12, "quadratic: max at end");
  rep = compare(&a, &b, NULL);
  EXPECT(!rep.exceeded_any, "default tolerances date divergence but do not fail");
  lp_traj_free(&a);
  lp_traj_free(&b);

  make(&a, 1e-3, 0.4, linear, 0);
  make(&b, 7e-4, 0.45, linear, 0.1);
  rep = compare(&a, &b, NULL);
  EXPECT_NEAR(rep.ch[LP_CH_HEAVY_Y].max_abs, 0.1, 1e-12, "different grids: linear offset exact");
  EXPECT_NEAR(rep.ch[LP_CH_TENSION_HEAVY].max_abs, 0, 1e-12, "different grids: same line");
  EXPECT_NEAR(rep.t1, 0.4, 1e-12, "overlap ends at the shorter run");
  lp_traj_free(&a);
  lp_traj_free(&b);

  make(&a, 1e-3, 0.5, stopping, 0.3217);
  lp_events ev;
  lp_trajectory_events(&a, &ev);
  EXPECT_NEAR(ev.arrest_time, 0.3217, 1e-9, "arrest time from the velocity's zero [s]");
  EXPECT_NEAR(ev.arrest_drop, 0.5 * 0.3217 * 0.3217, 1e-6, "arrest drop [m]");
  lp_traj_free(&a);
  return test_finish("test_compare");
}
