/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Error reporting shared by every module: a code that becomes the process exit
 * status and one message that names what went wrong and where. */
#ifndef LP_ERROR_H
#define LP_ERROR_H

#include <stdarg.h>

enum {
  LP_OK = 0,
  LP_EXCEEDED = 1,  /* a comparison exceeded its tolerances */
  LP_BAD_INPUT = 2, /* unknown key, invalid value, unreadable file */
  LP_SIM_FAILED = 3 /* solver error, blow-up, string fully wound */
};

typedef struct lp_error {
  int code;
  char msg[1024];
} lp_error;

/* Records the first failure only: later calls keep the original cause. Returns code. */
int lp_fail(lp_error *err, int code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void lp_error_clear(lp_error *err);

#endif
