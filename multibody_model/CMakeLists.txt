# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Threads REQUIRED)
add_library(lp_multibody STATIC multibody_model.c mb_release.c mb_chain.c mb_chain_beads.c mb_contact.c mb_step.c
                                mb_observe.c mb_drag.c mb_elastic.c mb_thick_wrap.c)
target_include_directories(lp_multibody PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_multibody PUBLIC lp_core PkgConfig::ODE Threads::Threads m)
