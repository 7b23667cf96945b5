# SPDX-License-Identifier: GPL-3.0-or-later
# Measured data, fits, sensitivities and uncertainty: the harness against
# experiments (GSL's least squares, statistics and random numbers).
add_library(lp_experiment STATIC data.c data_trajectory.c data_tracker.c data_drop_table.c
                                 fit_model.c fit.c fit_task.c fit_report.c sensitivity.c
                                 uncertainty.c)
target_include_directories(lp_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_experiment PUBLIC lp_runner lp_compare PkgConfig::GSL m)
if(LP_OPENMP)
  target_link_libraries(lp_experiment PUBLIC OpenMP::OpenMP_C)
endif()
