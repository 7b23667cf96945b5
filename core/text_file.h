/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The text files users give (scenarios, trajectories, Tracker exports, drop
 * tables) as they arrive: a UTF-8 byte-order mark, which Excel's "CSV UTF-8"
 * and Windows Notepad write, is read past; UTF-16 or UTF-32 text, and any
 * NUL byte, is refused with the file and line named (exit 2). */
#ifndef LP_TEXT_FILE_H
#define LP_TEXT_FILE_H

#include <stddef.h>
#include <stdio.h>

#include "lp_error.h"

/* Opens path for reading past a UTF-8 byte-order mark; NULL with err set
 * when it cannot be read or begins with a UTF-16 or UTF-32 mark. */
FILE *lp_text_open(const char *path, lp_error *err);

/* n bytes read from path, starting on line *line (1-based): code 2 naming
 * the line of a NUL byte; otherwise *line moves past the chunk's line ends. */
int lp_text_check(const char *path, const char *buf, size_t n, size_t *line, lp_error *err);

#endif
