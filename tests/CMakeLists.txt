# SPDX-License-Identifier: GPL-3.0-or-later
# Tests assert physics; docs/tests.md says where each expected value comes from.
add_subdirectory(fuzz)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/multibody/CMakeLists.txt)
  add_subdirectory(multibody)
endif()

function(lp_test name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE lp_compare lp_reduced lp_core)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# lp fit recovers known parameters from synthetic noisy data of each model,
# in each data format, and reports uncertainties that match the scatter of
# 20 fits (tests/test_fit_recovery.c).
function(lp_fit_case name)
  add_test(NAME fit.recovery_${name} COMMAND test_fit_recovery ${name} ${ARGN})
endfunction()
lp_test(test_fit_recovery)
target_link_libraries(test_fit_recovery PRIVATE lp_experiment)
lp_fit_case(reduced_trajectory)
lp_fit_case(reduced_tracker)
lp_fit_case(reduced_drop_table)
lp_fit_case(multibody_trajectory)
lp_fit_case(multibody_drop_table)
set_tests_properties(fit.recovery_multibody_trajectory fit.recovery_multibody_drop_table
                     PROPERTIES LABELS "multibody;long")
# The reduced model's own tests (tests/reduced/CMakeLists.txt).
add_subdirectory(reduced)

# The command line's cases (bad input: exit 2, a message naming the file, line
# and key, nothing written; failed simulations: exit 3; the commands' outputs),
# one table in cli_cases.py, one ctest case each.
set(LP $<TARGET_FILE:lp>)
execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.py --list
                OUTPUT_VARIABLE cli_cases OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.py)
string(REPLACE "\n" ";" cli_cases "${cli_cases}")
foreach(name ${cli_cases})
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_cases.py ${LP}
                                ${PROJECT_SOURCE_DIR} ${name})
  if(name MATCHES "^multibody\\.")
    set_tests_properties(${name} PROPERTIES LABELS multibody)
  endif()
endforeach()
# Every file the README, the docs or a comment names exists; every Markdown link resolves.
add_test(NAME docs.paths COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths.py
                                 ${PROJECT_SOURCE_DIR})
# LICENSE is the GPL 3, and every source file says GPL-3.0-or-later in an SPDX line.
add_test(NAME docs.licence COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths.py
                                   ${PROJECT_SOURCE_DIR} --licence)
# Files as they arrive: a UTF-8 byte-order mark read past by every reader, a
# Windows-style Tracker export fitted as the original, UTF-16 and NUL bytes refused.
foreach(case scenario trajectory tracker drop_table utf16 nul)
  add_test(NAME input.text_${case} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/text_files.py
                                           ${LP} ${PROJECT_SOURCE_DIR} ${case})
endforeach()
# Dormand-Prince's hand-over to CVODE where the light bob winds fully: the
# winding and the rows of a CVODE run at 1e-12.
add_test(NAME sim.dp_fallback_winds_as_cvode
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fallback_cases.py ${LP})
# Progress lines only on a terminal: none with stderr to a file, none with --quiet.
foreach(case fit uncertainty sweep study bench)
  add_test(NAME output.progress_${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/progress_cases.sh ${LP}
                                                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${case})
endforeach()
# liblp exports exactly what include/lp/lp.h declares.
add_test(NAME api.exports COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/api_exports.sh $<TARGET_FILE:liblp>
                                  ${PROJECT_SOURCE_DIR}/include/lp/lp.h)
# lp's conventions: --help, help CMD, --version, the nearest option, the
# man page and the bash completion.
add_test(NAME cli.conventions COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_conventions.sh ${LP}
                                      ${PROJECT_SOURCE_DIR}/app/lp-completion.bash
                                      ${CMAKE_BINARY_DIR}/app/lp.1)
# Every writing command checks its outputs before its run: exit 2 at once, nothing written.
foreach(case reduced multibody compare validate paper sweep study bench fit uncertainty)
  add_test(NAME output.unwritable_${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_probe.sh ${LP} ${case})
endforeach()
lp_test(test_scenario_files)
add_test(NAME scenario.files_match_builtins COMMAND test_scenario_files
         ${PROJECT_SOURCE_DIR}/scenarios/script.ini ${PROJECT_SOURCE_DIR}/scenarios/experiment.ini)
# The trajectory CSV has docs/design.md's columns in order; the JSON summary parses.
add_test(NAME output.csv_columns_and_json COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_format.sh ${LP})
lp_test(test_paper_table)
add_test(NAME paper.published_column COMMAND test_paper_table
         ${PROJECT_SOURCE_DIR}/reference/paper_table.csv
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/paper_table_octave.csv)
add_test(NAME paper.published_column_cvode COMMAND test_paper_table
         ${PROJECT_SOURCE_DIR}/reference/paper_table.csv
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/paper_table_octave.csv cvode)

lp_test(test_compare)
add_test(NAME compare.known_divergences COMMAND test_compare)
# lp sweep: deterministic across threads, shardable under GNU parallel, resumable after SIGINT.
foreach(case threads threads_multibody shards resume failures)
  add_test(NAME sweep.${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cases.sh ${LP} ${case})
endforeach()
# lp sweep under a one-node Slurm of the test's own (scripts/sweep.sbatch as a job array):
# shards merge byte-identical, killed tasks requeue and resume, merge refuses incomplete parts.
# A passing case takes 6-14 s; the timeout stays above the script's own waits
# (wait_rows 60 s, wait_jobs 180 s), so that on a loaded machine the script
# fails with its message and stops its daemons, rather than being killed.
foreach(case shards requeue merge_incomplete)
  add_test(NAME cluster.${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster_cases.sh ${LP}
           ${PROJECT_SOURCE_DIR}/scripts/sweep.sbatch ${case})
  set_tests_properties(cluster.${case} PROPERTIES LABELS cluster RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
lp_test(test_random_reduced)
lp_test(test_random_multibody)
target_link_libraries(test_random_multibody PRIVATE lp_multibody)
add_test(NAME robust.random_multibody_50 COMMAND test_random_multibody 50)
set_tests_properties(robust.random_multibody_50 PROPERTIES LABELS multibody)
add_test(NAME robust.random_reduced_2000 COMMAND test_random_reduced 2000)
# Output faults: full disk, read-only file system, SIGTERM in a sweep (root: tmpfs mounts).
foreach(case disk_full read_only sweep_sigterm)
  add_test(NAME fault.${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fault_cases.sh ${LP} ${case})
  set_tests_properties(fault.${case} PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endforeach()
# Memory: a subset under valgrind memcheck (label valgrind; not in sanitizer builds).
if(NOT LP_SANITIZE AND NOT LP_FUZZ)
  set(VG ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_run.sh)
  add_test(NAME valgrind.reduced_paper_code COMMAND ${VG} ${LP} reduced --out t.csv --json s.json)
  add_test(NAME valgrind.reduced_corrected COMMAND ${VG} ${LP} reduced --preset corrected --out t.csv)
  add_test(NAME valgrind.reduced_arkode COMMAND ${VG} ${LP} reduced --set reduced.method=arkode-dp --out t.csv)
  add_test(NAME valgrind.reduced_cvode COMMAND ${VG} ${LP} reduced --set reduced.method=cvode --out t.csv)
  add_test(NAME valgrind.bad_input COMMAND sh -c "${VG} ${LP} reduced --set rod.radius=-1; test $? = 2")
  add_test(NAME valgrind.sweep COMMAND ${VG} ${LP} sweep --threads 1 --preset corrected
           --vary bobs.mass_ratio=4:40:4 --vary rod.mu=0.1,0.3 --out s.csv)
  add_test(NAME valgrind.compare_plot COMMAND ${VG} sh -c
           "${LP} reduced --out a.csv >/dev/null && ${LP} reduced --preset paper --out b.csv >/dev/null && ${LP} compare a.csv b.csv --json r.json --plot p.png")
  add_test(NAME valgrind.test_compare COMMAND ${VG} $<TARGET_FILE:test_compare>)
  add_test(NAME valgrind.test_scenario_files COMMAND ${VG} $<TARGET_FILE:test_scenario_files>
           ${PROJECT_SOURCE_DIR}/scenarios/script.ini ${PROJECT_SOURCE_DIR}/scenarios/experiment.ini)
  set_tests_properties(valgrind.reduced_paper_code valgrind.reduced_corrected valgrind.reduced_arkode
                       valgrind.reduced_cvode
                       valgrind.bad_input valgrind.sweep valgrind.compare_plot valgrind.test_compare
                       valgrind.test_scenario_files PROPERTIES LABELS valgrind)
endif()
# Monte Carlo against linear propagation through CVODES' sensitivities at a
# small sigma, and the same numbers on 1 and 2 threads.
add_test(NAME uncertainty.monte_carlo_vs_linear COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/uncertainty_case.sh ${LP})
# lp animate: frames against the trajectories (gifsicle, when installed, reads the GIF back).
lp_test(test_animate)
target_link_libraries(test_animate PRIVATE lp_animate lp_multibody)
find_program(GIFSICLE gifsicle)
if(GIFSICLE)
  add_test(NAME animate.frames COMMAND test_animate ${GIFSICLE})
else()
  add_test(NAME animate.frames COMMAND test_animate)
endif()
# cmake --install into a temporary prefix: the layout, the installed lp moved
# and run without the source tree, the C example (pkg-config, CMake) and the
# pytest suite on the installed package (not in sanitizer builds).
if(NOT LP_SANITIZE AND NOT LP_FUZZ)
  add_test(NAME install.prefix COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_case.sh ${CMAKE_BINARY_DIR}
                                       ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE} ${LP_PYTHON_INSTALL_DIR})
  set_tests_properties(install.prefix PROPERTIES LABELS python)
endif()
