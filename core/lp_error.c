/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "lp_error.h"

#include <stdio.h>

int lp_fail(lp_error *err, int code, const char *fmt, ...) {
  if (err == NULL || err->code != LP_OK)
    return err ? err->code : code;
  err->code = code;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err->msg, sizeof err->msg, fmt, ap);
  va_end(ap);
  return code;
}

void lp_error_clear(lp_error *err) {
  err->code = LP_OK;
  err->msg[0] = '\0';
}
