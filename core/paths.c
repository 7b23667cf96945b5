/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "paths.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

int lp_make_dirs(const char *path, lp_error *err) {
  char buf[4096];
  if (strlen(path) >= sizeof buf)
    return lp_fail(err, LP_BAD_INPUT, "%s: path too long", path);
  strcpy(buf, path);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/')
      continue;
    *p = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
      return lp_fail(err, LP_BAD_INPUT, "%s: cannot create directory: %s", buf, strerror(errno));
    *p = '/';
  }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot create directory: %s", buf, strerror(errno));
  return LP_OK;
}

const char *lp_path_join(char *buf, size_t n, const char *dir, const char *name) {
  snprintf(buf, n, "%s/%s", dir, name);
  return buf;
}
