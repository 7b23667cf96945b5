/* SPDX-License-Identifier: GPL-3.0-or-later */
/* string.thick_wrap: the string's thickness in the wrap. Each new turn lies
 * on the last, so the wound radius grows by one string diameter per turn:
 * a joint at cumulative wrap phi (from the heavy side's tangent point,
 * core/thick_wrap.h) lies on layer k = floor(phi / 2 pi), its contact sphere
 * (the string's radius) colliding with a cylinder of radius
 * r_rod + 2 k r_string, so that its centreline rests at r_rod + r_string
 * (2 k + 1). The layer of each joint comes from the chain's own cumulative
 * wrap at the start of each step. Planar mode: the turns lie on each other
 * in the plane; string-on-string contact is the layer's cylinder. */
#include <math.h>
#include <stdlib.h>

#include "mb_internal.h"
#include "thick_wrap.h"

/* Wound turns the chain can carry; far beyond any looping run (the string
 * of the experiment wound whole on the 3 mm rod makes about 20). */
#define MAX_LAYERS 64

void lp_mb_wrap_phi(const double (*pts)[2], int n, double reach, double *phi) {
  int j0 = -1;
  for (int j = 0; j <= n && j0 < 0; j++)
    if (hypot(pts[j][0], pts[j][1]) < reach)
      j0 = j;
  if (j0 < 0) {
    for (int j = 0; j <= n; j++)
      phi[j] = 0;
    return;
  }
  /* The heavy side's line arrives at the rod along e and wraps clockwise: it
   * touches the circle at the point r (-e_y, e_x). */
  int a = j0 > 0 ? j0 - 1 : 0, b = j0 > 0 ? j0 : 1;
  double e[2] = {pts[b][0] - pts[a][0], pts[b][1] - pts[a][1]};
  double tangent[2] = {-e[1], e[0]};
  for (int j = 0; j <= j0; j++)
    phi[j] = lp_mb_turn(tangent, pts[j]);
  for (int j = j0 + 1; j <= n; j++)
    phi[j] = phi[j - 1] + lp_mb_turn(pts[j - 1], pts[j]);
}

double mb_layer_contact_radius(const mb_sim *s, int k) {
  return lp_wrap_layer_radius(s->geo.r_rod, s->geo.r_string, k) - s->cfg.surface_layer;
}

int mb_thick_wrap_layers(mb_sim *s, lp_error *err) {
  if (!s->thick_wrap)
    return LP_OK;
  const int n = s->n;
  for (int k = 0; k <= n; k++) {
    double p[3];
    mb_joint_point(s, k, p);
    s->joint_xy[k][0] = p[0];
    s->joint_xy[k][1] = p[1];
  }
  const double reach =
      s->geo.r_rod + s->geo.r_string + 0.5 * s->geo.seg_len + s->cfg.contact_margin + 1e-4;
  lp_mb_wrap_phi((const double(*)[2])s->joint_xy, n, reach, s->joint_phi);
  for (int i = 0; i < n; i++) {
    int k = lp_wrap_layer(s->joint_phi[i + 1]);
    if (k >= MAX_LAYERS)
      return lp_fail(err, LP_SIM_FAILED,
                     "the string is wound %d turns deep, beyond the %d layers thick_wrap carries",
                     k, MAX_LAYERS);
    while (s->nlayers <= k) { /* the rod thickened by the layers below */
      dGeomID g = dCreateCapsule(0, s->geo.r_rod + 2 * s->geo.r_string * s->nlayers, 1.0);
      if (!g)
        return lp_fail(err, LP_SIM_FAILED, "ODE could not create the rod of layer %d", s->nlayers);
      s->rod_layer[s->nlayers++] = g;
    }
    s->cap_layer[i] = k;
  }
  return LP_OK;
}

dGeomID mb_rod_for_cap(const mb_sim *s, int i) {
  return s->thick_wrap ? s->rod_layer[s->cap_layer[i]] : s->rod;
}

void mb_thick_wrap_destroy(mb_sim *s) {
  if (s->rod_layer)
    for (int k = 1; k < s->nlayers; k++) /* layer 0 is s->rod */
      dGeomDestroy(s->rod_layer[k]);
  free(s->rod_layer);
  free(s->cap_layer);
  free(s->joint_phi);
  free(s->joint_xy);
}

int mb_thick_wrap_setup(mb_sim *s, lp_error *err) {
  s->thick_wrap = s->sc->thick_wrap;
  if (!s->thick_wrap)
    return LP_OK;
  const int n = s->n;
  s->rod_layer = calloc(MAX_LAYERS, sizeof *s->rod_layer);
  s->cap_layer = calloc((size_t)n, sizeof *s->cap_layer);
  s->joint_phi = calloc((size_t)n + 1, sizeof *s->joint_phi);
  s->joint_xy = calloc((size_t)n + 1, sizeof *s->joint_xy);
  if (!s->rod_layer || !s->cap_layer || !s->joint_phi || !s->joint_xy)
    return lp_fail(err, LP_SIM_FAILED, "multibody model failed at t = 0 s: out of memory");
  s->rod_layer[0] = s->rod;
  s->nlayers = 1;
  return LP_OK;
}
