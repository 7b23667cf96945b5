#include "run_model.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

const char *lp_model_name(lp_model_kind kind) {
  return kind == LP_MODEL_REDUCED ? "reduced" : "multibody";
}

int lp_run_model(lp_model_kind kind, lp_reduced_workspace *ws, const lp_scenario *sc, lp_traj *traj,
                 lp_run_summary *sum, lp_error *err) {
  if (traj) {
    int rc = kind == LP_MODEL_REDUCED ? lp_reduced_traj_init(traj, err)
                                      : lp_multibody_traj_init(traj, err);
    if (rc != LP_OK)
      return rc;
  }
  if (kind == LP_MODEL_REDUCED)
    return lp_reduced_run(ws, sc, traj, sum, err);
  return lp_multibody_run(sc, traj, sum, err);
}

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
