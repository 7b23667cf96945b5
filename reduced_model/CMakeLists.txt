# SPDX-License-Identifier: GPL-3.0-or-later
add_library(lp_reduced STATIC reduced_params.c integrator.c nvector_small.c integrator_cvode.c
                              integrator_arkode_dp.c reduced_model.c)
target_include_directories(lp_reduced PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_reduced PUBLIC lp_core SUNDIALS::cvodes SUNDIALS::arkode
                      SUNDIALS::nvecserial m)
# The physics variants behind reduced_variant.h, one file each: the report's
# eq. 21 (presets paper-code, paper, corrected), massive, links.
target_sources(lp_reduced PRIVATE reduced_variant.c reduced_eq21.c reduced_massive.c
                                  reduced_links.c)
