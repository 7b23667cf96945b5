/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "atomic_file.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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

/* mkstemp creates its file 0600; the output should get what fopen would
 * give it, 0666 less the umask. The umask is read from /proc (Linux): setting
 * it to read it back would race with threads that create files. */
static mode_t output_mode = 0644;
static pthread_once_t mode_once = PTHREAD_ONCE_INIT;

static void read_umask(void) {
  FILE *st = fopen("/proc/self/status", "r");
  char line[256];
  unsigned mask;
  while (st && fgets(line, sizeof line, st))
    if (sscanf(line, "Umask: %o", &mask) == 1) {
      output_mode = (mode_t)(0666 & ~mask);
      break;
    }
  if (st)
    fclose(st);
}

mode_t lp_output_mode(void) {
  pthread_once(&mode_once, read_umask);
  return output_mode;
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
  if (fchmod(fd, lp_output_mode()) != 0) {
    int e = errno;
    close(fd);
    unlink(f->tmp_path);
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", path, strerror(e));
  }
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

int lp_output_probe(const char *path, lp_error *err) {
  struct stat st;
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", path, strerror(EISDIR));
  char probe[4096 + 16];
  if (snprintf(probe, sizeof probe, "%s.tmpXXXXXX", path) >= (int)sizeof probe)
    return lp_fail(err, LP_BAD_INPUT, "%s: output path too long", path);
  int fd = mkstemp(probe);
  if (fd < 0)
    return lp_fail(err, LP_BAD_INPUT, "%s: cannot write output: %s", path, strerror(errno));
  close(fd);
  unlink(probe);
  return LP_OK;
}

int lp_atomic_write(const char *path, void (*write)(const void *what, FILE *fp), const void *what,
                    lp_error *err) {
  lp_atomic_file f;
  if (lp_atomic_open(&f, path, err) != LP_OK)
    return err->code;
  write(what, f.fp);
  return lp_atomic_commit(&f, err);
}
