/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "text_file.h"

#include <errno.h>
#include <string.h>

FILE *lp_text_open(const char *path, lp_error *err) {
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    lp_fail(err, LP_BAD_INPUT, "%s: cannot read: %s", path, strerror(errno));
    return NULL;
  }
  unsigned char mark[4] = {0};
  size_t n = fread(mark, 1, sizeof mark, fp);
  const char *utf = NULL;
  if (n >= 4 && ((mark[0] == 0xFF && mark[1] == 0xFE && !mark[2] && !mark[3]) ||
                 (!mark[0] && !mark[1] && mark[2] == 0xFE && mark[3] == 0xFF)))
    utf = "UTF-32";
  else if (n >= 2 && ((mark[0] == 0xFF && mark[1] == 0xFE) || (mark[0] == 0xFE && mark[1] == 0xFF)))
    utf = "UTF-16";
  if (utf) {
    fclose(fp);
    lp_fail(err, LP_BAD_INPUT,
            "%s:1: the file is %s text (its byte-order mark %02X %02X); save it as UTF-8", path,
            utf, mark[0], mark[1]);
    return NULL;
  }
  int bom = n >= 3 && mark[0] == 0xEF && mark[1] == 0xBB && mark[2] == 0xBF;
  if (fseek(fp, bom ? 3 : 0, SEEK_SET) != 0) {
    fclose(fp);
    lp_fail(err, LP_BAD_INPUT, "%s: cannot read: %s", path, strerror(errno));
    return NULL;
  }
  return fp;
}

int lp_text_check(const char *path, const char *buf, size_t n, size_t *line, lp_error *err) {
  const char *nul = memchr(buf, '\0', n);
  const char *end = nul ? nul : buf + n;
  for (const char *p = buf; (p = memchr(p, '\n', (size_t)(end - p))) != NULL; p++)
    (*line)++;
  if (nul)
    return lp_fail(err, LP_BAD_INPUT,
                   "%s:%zu: a NUL byte: not a text file (UTF-16 without its byte-order mark?)",
                   path, *line);
  return LP_OK;
}
