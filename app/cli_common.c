/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "cli_common.h"

#include <stdlib.h>
#include <unistd.h>

const char *const lp_cli_model_names[] = {"reduced", "multibody", NULL};

int lp_cli_report(const lp_error *err) {
  if (err->code != LP_OK)
    fprintf(stderr, "lp: %s: %s\n",
            err->code == LP_BAD_INPUT    ? "error"
            : err->code == LP_SIM_FAILED ? "simulation failed"
                                         : "tolerance exceeded",
            err->msg);
  return err->code;
}

static void draw(void *user, size_t done, size_t total, size_t failed, double elapsed, double eta,
                 const char *note) {
  lp_cli_progress *p = user;
  p->shown = 1;
  if (total == 0) /* a job of unknown size: the time it has taken */
    fprintf(stderr, "\r%s: %.1f s elapsed", p->what, elapsed);
  else
    fprintf(stderr, "\r%s: %zu/%zu %s, %zu failed, %.1f s elapsed", p->what, done, total, p->unit,
            failed, elapsed);
  if (eta >= 0)
    fprintf(stderr, ", ETA %.1f s", eta);
  if (note)
    fprintf(stderr, "; %s", note);
  fputs("   ", stderr);
}

const lp_progress *lp_cli_progress_start(lp_cli_progress *p, const char *what, const char *unit,
                                         int quiet) {
  *p = (lp_cli_progress){{draw, p}, what, unit, 0};
  return quiet || !isatty(STDERR_FILENO) ? NULL : &p->progress;
}

void lp_cli_progress_end(lp_cli_progress *p) {
  if (p->shown)
    fputc('\n', stderr);
  p->shown = 0;
}

void lp_cli_print_file(const char *path) {
  FILE *in = fopen(path, "r");
  char line[2048];
  while (in && fgets(line, sizeof line, in))
    fputs(line, stdout);
  if (in)
    fclose(in);
}

int lp_cli_run(const lp_command *cmd, int argc, char **argv, int first) {
  lp_error err;
  lp_error_clear(&err);
  void *opts = calloc(1, cmd->size ? cmd->size : 1);
  if (!opts)
    return lp_fail(&err, LP_BAD_INPUT, "out of memory"), lp_cli_report(&err);
  if (cmd->init)
    cmd->init(opts);
  int rc = lp_cli_parse(cmd, opts, argc, argv, first, first, &err);
  if (rc == LP_CLI_HELP) {
    lp_cli_print_help(cmd, stdout);
    rc = LP_OK;
  } else if (rc == LP_OK) {
    cmd->run(opts, &err);
    rc = lp_cli_report(&err);
  } else {
    rc = lp_cli_report(&err);
  }
  free(opts);
  return rc;
}
