#include "atomic_file.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Open temporaries, so that an interrupted run can remove them. */
#define MAX_OPEN 16
static lp_atomic_file *volatile open_files[MAX_OPEN];

static void track(lp_atomic_file *f, int add) {
  for (int i = 0; i < MAX_OPEN; i++) {
    if (add && open_files[i] == NULL) {
      open_files[i] = f;
      return;
    }
    if (!add && open_files[i] == f) {
      open_files[i] = NULL;
      return;
    }
  }
}

int lp_atomic_open(lp_atomic_file *f, const char *path, lp_error *err) {
  memset(f, 0, sizeof *f);
  if (strlen(path) >= sizeof f->path)
    return lp_fail(err, LP_BAD_INPUT, "%s: output path too long", path);
  strcpy(f->path, path);
  snprintf(f->tmp_path, sizeof f->tmp_path, "%s.tmpXXXXXX", path);
  int fd = mkstemp(f->tmp_path);
  if (fd < 0)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", path, strerror(errno));
  f->fp = fdopen(fd, "w");
  if (!f->fp) {
    int e = errno;
    close(fd);
    unlink(f->tmp_path);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", path, strerror(e));
  }
  track(f, 1);
  return LP_OK;
}

int lp_atomic_commit(lp_atomic_file *f, lp_error *err) {
  int failed = ferror(f->fp) || fflush(f->fp) != 0 || fsync(fileno(f->fp)) != 0;
  int e = errno;
  if (fclose(f->fp) != 0 && !failed) {
    failed = 1;
    e = errno;
  }
  f->fp = NULL;
  if (!failed && rename(f->tmp_path, f->path) != 0) {
    failed = 1;
    e = errno;
  }
  if (failed) {
    unlink(f->tmp_path);
    track(f, 0);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", f->path,
                   e ? strerror(e) : "write error");
  }
  track(f, 0);
  return LP_OK;
}

void lp_atomic_abort(lp_atomic_file *f) {
  if (f->fp) {
    fclose(f->fp);
    f->fp = NULL;
    unlink(f->tmp_path);
  }
  track(f, 0);
}

void lp_atomic_abort_all(void) {
  for (int i = 0; i < MAX_OPEN; i++) {
    lp_atomic_file *f = open_files[i];
    if (f)
      unlink(f->tmp_path); /* async-signal-safe; the process is about to end */
  }
}
