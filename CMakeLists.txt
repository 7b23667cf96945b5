# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.18)
project(looping_pendulum C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LP_OPENMP "Parallel sweeps with OpenMP" ON)
option(LP_FUZZ "Build the libFuzzer targets (clang; implies ASan and UBSan)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# Every module also goes into the shared liblp (lib/), so all code is PIC;
# calls within the library bind locally (no interposition), as in a static
# build. Hidden by default: liblp exports only what include/lp/lp.h declares.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_VISIBILITY_PRESET hidden)
add_compile_options(-fno-semantic-interposition)
include(GNUInstallDirs)
# liblp (lib/) links what each module's folder found: its targets must be seen there.
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)
add_compile_definitions(_DEFAULT_SOURCE)
if(LP_FUZZ OR LP_SANITIZE)
  add_compile_definitions(LP_WITH_ASAN)
endif()
if(LP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(GD REQUIRED IMPORTED_TARGET gdlib)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvodes arkode nvecserial)
# libcsv ships no pkg-config or CMake file.
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(CSV_LIBRARY csv REQUIRED)
add_library(libcsv::csv UNKNOWN IMPORTED)
set_target_properties(libcsv::csv PROPERTIES IMPORTED_LOCATION "${CSV_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${CSV_INCLUDE_DIR}")
if(LP_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS C)
endif()
# Debian's python3 (its numpy, pytest, matplotlib), not one earlier on PATH.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# liblp's version (include/lp/lp.h says the same) and its SONAME's number.
set(LP_VERSION 1.0.0)
set(LP_SOVERSION 1)

# The data lp and liblp read (core/data_dir.h): installed under
# share/looping-pendulum, and copied to the same place in the build tree, so
# that a build finds its data as an installed prefix does.
set(LP_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/looping-pendulum)
set(lp_data_build ${PROJECT_BINARY_DIR}/${LP_DATA_INSTALL_DIR})
set(lp_data_files
    scenarios/script.ini scenarios/experiment.ini reference/paper_table.csv
    tests/fixtures/fit_tracker.txt tests/fixtures/fit_trajectory.csv
    tests/fixtures/fit_tracker_one_track.csv bench/bench_scipy.py bench/bench_octave.m
    examples/fit_your_video.ipynb)
set(lp_data_copies)
foreach(f ${lp_data_files})
  # the fit fixtures ship under examples/: data for a first fit and for lp bench fit
  string(REGEX REPLACE "^tests/fixtures/" "examples/" dest ${f})
  add_custom_command(OUTPUT ${lp_data_build}/${dest} DEPENDS ${PROJECT_SOURCE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/${f} ${lp_data_build}/${dest})
  list(APPEND lp_data_copies ${lp_data_build}/${dest})
  get_filename_component(dest_dir ${dest} DIRECTORY)
  install(FILES ${f} DESTINATION ${LP_DATA_INSTALL_DIR}/${dest_dir})
endforeach()
add_custom_target(lp_data ALL DEPENDS ${lp_data_copies})

add_subdirectory(core)
add_subdirectory(reduced_model)
add_subdirectory(multibody_model)
add_subdirectory(compare)
add_subdirectory(animate)
add_subdirectory(runner)
add_subdirectory(experiment)
add_subdirectory(lib)
add_subdirectory(app)

enable_testing()
add_subdirectory(python)
add_subdirectory(tests)
