/* SPDX-License-Identifier: GPL-3.0-or-later */
/* LeakSanitizer's suppressions for the programs (lp and the test drivers
 * that draw): the caches that fontconfig, pango and glib keep under PLplot's
 * cairo driver, and the driver PLplot dlopens and never closes, are not
 * leaks of ours (tests/valgrind.supp says the same to valgrind). Linked into
 * each program of a sanitizer build, never into liblp; visible, so that the
 * sanitizer's runtime finds it. */
const char *__lsan_default_suppressions(void) __attribute__((visibility("default")));
const char *__lsan_default_suppressions(void) {
  return "leak:libfontconfig.so\nleak:libpango-1.0.so\nleak:libpangoft2-1.0.so\n"
         "leak:libpangocairo-1.0.so\nleak:libgobject-2.0.so\nleak:libglib-2.0.so\n"
         "leak:lt__malloc\nleak:libcairo.so\n";
}
