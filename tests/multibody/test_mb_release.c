/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multibody model's pure pieces: the release drape (geometry only, no
 * ODE), both chains' bodies at release, the polygon friction coefficient, the friction bound and
 * the angle helpers. Expected values from geometry and the capstan law. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mb_check.h"

/* Quiet on a pass: the drape and friction checks run by the hundred. */
#define CHECK(cond, ...)                                                                           \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      mbt_failures++;                                                                              \
      printf("FAIL %s:%d: ", __FILE__, __LINE__);                                                  \
      printf(__VA_ARGS__);                                                                         \
      printf("\n");                                                                                \
    }                                                                                              \
  } while (0)

/* Distance from the rod axis (z) to the segment a-b, in the x-y plane. */
static double axis_distance(const double *a, const double *b) {
  double p[3] = {0, 0, 0}, q[3], a2[3] = {a[0], a[1], 0}, b2[3] = {b[0], b[1], 0};
  lp_mb_closest_on_segment(a2, b2, p, q);
  return hypot(q[0], q[1]);
}

static void check_drape(double theta0, int n, const char *contact) {
  /* the drape is the chain's either way (mbt_release_sets picks the chain) */
  mbt_release rs;
  mbt_release_sets(&rs, theta0, n, contact);
  lp_scenario sc;
  lp_mb_geometry g;
  if (mbt_scenario(&sc, rs.sets, 4, NULL) || mbt_geometry(&sc, &g))
    return;
  double heavy;
  double(*p)[3] = mbt_release_points(&sc, &g, &heavy);
  if (!p)
    return;
  const double s = sc.string_length / n;
  const double rc = sc.rod_radius + sc.string_radius - sc.multibody.surface_layer;
  const double sigma0 = M_PI + theta0;
  double worst_len = 0, min_dist = INFINITY, turn = 0;
  int touching = 0;
  for (int i = 0; i < n; i++) {
    double l = sqrt(pow(p[i + 1][0] - p[i][0], 2) + pow(p[i + 1][1] - p[i][1], 2) +
                    pow(p[i + 1][2] - p[i][2], 2));
    worst_len = fmax(worst_len, fabs(l - s));
    if (g.joint_contact) {
      double r = hypot(p[i + 1][0], p[i + 1][1]);
      min_dist = fmin(min_dist, r);
      touching += fabs(r - rc) < 1e-12;
    } else {
      double r = axis_distance(p[i], p[i + 1]);
      min_dist = fmin(min_dist, r);
      touching += fabs(r - rc) < 1e-12;
    }
    if (i > 0) {
      double a[2] = {p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]};
      double b[2] = {p[i + 1][0] - p[i][0], p[i + 1][1] - p[i][1]};
      turn += lp_mb_turn(a, b);
    }
  }
  /* The wrap touches about sigma0 / D joints or chords (plus the ends). */
  int expect_touch = (int)floor(sigma0 / g.chord_angle);
  double d[2] = {-sin(theta0), -cos(theta0)};
  double e[2] = {p[n][0] - p[n - 1][0], p[n][1] - p[n - 1][1]};
  double along = hypot(e[0], e[1]);
  double cross = (e[0] * d[1] - e[1] * d[0]) / along;
  /* Free length from the tangent point of the free side's line. */
  double foot = p[n][0] * d[0] + p[n][1] * d[1];
  printf("%-8s theta0 %+.4f N %3d: |len - s| %.2g, min axis distance - rc %.2g, touching %d "
         "(>= %d), turning - sigma0 %.2g, free length %.6g (L %.6g), heavy side %.6g\n",
         contact, theta0, n, worst_len, min_dist - rc, touching, expect_touch, turn - sigma0, foot,
         sc.free_length, heavy);
  CHECK(worst_len < 1e-12 * (1 + s), "segment lengths differ from s by %g", worst_len);
  CHECK(min_dist > rc - 1e-12, "the drape penetrates the rod by %g m", rc - min_dist);
  CHECK(touching >= expect_touch, "only %d of >= %d wrapped %s touch the rod", touching,
        expect_touch, g.joint_contact ? "joints" : "chords");
  CHECK(fabs(turn - sigma0) < 1e-9, "the string turns %.12g rad, wrap %.12g", turn, sigma0);
  CHECK(fabs(cross) < 1e-12, "the free side leaves off the direction d by %g", cross);
  CHECK(fabs(foot - sc.free_length) <= 0.5 * s + 1e-12, "free length %g, L %g (s/2 = %g)", foot,
        sc.free_length, 0.5 * s);
  CHECK(fabs(p[0][0] + rc) < 1e-12, "heavy bob at x %g, not below the rod's side -%g", p[0][0], rc);
  /* The string's length is conserved: heavy side + wrap + free side. */
  free(p);
}

/* Both chains at release: the bodies' masses sum to M + m + the string's mass
 * (the bead chain lumps each segment's half at its ends, the bobs included),
 * the joints close (no gap, no link off its length), and the bead chain's
 * segment axes are the drape's chords. */
static void check_chain(const char *chain) {
  char set[64];
  snprintf(set, sizeof set, "multibody.chain=%s", chain);
  const char *sets[] = {set};
  lp_scenario sc;
  mb_sim s;
  if (mbt_sim(&s, &sc, sets, 1, NULL))
    return;
  double total = 0;
  for (int i = 0; i < s.nbodies; i++) {
    dMass m;
    dBodyGetMass(s.body[i], &m);
    total += m.mass;
  }
  double expected = sc.heavy_mass + sc.light_mass + lp_mb_string_mass(&sc);
  CHECK(fabs(total / expected - 1) < 1e-13, "%s: bodies' mass %.15g, M + m + Ms %.15g", chain,
        total, expected);
  CHECK(mb_stretch(&s) < 1e-12, "%s: joints open by %g m at release", chain, mb_stretch(&s));
  for (int i = 0; i < s.n; i++) {
    double a[3], b[3], e[3];
    mb_segment_ends(&s, i, a, b);
    mb_segment_axis(&s, i, e);
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double len = mb_norm3(d);
    CHECK(fabs(len - s.geo.seg_len) < 1e-12, "%s: segment %d is %.15g m, not %.15g", chain, i, len,
          s.geo.seg_len);
    CHECK(fabs(e[0] * d[0] + e[1] * d[1] + e[2] * d[2] - len) < 1e-12,
          "%s: segment %d's axis is not its chord", chain, i);
  }
  printf("%s chain: mass %.9g kg = M + m + Ms, joints closed, segments of %.6g m\n", chain, total,
         s.geo.seg_len);
  mb_sim_destroy(&s);
}

int main(void) {
  if (!dInitODE2(0)) {
    printf("FAIL: dInitODE2\n");
    return 1;
  }
  check_chain("beads");
  check_chain("capsules");
  dCloseODE();

  const double thetas[] = {-M_PI / 2, 0, 2 * M_PI};
  const int ns[] = {120, 150, 301};
  const char *modes[] = {"joint", "axis"};
  for (int m = 0; m < 2; m++)
    for (int t = 0; t < 3; t++)
      for (int k = 0; k < 3; k++)
        check_drape(thetas[t], ns[k], modes[m]);

  /* Polygon friction: a point contact where the string turns by d passes
   * (1 + mu' tan(d/2)) / (1 - mu' tan(d/2)), which must equal e^{mu d}. */
  const double mus[] = {0.1, 0.257, 0.6};
  for (int i = 0; i < 3; i++)
    for (double dd = 0.05; dd < 2.0; dd += 0.35) {
      double mp = lp_mb_polygon_mu(mus[i], dd), t = tan(0.5 * dd);
      double ratio = (1 + mp * t) / (1 - mp * t);
      CHECK(fabs(ratio / exp(mus[i] * dd) - 1) < 1e-12,
            "polygon mu %g at %g rad: ratio %.15g, e^{mu d} %.15g", mus[i], dd, ratio,
            exp(mus[i] * dd));
    }
  CHECK(fabs(lp_mb_polygon_mu(0.257, 1e-9) - 0.257) < 1e-12, "polygon mu at 0 turn");
  printf("polygon friction: (1 + mu' t)/(1 - mu' t) = e^{mu d} checked\n");

  /* Friction bound: mu_static below the static speed, mu above; 0 without a
   * previous normal force. */
  CHECK(lp_mb_friction_cap(2.0, 1e-4, 0.2, 0.3, 1e-3) == 0.3 * 2.0, "static cap");
  CHECK(lp_mb_friction_cap(2.0, 1e-2, 0.2, 0.3, 1e-3) == 0.2 * 2.0, "kinetic cap");
  CHECK(lp_mb_friction_cap(0.0, 1e-2, 0.2, 0.3, 1e-3) == 0.0, "no normal force, no friction");

  /* Angles in the report's convention, d = (-sin theta, -cos theta). */
  double dh[2] = {1, 0}; /* horizontal towards +x: theta = -pi/2 */
  CHECK(fabs(lp_mb_theta_of(dh, -1.5) + M_PI / 2) < 1e-15, "theta of +x");
  CHECK(fabs(lp_mb_theta_of(dh, 2 * M_PI - 1.5) - (1.5 * M_PI)) < 1e-12, "theta unwrapped");
  double up[2] = {0, 1}, right[2] = {1, 0};
  CHECK(fabs(lp_mb_turn(up, right) - M_PI / 2) < 1e-15, "clockwise turn is positive");
  double r[2] = {0.5, 0}, v[2] = {0, -1}; /* bob at +x moving down: winding, theta grows */
  CHECK(fabs(lp_mb_theta_rate(r, v) - 2.0) < 1e-15, "theta rate %g", lp_mb_theta_rate(r, v));

  printf("test_mb_release: %s (%d failure%s)\n", mbt_failures ? "FAILED" : "passed", mbt_failures,
         mbt_failures == 1 ? "" : "s");
  return mbt_failures ? 1 : 0;
}
