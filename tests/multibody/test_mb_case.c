/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One validation case as a test: tests/multibody/mb_cases.c runs it, the
 * expected value comes from mechanics (see each case's note). Extra
 * arguments are "section.key=value" overrides (smaller N or larger dt for the
 * suite's time budget; the study runs the cases at the defaults). */
#include <stdio.h>
#include <string.h>

#include "mb_cases.h"

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_mb_case NAME [section.key=value]...\n");
    return 2;
  }
  const char *name = argv[1];
  mbc_config cfg = {(const char *const *)argv + 2, argc - 2};
  mbc_result r;
  if (strcmp(name, "convergence_N") == 0 || strcmp(name, "convergence_dt") == 0) {
    /* The default scenario (the looping run, M/m = 7.88) over its first
     * 0.04 s: dt against dt/2 at the defaults. */
    static const char *const base[] = {"run.t_end=0.04"};
    mbc_convergence(&cfg, base, 1, name[12], 0.01, &r);
  } else if (strcmp(name, "convergence_N_looping") == 0 ||
             strcmp(name, "convergence_dt_looping") == 0) {
    /* The default scenario whole (the looping run, M/m = 7.88, 0.4 s): its
     * final drop, N against 2N and dt against dt/2 at the defaults. */
    static const char *const base[] = {"run.t_end=0.4"};
    mbc_convergence(&cfg, base, 1, name[12], 0.01, &r);
  } else if (strcmp(name, "convergence_N_drape") == 0) {
    /* N against 2N at an affordable size: the capstan drape (wrap pi,
     * mu = 0.257, 0.3 m string) over 0.06 s. */
    static const char *const base[] = {"string.length=0.3", "release.free_length=0.2",
                                       "string.mass=2e-5",  "release.theta0=0",
                                       "run.t_end=0.06",    "multibody.segments=120"};
    mbc_convergence(&cfg, base, 6, 'N', 0.01, &r);
  } else if (mbc_run_named(name, &cfg, &r) < 0) {
    fprintf(stderr, "test_mb_case: unknown case %s\n", name);
    return 2;
  }
  printf("%s %s: expected %.8g, measured %.8g, error %.4g (bound %.4g); N = %d, dt = %g s, "
         "%ld steps, %.2f s wall\n  %s\n",
         r.pass ? "ok  " : "FAIL", r.name, r.expected, r.measured, r.error, r.tol, r.segments, r.dt,
         r.steps, r.wall, r.note);
  return r.pass ? 0 : 1;
}
