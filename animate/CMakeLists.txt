# SPDX-License-Identifier: GPL-3.0-or-later
add_library(lp_animate STATIC animate.c animate_request.c)
target_include_directories(lp_animate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_animate PUBLIC lp_core PkgConfig::GD m)
