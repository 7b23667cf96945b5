/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multibody study's driver: runs the validation cases, the looping runs
 * and the cost measurements for one configuration and prints markdown table
 * rows (scripts/multibody_study.sh assembles them into results/multibody/).
 *   mb_study cases  [section.key=value]...
 *   mb_study case NAME [section.key=value]...   (atwood capstan_pi capstan_3pi
 *                                                hold slip pendulum energy)
 *   mb_study loop RATIO [--out FILE] [section.key=value]...
 *   mb_study cost N [section.key=value]...      (per-step cost, looping geometry)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mb_cases.h"

static void row(const mbc_result *r) {
  printf("| %s | %.6g | %.6g | %.3g | %.3g | %s | %d | %.3g | %.2f | %ld |\n", r->name, r->expected,
         r->measured, r->error, r->tol, r->pass ? "pass" : (r->rc ? "FAILED RUN" : "FAIL"),
         r->segments, r->dt, r->wall, r->steps);
  if (r->rc)
    fprintf(stderr, "%s: %s\n", r->name, r->note);
  fflush(stdout);
}

static int one_case(const char *name, const mbc_config *cfg) {
  mbc_result r;
  if (mbc_run_named(name, cfg, &r) < 0) {
    fprintf(stderr, "mb_study: unknown case %s\n", name);
    return 2;
  }
  row(&r);
  return r.pass ? 0 : 1;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: mb_study cases|case NAME|loop RATIO|cost N [section.key=value]...\n");
    return 2;
  }
  const char *cmd = argv[1];
  int first = 2;
  const char *arg = NULL, *out = NULL;
  if (strcmp(cmd, "case") == 0 || strcmp(cmd, "loop") == 0 || strcmp(cmd, "cost") == 0) {
    if (argc < 3)
      return 2;
    arg = argv[2];
    first = 3;
  }
  if (first + 1 < argc && strcmp(argv[first], "--out") == 0) {
    out = argv[first + 1];
    first += 2;
  }
  mbc_config cfg = {(const char *const *)argv + first, argc - first};
  if (strcmp(cmd, "cases") == 0) {
    const char *names[] = {"atwood", "capstan_pi", "capstan_3pi", "hold",
                           "slip",   "pendulum",   "energy"};
    int bad = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
      bad |= one_case(names[i], &cfg);
    return bad;
  }
  if (strcmp(cmd, "case") == 0)
    return one_case(arg, &cfg);
  if (strcmp(cmd, "loop") == 0) {
    lp_run_summary sum;
    lp_error err;
    lp_traj tr = {0};
    lp_error_clear(&err);
    int rc = mbc_looping(&cfg, atof(arg), &sum, &tr, &err);
    /* When the wrap first passes 2 pi (the light bob has wound the string
     * once round the rod), from the trajectory. */
    double t2pi = -1;
    int cw = lp_traj_column(&tr, "wrap_angle");
    for (size_t i = 0; cw >= 0 && i < tr.nrows; i++)
      if (lp_traj_at(&tr, i, (size_t)cw) > 2 * M_PI) {
        t2pi = lp_traj_at(&tr, i, 0);
        break;
      }
    double drift = lp_summary_get(&sum, "drift_after_arrest", 0);
    char t2pi_text[32];
    printf("| %s | %s | %.4f | %.4f | %.4f | %.4f | %.3f | %.4f | %.4f | %ld | %.1f | %s |\n", arg,
           rc ? "FAILED" : sum.status, sum.arrested ? sum.arrest_time : -1,
           sum.arrested ? sum.arrest_drop : -1, sum.final_drop, drift, sum.max_wrap,
           sum.min_free_length, sum.max_drop, sum.steps, sum.wall_seconds,
           t2pi >= 0 ? (snprintf(t2pi_text, sizeof t2pi_text, "%.3f", t2pi), t2pi_text) : "-");
    if (rc)
      fprintf(stderr, "loop %s: %s\n", arg, err.msg);
    if (out && rc == LP_OK)
      rc = lp_traj_write_csv(&tr, out, &err);
    lp_traj_free(&tr);
    return rc;
  }
  if (strcmp(cmd, "cost") == 0) {
    char segs[64], len[64], free_len[64];
    int n = atoi(arg);
    /* The experiment's 0.67 m string; shorter where its segments would be
     * too long to wrap the 3 mm rod (N < 100). */
    double l = 0.67 / n < 6.9e-3 ? 0.67 : 6e-3 * n;
    snprintf(segs, sizeof segs, "multibody.segments=%d", n);
    snprintf(len, sizeof len, "string.length=%.6g", l);
    snprintf(free_len, sizeof free_len, "release.free_length=%.6g", 0.5 / 0.67 * l);
    const char *base[] = {segs, len, free_len, "run.t_end=0.02", "run.output_dt=0.001"};
    lp_scenario sc;
    lp_error err;
    if (mbc_scenario(&sc, base, 5, &cfg, &err) != LP_OK) {
      fprintf(stderr, "%s\n", err.msg);
      return 2;
    }
    lp_run_summary sum;
    int rc = lp_multibody_run(&sc, NULL, &sum, &err);
    double per = sum.wall_seconds / (double)(sum.steps ? sum.steps : 1);
    printf("| %s | %.3g | %.4g | %.4g | %.4g |\n", arg, sc.multibody.dt, per * 1e3,
           per / sc.multibody.segments * 1e6, sc.multibody.dt / per);
    return rc;
  }
  fprintf(stderr, "mb_study: unknown command %s\n", cmd);
  return 2;
}
