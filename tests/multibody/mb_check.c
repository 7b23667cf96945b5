/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "mb_check.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int mbt_failures;

void mbt_check(int ok, const char *fmt, ...) {
  printf("%s ", ok ? "ok  " : "FAIL");
  va_list ap;
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
  if (!ok)
    mbt_failures++;
}

int mbt_scenario(lp_scenario *sc, const char *const *sets, int n, const mbc_config *cfg) {
  lp_error err;
  if (mbc_scenario(sc, sets, n, cfg, &err) != LP_OK) {
    mbt_check(0, "scenario rejected: %s", err.msg);
    return -1;
  }
  return 0;
}

int mbt_run(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum) {
  lp_error err;
  int rc = mbc_run(sc, tr, sum, &err);
  if (rc != LP_OK)
    mbt_check(0, "run failed (exit %d): %s", rc, err.msg);
  return rc;
}

int mbt_sim(mb_sim *s, lp_scenario *sc, const char *const *sets, int n, const mbc_config *cfg) {
  if (mbt_scenario(sc, sets, n, cfg))
    return -1;
  lp_error err;
  if (mb_sim_create(s, sc, &err) != LP_OK) {
    mbt_check(0, "chain not built: %s", err.msg);
    mb_sim_destroy(s); /* what a failed create had made */
    return -1;
  }
  return 0;
}

int mbt_geometry(const lp_scenario *sc, lp_mb_geometry *g) {
  lp_error err;
  if (lp_mb_geometry_from(sc, g, &err) != LP_OK) {
    mbt_check(0, "geometry rejected: %s", err.msg);
    return -1;
  }
  return 0;
}

mbt_point *mbt_release_points(const lp_scenario *sc, const lp_mb_geometry *g, double *heavy) {
  lp_error err;
  mbt_point *p = malloc(sizeof(mbt_point) * (size_t)(g->n + 1));
  if (!p) {
    mbt_check(0, "no memory for %d release points", g->n + 1);
    return NULL;
  }
  if (lp_mb_release_points(sc, g, p, heavy, &err) != LP_OK) {
    mbt_check(0, "release rejected: %s", err.msg);
    free(p);
    return NULL;
  }
  return p;
}

void mbt_release_sets(mbt_release *rs, double theta0, int n, const char *contact) {
  snprintf(rs->theta0, sizeof rs->theta0, "release.theta0=%.17g", theta0);
  snprintf(rs->segments, sizeof rs->segments, "multibody.segments=%d", n);
  snprintf(rs->contact, sizeof rs->contact, "multibody.contact_point=%s", contact);
  rs->sets[0] = rs->theta0;
  rs->sets[1] = rs->segments;
  rs->sets[2] = rs->contact;
  rs->sets[3] =
      strcmp(contact, "joint") == 0 ? "multibody.chain=beads" : "multibody.chain=capsules";
  rs->sets[4] = NULL;
}
