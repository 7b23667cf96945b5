/* SPDX-License-Identifier: GPL-3.0-or-later */
/* How a long job (a sweep, a fit's starts, a Monte Carlo run, a benchmark)
 * says how far it is: the engine calls report(), and whoever runs it decides
 * what to show (the command line draws a line on a terminal and nothing
 * elsewhere; the library shows nothing). */
#ifndef LP_PROGRESS_H
#define LP_PROGRESS_H

#include <stddef.h>

typedef struct lp_progress {
  /* done of total units finished (failed of them failed), elapsed seconds
   * since the job began, eta the seconds still to go (< 0: unknown), note
   * what the current unit is doing (NULL: nothing to say). Called at most
   * about twice a second, and once when done reaches total. May be NULL. */
  void (*report)(void *user, size_t done, size_t total, size_t failed, double elapsed, double eta,
                 const char *note);
  void *user;
} lp_progress;

#endif
