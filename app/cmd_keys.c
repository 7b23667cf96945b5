/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp keys: every scenario key with its default (the published script's
 * setup) and its unit and meaning. */
#include <stdio.h>
#include <string.h>

#include "commands.h"

int lp_cli_cmd_keys(void *opts, lp_error *err) {
  (void)opts, (void)err;
  lp_scenario sc;
  lp_scenario_default_script(&sc);
  const char *section = "";
  for (size_t i = 0; i < lp_key_count(); i++) {
    const lp_key_def *k = lp_key_at(i);
    if (strcmp(k->section, section) != 0) {
      printf("%s[%s]\n", i ? "\n" : "", k->section);
      section = k->section;
    }
    char value[64];
    lp_key_format(&sc, k, value, sizeof value);
    printf("%-20s = %-14s ; %s\n", k->name, value, k->doc);
  }
  return LP_OK;
}
