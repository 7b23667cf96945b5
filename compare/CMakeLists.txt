# SPDX-License-Identifier: GPL-3.0-or-later
add_library(lp_compare STATIC plot.c compare.c)
target_include_directories(lp_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_compare PUBLIC lp_core PkgConfig::PLPLOT m)
