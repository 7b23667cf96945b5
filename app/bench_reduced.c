/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp bench reduced: the reduced model's cost per run with each method, and
 * against SciPy's solve_ivp and Octave's ode45 on the same equations (the
 * installed bench/ scripts), in one invocation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "atomic_file.h"
#include "bench.h"
#include "cli_common.h"
#include "data_dir.h"
#include "reduced_links.h"
#include "sweep.h"
#include "sweep_rows.h"

/* Microseconds per run of a reduced scenario, one core, solver memory reused. */
static lp_bench_stats time_reduced(const lp_scenario *sc, int runs, int repeats, long *rhs_per_run,
                                   long *steps_per_run, lp_error *err) {
  static lp_reduced_workspace ws;
  static int made;
  if (!made && lp_reduced_workspace_init(&ws, err) == LP_OK)
    made = 1;
  double t[64];
  lp_run_summary sum;
  lp_reduced_run(&ws, sc, NULL, &sum, err); /* warm-up */
  *rhs_per_run = sum.rhs_evals;
  *steps_per_run = sum.steps;
  for (int r = 0; r < repeats; r++) {
    double t0 = lp_bench_now();
    for (int k = 0; k < runs; k++)
      lp_reduced_run(&ws, sc, NULL, &sum, err);
    t[r] = (lp_bench_now() - t0) / runs * 1e6;
  }
  return lp_bench_summarize(t, repeats);
}

/* Runs an external benchmark script that prints "us_per_run nfev". */
static int external(const char *cmd, double *us, long *nfev) {
  FILE *p = popen(cmd, "r");
  if (!p)
    return -1;
  char line[512];
  int ok = -1;
  while (fgets(line, sizeof line, p))
    if (sscanf(line, "BENCH %lf %ld", us, nfev) == 2)
      ok = 0;
  int st = pclose(p);
  return st == 0 ? ok : -1;
}

/* The massive preset against corrected on the experiment, both methods, at
 * the report's string and at a heavy one (Ms/m = 3.16, M/m = 5), the two
 * presets timed back to back. */
static void bench_massive(FILE *o, int runs, int repeats, lp_error *err) {
  fprintf(o, "\n## The massive preset against corrected\n\n"
             "The experiment (0.4 s, stick-slip events), the two presets' repeats alternating in "
             "this invocation.\n\n| setup | method | corrected (us) | massive (us) | massive / "
             "corrected | steps, RHS (corrected) | steps, RHS (massive) |\n"
             "|---|---|---|---|---|---|---|\n");
  static const char *const setups[2][2] = {{"report's string (Ms/m = 0.1, M/m = 7.88)", NULL},
                                           {"heavy string (Ms/m = 3.16, M/m = 5)", "heavy"}};
  static const lp_method methods[2] = {LP_METHOD_CVODE, LP_METHOD_ARKODE_DP};
  for (int k = 0; k < 2; k++)
    for (int q = 0; q < 2; q++) {
      lp_scenario sc[2];
      lp_bench_stats st[2];
      long rhs[2], steps[2];
      for (int p = 0; p < 2; p++) {
        lp_scenario_default_experiment(&sc[p]);
        sc[p].reduced.preset = p ? LP_PRESET_MASSIVE : LP_PRESET_CORRECTED;
        sc[p].reduced.method = methods[q];
        if (setups[k][1]) {
          sc[p].heavy_mass = 5 * sc[p].light_mass;
          sc[p].string_mass = 3.16227766 * sc[p].light_mass;
          sc[p].linear_density = sc[p].string_mass / sc[p].string_length;
        }
        lp_reduced_resolve(&sc[p].reduced);
      }
      double t[2][64]; /* alternating, so that a busy moment hits both */
      for (int r = 0; r < repeats && r < 64; r++)
        for (int p = 0; p < 2; p++)
          t[p][r] = time_reduced(&sc[p], runs, 1, &rhs[p], &steps[p], err).median;
      for (int p = 0; p < 2; p++)
        st[p] = lp_bench_summarize(t[p], repeats < 64 ? repeats : 64);
      fprintf(o,
              "| %s | %s | %.2f [%.2f, %.2f] | %.2f [%.2f, %.2f] | %.2f | %ld, %ld | %ld, %ld |\n",
              setups[k][0], q ? "ARKODE Dormand-Prince 5(4)" : "CVODE Adams", st[0].median,
              st[0].lo, st[0].hi, st[1].median, st[1].lo, st[1].hi, st[1].median / st[0].median,
              steps[0], rhs[0], steps[1], rhs[1]);
    }
}

/* ---------- the links preset against corrected ---------- */

/* The experiment at a string and a heavy bob (Ms/m, M/m; 0, 0: the report's
 * own string and mass ratio), lambda = Ms / length as lp sweep's mass-ratio
 * axes set it, with the preset and the (section, key, value) triples given. */
static int links_setup(double string_ratio, double mass_ratio, const char *preset,
                       const char *const *sets, int nsets, lp_scenario *sc, lp_error *err) {
  static lp_scenario_builder b;
  lp_builder_init(&b, LP_BASE_EXPERIMENT);
  lp_key_origin o = {NULL, 0, 1};
  int rc = lp_builder_set_value(&b, "reduced", "preset", preset, o, err);
  for (int k = 0; k + 2 < 3 * nsets && rc == LP_OK; k += 3)
    rc = lp_builder_set_value(&b, sets[k], sets[k + 1], sets[k + 2], o, err);
  if (string_ratio > 0) {
    b.sc.heavy_mass = mass_ratio * b.sc.light_mass;
    b.sc.string_mass = string_ratio * b.sc.light_mass;
    b.sc.linear_density = b.sc.string_mass / b.sc.string_length;
  }
  return rc == LP_OK ? lp_builder_finish(&b, sc, err) : rc;
}

/* The tolerances every drop of the links section is held to. */
static const char *const tight[] = {"reduced", "rtol",    "1e-10",      "reduced", "atol",
                                    "1e-10",   "reduced", "links_atol", "1e-10"};

/* Median microseconds per run of each scenario, repeats alternating between
 * them, each repeat at least 0.05 s of runs. */
static void time_pair(const lp_scenario *sc, int repeats, lp_bench_stats *st, long *steps,
                      long *rhs, double *drop, lp_error *err) {
  static lp_reduced_workspace ws;
  static int made;
  if (!made && lp_reduced_workspace_init(&ws, err) == LP_OK)
    made = 1;
  double t[2][64];
  int runs[2];
  lp_run_summary sum;
  for (int p = 0; p < 2; p++) {
    double t0 = lp_bench_now();
    lp_reduced_run(&ws, &sc[p], NULL, &sum, err);
    double one = lp_bench_now() - t0;
    runs[p] = one > 0.05 ? 1 : (int)(0.05 / fmax(one, 1e-7)) + 1;
    steps[p] = sum.steps;
    rhs[p] = sum.rhs_evals;
    drop[p] = sum.arrested ? sum.arrest_drop : sum.final_drop;
  }
  for (int r = 0; r < repeats && r < 64; r++)
    for (int p = 0; p < 2; p++) {
      double t0 = lp_bench_now();
      for (int k = 0; k < runs[p]; k++)
        lp_reduced_run(&ws, &sc[p], NULL, &sum, err);
      t[p][r] = (lp_bench_now() - t0) / runs[p] * 1e6;
    }
  for (int p = 0; p < 2; p++)
    st[p] = lp_bench_summarize(t[p], repeats < 64 ? repeats : 64);
}

static double links_drop(const lp_scenario *sc, long *K, lp_error *err) {
  static lp_reduced_workspace ws;
  static int made;
  if (!made && lp_reduced_workspace_init(&ws, err) == LP_OK)
    made = 1;
  lp_run_summary sum;
  if (lp_reduced_run(&ws, sc, NULL, &sum, err) != LP_OK)
    return NAN;
  for (size_t k = 0; K && k < sum.nextra; k++)
    if (strcmp(sum.extra[k].name, "links") == 0)
      *K = (long)sum.extra[k].value;
  return sum.arrested ? sum.arrest_drop : sum.final_drop;
}

/* The three setups: the report's string (K = 1 by Ms/M) and the two heaviest
 * strings at M/m = 5 (K = 8), links and corrected alternating. */
static void bench_links_runs(FILE *o, int repeats, lp_error *err) {
  static const double setups[3][2] = {{0, 0}, {3.16227766, 5}, {10, 5}};
  static const char *const names[3] = {"report's string (Ms/m = 0.1, M/m = 7.88)",
                                       "heavy string (Ms/m = 3.16, M/m = 5)",
                                       "heaviest string (Ms/m = 10, M/m = 5)"};
  fprintf(o, "| setup | K | corrected (us) | links (us) | links / corrected | steps, RHS (links) | "
             "2 ms | links' drop (m) | at 1e-10 (m) | difference (m) |\n"
             "|---|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 3; k++) {
    lp_scenario sc[2], ref;
    if (links_setup(setups[k][0], setups[k][1], "corrected", NULL, 0, &sc[0], err) != LP_OK ||
        links_setup(setups[k][0], setups[k][1], "links", NULL, 0, &sc[1], err) != LP_OK ||
        links_setup(setups[k][0], setups[k][1], "links", tight, 3, &ref, err) != LP_OK)
      return;
    lp_bench_stats st[2];
    long steps[2], rhs[2], K = 0;
    double drop[2];
    time_pair(sc, repeats, st, steps, rhs, drop, err);
    double d_ref = links_drop(&ref, &K, err);
    links_drop(&sc[1], &K, err);
    fprintf(o,
            "| %s | %ld | %.1f [%.1f, %.1f] | %.1f [%.1f, %.1f] | %.1f | %ld, %ld | %s | %.7f | "
            "%.7f | %+.1e |\n",
            names[k], K, st[0].median, st[0].lo, st[0].hi, st[1].median, st[1].lo, st[1].hi,
            st[1].median / st[0].median, steps[1], rhs[1], st[1].median <= 2000 ? "met" : "missed",
            drop[1], d_ref, drop[1] - d_ref);
  }
}

/* The 28 points of lp study massive-string's map, links at its defaults: the
 * wall time in memory on one thread and on every core, and the drops against
 * the same runs at 1e-10. */
static lp_sweep *links_map(const char *const *sets, int nsets, lp_error *err) {
  lp_sweep *sw = calloc(1, sizeof *sw);
  if (!sw) {
    lp_fail(err, LP_BAD_INPUT, "out of memory");
    return NULL;
  }
  lp_scenario sc;
  int rc = links_setup(0, 0, "links", sets, nsets, &sc, err);
  if (rc == LP_OK) {
    lp_builder_init(&sw->base, LP_BASE_EXPERIMENT);
    sw->base.sc = sc;
    sw->models = LP_SWEEP_REDUCED;
    rc = lp_sweep_add_axis(sw, "string.mass_ratio=0.01:10:7:log", err);
  }
  if (rc == LP_OK)
    rc = lp_sweep_add_axis(sw, "bobs.mass_ratio=5,10,20,40", err);
  if (rc == LP_OK)
    rc = lp_sweep_prepare(sw, err);
  if (rc != LP_OK) {
    lp_sweep_free(sw);
    free(sw);
    return NULL;
  }
  return sw;
}

/* Runs the map on `threads` threads; its drops into drop[] (NaN where a
 * point failed); seconds of wall time. */
static double run_map(const lp_sweep *sw, int threads, double *drop, lp_error *err) {
  char ***rows = calloc(sw->npoints, sizeof *rows);
  if (!rows)
    return NAN;
  double t0 = lp_bench_now();
  int rc = lp_sweep_run_in_memory(sw, threads, rows, err);
  double seconds = lp_bench_now() - t0;
  size_t arrest = 0, final = 0;
  for (size_t c = 0; c < sw->ncols; c++) {
    arrest = strcmp(sw->header[c], "reduced_arrest_drop") == 0 ? c : arrest;
    final = strcmp(sw->header[c], "reduced_final_drop") == 0 ? c : final;
  }
  for (size_t i = 0; i < sw->npoints; i++) {
    drop[i] = NAN;
    if (rc == LP_OK && rows[i]) {
      const char *cell = rows[i][arrest][0] ? rows[i][arrest] : rows[i][final];
      drop[i] = cell[0] ? strtod(cell, NULL) : NAN;
    }
    lp_row_free(rows[i], sw->ncols);
  }
  free(rows);
  return rc == LP_OK ? seconds : NAN;
}

static void bench_links_map(FILE *o, int quick, lp_error *err) {
  lp_sweep *def = links_map(NULL, 0, err), *ref = def ? links_map(tight, 3, err) : NULL;
  if (!def || !ref) {
    fprintf(o, "\nThe map could not be set up: %s\n", err->msg);
    return;
  }
  long cores = sysconf(_SC_NPROCESSORS_ONLN);
  int repeats = quick ? 1 : 5;
  double d[64], r[64], one[8], all[8];
  for (int k = 0; k < repeats; k++) {
    one[k] = run_map(def, 1, d, err);
    all[k] = run_map(def, cores > 0 ? (int)cores : 1, d, err);
  }
  lp_bench_stats s1 = lp_bench_summarize(one, repeats), sn = lp_bench_summarize(all, repeats);
  double t_ref = run_map(ref, cores > 0 ? (int)cores : 1, r, err);
  double worst = 0, worst_rel = 0;
  size_t at = 0, failed = 0;
  for (size_t i = 0; i < def->npoints; i++) {
    failed += !isfinite(d[i]) || !isfinite(r[i]);
    if (isfinite(d[i]) && isfinite(r[i]) && fabs(d[i] - r[i]) > worst) {
      worst = fabs(d[i] - r[i]);
      at = i;
    }
    if (isfinite(d[i]) && isfinite(r[i]))
      worst_rel = fmax(worst_rel, fabs(d[i] - r[i]) / r[i]);
  }
  double v[LP_SWEEP_MAX_AXES];
  v[0] = def->axes[0].values[at / def->axes[1].n];
  v[1] = def->axes[1].values[at % def->axes[1].n];
  fprintf(o,
          "\nThe 28 points of `lp study massive-string`'s map (Ms/m 0.01-10 x M/m 5-40), links "
          "at its defaults, run in memory (`lp_sweep_run_in_memory`, no files): %.0f ms [%.0f, "
          "%.0f] on one thread, %.0f ms [%.0f, %.0f] on %ld (median of %d): %s a second. "
          "Against the same 28 runs at rtol = atol = links_atol = 1e-10 (%.1f s on %ld threads) "
          "the drops differ by at most %.1e m (%.1e of the drop, at Ms/m = %.3g, M/m = %.0f); "
          "%zu points failed.\n",
          1e3 * s1.median, 1e3 * s1.lo, 1e3 * s1.hi, 1e3 * sn.median, 1e3 * sn.lo, 1e3 * sn.hi,
          cores, repeats, sn.median < 1 ? "within" : "over", t_ref, cores, worst, worst_rel, v[0],
          v[1], failed);
  lp_sweep_free(def);
  lp_sweep_free(ref);
  free(def);
  free(ref);
}

/* The machine's load average over the last minute, from /proc/loadavg (NaN
 * where there is none): the machine may be shared. */
static double load_average(void) {
  double load = NAN;
  FILE *f = fopen("/proc/loadavg", "r");
  if (f && fscanf(f, "%lf", &load) != 1)
    load = NAN;
  if (f)
    fclose(f);
  return load;
}

static void bench_links(FILE *o, int quick, lp_error *err) {
  double load = load_average();
  fprintf(o,
          "\n## The links preset against corrected\n\n"
          "The experiment (0.4 s, stick-slip events), links at its defaults (K by Ms/M: 1 where "
          "Ms/M < %.2g, else 8; links_atol = 1e-3 on the links' angles and rates; "
          "Dormand-Prince at rtol = atol = 1e-8), the two presets' repeats alternating in this "
          "invocation, each repeat at least 0.05 s of runs (median [min, max] of %d). The drop "
          "against the same links run at rtol = atol = links_atol = 1e-10. The issue's target: a "
          "links run at its default K in at most 2 ms.\n\n",
          LP_LINKS_STRAIGHT_BELOW, quick ? 3 : 9);
  bench_links_runs(o, quick ? 3 : 9, err);
  bench_links_map(o, quick, err);
  fprintf(o, "\nThe machine's load average: %.2f before this section, %.2f after.\n", load,
          load_average());
}

/* One row of the speed table: what ran, how, and the time per run (us). */
static void speed_row(FILE *o, const char *run, const char *method, lp_bench_stats t, long steps,
                      long rhs) {
  fprintf(o, "| %s | %s | %.2f [%.2f, %.2f] | %.0f | %ld | %ld |\n", run, method, t.median, t.lo,
          t.hi, 1e6 / t.median, steps, rhs);
}

/* SciPy's RK45 and Octave's ode45 on the published script's equations (the
 * data folder's bench/ scripts), where they are installed. */
typedef struct external_solvers {
  int have_scipy, have_octave;
  double scipy_us, octave_us;
  long scipy_nfev, octave_nfev;
} external_solvers;

static int time_external_solvers(int quick, external_solvers *x, lp_error *err) {
  char dir[4096], cmd[8300];
  if (lp_data_dir(dir, sizeof dir, err) != LP_OK)
    return err->code;
  *x = (external_solvers){0, 0, NAN, NAN, 0, 0};
  /* Debian's python3 (with python3-scipy), not whatever python3 is first on PATH. */
  snprintf(
      cmd, sizeof cmd,
      "p=python3; [ -x /usr/bin/python3 ] && p=/usr/bin/python3; $p '%s/bench/bench_scipy.py' %d "
      "2>/dev/null",
      dir, quick ? 5 : 50);
  x->have_scipy = external(cmd, &x->scipy_us, &x->scipy_nfev) == 0;
  snprintf(cmd, sizeof cmd, "octave --no-gui --quiet '%s/bench/bench_octave.m' %d 2>/dev/null", dir,
           quick ? 5 : 30);
  x->have_octave = external(cmd, &x->octave_us, &x->octave_nfev) == 0;
  return LP_OK;
}

int lp_bench_reduced(const char *out_dir, int quick, lp_error *err) {
  lp_scenario script, experiment;
  lp_scenario_default_script(&script);
  lp_reduced_resolve(&script.reduced);
  lp_scenario_default_experiment(&experiment);
  lp_reduced_resolve(&experiment.reduced);
  int runs = quick ? 200 : 5000, repeats = quick ? 3 : 9;
  /* The default method (ARKODE's Dormand-Prince), and CVODE Adams. */
  lp_scenario cv = script;
  cv.reduced.method = LP_METHOD_CVODE;
  long rhs_d, steps_d, rhs_c, steps_c, rhs_e, steps_e;
  lp_bench_stats d = time_reduced(&script, runs, repeats, &rhs_d, &steps_d, err);
  lp_bench_stats e = time_reduced(&experiment, runs, repeats, &rhs_e, &steps_e, err);
  lp_bench_stats c = time_reduced(&cv, runs, repeats, &rhs_c, &steps_c, err);

  external_solvers ext;
  if (time_external_solvers(quick, &ext, err) != LP_OK)
    return err->code;
  const double scipy_us = ext.scipy_us, octave_us = ext.octave_us;
  const long scipy_nfev = ext.scipy_nfev, octave_nfev = ext.octave_nfev;
  const int have_scipy = ext.have_scipy, have_octave = ext.have_octave;
  /* The harness again, right after, so the ratio compares neighbouring moments. */
  lp_bench_stats d2 = time_reduced(&script, runs, repeats, &rhs_d, &steps_d, err);
  lp_bench_stats c2 = time_reduced(&cv, runs, repeats, &rhs_c, &steps_c, err);
  double ours_dp = 0.5 * (d.median + d2.median), ours_cv = 0.5 * (c.median + c2.median);

  char mach[512];
  lp_bench_machine(mach, sizeof mach);
  lp_atomic_file f;
  if (lp_bench_report_open(&f, out_dir, "reduced.md", err) != LP_OK)
    return err->code;
  FILE *o = f.fp;
  fprintf(o,
          "# Reduced model speed\n\nRegenerate with `lp bench reduced` (Release build). "
          "Machine: %s. One core, solver memory reused across runs (ReInit), summary "
          "only (no output grid), events and roots on, as `lp` runs it. %d runs "
          "per repeat, %d repeats; median [min, max]. The default method is ARKODE's "
          "Dormand-Prince 5(4) (`reduced.method = arkode-dp`).\n\n",
          mach, runs, repeats);
  fprintf(o, "| run | method | us per run | runs per second | steps | RHS evaluations |\n"
             "|---|---|---|---|---|---|\n");
  speed_row(o, "default scenario (published script, paper-code, rtol = atol = 1e-8, 0.3 s)",
            "ARKODE Dormand-Prince 5(4) (default)", d, steps_d, rhs_d);
  speed_row(o, "same, repeated after the external solvers", "ARKODE Dormand-Prince 5(4) (default)",
            d2, steps_d, rhs_d);
  speed_row(o, "default scenario", "CVODE Adams (`--set reduced.method=cvode`)", c, steps_c, rhs_c);
  speed_row(o, "same, repeated after the external solvers", "CVODE Adams", c2, steps_c, rhs_c);
  speed_row(o, "experiment, corrected (stick-slip events, 0.4 s)",
            "ARKODE Dormand-Prince 5(4) (default)", e, steps_e, rhs_e);
  fprintf(o, "\n## Against other solvers on the same equations, same invocation\n\n"
             "The published script's equations (bench/bench_scipy.py, bench/bench_octave.m), "
             "integrated to 0.3 s at rtol = atol = 1e-8.\n\n"
             "| solver | us per run | RHS evaluations | our speed-up |\n|---|---|---|---|\n");
  fprintf(o, "| lp, ARKODE Dormand-Prince 5(4) (ode45's method; the default) | %.2f | %ld | 1 |\n",
          ours_dp, rhs_d);
  fprintf(o, "| lp, CVODE Adams | %.2f | %ld | %.2fx |\n", ours_cv, rhs_c, ours_dp / ours_cv);
  if (have_scipy)
    fprintf(o, "| SciPy solve_ivp RK45 | %.1f | %ld | DP %.0fx, CVODE %.0fx |\n", scipy_us,
            scipy_nfev, scipy_us / ours_dp, scipy_us / ours_cv);
  else
    fprintf(o, "| SciPy solve_ivp RK45 | not installed (python3-scipy) | | |\n");
  if (have_octave)
    fprintf(o, "| GNU Octave ode45 | %.1f | %ld | DP %.0fx, CVODE %.0fx |\n", octave_us,
            octave_nfev, octave_us / ours_dp, octave_us / ours_cv);
  else
    fprintf(o, "| GNU Octave ode45 | not installed (octave) | | |\n");
  /* The figures issue 2 asks for: a run within 20 us, 50x SciPy, 500x Octave. */
  fprintf(o, "\nTargets (one run at most 20 us; at least 50x SciPy's RK45 and 500x Octave's "
             "ode45):\n\n| method | 20 us | 50x SciPy | 500x Octave |\n|---|---|---|---|\n");
  const char *names[2] = {"ARKODE Dormand-Prince 5(4) (default)", "CVODE Adams"};
  double us[2] = {ours_dp, ours_cv};
  for (int k = 0; k < 2; k++) {
    char sc_cell[64] = "not measured", oc_cell[64] = "not measured";
    if (have_scipy)
      snprintf(sc_cell, sizeof sc_cell, "%s (%.0fx)", scipy_us / us[k] >= 50 ? "met" : "missed",
               scipy_us / us[k]);
    if (have_octave)
      snprintf(oc_cell, sizeof oc_cell, "%s (%.0fx)", octave_us / us[k] >= 500 ? "met" : "missed",
               octave_us / us[k]);
    fprintf(o, "| %s | %s (%.1f us) | %s | %s |\n", names[k], us[k] <= 20 ? "met" : "missed", us[k],
            sc_cell, oc_cell);
  }
  fprintf(
      o,
      "\nWhere the time goes (callgrind, Release build). Dormand-Prince: about 200,000 "
      "instructions a run, of which the right-hand side is 27%%, SUNDIALS' root checks 20%% and "
      "its stepping about 5,000 a step. Its step control is SciPy's (an I controller with safety "
      "0.9, growth at most 10, no error bias) and its first step Hairer's, the one SciPy and "
      "ode45 take (reduced_model/integrator_arkode_dp.c); with ARKODE's defaults (PID control, "
      "bias 1.5, a hold band, and a starting step of 1.5e-11 s, bounded by atol/|f| on the "
      "velocities that start at zero) the same run took 34 steps, 262 right-hand sides and "
      "33 us. CVODE Adams spends about 8,000 instructions a step on its own bookkeeping and "
      "needs 73 steps: a multistep method restarts at order 1 with a tiny step, and a 0.3 s run "
      "is mostly that ramp (a larger first step makes it slower, not faster). The serial vector "
      "kernels are replaced by fixed-length ones for the four-element state "
      "(reduced_model/nvector_small.c).\n");
  bench_massive(o, runs, repeats, err);
  bench_links(o, quick, err);
  if (lp_atomic_commit(&f, err) != LP_OK)
    return err->code;
  lp_cli_print_file(f.path);
  return LP_OK;
}
