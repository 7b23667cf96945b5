/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output folders: made with their parents, and file names joined to them. */
#ifndef LP_PATHS_H
#define LP_PATHS_H

#include <stddef.h>

#include "lp_error.h"

/* Creates a directory and its parents; code 2 with a message on failure. */
int lp_make_dirs(const char *path, lp_error *err);
/* dir + "/" + name into buf. */
const char *lp_path_join(char *buf, size_t n, const char *dir, const char *name);

#endif
