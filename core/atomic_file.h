/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output files appear whole or not at all: written under a temporary name in
 * the target's directory, then renamed over it. */
#ifndef LP_ATOMIC_FILE_H
#define LP_ATOMIC_FILE_H

#include <stdio.h>
#include <sys/types.h>

#include "lp_error.h"

typedef struct lp_atomic_file {
  FILE *fp;
  char path[4096];
  char tmp_path[4096 + 16];
} lp_atomic_file;

int lp_atomic_open(lp_atomic_file *f, const char *path, lp_error *err);
/* The permissions of an output file: 0666 less the umask, as fopen gives. */
mode_t lp_output_mode(void);
/* Flushes, syncs, closes and renames; on any failure removes the temporary. */
int lp_atomic_commit(lp_atomic_file *f, lp_error *err);
void lp_atomic_abort(lp_atomic_file *f);
/* Removes every temporary still open (for signal handlers and exit paths). */
void lp_atomic_abort_all(void);

/* Checks, before any work, that path can be written: creates and removes a
 * temporary file beside it (a missing or read-only directory, a path that is
 * a directory, no permission). Code 2, "<path>: cannot write output: <why>",
 * so a run that could not save its result fails before it starts. */
int lp_output_probe(const char *path, lp_error *err);

/* Writes a whole file through write(what, fp) atomically: a temporary name
 * renamed into place, nothing at path on failure. */
int lp_atomic_write(const char *path, void (*write)(const void *what, FILE *fp), const void *what,
                    lp_error *err);

#endif
