/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp validate: the reduced model against the multibody chain on one scenario,
 * with the divergence report and a plot; --ablate flips each assumption
 * switch of the reduced model alone and says which one costs the most. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "animate.h"
#include "atomic_file.h"
#include "commands.h"
#include "compare.h"
#include "csv_out.h"
#include "run_model.h"

static lp_reduced_workspace ws;

/* One switch flipped from the preset's value, for the ablation. */
typedef struct ablation_case {
  const char *name; /* what the reduced model then assumes */
  const char *set;  /* section.key=value */
  const char *set2; /* a second switch flipped with it, or NULL */
} ablation_case;

static const ablation_case ablations[] = {
    {"baseline (the preset as it is)", NULL, NULL},
    {"omega = the script's constant 1.5 rad/s in eq. 21", "reduced.omega_mode=constant", NULL},
    {"pi = 3.14159 in l (the script)", "reduced.exact_pi=false", NULL},
    {"free length from eq. 22 (l = L + y - r(pi + theta))", "reduced.wrap_geometry=paper", NULL},
    {"friction always e^{+mu sigma} (no slip direction)", "reduced.friction_direction=fixed", NULL},
    /* With the slip direction the kinetic capstan still holds a stopped bob
     * that neither slip direction is consistent for; mu_static = mu in the
     * experiment, so this row alone changes nothing. */
    {"no static sticking (the kinetic capstan alone holds; mu_static = mu here)",
     "reduced.sticking=false", NULL},
    {"fixed friction sign and no sticking (the printed model's pair)",
     "reduced.friction_direction=fixed", "reduced.sticking=false"},
    {"eq. 21 as printed (mu not divided out)", "reduced.mu_divided_out=false", NULL},
    {"whole preset: paper", "reduced.preset=paper", NULL},
    {"whole preset: paper-code (on this setup)", "reduced.preset=paper-code", NULL},
};

static int flip_switch(const lp_scenario *base, const char *set, const char *set2, lp_scenario *out,
                       lp_error *err) {
  *out = *base;
  if (!set)
    return LP_OK;
  static lp_scenario_builder b;
  memset(&b, 0, sizeof b);
  b.sc = *base;
  lp_reduced_switches resolved = base->reduced.sw;
  if (strncmp(set, "reduced.preset=", 15) == 0)
    b.sc.reduced.sw = (lp_reduced_switches){-1, -1, -1, -1, -1, -1};
  else
    b.sc.reduced.sw = resolved;
  if (lp_builder_set(&b, set, 0, err) != LP_OK ||
      (set2 && lp_builder_set(&b, set2, 0, err) != LP_OK))
    return err->code;
  return lp_builder_finish(&b, out, err);
}

static int run_reduced(const lp_scenario *sc, lp_traj *tr, lp_run_summary *sum, lp_error *err) {
  return lp_run_model(LP_MODEL_REDUCED, &ws, sc, tr, sum, err);
}

static int write_ablation(const validate_opts *o, const lp_scenario *base, const lp_traj *mb,
                          const char *mb_name, lp_error *err) {
  size_t n = sizeof ablations / sizeof ablations[0];
  struct result {
    int ok;
    char status[160];
    double final_drop, arrest_drop, rms, div_time, drop_error, max_wrap;
  } res[sizeof ablations / sizeof ablations[0]];
  lp_events mb_ev;
  lp_trajectory_events(mb, &mb_ev);
  for (size_t i = 0; i < n; i++) {
    struct result *r = &res[i];
    memset(r, 0, sizeof *r);
    lp_scenario sc;
    lp_traj tr = {0};
    lp_run_summary sum;
    lp_error e;
    lp_error_clear(&e);
    if (flip_switch(base, ablations[i].set, ablations[i].set2, &sc, &e) == LP_OK &&
        run_reduced(&sc, &tr, &sum, &e) == LP_OK) {
      lp_compare_report rep;
      if (lp_compare_trajectories(mb, &tr, &o->tol, &rep, &e) == LP_OK) {
        r->ok = 1;
        r->final_drop = rep.ev_b.final_drop;
        r->arrest_drop = rep.ev_b.arrest_drop;
        r->rms = rep.ch[LP_CH_HEAVY_Y].rms;
        r->div_time = rep.ch[LP_CH_HEAVY_Y].divergence_time;
        r->max_wrap = rep.ev_b.max_wrap;
        double ref = isfinite(mb_ev.arrest_drop) ? mb_ev.arrest_drop : mb_ev.final_drop;
        double own = isfinite(r->arrest_drop) ? r->arrest_drop : r->final_drop;
        r->drop_error = own - ref;
        snprintf(r->status, sizeof r->status, "%s", sum.status);
      }
    }
    if (!r->ok)
      snprintf(r->status, sizeof r->status, "failed: %.140s", e.msg);
    lp_traj_free(&tr);
  }
  char path[4200];
  if (lp_make_dirs(o->ablation_dir, err) != LP_OK)
    return err->code;
  lp_atomic_file f;
  if (lp_atomic_open(&f, lp_path_join(path, sizeof path, o->ablation_dir, "ablation.md"), err))
    return err->code;
  FILE *md = f.fp;
  fprintf(md,
          "# Which assumption costs the reduced model the most?\n\n"
          "Regenerate with `lp validate --ablate` (see README). Reference: %s (arrest drop "
          "%.4f m at %.4f s, final drop %.4f m). Each row flips one switch of the `%s` preset "
          "alone and compares the reduced trajectory with the reference: heavy_y RMS over the "
          "common time span, the time heavy_y first differs by more than %.3g m, and the drop "
          "at arrest (final drop if the model does not stop) minus the reference's.\n\n",
          mb_name, mb_ev.arrest_drop, mb_ev.arrest_time, mb_ev.final_drop,
          lp_preset_name(base->reduced.preset), o->tol.value[LP_CH_HEAVY_Y]);
  fprintf(
      md,
      "| assumption | status | drop at arrest (m) | final drop (m) | drop error (m) | "
      "heavy_y RMS (m) | diverges at (s) | max wrap (rad) |\n|---|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < n; i++) {
    const struct result *r = &res[i];
    char div[32], arr[32];
    if (isfinite(r->div_time))
      snprintf(div, sizeof div, "%.4f", r->div_time);
    else
      snprintf(div, sizeof div, "never");
    if (isfinite(r->arrest_drop))
      snprintf(arr, sizeof arr, "%.4f", r->arrest_drop);
    else
      snprintf(arr, sizeof arr, "no arrest");
    if (r->ok)
      fprintf(md, "| %s | %s | %s | %.4f | %+.4f | %.4f | %s | %.2f |\n", ablations[i].name,
              r->status, arr, r->final_drop, r->drop_error, r->rms, div, r->max_wrap);
    else
      fprintf(md, "| %s | %s | | | | | | |\n", ablations[i].name, r->status);
  }
  size_t worst = 0;
  for (size_t i = 1; i < n - 2; i++)
    if (res[i].ok && (!res[worst].ok || fabs(res[i].drop_error) > fabs(res[worst].drop_error)))
      worst = i;
  fprintf(md,
          "\nThe single switch that moves the drop furthest from the reference: **%s** "
          "(drop error %+.4f m against %+.4f m for the baseline).\n",
          ablations[worst].name, res[worst].drop_error, res[0].drop_error);
  if (lp_atomic_commit(&f, err) != LP_OK)
    return err->code;
  lp_csv_out c;
  if (lp_csv_out_open(&c, lp_path_join(path, sizeof path, o->ablation_dir, "ablation.csv"), err))
    return err->code;
  const char *head[] = {"assumption", "set",         "status",          "arrest_drop", "final_drop",
                        "drop_error", "heavy_y_rms", "divergence_time", "max_wrap"};
  for (int k = 0; k < 9; k++)
    lp_csv_out_text(&c, head[k]);
  lp_csv_out_end_row(&c);
  for (size_t i = 0; i < n; i++) {
    lp_csv_out_text(&c, ablations[i].name);
    char sets[256];
    snprintf(sets, sizeof sets, "%s%s%s", ablations[i].set ? ablations[i].set : "",
             ablations[i].set2 ? " " : "", ablations[i].set2 ? ablations[i].set2 : "");
    lp_csv_out_text(&c, sets);
    lp_csv_out_text(&c, res[i].status);
    lp_csv_out_number(&c, res[i].ok ? res[i].arrest_drop : NAN);
    lp_csv_out_number(&c, res[i].ok ? res[i].final_drop : NAN);
    lp_csv_out_number(&c, res[i].ok ? res[i].drop_error : NAN);
    lp_csv_out_number(&c, res[i].ok ? res[i].rms : NAN);
    lp_csv_out_number(&c, res[i].ok ? res[i].div_time : NAN);
    lp_csv_out_number(&c, res[i].ok ? res[i].max_wrap : NAN);
    lp_csv_out_end_row(&c);
  }
  if (lp_csv_out_close(&c, err) != LP_OK)
    return err->code;
  lp_cli_print_file(lp_path_join(path, sizeof path, o->ablation_dir, "ablation.md"));
  printf("\nwrote %s/ablation.md and ablation.csv\n", o->ablation_dir);
  return LP_OK;
}

/* validation.gif: the reduced model's string and the chain's nodes (or the
 * reference trajectory) overlaid; validation_frame.png: its frame at the
 * reduced model's arrest (its last frame when the bob is not arrested). */
static int write_animation(const validate_opts *o, const lp_scenario *sc, const lp_traj *red,
                           const lp_run_summary *red_sum, const lp_traj *other,
                           const lp_traj *nodes, lp_error *err) {
  lp_anim_run runs[2];
  memset(runs, 0, sizeof runs);
  runs[0].traj = red;
  snprintf(runs[0].label, sizeof runs[0].label, "reduced (%s)", lp_preset_name(sc->reduced.preset));
  runs[1].traj = other;
  runs[1].nodes = nodes;
  snprintf(runs[1].label, sizeof runs[1].label, "%s", nodes ? "chain (multibody)" : "reference");
  lp_anim_options ao;
  lp_anim_options_default(&ao, sc);
  static lp_anim anim;
  char path[4200];
  if (lp_anim_prepare(&anim, runs, 2, &ao, err) != LP_OK ||
      lp_anim_write_gif(&anim, lp_path_join(path, sizeof path, o->out_dir, "validation.gif"),
                        err) != LP_OK)
    return err->code;
  double t = red_sum->arrested ? red_sum->arrest_time : INFINITY;
  return lp_anim_write_png(
      &anim, t, lp_path_join(path, sizeof path, o->out_dir, "validation_frame.png"), err);
}

/* The two runs: the reduced model and the chain (with its nodes, for the
 * animation), or the reduced model and the reference trajectory. */
static int run_models(const validate_opts *o, const lp_scenario *sc, const char *desc, lp_traj *red,
                      lp_run_summary *red_sum, lp_traj *mb, lp_run_summary *mb_sum, lp_traj *nodes,
                      lp_error *err) {
  lp_summary_init(mb_sum, "multibody");
  printf("scenario         %s\n\n== reduced model\n", desc);
  int rc = run_reduced(sc, red, red_sum, err);
  snprintf(red_sum->scenario, sizeof red_sum->scenario, "%s", desc);
  lp_summary_print(red_sum, stdout);
  if (rc == LP_OK && o->reference) {
    printf("\n== reference trajectory %s\n", o->reference);
    rc = lp_traj_read_csv(mb, o->reference, err);
  } else if (rc == LP_OK) {
    printf("\n== multibody model\n");
    fflush(stdout);
    rc = lp_multibody_traj_init(mb, err);
    if (rc == LP_OK) /* with the chain's nodes, for the animation */
      rc = lp_multibody_run_nodes(sc, mb, nodes, mb_sum, err);
    snprintf(mb_sum->scenario, sizeof mb_sum->scenario, "%s", desc);
    lp_summary_print(mb_sum, stdout);
  }
  return rc;
}

/* The trajectories, report.json and validation.png. */
static int write_outputs(const validate_opts *o, const lp_scenario *sc, const char *desc,
                         const lp_traj *red, const lp_run_summary *red_sum, const lp_traj *mb,
                         const lp_run_summary *mb_sum, const lp_compare_report *rep,
                         lp_error *err) {
  char path[4200];
  const char *name_a = "reduced", *name_b = o->reference ? o->reference : "multibody";
  int rc = lp_traj_write_csv(red, lp_path_join(path, sizeof path, o->out_dir, "reduced.csv"), err);
  if (rc == LP_OK && !o->reference)
    rc = lp_traj_write_csv(mb, lp_path_join(path, sizeof path, o->out_dir, "multibody.csv"), err);
  if (rc == LP_OK) {
    cJSON *doc = cJSON_CreateObject();
    cJSON_AddStringToObject(doc, "scenario", desc);
    lp_summary_to_json(red_sum, cJSON_AddObjectToObject(doc, "reduced"));
    if (!o->reference)
      lp_summary_to_json(mb_sum, cJSON_AddObjectToObject(doc, "multibody"));
    lp_compare_report_to_json(rep, name_a, name_b, cJSON_AddObjectToObject(doc, "divergence"));
    rc = lp_json_write_file(doc, lp_path_join(path, sizeof path, o->out_dir, "report.json"), err);
    cJSON_Delete(doc);
  }
  if (rc == LP_OK) {
    char label_a[96];
    snprintf(label_a, sizeof label_a, "reduced (%s)", lp_preset_name(sc->reduced.preset));
    rc = lp_compare_plot(red, mb, rep, label_a, o->reference ? "reference" : "multibody",
                         lp_path_join(path, sizeof path, o->out_dir, "validation.png"), err);
  }
  return rc;
}

int lp_cli_cmd_validate(void *opts, lp_error *err) {
  validate_opts *o = opts;
  o->req.runs_multibody = !o->reference;
  lp_scenario sc;
  char desc[512];
  if (lp_scenario_build(&o->req, LP_BASE_EXPERIMENT, &sc, desc, sizeof desc, err))
    return err->code;
  char path[4200];
  if (lp_make_dirs(o->out_dir, err) ||
      lp_output_probe(lp_path_join(path, sizeof path, o->out_dir, "report.json"), err) ||
      (o->ablate &&
       (lp_make_dirs(o->ablation_dir, err) ||
        lp_output_probe(lp_path_join(path, sizeof path, o->ablation_dir, "ablation.md"), err))) ||
      lp_reduced_workspace_init(&ws, err))
    return err->code;
  lp_traj red = {0}, mb = {0}, nodes = {0};
  lp_run_summary red_sum, mb_sum;
  int rc = run_models(o, &sc, desc, &red, &red_sum, &mb, &mb_sum, &nodes, err);
  lp_compare_report rep;
  if (rc == LP_OK)
    rc = lp_compare_trajectories(&red, &mb, &o->tol, &rep, err);
  if (rc == LP_OK) {
    printf("\n== divergence (B - A)\n");
    lp_compare_report_print(&rep, "reduced", o->reference ? o->reference : "multibody", stdout);
    rc = write_outputs(o, &sc, desc, &red, &red_sum, &mb, &mb_sum, &rep, err);
  }
  if (rc == LP_OK)
    rc = write_animation(o, &sc, &red, &red_sum, &mb, o->reference ? NULL : &nodes, err);
  if (rc == LP_OK)
    printf("\nwrote %s/: reduced.csv%s, report.json, validation.png, validation.gif, "
           "validation_frame.png\n",
           o->out_dir, o->reference ? "" : ", multibody.csv");
  if (rc == LP_OK && o->ablate) {
    printf("\n== ablation\n");
    rc = write_ablation(o, &sc, &mb, o->reference ? o->reference : "the multibody chain", err);
  }
  if (rc == LP_OK && rep.exceeded_any)
    rc = lp_fail(err, LP_EXCEEDED, "the models diverge beyond a --tol tolerance");
  lp_traj_free(&red);
  lp_traj_free(&mb);
  lp_traj_free(&nodes);
  lp_reduced_workspace_free(&ws);
  return rc;
}
