/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp bench multibody: the chain's cost per ODE step against N, and the
 * default looping run whole. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "bench.h"
#include "cli_common.h"

/* The size table's scenario for n segments of seg_len. */
static void size_scenario(const lp_scenario *base, double seg_len, int n, double sim,
                          lp_scenario *sc) {
  *sc = *base;
  sc->string_length = seg_len * n;
  sc->string_mass = base->string_mass * sc->string_length / base->string_length;
  sc->linear_density = sc->string_mass / sc->string_length;
  sc->free_length = 0.5 * sc->string_length;
  sc->multibody.segments = n;
  sc->t_end = sim;
}

/* Multibody cost per ODE step against N, and the default looping run whole.
 * The size table keeps the default's segment length (string length / segments)
 * and scales the string with N, free length half of it: a chain must have
 * segments shorter than the wrap's diameter and longer than the string's, and
 * no single string length admits both N = 50 and N = 400. */
int lp_bench_multibody(const char *out_dir, int quick, lp_error *err) {
  static const int sizes[] = {50, 100, 200, 400};
  int nsizes = quick ? 2 : 4;
  char mach[512];
  lp_bench_machine(mach, sizeof mach);
  if (lp_make_dirs(out_dir, err) != LP_OK)
    return err->code;
  lp_scenario base;
  lp_scenario_default_experiment(&base);
  lp_reduced_resolve(&base.reduced);
  const double seg_len = base.string_length / base.multibody.segments;
  double sim = quick ? 0.005 : 0.02;
  struct {
    int n, ok;
    double wall, per_step, per_segment_step, realtime;
    long steps, ode_steps;
    char note[200];
  } r[4];
  for (int k = 0; k < nsizes; k++) {
    lp_scenario sc;
    size_scenario(&base, seg_len, sizes[k], sim, &sc);
    lp_run_summary sum;
    lp_error e;
    lp_error_clear(&e);
    double t0 = lp_bench_now();
    int rc = lp_multibody_run(&sc, NULL, &sum, &e);
    r[k].wall = lp_bench_now() - t0;
    r[k].n = sizes[k];
    r[k].ok = rc == LP_OK;
    r[k].steps = sum.steps;
    r[k].ode_steps = (long)lp_summary_get(&sum, "ode_steps", (double)sum.steps);
    r[k].per_step = r[k].ode_steps ? r[k].wall / (double)r[k].ode_steps : NAN;
    r[k].per_segment_step = r[k].per_step / sizes[k];
    r[k].realtime = sum.t_stop / r[k].wall;
    snprintf(r[k].note, sizeof r[k].note, "%.190s", rc ? e.msg : "");
  }
  /* The default-size chain both ways in the same invocation: the per-step
   * ratio is what the bead chain buys. */
  double chain_per_step[2] = {NAN, NAN}; /* beads, capsules */
  int chains_ok = !quick;
  for (int k = 0; k < 2 && !quick; k++) {
    lp_scenario sc;
    size_scenario(&base, seg_len, base.multibody.segments, sim, &sc);
    sc.multibody.chain = k == 0 ? LP_MB_CHAIN_BEADS : LP_MB_CHAIN_CAPSULES;
    lp_run_summary sum;
    lp_error e;
    lp_error_clear(&e);
    double t0 = lp_bench_now();
    chains_ok = chains_ok && lp_multibody_run(&sc, NULL, &sum, &e) == LP_OK;
    double wall = lp_bench_now() - t0;
    double steps = lp_summary_get(&sum, "ode_steps", (double)sum.steps);
    chain_per_step[k] = steps > 0 ? wall / steps : NAN;
  }
  lp_run_summary full;
  lp_error e;
  lp_error_clear(&e);
  double t0 = lp_bench_now();
  int full_rc = quick ? LP_OK : lp_multibody_run(&base, NULL, &full, &e);
  double full_wall = lp_bench_now() - t0;
  lp_atomic_file f;
  if (lp_bench_report_open(&f, out_dir, "multibody.md", err) != LP_OK)
    return err->code;
  FILE *o = f.fp;
  fprintf(o,
          "# Multibody speed\n\nRegenerate with `lp bench multibody` (Release build). Machine: "
          "%s. One core. The experiment's scenario with the defaults (dt = %g s, solver %s, "
          "auto-substepping %s); each size keeps the default's segment length (%.4g m: the "
          "string N x that, free length half of it, same linear density), %g s simulated per size. "
          "A step is one dWorld step (substeps counted).\n\n| N | output "
          "steps | ODE steps | wall (s) | per ODE step (ms) | per segment-step (us) | real-time "
          "factor | note |\n|---|---|---|---|---|---|---|---|\n",
          mach, base.multibody.dt,
          base.multibody.solver == LP_MB_STEP ? "dWorldStep" : "dWorldQuickStep",
          base.multibody.auto_substep ? "on" : "off", seg_len, sim);
  for (int k = 0; k < nsizes; k++)
    fprintf(o, "| %d | %ld | %ld | %.3f | %.4f | %.3f | %.4f | %s |\n", r[k].n, r[k].steps,
            r[k].ode_steps, r[k].wall, 1e3 * r[k].per_step, 1e6 * r[k].per_segment_step,
            r[k].realtime, r[k].ok ? "" : r[k].note);
  if (nsizes >= 2 && r[0].ok && r[nsizes - 1].ok) {
    double ratio = r[nsizes - 1].per_step / r[0].per_step;
    double n_ratio = (double)r[nsizes - 1].n / r[0].n;
    fprintf(o,
            "\nPer-step cost from N = %d to N = %d: x%.1f for x%.0f segments, an exponent of "
            "%.2f (1 would be linear).\n",
            r[0].n, r[nsizes - 1].n, ratio, n_ratio, log(ratio) / log(n_ratio));
  }
  if (chains_ok)
    fprintf(o,
            "\nchain = %s is the default. At the default N = %d (same scenario, same %g s): the "
            "bead chain (double-ball links, one constraint row per segment) %.4f ms per ODE "
            "step, the capsule chain (chain = capsules, ball joints, three rows per joint) "
            "%.4f ms, %.1f times as much.\n",
            base.multibody.chain == LP_MB_CHAIN_BEADS ? "beads" : "capsules",
            base.multibody.segments, sim, 1e3 * chain_per_step[0], 1e3 * chain_per_step[1],
            chain_per_step[1] / chain_per_step[0]);
  if (!quick) {
    if (full_rc == LP_OK)
      fprintf(o,
              "\nThe default looping run (M/m 7.88, N = %d, %g s simulated): %.1f s wall, %ld "
              "steps (%.0f ODE steps), drop %.4f m%s.\n",
              base.multibody.segments, base.t_end, full_wall, full.steps,
              lp_summary_get(&full, "ode_steps", (double)full.steps),
              full.arrested ? full.arrest_drop : full.final_drop,
              full.arrested ? " at arrest" : " (not arrested)");
    else
      fprintf(o, "\nThe default looping run failed: %s\n", e.msg);
  }
  if (lp_atomic_commit(&f, err) != LP_OK)
    return err->code;
  lp_cli_print_file(f.path);
  return LP_OK;
}
