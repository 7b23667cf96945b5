/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp study: the studies whose results are committed in results/, each in
 * its own file: mass-ratio (study_mass_ratio.c), massive-string
 * (study_massive_string.c) and experiment (study_experiment.c, a command of
 * its own for its own options). The first two run through the sweep engine
 * (journal, --resume, threads) and then draw and summarise its output. */
#include <string.h>

#include "atomic_file.h"
#include "commands.h"

int lp_cli_cmd_study(void *opts, lp_error *err) {
  study_opts *o = opts;
  const char *name = o->names[0];
  int which = strcmp(name, "mass-ratio") == 0 ? 0 : strcmp(name, "massive-string") == 0 ? 1 : -1;
  if (which < 0)
    return lp_fail(err, LP_BAD_INPUT,
                   "lp study: unknown study '%s' (mass-ratio, massive-string, experiment)", name);
  if (!o->out_dir)
    o->out_dir = which == 0 ? "results/sweeps/mass_ratio" : "results/sweeps/massive_string";
  char probe[4200];
  if (lp_make_dirs(o->out_dir, err) != LP_OK ||
      lp_output_probe(lp_path_join(probe, sizeof probe, o->out_dir,
                                   which == 0 ? "mass_ratio.md" : "massive_string.md"),
                      err) != LP_OK)
    return err->code;
  return which == 0 ? lp_study_mass_ratio(o, err) : lp_study_massive_string(o, err);
}
