/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where the harness's data lives (the shipped scenarios, the report's
 * reference table, the example data, the benchmark scripts): the folder
 * share/looping-pendulum beside the installed program and library, found
 * from where the running lp or liblp lies (so a copied or moved prefix still
 * works, and a build tree has its own copy), or the folder the environment
 * variable LP_DATA_DIR names. */
#ifndef LP_DATA_DIR_H
#define LP_DATA_DIR_H

#include <stddef.h>

#include "lp_error.h"

#define LP_DATA_DIR_ENV "LP_DATA_DIR"

/* The data folder into buf; code 2 saying where it looked when there is none. */
int lp_data_dir(char *buf, size_t n, lp_error *err);
/* The data folder joined with relative ("reference/paper_table.csv"). */
int lp_data_path(char *buf, size_t n, const char *relative, lp_error *err);

#endif
