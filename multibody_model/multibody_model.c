#include "multibody_model.h"

int lp_multibody_traj_init(lp_traj *traj, lp_error *err) { return lp_traj_init(traj, NULL, 0, err); }

int lp_multibody_run(const lp_scenario *sc, lp_traj *traj, lp_run_summary *sum, lp_error *err) {
  (void)sc;
  (void)traj;
  lp_summary_init(sum, "multibody");
  return lp_fail(err, LP_SIM_FAILED, "multibody model not built yet");
}
