/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every command's options and its definition, in one table per command: the
 * option's name, kind, bounds, default, unit and help are declared once,
 * here, and the parser, lp CMD --help, the man page and the completion all
 * read them (cli_options.h). The commands' work is in cmd_*.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "commands.h"

/* Option values that take parsing of their own, each writing the field the
 * option's .at names. */
const char *const lp_cli_model_sets[] = {"reduced", "multibody", "both", NULL};

/* The scenario options every model-running command shares (LP_CMD_SCENARIO;
 * --set alone with LP_CMD_SETS), into its lp_scenario_request. */
const lp_opt lp_cli_scenario_options[3] = {
    {.name = "--scenario",
     .kind = LP_OPT_TEXT,
     .value = "FILE",
     .help = "scenario file (INI) over the built-in base",
     .fallback = "the command's built-in setup",
     .at = offsetof(lp_scenario_request, scenario_path)},
    {.name = "--preset",
     .kind = LP_OPT_TEXT,
     .value = "PRESET",
     .help = "the reduced model's preset (reduced.preset; see lp keys)",
     .fallback = "the scenario's",
     .at = offsetof(lp_scenario_request, preset)},
    {.name = "--set",
     .kind = LP_OPT_CALL,
     .value = "SECTION.KEY=VALUE",
     .help = "override any scenario key, in order, after the file and the preset (repeatable)",
     .call = lp_cli_add_set},
};

static int add_tol(void *tol, const char *v, lp_error *err) {
  return lp_tolerances_parse(tol, v, err);
}

static int add_random(void *sweep, const char *v, lp_error *err) {
  return lp_sweep_add_random(sweep, v, err);
}

static int add_track(void *data_opts, const char *v, lp_error *err) {
  return lp_data_track_option(data_opts, v, err);
}

/* ---------- lp reduced, lp multibody ---------- */

#undef AT
#define AT(field) LP_OPT_AT(run_opts, field)

#define OUT_OPT                                                                                    \
  {                                                                                                \
    .name = "--out", .kind = LP_OPT_TEXT, .value = "FILE.csv",                                     \
    .help = "write the trajectory (the columns of docs/design.md and the model's own)",            \
    .fallback = "no trajectory: the summary only", .at = AT(out)                                   \
  }

#define JSON_OPT                                                                                   \
  {                                                                                                \
    .name = "--json", .kind = LP_OPT_TEXT, .value = "FILE.json",                                   \
    .help = "write the summary as JSON", .at = AT(json)                                            \
  }

static const lp_opt reduced_opts[] = {OUT_OPT, JSON_OPT};

static const lp_opt multibody_opts[] = {
    OUT_OPT,
    JSON_OPT,
    {.name = "--nodes",
     .kind = LP_OPT_TEXT,
     .value = "FILE.csv",
     .help = "write the chain's node positions at every output row (t, x_k, y_k; k = 0 at the "
             "heavy bob)",
     .at = AT(nodes)},
};

const lp_command lp_cmd_reduced = {
    .name = "reduced",
    .summary = "run the reduced model (the report's equations, SUNDIALS) on a scenario",
    .synopsis = "[--scenario FILE] [--preset PRESET] [--set SECTION.KEY=VALUE]... [--out FILE.csv] "
                "[--json FILE.json]",
    .about = "Without --scenario the published script's setup (M/m 7.88, preset paper-code); "
             "--preset corrected, massive (or any preset made for the experiment) starts from the "
             "report's experiment instead. The summary goes to stdout.",
    .opts = reduced_opts,
    .nopts = sizeof reduced_opts / sizeof reduced_opts[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(req),
    .size = sizeof(run_opts),
    .run = lp_cli_cmd_reduced,
};

const lp_command lp_cmd_multibody = {
    .name = "multibody",
    .summary = "run the multibody chain (Open Dynamics Engine) on a scenario",
    .synopsis =
        "[--scenario FILE] [--set SECTION.KEY=VALUE]... [--out FILE.csv] [--json FILE.json] "
        "[--nodes FILE.csv]",
    .about = "Without --scenario the report's experiment. The [multibody] keys set the chain "
             "(lp keys); the default run takes about 10 s on one core.",
    .opts = multibody_opts,
    .nopts = sizeof multibody_opts / sizeof multibody_opts[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(req),
    .size = sizeof(run_opts),
    .run = lp_cli_cmd_multibody,
};

/* ---------- lp compare ---------- */

#undef AT
#define AT(field) LP_OPT_AT(compare_opts, field)

static const lp_opt compare_options[] = {
    {.name = "--json",
     .kind = LP_OPT_TEXT,
     .value = "FILE.json",
     .help = "write the report as JSON",
     .at = AT(json)},
    {.name = "--plot",
     .kind = LP_OPT_TEXT,
     .value = "FILE.png",
     .help = "draw both runs and their differences over time",
     .at = AT(plot)},
    {.name = "--tol",
     .kind = LP_OPT_CALL,
     .value = "CHANNEL=VALUE",
     .help = "a tolerance that fails the comparison (exit 1) when exceeded; channels heavy_y, "
             "light_position, theta, free_length, wrap_angle, tension_heavy, in their SI units",
     .fallback = "defaults that only date the divergence",
     .at = AT(tol),
     .call = add_tol},
};

static void compare_init(void *o) { lp_tolerances_default(&((compare_opts *)o)->tol); }

const lp_command lp_cmd_compare = {
    .name = "compare",
    .summary = "the divergence between two trajectory files",
    .synopsis = "A.csv B.csv [--json FILE.json] [--plot FILE.png] [--tol CHANNEL=VALUE]...",
    .about = "Both files go onto one uniform grid over their common time span (linear "
             "interpolation). Per channel: the RMS and largest difference (B - A) and when, the "
             "difference at the end and the divergence time (the first time the difference "
             "exceeds the tolerance); the light bob's path distance; each file's events.",
    .opts = compare_options,
    .nopts = sizeof compare_options / sizeof compare_options[0],
    .min_positional = 2,
    .max_positional = 2,
    .positional_at = AT(files),
    .npositional_at = AT(nfiles),
    .positional_help = "two trajectory files",
    .size = sizeof(compare_opts),
    .init = compare_init,
    .run = lp_cli_cmd_compare,
};

/* ---------- lp validate ---------- */

#undef AT
#define AT(field) LP_OPT_AT(validate_opts, field)

static const lp_opt validate_options[] = {
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "where reduced.csv, multibody.csv, report.json, validation.png, validation.gif and "
             "validation_frame.png go",
     .fallback = "results/validation",
     .at = AT(out_dir)},
    {.name = "--reference",
     .kind = LP_OPT_TEXT,
     .value = "FILE.csv",
     .help = "compare the reduced model with this trajectory (a tracked experiment, another "
             "model) instead of running the chain",
     .at = AT(reference)},
    {.name = "--ablate",
     .kind = LP_OPT_FLAG,
     .help = "also flip each assumption switch of the reduced model alone against the same "
             "reference",
     .at = AT(ablate)},
    {.name = "--ablation-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "where --ablate writes ablation.md and ablation.csv",
     .fallback = "results/ablation",
     .at = AT(ablation_dir)},
    {.name = "--tol",
     .kind = LP_OPT_CALL,
     .value = "CHANNEL=VALUE",
     .help = "a tolerance the models must meet (exit 1 when exceeded); see lp compare --help",
     .fallback = "defaults that only date the divergence",
     .at = AT(tol),
     .call = add_tol},
};

static void validate_init(void *opts) {
  validate_opts *o = opts;
  o->out_dir = "results/validation";
  o->ablation_dir = "results/ablation";
  lp_tolerances_default(&o->tol);
}

const lp_command lp_cmd_validate = {
    .name = "validate",
    .summary = "the reduced model against the multibody chain: divergence report, plot, animation",
    .synopsis = "[--scenario FILE] [--set SECTION.KEY=VALUE]... [--out-dir DIR] "
                "[--reference FILE.csv] [--ablate [--ablation-dir DIR]] [--tol CHANNEL=VALUE]...",
    .about = "Runs both models on one scenario (the report's experiment by default, the reduced "
             "model with its corrected preset), prints both summaries and the divergence report "
             "(lp compare), and writes the trajectories, report.json, validation.png and the "
             "animation. --ablate says which assumption of the reduced model costs the most.",
    .opts = validate_options,
    .nopts = sizeof validate_options / sizeof validate_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(req),
    .size = sizeof(validate_opts),
    .init = validate_init,
    .run = lp_cli_cmd_validate,
};

/* ---------- lp paper ---------- */

#undef AT
#define AT(field) LP_OPT_AT(paper_opts, field)

static const lp_opt paper_options[] = {
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "where paper_table.md, paper_table.csv and paper_fig25.png go",
     .fallback = "results/paper",
     .at = AT(out_dir)},
    {.name = "--table",
     .kind = LP_OPT_TEXT,
     .value = "FILE.csv",
     .help = "the report's table (mass_ratio, experiment_mean, experiment_uncertainty, "
             "published_simulation, published_time_span)",
     .fallback = "the installed reference/paper_table.csv",
     .at = AT(table)},
    {.name = "--no-multibody",
     .kind = LP_OPT_FLAG,
     .help = "leave out the chain's column (the four chain runs take about 40 s)",
     .at = AT(no_multibody)},
};

static void paper_init(void *o) { ((paper_opts *)o)->out_dir = "results/paper"; }

const lp_command lp_cmd_paper = {
    .name = "paper",
    .summary = "the report's table reproduced side by side, with its Fig. 25",
    .synopsis = "[--out-dir DIR] [--no-multibody] [--table FILE.csv] [--scenario FILE] "
                "[--set SECTION.KEY=VALUE]...",
    .about = "paper-code runs on the published script's setup, where it must reproduce the "
             "published simulation column; paper, corrected and the chain run on the text's "
             "experiment (or the scenario given). Drops at the report's time spans and at each "
             "model's arrest.",
    .opts = paper_options,
    .nopts = sizeof paper_options / sizeof paper_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(req),
    .size = sizeof(paper_opts),
    .init = paper_init,
    .run = lp_cli_cmd_paper,
};

/* ---------- lp sweep ---------- */

#undef AT
#define AT(field) LP_OPT_AT(sweep_opts, field)

#define JOB(field) LP_OPT_AT(sweep_opts, job.field)

static int parse_shard(void *opts, const char *v, lp_error *err) {
  lp_cli_sweep_job *o = &((sweep_opts *)opts)->job;
  char *end;
  o->shard_k = strtol(v, &end, 10);
  if (*end != '/' || (o->shard_n = strtol(end + 1, &end, 10), *end) || o->shard_n < 1 ||
      o->shard_k < 1 || o->shard_k > o->shard_n)
    return lp_fail(err, LP_BAD_INPUT, "--shard '%s': expected K/N with 1 <= K <= N", v);
  return LP_OK;
}

static int parse_also(void *opts, const char *v, lp_error *err) {
  return lp_sweep_add_also(&((sweep_opts *)opts)->job.sw, v, err);
}

static const lp_opt sweep_options[] = {
    {.name = "--vary",
     .kind = LP_OPT_LIST,
     .value = "KEY=START:STOP:COUNT[:log]|KEY=V1,V2,...",
     .help = "an axis of the grid, the last varying fastest; any numeric key, or "
             "bobs.mass_ratio (M = ratio m) and string.mass_ratio (string mass = ratio m)",
     .at = JOB(vary),
     .max = LP_SWEEP_MAX_AXES,
     .count_at = JOB(nvary)},
    {.name = "--out",
     .kind = LP_OPT_TEXT,
     .value = "FILE.csv",
     .help = "the sweep's rows (required); FILE.journal and FILE.partial while it runs",
     .at = JOB(out)},
    {.name = "--model",
     .kind = LP_OPT_CHOICE,
     .help = "which models run at every point",
     .fallback = "reduced",
     .at = AT(model),
     .choices = lp_cli_model_sets},
    {.name = "--also-preset",
     .kind = LP_OPT_CALL,
     .value = "PRESET[,PRESET]",
     .help = "run the reduced model again at every point with this preset, in columns "
             "prefixed PRESET_, each with its divergence from the same chain run; a --set of a "
             "key that belongs to one preset (reduced.links, reduced.links_atol: links) goes "
             "to that preset's runs only",
     .call = parse_also},
    {.name = "--threads",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "threads",
     .fallback = "all cores",
     .at = JOB(threads),
     .lo = 1,
     .hi = 1024},
    {.name = "--shard",
     .kind = LP_OPT_CALL,
     .value = "K/N",
     .help = "run only points K-1, K-1+N, K-1+2N, ... (join the shards with lp sweep merge)",
     .fallback = "1/1",
     .call = parse_shard},
    {.name = "--resume",
     .kind = LP_OPT_FLAG,
     .help = "run only the points the journal and partial output (or a finished FILE) lack",
     .at = JOB(resume)},
    {.name = "--tol",
     .kind = LP_OPT_CALL,
     .value = "CHANNEL=VALUE",
     .help = "the divergence tolerances of --model both (see lp compare --help)",
     .at = JOB(sw.tol),
     .call = add_tol},
    {.name = "--uncertain",
     .kind = LP_OPT_CALL,
     .value = "KEY=SIGMA[:normal|uniform]",
     .help = "a key drawn for each of --samples samples at every grid point (Monte Carlo)",
     .at = JOB(sw),
     .call = add_random},
    {.name = "--samples",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "samples per grid point with --uncertain",
     .fallback = "1",
     .at = AT(samples),
     .lo = 1,
     .hi = 1e8},
    {.name = "--seed",
     .kind = LP_OPT_COUNT,
     .value = "S",
     .help = "the draws' seed: a sample's draws depend on the seed and its index alone",
     .fallback = "0",
     .at = AT(seed),
     .lo = 0,
     .hi = 4294967295.0},
    {.name = "--quiet", .kind = LP_OPT_FLAG, .help = "no progress line", .at = JOB(quiet)},
};

static void sweep_init(void *opts) {
  sweep_opts *o = opts;
  o->job.shard_k = o->job.shard_n = 1;
  lp_tolerances_default(&o->job.sw.tol);
}

const lp_command lp_cmd_sweep = {
    .name = "sweep",
    .summary = "a parameter grid of either model or both, in parallel, shardable and resumable",
    .synopsis = "--vary KEY=SPEC [--vary ...] --out FILE.csv [--model reduced|multibody|both] "
                "[--also-preset PRESET] [--threads N] [--shard K/N] [--resume] [--scenario FILE] "
                "[--preset PRESET] [--set SECTION.KEY=VALUE]...",
    .about = "One row per point: the varied values, then per model its status, final drop, "
             "arrest time and drop, largest wrap, shortest free length and message, and with "
             "--model both their divergence. A point that fails is a row with its status; it "
             "never stops the sweep. The file is the same byte for byte whatever the thread "
             "count, shard split or resume.",
    .opts = sweep_options,
    .nopts = sizeof sweep_options / sizeof sweep_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = JOB(req),
    .size = sizeof(sweep_opts),
    .init = sweep_init,
    .run = lp_cli_cmd_sweep,
};

static const lp_opt merge_options[] = {
    {.name = "--out",
     .kind = LP_OPT_TEXT,
     .value = "FILE.csv",
     .help = "the whole sweep (required); nothing is written unless every point is there",
     .at = LP_OPT_AT(merge_opts, out)},
};

const lp_command lp_cmd_sweep_merge = {
    .name = "sweep merge",
    .summary = "join a sweep's shards into one file, in point order",
    .synopsis = "--out FILE.csv SHARD.csv...",
    .about = "Reads the shards row by row; exits 2 naming the missing points when they do not "
             "hold every point of the sweep, and then writes nothing.",
    .opts = merge_options,
    .nopts = 1,
    .min_positional = 1,
    .max_positional = MAX_SHARDS,
    .positional_at = LP_OPT_AT(merge_opts, shards),
    .npositional_at = LP_OPT_AT(merge_opts, nshards),
    .positional_help = "the shard files (at most 1024)",
    .size = sizeof(merge_opts),
    .run = lp_cli_cmd_sweep_merge,
};

/* ---------- lp study ---------- */

#undef AT
#define AT(field) LP_OPT_AT(study_opts, field)

static const lp_opt study_options[] = {
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "where the study writes",
     .fallback = "results/sweeps/mass_ratio or results/sweeps/massive_string",
     .at = AT(out_dir)},
    {.name = "--threads",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "the sweeps' threads",
     .fallback = "all cores",
     .at = AT(threads),
     .lo = 1,
     .hi = 1024},
    {.name = "--resume",
     .kind = LP_OPT_FLAG,
     .help = "go on with interrupted sweeps (or rewrite the figures from finished ones)",
     .at = AT(resume)},
    {.name = "--quiet", .kind = LP_OPT_FLAG, .help = "no progress line", .at = AT(quiet)},
};

const lp_command lp_cmd_study = {
    .name = "study",
    .summary = "the sweep studies of results/sweeps: mass-ratio, massive-string",
    .synopsis = "mass-ratio|massive-string [--out-dir DIR] [--threads N] [--resume] "
                "[--set SECTION.KEY=VALUE]...",
    .about = "mass-ratio: the drop against M/m from 4 to 40, both models on the report's "
             "experiment, with its four measured points (about 4 minutes on 2 cores). "
             "massive-string: string mass from 0.01 m to 10 m (log) against M/m, the chain and "
             "the reduced presets (about 20 minutes on 2 cores). lp study experiment is its "
             "own command (lp study experiment --help).",
    .opts = study_options,
    .nopts = sizeof study_options / sizeof study_options[0],
    .flags = LP_CMD_SETS,
    .request_at = AT(req),
    .min_positional = 1,
    .max_positional = 1,
    .positional_at = AT(names),
    .npositional_at = AT(nnames),
    .positional_help = "one study: mass-ratio or massive-string",
    .size = sizeof(study_opts),
    .run = lp_cli_cmd_study,
};

/* ---------- lp study experiment ---------- */

#undef AT
#define AT(field) LP_OPT_AT(experiment_opts, field)

static const lp_opt study_experiment_options[] = {
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "where hypotheses.md, hypotheses.csv, experiment_rows.png, sensitivities.md and "
             "fits/ go",
     .fallback = "results/experiment",
     .at = AT(out_dir)},
    {.name = "--data",
     .kind = LP_OPT_TEXT,
     .value = "FILE.csv",
     .help = "the drop table fitted",
     .fallback = "the installed reference/paper_table.csv",
     .at = AT(data_path)},
    {.name = "--models",
     .kind = LP_OPT_CHOICE,
     .help = "which models' hypotheses are fitted",
     .fallback = "both",
     .at = AT(models),
     .choices = lp_cli_model_sets},
    {.name = "--segments",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "the chain's segments in its fits (multibody.segments)",
     .fallback = "150",
     .at = AT(segments),
     .lo = 2,
     .hi = 100000},
};

static void study_experiment_init(void *opts) {
  experiment_opts *o = opts;
  o->out_dir = "results/experiment";
  o->models = 2;
  o->segments = 150;
}

const lp_command lp_cmd_study_experiment = {
    .name = "study experiment",
    .summary = "every hypothesis fitted to the report's 24 trials, in both models",
    .synopsis = "[--out-dir DIR] [--data FILE.csv] [--models reduced|multibody|both] "
                "[--segments N]",
    .about = "Each hypothesis (air drag, an elastic string, a bent release, the wound string's "
             "thickness, the string's own mass, the free length, the reading of the measurement; "
             "alone and in pairs) is fitted by weighted least squares in each model that has it. "
             "The chain's fits take about half an hour on 2 cores.",
    .opts = study_experiment_options,
    .nopts = sizeof study_experiment_options / sizeof study_experiment_options[0],
    .size = sizeof(experiment_opts),
    .init = study_experiment_init,
    .run = lp_cli_cmd_study_experiment,
};

/* ---------- lp fit ---------- */

#undef AT
#define AT(field) LP_OPT_AT(fit_opts, field)

static const char *const readings[] = {"drop", "depth", NULL};

static const char *const jacobians[] = {"sensitivities", "differences", NULL};

static const lp_opt fit_options[] = {
    {.name = "--data",
     .kind = LP_OPT_LIST,
     .value = "FILE",
     .help = "measured data (required): a trajectory CSV, a Tracker export or a drop table, told "
             "apart by their content",
     .at = AT(rq.files),
     .max = LP_DATA_MAX_FILES,
     .count_at = AT(rq.nfiles)},
    {.name = "--free",
     .kind = LP_OPT_LIST,
     .value = "SECTION.KEY=LO:HI",
     .help = "a scenario key fitted within its bounds (required; data.t0: the release time in "
             "the data's clock)",
     .at = AT(rq.free),
     .max = LP_FIT_MAX_PARAMS,
     .count_at = AT(rq.nfree)},
    {.name = "--model",
     .kind = LP_OPT_CHOICE,
     .help = "the model fitted",
     .fallback = "reduced",
     .at = AT(model),
     .choices = lp_cli_model_names},
    {.name = "--track",
     .kind = LP_OPT_CALL,
     .value = "NAME=heavy|light",
     .help = "which bob a Tracker track is (a name with heavy or light in it needs none)",
     .at = AT(rq.data),
     .call = add_track},
    {.name = "--reading",
     .kind = LP_OPT_CHOICE,
     .help = "what a drop table's values are: the drop, or the depth below the rod axis",
     .fallback = "drop",
     .at = AT(reading),
     .choices = readings},
    {.name = "--sigma",
     .kind = LP_OPT_REAL,
     .value = "S",
     .help = "every value's standard uncertainty, in the data's units, where the data give none",
     .fallback = "the data's own, else the residuals' rms",
     .at = AT(rq.data.sigma),
     .lo = 0,
     .hi = INFINITY,
     .open_lo = 1},
    {.name = "--starts",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "starting points (the scenario's values, then a Halton set over the box)",
     .fallback = "6 for the reduced model, 1 for the chain",
     .at = AT(starts),
     .lo = 1,
     .hi = LP_FIT_MAX_STARTS},
    {.name = "--threads",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "threads for the model runs",
     .fallback = "all cores",
     .at = AT(threads),
     .lo = 1,
     .hi = 1024},
    {.name = "--jacobian",
     .kind = LP_OPT_CHOICE,
     .help = "the reduced model's Jacobian: CVODES forward sensitivities or central differences",
     .fallback = "sensitivities (the chain: differences)",
     .at = AT(jacobian),
     .choices = jacobians},
    {.name = "--fd-step",
     .kind = LP_OPT_REAL,
     .value = "F",
     .help = "the differences' step, a fraction of each parameter's range",
     .fallback = "0.01 for the chain, 1e-4 for the reduced model",
     .at = AT(rq.fd_step),
     .lo = 0,
     .hi = 0.5,
     .open_lo = 1,
     .open_hi = 1},
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "write fit.json and fit.png (the data against the fitted model) there",
     .at = AT(out_dir)},
    {.name = "--json",
     .kind = LP_OPT_TEXT,
     .value = "FILE.json",
     .help = "write the fit's report as JSON",
     .at = AT(json)},
    {.name = "--quiet", .kind = LP_OPT_FLAG, .help = "no progress on stderr", .at = AT(quiet)},
};

static void fit_init(void *opts) { ((fit_opts *)opts)->rq.data.reading = LP_MEASURE_DROP; }

const lp_command lp_cmd_fit = {
    .name = "fit",
    .summary = "fit scenario keys to measured data by weighted least squares, in either model",
    .synopsis = "--data FILE [--data FILE]... --free SECTION.KEY=LO:HI [--free ...] "
                "[--model reduced|multibody] [--track NAME=heavy|light]... [options]",
    .about = "GSL's Levenberg-Marquardt from several starts, each parameter kept in its bounds. "
             "Prints each value with its standard error, the correlations, chi2, dof and the "
             "p-value, and the largest residual; --json and --out-dir write every residual.",
    .opts = fit_options,
    .nopts = sizeof fit_options / sizeof fit_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(rq.scenario),
    .size = sizeof(fit_opts),
    .init = fit_init,
    .run = lp_cli_cmd_fit,
};

/* ---------- lp sensitivity ---------- */

#undef AT
#define AT(field) LP_OPT_AT(sensitivity_opts, field)

static const lp_opt sensitivity_options[] = {
    {.name = "--model",
     .kind = LP_OPT_CHOICE,
     .help = "the model",
     .fallback = "reduced",
     .at = AT(model),
     .choices = lp_cli_model_names},
    {.name = "--keys",
     .kind = LP_OPT_TEXT,
     .value = "SECTION.KEY,...",
     .help = "the keys to differentiate by",
     .fallback = "every physical key the model reads",
     .at = AT(keys)},
    {.name = "--check",
     .kind = LP_OPT_FLAG,
     .help = "central differences beside the reduced model's CVODES sensitivities",
     .at = AT(check)},
    {.name = "--step",
     .kind = LP_OPT_REAL,
     .value = "REL",
     .help = "the differences' step, relative to each key's value",
     .fallback = "1e-4 (reduced), 0.01 (chain)",
     .at = AT(step),
     .lo = 0,
     .hi = 0.5,
     .open_lo = 1,
     .open_hi = 1},
    {.name = "--threads",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "threads for the differences' runs",
     .fallback = "all cores",
     .at = AT(threads),
     .lo = 1,
     .hi = 1024},
    {.name = "--json",
     .kind = LP_OPT_TEXT,
     .value = "FILE.json",
     .help = "write the derivatives as JSON",
     .at = AT(json)},
};

const lp_command lp_cmd_sensitivity = {
    .name = "sensitivity",
    .summary = "d(drop at arrest)/d(key) and the elasticities, for any set of keys",
    .synopsis = "[--model reduced|multibody] [--keys SECTION.KEY,...] [--check] [--step REL] "
                "[--threads N] [--json FILE.json] [--scenario FILE] [--set ...]",
    .about = "From CVODES' forward sensitivities for the reduced model (exact through its "
             "events), from central differences, every run in parallel, for the chain. A "
             "derivative of 0 says the model does not read the key.",
    .opts = sensitivity_options,
    .nopts = sizeof sensitivity_options / sizeof sensitivity_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(req),
    .size = sizeof(sensitivity_opts),
    .run = lp_cli_cmd_sensitivity,
};

/* ---------- lp uncertainty ---------- */

#undef AT
#define AT(field) LP_OPT_AT(uncertainty_opts, field)

static const lp_opt uncertainty_options[] = {
    {.name = "--uncertain",
     .kind = LP_OPT_CALL,
     .value = "SECTION.KEY=SIGMA[:normal|uniform]",
     .help = "a key's standard uncertainty, in its unit, and its distribution (required; uniform "
             "has the same standard deviation)",
     .at = AT(sw),
     .call = add_random},
    {.name = "--samples",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "Monte Carlo samples",
     .fallback = "1000 for the reduced model, 40 for the chain",
     .at = AT(rq.samples),
     .lo = 2,
     .hi = 1e7},
    {.name = "--seed",
     .kind = LP_OPT_COUNT,
     .value = "S",
     .help = "the draws' seed: the same seed gives the same numbers whatever the thread count",
     .fallback = "1",
     .at = AT(seed),
     .lo = 0,
     .hi = 4294967295.0},
    {.name = "--model",
     .kind = LP_OPT_CHOICE,
     .help = "the model",
     .fallback = "reduced",
     .at = AT(model),
     .choices = lp_cli_model_names},
    {.name = "--threads",
     .kind = LP_OPT_COUNT,
     .value = "N",
     .help = "threads",
     .fallback = "all cores",
     .at = AT(threads),
     .lo = 1,
     .hi = 1024},
    {.name = "--data",
     .kind = LP_OPT_LIST,
     .value = "FILE",
     .help = "measured heavy-bob data drawn against the band in uncertainty.png",
     .at = AT(rq.files),
     .max = LP_DATA_MAX_FILES,
     .count_at = AT(rq.nfiles)},
    {.name = "--track",
     .kind = LP_OPT_CALL,
     .value = "NAME=heavy|light",
     .help = "which bob a Tracker track is",
     .at = AT(rq.data),
     .call = add_track},
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "write uncertainty.json, uncertainty.png and samples.csv there",
     .at = AT(out_dir)},
    {.name = "--json",
     .kind = LP_OPT_TEXT,
     .value = "FILE.json",
     .help = "write the report as JSON",
     .at = AT(json)},
    {.name = "--quiet", .kind = LP_OPT_FLAG, .help = "no progress line", .at = AT(quiet)},
};

static void uncertainty_init(void *opts) {
  uncertainty_opts *o = opts;
  o->seed = 1;
  o->rq.data.reading = LP_MEASURE_DROP;
}

const lp_command lp_cmd_uncertainty = {
    .name = "uncertainty",
    .summary = "Monte Carlo propagation of input uncertainties to the drop at arrest",
    .synopsis = "--uncertain SECTION.KEY=SIGMA[:normal|uniform]... [--samples N] [--seed S] "
                "[--model reduced|multibody] [--data FILE]... [--out-dir DIR] [--json FILE.json]",
    .about = "Each sample's draws depend only on the seed and its index, so any thread count "
             "gives the same numbers (lp sweep --uncertain runs the same samples as a sweep). "
             "For the reduced model the linear propagation from CVODES' sensitivities is "
             "printed beside the Monte Carlo.",
    .opts = uncertainty_options,
    .nopts = sizeof uncertainty_options / sizeof uncertainty_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(rq.scenario),
    .size = sizeof(uncertainty_opts),
    .init = uncertainty_init,
    .run = lp_cli_cmd_uncertainty,
};

/* ---------- lp animate ---------- */

#undef AT
#define AT(field) LP_OPT_AT(animate_opts, field)

/* The node file belongs to the trajectory named before it (the first one
 * when none is). */
static int add_nodes(void *opts, const char *v, lp_error *err) {
  animate_opts *o = opts;
  int k = o->nfiles ? o->nfiles - 1 : 0;
  if (o->nodes[k])
    return lp_fail(err, LP_BAD_INPUT, "--nodes %s: trajectory %d already has --nodes %s", v, k + 1,
                   o->nodes[k]);
  o->nodes[k] = v;
  return LP_OK;
}

static int parse_size(void *opts, const char *v, lp_error *err) {
  animate_opts *o = opts;
  char tail;
  if (sscanf(v, "%dx%d%c", &o->width, &o->height, &tail) != 2)
    return lp_fail(err, LP_BAD_INPUT, "--size '%s': expected WIDTHxHEIGHT in pixels", v);
  return LP_OK;
}

static const lp_opt animate_options[] = {
    {.name = "--out",
     .kind = LP_OPT_TEXT,
     .value = "FILE.gif",
     .help = "the GIF (required)",
     .at = AT(out)},
    {.name = "--nodes",
     .kind = LP_OPT_CALL,
     .value = "FILE.csv",
     .help = "the chain's node positions (lp multibody --nodes) for the trajectory named before "
             "it",
     .call = add_nodes},
    {.name = "--label",
     .kind = LP_OPT_LIST,
     .value = "NAME",
     .help = "the legend's name of each trajectory, in order",
     .fallback = "reduced or chain, from the file's columns",
     .at = AT(labels),
     .max = LP_ANIM_MAX_RUNS,
     .count_at = AT(nlabels)},
    {.name = "--fps",
     .kind = LP_OPT_REAL,
     .value = "F",
     .help = "frames per second of the GIF",
     .fallback = "25",
     .unit = "1/s",
     .at = AT(fps),
     .lo = 1,
     .hi = 50},
    {.name = "--slow",
     .kind = LP_OPT_REAL,
     .value = "S",
     .help = "slow motion: GIF seconds per simulated second",
     .fallback = "10",
     .at = AT(slow),
     .lo = 0,
     .hi = 1e4,
     .open_lo = 1},
    {.name = "--size",
     .kind = LP_OPT_CALL,
     .value = "WxH",
     .help = "the frame size in pixels",
     .fallback = "520x520",
     .call = parse_size},
    {.name = "--t-start",
     .kind = LP_OPT_REAL,
     .value = "T",
     .help = "the first frame's time",
     .fallback = "the trajectories' start",
     .unit = "s",
     .at = AT(t_start),
     .lo = -INFINITY,
     .hi = INFINITY},
    {.name = "--t-end",
     .kind = LP_OPT_REAL,
     .value = "T",
     .help = "the last frame's time",
     .fallback = "the trajectories' end",
     .unit = "s",
     .at = AT(t_end),
     .lo = -INFINITY,
     .hi = INFINITY},
    {.name = "--still",
     .kind = LP_OPT_TEXT,
     .value = "FILE.png",
     .help = "also write one frame as a PNG",
     .at = AT(still)},
    {.name = "--still-time",
     .kind = LP_OPT_REAL,
     .value = "T",
     .help = "the still's time",
     .fallback = "the last frame",
     .unit = "s",
     .at = AT(still_time),
     .lo = -INFINITY,
     .hi = INFINITY},
};

static void animate_init(void *opts) {
  animate_opts *o = opts;
  o->fps = o->slow = o->t_start = o->t_end = o->still_time = NAN;
}

const lp_command lp_cmd_animate = {
    .name = "animate",
    .summary = "one trajectory or two overlaid as an animated GIF",
    .synopsis = "TRAJ.csv [TRAJ2.csv] [--nodes FILE.csv]... --out FILE.gif [--fps F] [--slow S] "
                "[--size WxH] [--t-start T] [--t-end T] [--still FILE.png [--still-time T]] "
                "[--label NAME]... [--scenario FILE] [--set ...]",
    .about = "The rod to scale with an inset of the wound turns, the string (the chain's nodes "
             "where given, else straight from the rod), both bobs, the light bob's trace and the "
             "time. The files do not say which rod and string they ran with: the scenario "
             "options give them.",
    .opts = animate_options,
    .nopts = sizeof animate_options / sizeof animate_options[0],
    .flags = LP_CMD_SCENARIO,
    .request_at = AT(req),
    .min_positional = 1,
    .max_positional = LP_ANIM_MAX_RUNS,
    .positional_at = AT(files),
    .npositional_at = AT(nfiles),
    .positional_help = "one or two trajectory files",
    .size = sizeof(animate_opts),
    .init = animate_init,
    .run = lp_cli_cmd_animate,
};

/* ---------- lp bench ---------- */

#undef AT
#define AT(field) LP_OPT_AT(bench_opts, field)

static const lp_opt bench_options[] = {
    {.name = "--out-dir",
     .kind = LP_OPT_TEXT,
     .value = "DIR",
     .help = "where BENCHMARK.md goes",
     .fallback = "results/bench",
     .at = AT(out_dir)},
    {.name = "--quick",
     .kind = LP_OPT_FLAG,
     .help = "fewer runs and repeats (a smoke test; the figures are noisy)",
     .at = AT(quick)},
    {.name = "--quiet", .kind = LP_OPT_FLAG, .help = "no progress line", .at = AT(quiet)},
};

static void bench_init(void *o) { ((bench_opts *)o)->out_dir = "results/bench"; }

const lp_command lp_cmd_bench = {
    .name = "bench",
    .summary = "timing runs, written to results/bench/ (not part of the tests)",
    .synopsis = "[reduced|multibody|sweep|fit] [--out-dir DIR] [--quick]",
    .about = "reduced: the reduced model per run with each method, against SciPy and Octave "
             "when installed (scripts/setup.sh bench); multibody: the chain per step against N "
             "and the default run; sweep: throughput on 1 and 2 threads and peak memory; fit: "
             "fits, Jacobians and Monte Carlo. Ratios are taken within one invocation.",
    .opts = bench_options,
    .nopts = sizeof bench_options / sizeof bench_options[0],
    .max_positional = 1,
    .positional_at = AT(names),
    .npositional_at = AT(nnames),
    .positional_help = "one benchmark: reduced (the default), multibody, sweep or fit",
    .size = sizeof(bench_opts),
    .init = bench_init,
    .run = lp_cli_cmd_bench,
};

const lp_command lp_cmd_keys = {
    .name = "keys",
    .summary = "every scenario key, its default and unit",
    .synopsis = "",
    .about = "The defaults are the published script's setup; scenarios/experiment.ini and the "
             "presets made for the experiment change the rod, the release and the preset.",
    .run = lp_cli_cmd_keys,
};
