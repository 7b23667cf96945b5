/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the trajectory CSV reader of lp compare. Properties: no
 * crash, leak or hang; a rejection is code 2 with a message; an accepted file
 * has the required columns, finite values and increasing time, and compared
 * with itself diverges by exactly zero. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "compare.h"
#include "csv_in.h"
#include "traj.h"

static char path[64];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (!path[0])
    snprintf(path, sizeof path, "/tmp/lp-fuzz-csv-%d.csv", (int)getpid());
  FILE *f = fopen(path, "wb");
  if (!f)
    return 0;
  fwrite(data, 1, size, f);
  fclose(f);
  lp_traj tr;
  lp_error err;
  lp_error_clear(&err);
  int rc = lp_traj_read_csv(&tr, path, &err);
  if (rc != 0 && (rc != 2 || err.msg[0] == '\0'))
    abort();
  if (rc == 0) {
    for (size_t r = 0; r < tr.nrows; r++) {
      for (size_t c = 0; c < tr.ncols; c++)
        if (!isfinite(lp_traj_at(&tr, r, c)))
          abort();
      if (r && !(lp_traj_at(&tr, r, LP_COL_T) > lp_traj_at(&tr, r - 1, LP_COL_T)))
        abort();
    }
    lp_tolerances tol;
    lp_tolerances_default(&tol);
    lp_compare_report rep;
    lp_error_clear(&err);
    if (lp_compare_trajectories(&tr, &tr, &tol, &rep, &err) == 0)
      for (int ch = 0; ch < LP_NCHANNELS; ch++)
        if (rep.ch[ch].max_abs != 0)
          abort();
    lp_traj_free(&tr);
  }
  lp_csv_table t;
  lp_error_clear(&err);
  if (lp_csv_table_read(&t, path, 0, &err) == 0)
    lp_csv_table_free(&t);
  return 0;
}
