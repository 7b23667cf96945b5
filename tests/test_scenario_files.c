/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The shipped scenario files say exactly what the built-in scenarios are, so
 * that a user editing a copy starts from the same numbers. */
#include <string.h>

#include "test_util.h"

static void compare(const char *path, lp_base base) {
  static lp_scenario_builder b;
  lp_scenario from_file, builtin;
  lp_error err;
  lp_error_clear(&err);
  lp_builder_init(&b, base == LP_BASE_SCRIPT ? LP_BASE_EXPERIMENT : LP_BASE_SCRIPT);
  if (lp_builder_load_file(&b, path, &err) || lp_builder_finish(&b, &from_file, &err)) {
    EXPECT(0, "%s", err.msg);
    return;
  }
  lp_builder_init(&b, base);
  lp_builder_finish(&b, &builtin, &err);
  int differ = 0;
  for (size_t i = 0; i < lp_key_count(); i++) {
    const lp_key_def *k = lp_key_at(i);
    if (strcmp(k->section, "multibody") == 0)
      continue; /* the files leave the multibody defaults to the code */
    char a[64], c[64];
    lp_key_format(&from_file, k, a, sizeof a);
    lp_key_format(&builtin, k, c, sizeof c);
    if (strcmp(a, c) != 0) {
      EXPECT(0, "%s [%s] %s = %s, built-in %s", path, k->section, k->name, a, c);
      differ++;
    }
  }
  printf("%s %s matches the built-in scenario\n", differ ? "FAIL" : "ok  ", path);
}

int main(int argc, char **argv) {
  if (argc < 3)
    return 2;
  compare(argv[1], LP_BASE_SCRIPT);
  compare(argv[2], LP_BASE_EXPERIMENT);
  return test_finish("test_scenario_files");
}
