/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A scenario as a command or a library call asks for it: a built-in base,
 * then a scenario file, then a preset, then section.key=value assignments in
 * order. The CLI and liblp build every scenario through this one function,
 * so that both give the same scenario and the same messages. */
#ifndef LP_SCENARIO_REQUEST_H
#define LP_SCENARIO_REQUEST_H

#include "scenario.h"

#define LP_REQUEST_MAX_SETS 512

typedef struct lp_scenario_request {
  const char *scenario_path; /* NULL: a built-in base */
  const char *preset;        /* NULL: the file's, or the base's */
  int nsets;
  const char *sets[LP_REQUEST_MAX_SETS]; /* "section.key=value" */
  int set_position[LP_REQUEST_MAX_SETS]; /* where each stands on the command line (lp = 0) */
  int runs_multibody;                    /* the multibody model will run */
} lp_scenario_request;

/* Appends an assignment; code 2 when there are too many. */
int lp_scenario_request_add_set(lp_scenario_request *r, const char *assignment, int position,
                                lp_error *err);

/* Builds the scenario: the built-in base (default_base, or the preset's own
 * base when a preset is asked for without a file; the script's under a
 * file), then the file, the preset and the assignments. desc says where it
 * came from, as the run summary's "scenario" line shows it. */
int lp_scenario_build(const lp_scenario_request *r, lp_base default_base, lp_scenario *out,
                      char *desc, size_t desc_size, lp_error *err);

#endif
