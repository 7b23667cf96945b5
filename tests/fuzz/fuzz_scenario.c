/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the scenario loader. The input is INI text, optionally
 * followed by a line "--" and one --set assignment per line. Properties: no
 * crash, leak or hang; the result is 0 or 2; a rejection always says why. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scenario.h"

static char path[64];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (!path[0])
    snprintf(path, sizeof path, "/tmp/lp-fuzz-scenario-%d.ini", (int)getpid());
  char *text = malloc(size + 1);
  if (!text)
    return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  char *sets = strstr(text, "\n--\n");
  if (sets) {
    *sets = '\0';
    sets += 4;
  }
  FILE *f = fopen(path, "wb");
  if (!f) {
    free(text);
    return 0;
  }
  fwrite(text, 1, strlen(text), f);
  fclose(f);
  static lp_scenario_builder b;
  lp_error err;
  lp_error_clear(&err);
  lp_builder_init(&b, size > 0 && (data[0] & 1) ? LP_BASE_EXPERIMENT : LP_BASE_SCRIPT);
  int rc = lp_builder_load_file(&b, path, &err);
  int position = 2;
  for (char *save = NULL, *line = sets ? strtok_r(sets, "\n", &save) : NULL; line && rc == 0;
       line = strtok_r(NULL, "\n", &save))
    rc = lp_builder_set(&b, line, position++, &err);
  lp_scenario sc;
  if (rc == 0)
    rc = lp_builder_finish(&b, &sc, &err);
  if (rc != 0 && rc != 2)
    abort(); /* the loader only ever accepts or rejects */
  if (rc == 2 && err.msg[0] == '\0')
    abort(); /* a rejection names what is wrong */
  if (rc == 0 && !(sc.light_mass > 0 && sc.heavy_mass > 0 && sc.rod_radius > 0 && sc.t_end > 0 &&
                   sc.output_dt > 0 && sc.output_dt <= sc.t_end && sc.free_length > 0 &&
                   sc.free_length <= sc.string_length))
    abort(); /* an accepted scenario obeys every rule */
  free(text);
  return 0;
}
