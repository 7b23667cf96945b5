# SPDX-License-Identifier: GPL-3.0-or-later
add_library(lp_core STATIC lp_error.c scenario_keys.c scenario_defaults.c
                           scenario_builder.c scenario_rules.c scenario_request.c paths.c
                           data_dir.c text_file.c traj.c atomic_file.c summary.c csv_out.c csv_in.c
                           drag.c thick_wrap.c)
target_include_directories(lp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(lp_core PUBLIC PkgConfig::INIH PkgConfig::CJSON libcsv::csv Threads::Threads m)
# The data folder relative to the installed program and library (data_dir.c).
file(RELATIVE_PATH lp_data_from_bin /p/${CMAKE_INSTALL_BINDIR} /p/${LP_DATA_INSTALL_DIR})
file(RELATIVE_PATH lp_data_from_lib /p/${CMAKE_INSTALL_LIBDIR} /p/${LP_DATA_INSTALL_DIR})
set_source_files_properties(data_dir.c PROPERTIES COMPILE_DEFINITIONS
  "LP_DATA_FROM_BIN=\"${lp_data_from_bin}\";LP_DATA_FROM_LIB=\"${lp_data_from_lib}\"")
target_link_libraries(lp_core PUBLIC ${CMAKE_DL_LIBS})
# The programs' LeakSanitizer suppressions, in sanitizer builds (an object
# library: linked into each program that names it, never into liblp).
add_library(lp_lsan_suppressions OBJECT lsan_suppressions.c)
