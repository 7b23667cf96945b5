/* lp bench reduced: the reduced model's cost per run with each method, and
 * against SciPy's solve_ivp and Octave's ode45 on the same equations (the
 * installed bench/ scripts), in one invocation. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "bench.h"
#include "cli_common.h"
#include "data_dir.h"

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

  char mach[512], path[4200];
  lp_bench_machine(mach, sizeof mach);
  if (lp_make_dirs(out_dir, err) != LP_OK)
    return err->code;
  lp_atomic_file f;
  if (lp_atomic_open(&f, lp_path_join(path, sizeof path, out_dir, "reduced.md"), err))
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
  fprintf(o,
          "| default scenario (published script, paper-code, rtol = atol = 1e-8, 0.3 s) | "
          "ARKODE Dormand-Prince 5(4) (default) | %.2f [%.2f, %.2f] | %.0f | %ld | %ld |\n",
          d.median, d.lo, d.hi, 1e6 / d.median, steps_d, rhs_d);
  fprintf(o,
          "| same, repeated after the external solvers | ARKODE Dormand-Prince 5(4) (default) | "
          "%.2f [%.2f, %.2f] | %.0f | %ld | %ld |\n",
          d2.median, d2.lo, d2.hi, 1e6 / d2.median, steps_d, rhs_d);
  fprintf(o,
          "| default scenario | CVODE Adams (`--set reduced.method=cvode`) | %.2f [%.2f, %.2f] | "
          "%.0f | %ld | %ld |\n",
          c.median, c.lo, c.hi, 1e6 / c.median, steps_c, rhs_c);
  fprintf(o,
          "| same, repeated after the external solvers | CVODE Adams | %.2f [%.2f, %.2f] | %.0f | "
          "%ld | %ld |\n",
          c2.median, c2.lo, c2.hi, 1e6 / c2.median, steps_c, rhs_c);
  fprintf(o,
          "| experiment, corrected (stick-slip events, 0.4 s) | ARKODE Dormand-Prince 5(4) "
          "(default) | %.2f [%.2f, %.2f] | %.0f | %ld | %ld |\n",
          e.median, e.lo, e.hi, 1e6 / e.median, steps_e, rhs_e);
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
  if (lp_atomic_commit(&f, err) != LP_OK)
    return err->code;
  lp_cli_print_file(path);
  return LP_OK;
}
