/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What liblp's API files share: the public objects' contents and the
 * status helpers. Not installed; the public header is include/lp/lp.h. */
#ifndef LP_API_INTERNAL_H
#define LP_API_INTERNAL_H

#define LP_BUILDING_LIBRARY
#include "lp/lp.h"

#include "compare.h"
#include "run_model.h"
#include "scenario_request.h"
#include "sweep.h"

struct lp_config {
  lp_scenario sc;
  int models; /* LP_SWEEP_REDUCED, _MULTIBODY or _BOTH */
  char desc[512];
};

struct lp_table {
  lp_traj tr;
};

/* Copies err into st (may be NULL); returns the code. */
int lp_api_report(lp_status *st, const lp_error *err);
/* Fails with what, reports it, returns NULL. */
void *lp_api_fail_null(lp_status *st, lp_error *err, int code, const char *what);
/* A model name of the API ("reduced", "multibody"; NULL: reduced). */
int lp_api_model(const char *name, lp_model_kind *out, lp_error *err);
/* The scenario's file, preset and sets as a request (positions as below). */
int lp_api_request(const lp_scenario_args *a, int runs_multibody, lp_scenario_request *out,
                   lp_error *err);
/* The scenario arguments as a request (sets' positions as on the equivalent
 * command line, after `lp CMD [--scenario F] [--preset P]`). */
int lp_api_scenario(const lp_scenario_args *a, lp_scenario_request *out, lp_model_kind *model,
                    lp_error *err);
/* "channel=value" tolerances over the defaults. */
int lp_api_tolerances(lp_tolerances *tol, const char *const *tols, size_t ntols, lp_error *err);
/* Text a printer writes to a FILE, as a malloc'd string. */
char *lp_api_capture(void (*print)(const void *what, FILE *out), const void *what);
/* A cJSON document's text as lp_json_write_file writes it (with its line end). */
struct cJSON;
char *lp_api_json_text(const struct cJSON *doc);
/* A job's report (doc's text; doc is deleted) and its printed text. */
int lp_api_job_texts(struct cJSON *doc, void (*print)(const void *job, FILE *out), const void *job,
                     char **report, char **text, lp_error *err);

#endif
