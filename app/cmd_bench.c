/* lp bench: timing runs, written to results/bench/ with the machine they ran
 * on, one file per benchmark (bench_reduced.c, bench_sweep.c,
 * bench_multibody.c, bench_fit.c). Not part of the tests. */
#include <string.h>

#include "atomic_file.h"
#include "bench.h"
#include "commands.h"

int lp_cli_cmd_bench(void *opts, lp_error *err) {
  bench_opts *o = opts;
  static const struct {
    const char *name;
    int (*run)(const char *out_dir, int quick, lp_error *err);
  } benches[] = {{"reduced", lp_bench_reduced},
                 {"sweep", lp_bench_sweep},
                 {"multibody", lp_bench_multibody},
                 {"fit", lp_bench_fit}};
  const char *what = o->nnames ? o->names[0] : "reduced";
  for (size_t k = 0; k < sizeof benches / sizeof benches[0]; k++) {
    if (strcmp(what, benches[k].name) != 0)
      continue;
    char name[32], probe[4200];
    snprintf(name, sizeof name, "%s.md", what);
    if (lp_make_dirs(o->out_dir, err) ||
        lp_output_probe(lp_path_join(probe, sizeof probe, o->out_dir, name), err))
      return err->code;
    return benches[k].run(o->out_dir, o->quick, err);
  }
  return lp_fail(err, LP_BAD_INPUT,
                 "lp bench: unknown benchmark '%s' (reduced, multibody, sweep, fit)", what);
}
