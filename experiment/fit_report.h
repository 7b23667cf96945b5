/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What lp fit reports: the one-screen summary, the JSON document (docs/design.md's
 * fit --json fields and more) and the figure of the data against the fitted
 * model. */
#ifndef LP_FIT_REPORT_H
#define LP_FIT_REPORT_H

#include <stdio.h>

#include "fit.h"

struct cJSON;

/* Names what each datum is: "heavy_y" at t, "drop" at M/m ... */
const char *lp_measure_name(const lp_datum *d);

void lp_fit_print(const lp_fit_model *fm, const lp_fit_result *res, const char *variant, FILE *out);
/* The fit as a JSON object (the caller deletes it). */
struct cJSON *lp_fit_json(const lp_fit_model *fm, const lp_fit_result *res, const char *variant);
/* The data against the model at the fitted values (PNG, PLplot): one panel
 * per measured quantity, and the normalised residuals. */
int lp_fit_plot(const char *path, const lp_fit_model *fm, const lp_fit_result *res, lp_error *err);

#endif
