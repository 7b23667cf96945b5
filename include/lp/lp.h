/* SPDX-License-Identifier: GPL-3.0-or-later */
/* liblp: the looping-pendulum harness as a library. The same code as the
 * `lp` command: build a scenario from a file and --set strings, run the
 * reduced model or the multibody chain into a trajectory and a summary,
 * compare two trajectories, run a parameter sweep.
 *
 * Conventions (the CLI's, see README.md):
 * - SI units; the trajectory columns are docs/design.md's (t, heavy_y, heavy_vy,
 *   light_x, light_y, theta, theta_dot, free_length, wrap_angle,
 *   tension_heavy, then the model's extras).
 * - Every call that can fail takes an lp_status (may be NULL) and returns
 *   its code (or NULL): the CLI's exit codes, with the CLI's message.
 * - Objects are opaque and freed by their own _free function; strings the
 *   library returns as `char *` are freed with lp_free.
 * - Calls on different objects may run on different threads at once (the
 *   Python package does); one object is not to be used by two threads at the
 *   same time.
 *
 * Build against the installed library with
 *   cc prog.c $(pkg-config --cflags --libs looping-pendulum)
 * or, in CMake, find_package(looping-pendulum) and looping-pendulum::lp. */
#ifndef LP_LP_H
#define LP_LP_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The library's exported names: liblp is built with hidden visibility, so
 * only what this header declares with LP_API is visible to a program. */
#if defined(LP_BUILDING_LIBRARY) && defined(__GNUC__)
#define LP_API __attribute__((visibility("default")))
#else
#define LP_API
#endif

#define LP_VERSION_MAJOR 1
#define LP_VERSION_MINOR 0
#define LP_VERSION_PATCH 0

/* "1.0.0": the version of the library that is loaded. */
LP_API const char *lp_version(void);

/* Status codes: the CLI's exit codes. */
enum {
  LP_STATUS_OK = 0,
  LP_STATUS_EXCEEDED = 1,  /* a comparison exceeded a tolerance that was set */
  LP_STATUS_BAD_INPUT = 2, /* unknown key, invalid value, unreadable file */
  LP_STATUS_SIM_FAILED = 3 /* solver error, blow-up, string fully wound (paper presets) */
};

typedef struct lp_status {
  int code;
  char message[1024]; /* what the CLI prints after "lp: error: ", "" when code is 0 */
} lp_status;

/* The folder of the shipped data (scenarios/, reference/paper_table.csv,
 * examples/ with the worked example's Tracker export, bench/): beside the
 * installed library (share/looping-pendulum), or $LP_DATA_DIR. */
LP_API int lp_data_folder(char *buf, size_t n, lp_status *st);

/* Frees a string returned by the library. */
LP_API void lp_free(void *p);

/* ---------- scenarios ---------- */

/* A finished, checked scenario for one model. */
typedef struct lp_config lp_config;

/* Builds the scenario as `lp MODEL [--scenario FILE] [--preset P] --set s...`
 * would: the built-in base (the published script, or the report's experiment
 * for the multibody model and the corrected preset) unless a file is given,
 * then the file, the preset, and each "section.key=value" in order.
 * model: "reduced", "multibody", or "both" (a sweep of both models; they
 * share the multibody model's base). scenario_file and preset may be NULL.
 * A rejected value is LP_STATUS_BAD_INPUT with the CLI's message, which names
 * the file and line, or the --set argument's position on that command line. */
LP_API lp_config *lp_config_build(const char *model, const char *scenario_file, const char *preset,
                                  const char *const *sets, size_t nsets, lp_status *st);
LP_API void lp_config_free(lp_config *cfg);
/* Where the scenario came from, as the summary's "scenario" line says it. */
LP_API const char *lp_config_description(const lp_config *cfg);
/* A key's value ("section.key") as INI text, into buf. */
LP_API int lp_config_get(const lp_config *cfg, const char *key, char *buf, size_t n, lp_status *st);

/* Every scenario key as a JSON array of objects {"key", "section", "name",
 * "type", "default", "choices", "doc"} (the defaults of `lp keys`). */
LP_API char *lp_keys_json(void);

/* ---------- tables (trajectories, node positions) ---------- */

typedef struct lp_table lp_table;

LP_API size_t lp_table_rows(const lp_table *t);
LP_API size_t lp_table_columns(const lp_table *t);
LP_API const char *lp_table_column_name(const lp_table *t, size_t col);
/* Column index by name, or -1. */
LP_API long lp_table_column_index(const lp_table *t, const char *name);
/* rows x columns doubles, row-major; valid until the table is freed. */
LP_API const double *lp_table_data(const lp_table *t);
/* Reads a trajectory CSV with lp compare's checks (required columns,
 * numbers, increasing t). */
LP_API lp_table *lp_table_load(const char *path, lp_status *st);
/* Reads any numeric CSV whose first column is an increasing t (the chain's
 * node positions, `lp multibody --nodes`). */
LP_API lp_table *lp_table_load_nodes(const char *path, lp_status *st);
/* Writes the table as `lp reduced --out` does (the same bytes): a temporary
 * file renamed into place, so a failure leaves nothing at path. */
LP_API int lp_table_save(const lp_table *t, const char *path, lp_status *st);
LP_API void lp_table_free(lp_table *t);

/* ---------- runs ---------- */

enum {
  LP_RUN_TRAJECTORY = 1, /* keep the trajectory (otherwise the summary only) */
  LP_RUN_NODES = 2       /* multibody: keep the chain's node positions per output row */
};

typedef struct lp_result lp_result;

/* Runs the config's model (model "both" runs the reduced one). Returns NULL
 * only when nothing ran (out of memory). When the simulation fails
 * (LP_STATUS_SIM_FAILED, or LP_STATUS_BAD_INPUT for a scenario the chain
 * cannot represent) the result still holds the summary, which says what
 * happened and when, and the rows up to the failure. */
LP_API lp_result *lp_run(const lp_config *cfg, unsigned flags, lp_status *st);
/* NULL unless LP_RUN_TRAJECTORY was given. */
LP_API const lp_table *lp_result_trajectory(const lp_result *r);
/* t, then x_k, y_k of the chain's nodes k = 0 (heavy bob) .. N (light bob);
 * NULL unless LP_RUN_NODES was given to a multibody run. */
LP_API const lp_table *lp_result_nodes(const lp_result *r);
/* The summary as `--json` writes it, and as `lp reduced` prints it. */
LP_API const char *lp_result_summary_json(const lp_result *r);
LP_API const char *lp_result_summary_text(const lp_result *r);
LP_API void lp_result_free(lp_result *r);

/* ---------- compare ---------- */

/* The divergence of b from a, as `lp compare A B --json` writes it (names
 * are the labels in it, NULL for "A" and "B"); tols are "channel=value"
 * strings as --tol takes them. Returns the JSON text (lp_free it), or NULL
 * on bad input. st->code is LP_STATUS_EXCEEDED when a given tolerance is
 * exceeded (the JSON is returned all the same). */
LP_API char *lp_compare_json(const lp_table *a, const lp_table *b, const char *name_a,
                             const char *name_b, const char *const *tols, size_t ntols,
                             lp_status *st);

/* A table built from numbers: ncols named columns, nrows rows, data
 * row-major. NaN is allowed: in measured data for a fit it means "not
 * measured at that time". Free with lp_table_free. */
LP_API lp_table *lp_table_new(const char *const *names, size_t ncols, const double *data,
                              size_t nrows, lp_status *st);

/* ---------- the experiment: fits, sensitivities, uncertainty ---------- */

/* The scenario an experiment command builds, as `lp fit` (sensitivity,
 * uncertainty, animate) would from --scenario, --preset and --set: the
 * report's experiment unless a file is given (or a preset of the published
 * script's). model: "reduced" or "multibody"; NULL: reduced. */
typedef struct lp_scenario_args {
  const char *model;
  const char *scenario_file, *preset; /* may be NULL */
  const char *const *sets;            /* "section.key=value", applied in order */
  size_t nsets;
} lp_scenario_args;

/* lp fit's inputs. Fields left 0 or NULL take lp fit's defaults. */
typedef struct lp_fit_request {
  lp_scenario_args scenario;
  const char *const *data_files; /* trajectory CSVs, Tracker exports, drop tables */
  size_t ndata_files;
  const lp_table *const
      *data_tables; /* columns t, <column>[, <column>_sigma]...; NaN: not measured */
  const char *const *data_table_names; /* how reports name each table (NULL: "table K") */
  size_t ndata_tables;
  const char *const *free; /* "section.key=lo:hi" (data.t0: the release time in the data's clock) */
  size_t nfree;
  const char *const *tracks; /* "NAME=heavy" or "NAME=light" for Tracker tracks */
  size_t ntracks;
  const char *reading;  /* a drop table's values: "drop" (NULL) or "depth" */
  double sigma;         /* > 0: every value's sigma where the data give none */
  int starts;           /* 0: 6 for the reduced model, 1 for the chain */
  int threads;          /* 0: all cores */
  const char *jacobian; /* "sensitivities" (NULL; the chain: differences) or "differences" */
  double fd_step;       /* the differences' step, a fraction of each range; 0: the default */
} lp_fit_request;

typedef struct lp_fit_job lp_fit_job;

/* Fits as `lp fit` does. NULL with st set on bad input (2, naming the file,
 * line and key) or when the fit fails (3). */
LP_API lp_fit_job *lp_fit_job_run(const lp_fit_request *req, lp_status *st);
/* The report `lp fit --json` writes (values, standard errors, correlations,
 * chi2, dof, p, residuals); what `lp fit` prints. */
LP_API const char *lp_fit_job_report(const lp_fit_job *job);
LP_API const char *lp_fit_job_text(const lp_fit_job *job);
/* fit.png: the data against the fitted model, and the residuals. */
LP_API int lp_fit_job_plot(const lp_fit_job *job, const char *path, lp_status *st);
LP_API void lp_fit_job_free(lp_fit_job *job);

/* lp sensitivity's inputs: keys NULL or empty for every physical key. */
typedef struct lp_sensitivity_request {
  lp_scenario_args scenario;
  const char *const *keys; /* "section.key" */
  size_t nkeys;
  int check;   /* central differences beside CVODES' sensitivities */
  double step; /* the differences' relative step; 0: 1e-4 (reduced), 0.01 (chain) */
  int threads; /* 0: all cores */
} lp_sensitivity_request;

typedef struct lp_sensitivity_job lp_sensitivity_job;
LP_API lp_sensitivity_job *lp_sensitivity_job_run(const lp_sensitivity_request *req, lp_status *st);
/* `lp sensitivity --json`'s report, and what it prints. */
LP_API const char *lp_sensitivity_job_report(const lp_sensitivity_job *job);
LP_API const char *lp_sensitivity_job_text(const lp_sensitivity_job *job);
LP_API void lp_sensitivity_job_free(lp_sensitivity_job *job);

/* lp uncertainty's inputs. lp_uncertainty_request_init sets the CLI's
 * defaults (seed 1, the model's sample count). */
typedef struct lp_uncertainty_request {
  lp_scenario_args scenario;
  const char *const *uncertain; /* "section.key=SIGMA[:normal|uniform]" */
  size_t nuncertain;
  size_t samples; /* 0: 1000 for the reduced model, 40 for the chain */
  unsigned long seed;
  const char *const *data_files; /* measured heavy-bob data for the figure */
  size_t ndata_files;
  const char *const *tracks;
  size_t ntracks;
  int threads; /* 0: all cores; the numbers do not depend on it */
} lp_uncertainty_request;

LP_API void lp_uncertainty_request_init(lp_uncertainty_request *req);

typedef struct lp_uncertainty_job lp_uncertainty_job;
/* Runs every sample as `lp uncertainty` does; NULL with st set on bad input,
 * or when fewer than two samples ran (3). */
LP_API lp_uncertainty_job *lp_uncertainty_job_run(const lp_uncertainty_request *req, lp_status *st);
/* `lp uncertainty --json`'s report, and what it prints. */
LP_API const char *lp_uncertainty_job_report(const lp_uncertainty_job *job);
LP_API const char *lp_uncertainty_job_text(const lp_uncertainty_job *job);
/* The samples, one row each: sample, the drawn value of each uncertain key
 * (named as the key), drop (m), arrest_time (s; NaN when not arrested) and
 * status (0 arrested, 1 not arrested, 2 rejected by a scenario rule, 3
 * failed); NaN where a sample did not run. Owned by the job. */
LP_API const lp_table *lp_uncertainty_job_samples(const lp_uncertainty_job *job);
/* heavy_y(t)'s band over the samples: t, p05, median, p95 (m). */
LP_API const lp_table *lp_uncertainty_job_band(const lp_uncertainty_job *job);
/* uncertainty.json, uncertainty.png and samples.csv into dir, as --out-dir writes them. */
LP_API int lp_uncertainty_job_write(const lp_uncertainty_job *job, const char *dir, lp_status *st);
LP_API void lp_uncertainty_job_free(lp_uncertainty_job *job);

/* ---------- animation ---------- */

/* lp animate's inputs; lp_animate_request_init sets the defaults (NaN or 0
 * below). The scenario gives the rod and the string the runs ran with. */
typedef struct lp_animate_request {
  lp_scenario_args scenario;
  const lp_table *const *trajectories; /* one or two */
  const lp_table *const *nodes;        /* per trajectory, the chain's nodes or NULL; may be NULL */
  const char *const *labels;           /* per trajectory or NULL; may be NULL */
  size_t ntrajectories;
  double fps, slow;      /* frames per second; GIF seconds per simulated second */
  double t_start, t_end; /* s: the span drawn; NaN: the trajectories' */
  int width, height;     /* px; 0: 520 x 520 */
  const char *still;     /* also a PNG of one frame, or NULL */
  double still_time;     /* s; NaN: the last frame */
} lp_animate_request;

LP_API void lp_animate_request_init(lp_animate_request *req);
/* Writes the GIF at out as `lp animate` does; the number of frames, or 0
 * with st set. */
LP_API size_t lp_animate(const lp_animate_request *req, const char *out, lp_status *st);

/* ---------- sweeps ---------- */

typedef struct lp_sweep_job lp_sweep_job;

/* The grid of `lp sweep --model M --vary v...` on the config's scenario
 * (its model: reduced, multibody or both). varies are --vary's specs:
 * "key=start:stop:count", "key=start:stop:count:log" or "key=v1,v2,...". */
LP_API lp_sweep_job *lp_sweep_job_new(const lp_config *base, const char *const *varies,
                                      size_t nvaries, const char *const *tols, size_t ntols,
                                      lp_status *st);
LP_API size_t lp_sweep_job_points(const lp_sweep_job *job);
LP_API size_t lp_sweep_job_columns(const lp_sweep_job *job);
LP_API const char *lp_sweep_job_column_name(const lp_sweep_job *job, size_t col);
/* Runs every point on `threads` threads (0: one per core). A point that
 * fails is a row with its status and message, as in lp sweep. */
LP_API int lp_sweep_job_run(lp_sweep_job *job, int threads, lp_status *st);
/* A cell of the output (the text lp sweep writes); NULL before the run. */
LP_API const char *lp_sweep_job_cell(const lp_sweep_job *job, size_t point, size_t col);
LP_API void lp_sweep_job_free(lp_sweep_job *job);

#ifdef __cplusplus
}
#endif

#endif
