/* SPDX-License-Identifier: GPL-3.0-or-later */
/* dladdr is a GNU extension. */
#define _GNU_SOURCE
#include "data_dir.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Set at configure time (core/CMakeLists.txt): the data folder relative to
 * the program's folder and to the library's. */
#ifndef LP_DATA_FROM_BIN
#define LP_DATA_FROM_BIN "../share/looping-pendulum"
#endif
#ifndef LP_DATA_FROM_LIB
#define LP_DATA_FROM_LIB "../share/looping-pendulum"
#endif

/* A folder is the data folder when it holds the reference table. */
static int holds_data(const char *dir) {
  char probe[4300];
  snprintf(probe, sizeof probe, "%s/reference/paper_table.csv", dir);
  return access(probe, R_OK) == 0;
}

/* The folder of the object (lp or liblp) this code was linked into. */
static const char anchor; /* an address inside this object */

static int own_folder(char *buf, size_t n) {
  Dl_info info;
  if (!dladdr(&anchor, &info) || !info.dli_fname)
    return -1;
  char *real = realpath(info.dli_fname, NULL);
  if (!real)
    return -1;
  char *slash = strrchr(real, '/');
  if (slash)
    *slash = '\0';
  snprintf(buf, n, "%s", real);
  free(real);
  return 0;
}

int lp_data_dir(char *buf, size_t n, lp_error *err) {
  const char *env = getenv(LP_DATA_DIR_ENV);
  if (env && *env) {
    if (!holds_data(env))
      return lp_fail(err, LP_BAD_INPUT,
                     "%s=%s: no reference/paper_table.csv there (not a looping-pendulum data "
                     "folder)",
                     LP_DATA_DIR_ENV, env);
    snprintf(buf, n, "%s", env);
    return LP_OK;
  }
  char here[4096] = "";
  if (own_folder(here, sizeof here) == 0) {
    const char *rel[] = {LP_DATA_FROM_BIN, LP_DATA_FROM_LIB};
    for (int k = 0; k < 2; k++) {
      char dir[4300];
      snprintf(dir, sizeof dir, "%s/%s", here, rel[k]);
      char *real = realpath(dir, NULL);
      if (real && holds_data(real)) {
        snprintf(buf, n, "%s", real);
        free(real);
        return LP_OK;
      }
      free(real);
    }
  }
  return lp_fail(err, LP_BAD_INPUT,
                 "cannot find the harness's data (share/looping-pendulum beside %s); set %s to "
                 "its folder",
                 here[0] ? here : "the program", LP_DATA_DIR_ENV);
}

int lp_data_path(char *buf, size_t n, const char *relative, lp_error *err) {
  char dir[4096];
  if (lp_data_dir(dir, sizeof dir, err) != LP_OK)
    return err->code;
  snprintf(buf, n, "%s/%s", dir, relative);
  return LP_OK;
}
