/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multibody model's hypothesis switches (issue 13), each against an
 * analytic case: air drag (core/drag.h, mb_drag.c), the elastic string
 * (mb_elastic.c), the bent release (mb_release.c) and the thickness of the
 * wound string (core/thick_wrap.h, mb_thick_wrap.c).
 *   test_mb_hypotheses CASE [section.key=value]...
 * Cases: pure, bend_geometry, drag_terminal, drag_string, elastic_spring,
 * thick_wrap_turns. Expected values come from mechanics and geometry, never
 * from the model's output. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "drag.h"
#include "mb_check.h"
#include "thick_wrap.h"

/* Every check prints its line, ok or FAIL, and counts its failure. */
#define CHECK mbt_check

#define LIGHT_MASS 0.0039
#define G_STD 9.80665

static const mbc_config *extra; /* the command line's overrides, applied last */

/* A scenario from the experiment's base, the case's settings, then extra. */
static int scenario(lp_scenario *sc, const char *const *sets, int n) {
  return mbt_scenario(sc, sets, n, extra);
}

static double column_at(const lp_traj *tr, const char *name, size_t row) {
  int c = lp_traj_column(tr, name);
  return c < 0 ? NAN : lp_traj_at(tr, row, (size_t)c);
}

/* ---------- pure functions ---------- */

static void pure(void) {
  /* A bob's radius from its mass and density: the sphere of that volume. */
  double r = lp_bob_radius(LIGHT_MASS, 0, 1700);
  CHECK(fabs(4.0 / 3.0 * M_PI * r * r * r * 1700 / LIGHT_MASS - 1) < 1e-12 &&
            fabs(r - 0.00818) < 5e-5,
        "bob radius from density: %.6g m (3.9 g of clay at 1700 kg/m^3: 8.18 mm)", r);
  CHECK(lp_bob_radius(LIGHT_MASS, 0.01, 1700) == 0.01, "an explicit bob radius is kept");
  /* Sphere: |F| = (1/2) rho Cd pi r^2 v^2, against the velocity. */
  double k = lp_drag_sphere_k(1.204, 0.47, 0.01), f[3];
  const double v[3] = {3, -4, 0};
  lp_drag_sphere_force(k, v, f);
  double want = 0.5 * 1.204 * 0.47 * M_PI * 1e-4 * 25;
  CHECK(fabs(mb_norm3(f) / want - 1) < 1e-14 && fabs(f[0] / f[1] + 0.75) < 1e-14 && f[0] < 0,
        "sphere drag %.6g N = rho Cd pi r^2 v^2 / 2 = %.6g N, against v", mb_norm3(f), want);
  /* Cylinder: only the normal velocity, (1/2) rho Cd d v_n^2 per length. */
  double c = lp_drag_cylinder_c(1.204, 1.2, 1e-3);
  const double axis[3] = {1, 0, 0}, w[3] = {2, 3, 0};
  lp_drag_cylinder_force(c, 0.1, axis, w, f);
  want = 0.5 * 1.204 * 1.2 * 1e-3 * 0.1 * 9;
  CHECK(f[0] == 0 && fabs(-f[1] / want - 1) < 1e-14,
        "string drag (%.3g, %.6g) N: normal velocity only, rho Cd d L v_n^2 / 2 = %.6g N", f[0],
        f[1], want);

  /* Layers: floor(phi / 2 pi); the wound length, against a numerical
   * integral of the layer rule's radius. */
  CHECK(lp_wrap_layer(-1) == 0 && lp_wrap_layer(2 * M_PI - 1e-9) == 0 &&
            lp_wrap_layer(2 * M_PI) == 1 && lp_wrap_layer(4 * M_PI + 0.1) == 2,
        "layer k = floor(phi / 2 pi), 0 below 2 pi");
  CHECK(fabs(lp_wrap_layer_radius(0.003, 0.0005, 2) - 0.0055) < 1e-15,
        "layer 2's centreline radius r_rod + 5 r_string = 5.5 mm");
  const double phis[] = {0.5, 2 * M_PI, 3 * M_PI, 13.0};
  for (int i = 0; i < 4; i++) {
    double sum = 0, dphi = phis[i] / 200000;
    for (int j = 0; j < 200000; j++) {
      double p = (j + 0.5) * dphi;
      sum += lp_wrap_layer_radius(0.003, 0.0005, (int)floor(p / (2 * M_PI))) * dphi;
    }
    double got = lp_wrap_wound_length(0.003, 0.0005, phis[i]);
    /* the midpoint sum straddles each layer's step of 2 r_string: 1e-7 m */
    CHECK(fabs(got - sum) < 1e-7, "wound length to phi %.4g: %.9g m, integral of r(phi) %.9g m",
          phis[i], got, sum);
  }
  CHECK(fabs(lp_wrap_wound_length(0.003, 0.0005, 3 * M_PI) - (2 * M_PI * 0.0035 + M_PI * 0.0045)) <
            1e-15,
        "one and a half turns: 2 pi (r_rod + r_s) + pi (r_rod + 3 r_s)");

  /* The elastic gap: T = EA gap / s + c rate / s. */
  double gap = lp_mb_elastic_gap(2.0, 0.01, 100, 0.5, 0.01);
  CHECK(fabs(100 * gap / 0.01 + 0.5 * 0.01 / 0.01 - 2.0) < 1e-14,
        "elastic gap %.6g m: EA gap / s + c rate / s = T", gap);

  /* Cumulative wrap along a chain: a vertical heavy line up to (-r, 0), then
   * joints every 0.3 rad clockwise round the rod for 1.6 turns (radius
   * growing), then a free line: phi is the angle travelled from (-r, 0). */
  enum { NH = 5, NW = 34, NF = 5 };
  double pts[NH + NW + NF + 1][2];
  int np = 0;
  const double rr = 0.0035;
  for (int i = NH; i >= 1; i--, np++) {
    pts[np][0] = -rr;
    pts[np][1] = -0.003 * i;
  }
  for (int i = 0; i < NW; i++, np++) {
    double a = 0.3 * i; /* clockwise from angle pi */
    double rad = rr + 1e-4 * i;
    pts[np][0] = rad * cos(M_PI - a);
    pts[np][1] = rad * sin(M_PI - a);
  }
  for (int i = 1; i <= NF; i++, np++) {
    pts[np][0] = pts[NH + NW - 1][0] + 0.01 * i;
    pts[np][1] = pts[NH + NW - 1][1];
  }
  double phi[NH + NW + NF + 1];
  lp_mb_wrap_phi((const double(*)[2])pts, np - 1, rr + 0.004, phi);
  double worst = 0;
  for (int i = 0; i < NW; i++)
    worst = fmax(worst, fabs(phi[NH + i] - 0.3 * i));
  CHECK(worst < 1e-12 && phi[0] < 0, "cumulative wrap of a 1.6-turn spiral: max error %.3g rad",
        worst);
}

/* ---------- release.bend ---------- */

/* The distance of p below the line through a along unit u (positive on the
 * side of n, n the normal pointing down). */
static double below_line(const double a[2], const double u[2], const double n[2],
                         const double p[2]) {
  (void)u;
  return (p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1];
}

static void check_arc(void) {
  const double c[2] = {0.001, 0.0034}, p[2] = {0.5, 0.0034}, in[2] = {1, -0.2};
  const double s = 0.00268, bends[] = {0.002, 0.02, 0.08};
  for (int b = 0; b < 3; b++) {
    int nf;
    double turn, pts[600][2];
    if (lp_mb_bend_arc(c, p, bends[b], s, in, &nf, &turn, pts, 600) != 0) {
      CHECK(0, "bend arc %g m refused", bends[b]);
      continue;
    }
    double worst = 0, sag = 0;
    const double u[2] = {1, 0}, n[2] = {0, -1};
    double e[2] = {pts[nf][0] - c[0], pts[nf][1] - c[1]};
    double chord = hypot(e[0], e[1]);
    for (int j = 0; j < nf; j++)
      worst = fmax(worst, fabs(hypot(pts[j + 1][0] - pts[j][0], pts[j + 1][1] - pts[j][1]) - s));
    for (int j = 0; j <= nf; j++)
      sag = fmax(sag, below_line(c, u, n, pts[j]));
    CHECK(worst < 1e-12 && fabs(sag - bends[b]) < 1e-12 && fabs(chord - 0.499) <= 0.5 * s &&
              fabs(e[1]) < 1e-12,
          "bend arc %g m: %d chords of s (worst %.2g m), sagitta %.12g m, end %.6g m along the "
          "chord of %.6g m",
          bends[b], nf, worst, sag, chord, 0.499);
  }
  const double vert[2] = {0.001, 0.5};
  int nf;
  double turn;
  CHECK(lp_mb_bend_arc(c, vert, 0.01, s, in, &nf, &turn, NULL, 0) != 0,
        "a vertical free side has no side below it: refused");
}

/* The whole release with a bend: every segment s, the bow's sagitta below the
 * chord from the departure joint to the light bob, the bob where the
 * straight release puts it (within a segment), the string leaving the rod
 * within one corner's turning of its tangent, no joint inside the rod, and
 * the string's length conserved: the free side's extra string taken from the
 * heavy side. */
static void check_bent_release(double theta0, double bend, int n, const char *contact) {
  /* The straight release's settings, then the same with the bend. */
  mbt_release rs;
  mbt_release_sets(&rs, theta0, n, contact);
  char bd[64];
  snprintf(bd, sizeof bd, "release.bend=%.17g", bend);
  rs.sets[4] = bd;
  lp_scenario s0, s1;
  lp_mb_geometry g;
  if (scenario(&s0, rs.sets, 4) || scenario(&s1, rs.sets, 5) || mbt_geometry(&s1, &g))
    return;
  double h0, h1;
  double(*p0)[3] = mbt_release_points(&s0, &g, &h0);
  double(*p1)[3] = p0 ? mbt_release_points(&s1, &g, &h1) : NULL;
  if (!p1) {
    free(p0);
    return;
  }
  const double s = g.seg_len, rc = g.r_contact;
  double worst = 0, inside = INFINITY;
  for (int i = 0; i < n; i++) {
    double d[3] = {p1[i + 1][0] - p1[i][0], p1[i + 1][1] - p1[i][1], p1[i + 1][2] - p1[i][2]};
    worst = fmax(worst, fabs(mb_norm3(d) - s));
  }
  for (int i = 0; i <= n; i++)
    inside = fmin(inside, hypot(p1[i][0], p1[i][1]) - rc);
  /* The free side: the joints beyond the last one on the rod's circle. */
  int dep = n;
  while (dep > 0 && fabs(hypot(p1[dep][0], p1[dep][1]) - g.r_joint) > 1e-9)
    dep--;
  const double *a = p1[dep], *bob = p1[n];
  double u[2] = {bob[0] - a[0], bob[1] - a[1]}, chord = hypot(u[0], u[1]);
  u[0] /= chord;
  u[1] /= chord;
  double nrm[2] = {u[1], -u[0]};
  if (nrm[1] > 0)
    nrm[0] = -nrm[0], nrm[1] = -nrm[1];
  double sag = 0;
  for (int j = dep; j <= n; j++)
    sag = fmax(sag, below_line(a, u, nrm, p1[j]));
  /* Turning at the departure joint, from the wrap's last chord (or the heavy
   * side's vertical) to the first free chord. */
  double in[2] = {p1[dep][0] - p1[dep - 1][0], p1[dep][1] - p1[dep - 1][1]};
  double out[2] = {p1[dep + 1][0] - p1[dep][0], p1[dep + 1][1] - p1[dep][1]};
  double turn = lp_mb_turn(in, out);
  double hand = hypot(bob[0] - p0[n][0], bob[1] - p0[n][1]);
  int nf = n - dep;
  /* Heavy side: its length plus the wrap's and the free side's segments is
   * the string (joint contacts: the heavy line ends at corner 0; midpoint
   * contacts: half a segment above its top joint). */
  int kmin = g.joint_contact ? 0 : 1, wrap_corners = 0;
  for (int j = dep; j >= 0 && fabs(hypot(p1[j][0], p1[j][1]) - g.r_joint) < 1e-9; j--)
    wrap_corners++; /* the departure joint back to the heavy line's top (midpoint contacts:
                       and the heavy line's next joint, on the same circle) */
  double heavy_expect =
      s1.string_length - nf * s - (wrap_corners - 1 - kmin) * s + (g.joint_contact ? 0 : 0.5 * s);
  printf("  %-5s theta0 %+.4f bend %.3g N %d: %d free segments (straight %d), sagitta %.12g, "
         "departure turn %.4f of [0, %.4f], bob %.3g m from the hand, heavy side %.6g m "
         "(straight %.6g)\n",
         contact, theta0, bend, n, nf, (int)lround(s0.free_length / s), sag, turn, g.chord_angle,
         hand, h1, h0);
  CHECK(worst < 1e-12, "every segment is s (worst |len - s| %.2g m)", worst);
  CHECK(fabs(sag - bend) < 1e-9, "the free side's bow is the stated sagitta (%.12g m)", sag);
  CHECK(turn > -1e-12 && turn < g.chord_angle + 1e-9,
        "the string leaves the rod within one corner's turning of its tangent");
  CHECK(inside > -1e-12, "no joint inside the rod (closest %.3g m outside)", inside);
  CHECK(hand <= 0.5 * s + 1e-12,
        "the light bob where the straight release puts it (%.3g m off, bound s/2 = %.3g m)", hand,
        0.5 * s);
  CHECK(fabs(h1 - heavy_expect) < 1e-12 && h1 <= h0 + 1e-12,
        "length conserved: heavy side %.9g m = length - free side - wrap (%.9g m), no longer "
        "than the straight release's %.9g m (shorter by whole segments: a bow's extra string "
        "8 b^2 / 3 L = %.3g m)",
        h1, heavy_expect, h0, 8 * bend * bend / (3 * s1.free_length));
  free(p0);
  free(p1);
}

static void bend_geometry(void) {
  check_arc();
  const double thetas[] = {-M_PI / 2, -M_PI / 4, -2.2};
  const double bends[] = {0.005, 0.03, 0.1};
  for (int t = 0; t < 3; t++)
    for (int b = 0; b < 3; b++)
      check_bent_release(thetas[t], bends[b], b == 1 ? 150 : 250, "joint");
  check_bent_release(-M_PI / 2, 0.03, 200, "axis");
}

/* ---------- air drag ---------- */

/* The Atwood drape (wrap pi, mu = 0) with drag on the bobs only:
 * (M + m) dv/dt = (M - m) g - k v^2, k = rho (Cd A_H + Cd A_L) / 2, from rest:
 * v(t) = v_t tanh((M - m) g t / ((M + m) v_t)), v_t = sqrt((M - m) g / k).
 * The air is made 330 times denser than air (400 kg/m^3) so that the drag
 * matters within the drape's 0.18 s: v reaches 0.7 v_t. The string's mass
 * (2e-5 kg) adds 0.06% to the moving mass. The chain's velocity carries the
 * chordal ripple of the joints passing over the rod (+-2.5% at 1 m/s, as
 * much without drag), so the law is checked on the drop, its integral
 * y(t) = (v_t^2 / g') ln cosh(g' t / v_t), g' = (M - m) g / (M + m). */
static void drag_terminal(void) {
  const double M = 0.030732, m = LIGHT_MASS, rho = 400, cd = 0.47;
  const char *sets[] = {"string.length=0.3",     "release.free_length=0.2", "string.mass=2e-5",
                        "multibody.segments=90", "release.theta0=0",        "rod.mu=0",
                        "rod.mu_static=0",       "run.t_end=0.18",          "air.drag=true",
                        "air.density=400",       "air.string_cd=0"};
  lp_scenario sc;
  if (scenario(&sc, sets, MBC_COUNT(sets)))
    return;
  double rh = lp_bob_radius(M, 0, sc.bob_density), rl = lp_bob_radius(m, 0, sc.bob_density);
  double k = 0.5 * rho * cd * M_PI * (rh * rh + rl * rl);
  double vt = sqrt((M - m) * G_STD / k), a = (M - m) * G_STD / (M + m);
  lp_traj tr = {0};
  lp_run_summary sum;
  if (mbt_run(&sc, &tr, &sum) == LP_OK) {
    double worst = 0, no_drag = 0, vmean = 0, vwant = 0;
    int nv = 0;
    for (size_t i = 0; i < tr.nrows; i++) {
      double t = column_at(&tr, "t", i);
      if (t >= 0.14) { /* the velocity's mean over the last 40 ms, ripple and all */
        vmean += -column_at(&tr, "heavy_vy", i);
        vwant += vt * tanh(a * t / vt);
        nv++;
      }
      if (t < 0.05)
        continue;
      double want = vt * vt / a * log(cosh(a * t / vt)), got = -column_at(&tr, "heavy_y", i);
      worst = fmax(worst, fabs(got / want - 1));
      no_drag = fmax(no_drag, fabs(0.5 * a * t * t / want - 1));
    }
    CHECK(worst < 0.01,
          "Atwood with bob drag: drop against (v_t^2 / g') ln cosh(g' t / v_t), v_t = %.4g m/s, "
          "k = %.4g kg/m (bob radii %.4g, %.4g m): max relative error %.4f over 0.05-0.18 s "
          "(bound 0.01; without drag the law would miss by %.3f)",
          vt, k, rh, rl, worst, no_drag);
    CHECK(nv > 0 && fabs(vmean / vwant - 1) < 0.02,
          "its velocity over 0.14-0.18 s: mean %.5g m/s, v_t tanh(g' t / v_t) %.5g m/s (bound "
          "0.02)",
          vmean / nv, vwant / nv);
  }
  lp_traj_free(&tr);
}

/* String drag: a straight string rotating rigidly at omega about its end
 * dissipates rho Cd d omega^3 L^4 / 8. The pendulum case (heavy bob held,
 * horizontal free side of L), velocities set to that rotation about the
 * joint the string leaves the rod from, bob drag off; then the same chain
 * swinging, whose energy loss must be the drag's work. */
static void drag_power(const char *chain) {
  char ch[64];
  snprintf(ch, sizeof ch, "multibody.chain=%s", chain);
  const char *sets[] = {"string.length=0.35",     "release.free_length=0.3",
                        "string.mass=2.09e-4",    "multibody.heavy_fixed=true",
                        "multibody.segments=120", "air.drag=true",
                        "air.bob_cd=0",           ch};
  lp_scenario sc;
  mb_sim s;
  if (mbt_sim(&s, &sc, sets, MBC_COUNT(sets), extra))
    return;
  const int n = s.n;
  double bob[3], p[3];
  mb_joint_point(&s, n, bob);
  int dep = n; /* the horizontal free side: joints at the bob's height */
  for (int k = n - 1; k >= 0; k--) {
    mb_joint_point(&s, k, p);
    if (fabs(p[1] - bob[1]) > 1e-12)
      break;
    dep = k;
  }
  double c[3];
  mb_joint_point(&s, dep, c);
  const double omega = 7.0, L = bob[0] - c[0];
  /* v = omega z x (p - c) on the free side, 0 elsewhere. */
  for (int b = 0; b < s.nbodies; b++) {
    const dReal *q = dBodyGetPosition(s.body[b]);
    double v[3] = {0, 0, 0};
    if (q[0] > c[0] + 1e-12 && fabs(q[1] - c[1]) < 1e-9) {
      v[0] = -omega * (q[1] - c[1]);
      v[1] = omega * (q[0] - c[0]);
    }
    dBodySetLinearVel(s.body[b], v[0], v[1], v[2]);
  }
  double d = 2 * sc.string_radius;
  double want = -sc.air_density * sc.string_cd * d * pow(omega, 3) * pow(L, 4) / 8;
  double got = mb_drag_power(&s);
  int nfree = n - dep;
  CHECK(fabs(got / want - 1) < 1.0 / (2.0 * nfree * nfree) + 1e-9,
        "%s chain: drag power of the string rotating rigidly at %g rad/s, L = %.5g m: %.8g W, "
        "rho Cd d omega^3 L^4 / 8 = %.8g W (relative %.3g; the midpoint rule's 1/(2 N^2) = %.3g)",
        chain, omega, L, got, want, fabs(got / want - 1), 1.0 / (2.0 * nfree * nfree));
  mb_sim_destroy(&s);
}

static void drag_energy(void) {
  /* The pendulum swinging 0.5 rad on 0.3 m (the energy case), mu = 0, air 20
   * times denser than air so that its work is a fifth of the swing's energy:
   * energy change = drag work (the chain's own drift there is 0.1%). */
  const char *sets[] = {MBC_SWING_SETS, "air.drag=true", "air.density=20"};
  lp_scenario sc;
  if (scenario(&sc, sets, MBC_COUNT(sets)))
    return;
  lp_traj tr = {0};
  lp_run_summary sum;
  if (mbt_run(&sc, &tr, &sum) == LP_OK) {
    double de = lp_summary_get(&sum, "energy_change", NAN);
    double w = lp_summary_get(&sum, "drag_work", NAN);
    double swing = LIGHT_MASS * G_STD * 0.3 * (1 - cos(0.5));
    CHECK(fabs(de / w - 1) < 0.02 && -w > 0.05 * swing,
          "swinging with drag: energy change %.6g J, drag work %.6g J (%.1f%% of the swing's "
          "%.4g J): relative %.4f (bound 0.02)",
          de, w, -100 * w / swing, swing, fabs(de / w - 1));
  }
  lp_traj_free(&tr);
}

/* The string's drag: its power on both chains, then its work on a swing. */
static void drag_string(void) {
  drag_power("beads");
  drag_power("capsules");
  drag_energy();
}

/* ---------- the elastic string ---------- */

/* The light bob hanging from the held heavy bob over the frictionless rod
 * (the Atwood drape, mu = 0, heavy bob held): a bob m on a spring of the
 * whole string's length l = 0.3 m and stiffness EA / l. Released with the
 * string unstretched it oscillates about the static stretch m g l / EA with
 * period 2 pi sqrt(m l / EA); with damping c (N s: force per unit strain
 * rate, c / l per metre of the whole string) the damping ratio is
 * zeta = c / (2 sqrt(EA m l)) and x(t) = delta (1 - e^{-zeta w t} (cos w_d t +
 * zeta / sqrt(1 - zeta^2) sin w_d t)). The string's mass (2e-6 kg) would add
 * m_s / 3 to the bob (0.02% of the period) and its weight m_s g l / 2 EA to
 * the stretch (0.03%); the frictionless wrap passes the tension unchanged,
 * but the string sliding over the polygon of joints changes the length of
 * its path with the joints' phase: the stretch and period come out 0.5% long
 * at N = 90 (3.3 mm segments; 2.9% and 1.5% at N = 60, 5 mm), hence the 1%
 * bounds. EA = 20 N makes the stretch (0.57 mm) and period
 * (48 ms) resolvable at 1 ms rows; the stretch is twice the old guard's
 * max_stretch (0.002 of 0.3 m), which now subtracts what the tensions
 * explain. */
static void elastic_spring(void) {
  const double ea = 20, l = 0.3, m = LIGHT_MASS;
  const double delta = m * G_STD * l / ea, w = sqrt(ea / (m * l));
  const double zeta = 0.2, c = 2 * zeta * sqrt(ea * m * l);
  char damp[64];
  snprintf(damp, sizeof damp, "string.axial_damping=%.17g", c);
  const char *base[] = {
      "string.length=0.3",     "release.free_length=0.2",    "string.mass=2e-6",
      "multibody.segments=90", "release.theta0=0",           "rod.mu=0",
      "rod.mu_static=0",       "multibody.heavy_fixed=true", "run.t_end=0.25",
      "string.elastic=true",   "string.axial_stiffness=20",  "string.axial_damping=0"};
  const int nbase = (int)(sizeof base / sizeof base[0]);
  lp_scenario sc;
  lp_traj tr = {0};
  lp_run_summary sum;
  if (scenario(&sc, base, nbase))
    return;
  if (mbt_run(&sc, &tr, &sum) == LP_OK) {
    double y0 = column_at(&tr, "light_y", 0), lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < tr.nrows; i++) {
      double x = y0 - column_at(&tr, "light_y", i);
      lo = fmin(lo, x);
      hi = fmax(hi, x);
    }
    double mid = 0.5 * (lo + hi);
    int k = 0;
    double period = mbc_period(&tr, "light_y", y0 - mid, &k);
    double want_t = 2 * M_PI / w;
    CHECK(fabs(mid / delta - 1) < 0.01,
          "undamped: the bob oscillates about %.6g m, static stretch m g l / EA = %.6g m "
          "(relative %.4f, bound 0.01)",
          mid, delta, fabs(mid / delta - 1));
    CHECK(fabs(period / want_t - 1) < 0.01 && k >= 8,
          "undamped: period %.6g s over %d crossings, 2 pi sqrt(m l / EA) = %.6g s (relative "
          "%.4f, bound 0.01)",
          period, k, want_t, fabs(period / want_t - 1));
    double st = lp_summary_get(&sum, "max_stretch", NAN);
    double un = lp_summary_get(&sum, "max_unexplained_stretch", NAN);
    CHECK(st > sc.multibody.max_stretch * sc.string_length && un < 0.05 * st,
          "the guard: stretch %.4g m beyond max_stretch x length %.4g m, of which the tensions "
          "leave %.3g m unexplained",
          st, sc.multibody.max_stretch * sc.string_length, un);
  }
  lp_traj_free(&tr);
  const char *damped[16];
  memcpy(damped, base, sizeof base);
  damped[nbase - 1] = damp;
  if (scenario(&sc, damped, nbase))
    return;
  memset(&tr, 0, sizeof tr);
  if (mbt_run(&sc, &tr, &sum) == LP_OK) {
    double y0 = column_at(&tr, "light_y", 0), wd = w * sqrt(1 - zeta * zeta), ss = 0;
    size_t last = tr.nrows - 1;
    for (size_t i = 0; i < tr.nrows; i++) {
      double t = column_at(&tr, "t", i), x = y0 - column_at(&tr, "light_y", i);
      double want = delta * (1 - exp(-zeta * w * t) *
                                     (cos(wd * t) + zeta / sqrt(1 - zeta * zeta) * sin(wd * t)));
      ss += (x - want) * (x - want);
    }
    double rms = sqrt(ss / (double)tr.nrows), end = y0 - column_at(&tr, "light_y", last);
    CHECK(fabs(end / delta - 1) < 0.01,
          "damped (c = %.4g N s, zeta %.2g): settles at %.6g m, m g l / EA = %.6g m (relative "
          "%.4f, bound 0.01)",
          c, zeta, end, delta, fabs(end / delta - 1));
    CHECK(rms < 0.02 * delta,
          "damped: x(t) against the damped spring-mass law, rms %.3g m = %.4f of the stretch "
          "(bound 0.02)",
          rms, rms / delta);
  }
  lp_traj_free(&tr);
}

/* ---------- the thickness of the wound string ---------- */

/* Steps the chain as lp_multibody_run does (auto substeps) until the wrapped
 * joints reach phi_stop or t_end; returns the time reached, < 0 on failure. */
static double drive(mb_sim *s, double t_end, double phi_stop) {
  lp_error err;
  lp_error_clear(&err);
  if (mb_collide(s, &err) != LP_OK) {
    CHECK(0, "collide: %s", err.msg);
    return -1;
  }
  const double dt = s->cfg.dt;
  double t = 0;
  while (t < t_end) {
    int k = lp_mb_substeps(dt, s->geo.seg_mass, s->geo.seg_len, 1.25 * mb_peak_tension(s));
    for (int j = 0; j < k; j++)
      if (mb_step(s, t + j * dt / k, dt / k, &err) != LP_OK) {
        CHECK(0, "step: %s", err.msg);
        return -1;
      }
    t += dt;
    double top = 0;
    for (int i = 0; i < s->n; i++)
      if (s->contact_count[i] > 0)
        top = fmax(top, s->joint_phi[i + 1]);
    if (top >= phi_stop)
      break;
  }
  return t;
}

/* The polygon of chords s inscribed in a layer's circle turns by
 * D_k = 2 asin(s / 2 r_k) per chord: its string per radian is s / D_k, the
 * centreline radius r_k less the chords' sag (2.6% at layer 0 here). */
static double polygon_wound(const mb_sim *s, double a, double b, int layers) {
  double sum = 0;
  for (int k = 0; k < 8; k++) {
    double lo = fmax(a, 2 * M_PI * k), hi = fmin(b, 2 * M_PI * (k + 1));
    if (hi <= lo)
      continue;
    double r = mb_layer_contact_radius(s, layers ? k : 0);
    sum += (hi - lo) * s->geo.seg_len / (2 * asin(0.5 * s->geo.seg_len / r));
  }
  return sum;
}

static void thick_wrap_turns(void) {
  /* A short looping pendulum (0.3 m, M/m 40, mu 0.257) winds more than a
   * turn and a half before the light bob reaches the rod; stopped when the
   * wrapped joints reach 2 pi + 2.5 rad. */
  const char *sets[] = {"string.length=0.3",  "release.free_length=0.15",
                        "string.mass=1.8e-4", "multibody.segments=110",
                        "bobs.M=0.156",       "string.thick_wrap=true"};
  lp_scenario sc;
  mb_sim s;
  if (mbt_sim(&s, &sc, sets, MBC_COUNT(sets), extra))
    return;
  double t = drive(&s, 0.3, 2 * M_PI + 2.5);
  if (t < 0) {
    mb_sim_destroy(&s);
    return;
  }
  lp_error err;
  lp_error_clear(&err);
  if (mb_collide(&s, &err) != LP_OK) { /* this instant's contacts and layers */
    CHECK(0, "collide: %s", err.msg);
    mb_sim_destroy(&s);
    return;
  }
  const int n = s.n;
  /* A wrapped joint rests on its layer (its contact sunk by the surface
   * layer), arrives within the speculative contact margin outside it, or,
   * having slid onto the next layer, climbs out from up to one string
   * diameter inside it. */
  const double rest = 2e-5, margin = s.cfg.contact_margin + 1e-5;
  int first = -1, last = -1, count[4] = {0}, climbing = 0, arriving = 0, astray = 0;
  double rsum[4] = {0}, worst = 0;
  for (int i = 0; i < n; i++)
    if (s.contact_count[i] > 0) {
      if (first < 0)
        first = i + 1;
      last = i + 1;
    }
  for (int j = first; j >= 0 && j <= last; j++) {
    double p[3];
    mb_joint_point(&s, j, p);
    int k = lp_wrap_layer(s.joint_phi[j]);
    double r = hypot(p[0], p[1]), want = mb_layer_contact_radius(&s, k);
    if (fabs(r - want) <= rest) {
      if (k < 4) {
        count[k]++;
        rsum[k] += r;
      }
      worst = fmax(worst, fabs(r - want));
    } else if (r > want && r - want <= margin) {
      arriving++;
    } else if (r < want && want - r <= 2 * s.geo.r_string + rest) {
      climbing++;
    } else {
      astray++;
      printf("  joint %d at phi %.4f: radius %.6g m, its layer %d's %.6g m\n", j, s.joint_phi[j], r,
             k, want);
    }
  }
  printf("  stopped at t = %.4f s: wrapped joints %d..%d, phi %.4f..%.4f rad\n", t, first, last,
         s.joint_phi[first], s.joint_phi[last]);
  for (int k = 0; k < 2; k++)
    printf("  turn %d: %d joints, mean radius %.6g m; rule r_rod + r_string (2k + 1) = %.6g m "
           "(less the surface layer %.0e)\n",
           k, count[k], count[k] ? rsum[k] / count[k] : NAN,
           lp_wrap_layer_radius(s.geo.r_rod, s.geo.r_string, k), s.cfg.surface_layer);
  CHECK(count[0] >= 3 && count[1] >= 3 && astray == 0 && climbing + arriving <= 2,
        "every wrapped joint on its layer's radius r_rod + r_string (2 floor(phi / 2 pi) + 1): "
        "%d resting within %.2g m (bound %.0e m), %d arriving within the contact margin, %d "
        "climbing onto a new layer, %d astray",
        count[0] + count[1], worst, rest, arriving, climbing, astray);
  double m0 = count[0] ? rsum[0] / count[0] : NAN, m1 = count[1] ? rsum[1] / count[1] : NAN;
  CHECK(fabs(m1 - m0 - 2 * s.geo.r_string) < 1e-5,
        "the wound radius grows by one string diameter per turn: %.6g m (2 r_string = %.6g m)",
        m1 - m0, 2 * s.geo.r_string);
  /* The string consumed between the first and last wrapped joints against
   * the integral of the radius over their wrap. */
  double consumed = (last - first) * s.geo.seg_len;
  double a = s.joint_phi[first], b = s.joint_phi[last];
  double want = polygon_wound(&s, a, b, 1), one = polygon_wound(&s, a, b, 0);
  double smooth = lp_wrap_wound_length(s.geo.r_rod, s.geo.r_string, b) -
                  lp_wrap_wound_length(s.geo.r_rod, s.geo.r_string, fmax(a, 0));
  CHECK(fabs(consumed - want) < 3e-4 && fabs(consumed - one) > 3 * 3e-4,
        "string wound from phi %.4f to %.4f: %.6g m; integral of the layers' radius (as chords "
        "of s) %.6g m (bound 3e-4 m); one layer would give %.6g m; the continuous rule's "
        "integral %.6g m",
        a, b, consumed, want, one, smooth);
  mb_sim_destroy(&s);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_mb_hypotheses CASE [section.key=value]...\n");
    return 2;
  }
  mbc_config cfg = {(const char *const *)argv + 2, argc - 2};
  extra = &cfg;
  const char *name = argv[1];
  if (!dInitODE2(0) || !dAllocateODEDataForThread(dAllocateMaskAll)) {
    printf("FAIL: ODE did not initialise\n");
    return 1;
  }
  static const struct {
    const char *name;
    void (*run)(void);
  } cases[] = {{"pure", pure},
               {"bend_geometry", bend_geometry},
               {"drag_terminal", drag_terminal},
               {"drag_string", drag_string},
               {"elastic_spring", elastic_spring},
               {"thick_wrap_turns", thick_wrap_turns}};
  size_t i = 0;
  while (i < sizeof cases / sizeof cases[0] && strcmp(name, cases[i].name) != 0)
    i++;
  if (i == sizeof cases / sizeof cases[0]) {
    fprintf(stderr, "test_mb_hypotheses: unknown case %s\n", name);
    return 2;
  }
  cases[i].run();
  dCloseODE();
  printf("test_mb_hypotheses %s: %s (%d failure%s)\n", name, mbt_failures ? "FAILED" : "passed",
         mbt_failures, mbt_failures == 1 ? "" : "s");
  return mbt_failures ? 1 : 0;
}
