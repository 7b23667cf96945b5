# SPDX-License-Identifier: GPL-3.0-or-later
# lp, the command line: option tables, printing, one file per command, per
# study and per benchmark. It links the library's modules directly; liblp's
# public API (include/lp/lp.h) is for programs and Python, not a way in.
add_executable(lp lp.c cli_options.c cli_common.c commands.c cmd_run.c cmd_compare.c cmd_validate.c
                  cmd_paper.c cmd_sweep.c cmd_study.c study_common.c study_mass_ratio.c
                  study_massive_string.c study_experiment.c cmd_fit.c cmd_sensitivity.c
                  cmd_uncertainty.c cmd_animate.c cmd_keys.c cmd_bench.c bench_common.c
                  bench_reduced.c bench_sweep.c bench_multibody.c bench_fit.c)
target_include_directories(lp PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(lp PRIVATE lp_experiment lp_runner lp_animate lp_compare lp_reduced
                                 lp_multibody lp_core)
if(LP_OPENMP)
  target_link_libraries(lp PRIVATE OpenMP::OpenMP_C)
endif()
if(LP_SANITIZE OR LP_FUZZ)
  target_sources(lp PRIVATE $<TARGET_OBJECTS:lp_lsan_suppressions>)
endif()
install(TARGETS lp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# lp(1), from lp's own help (help2man), and the bash completion, which asks
# lp for its commands and options.
find_program(HELP2MAN help2man REQUIRED)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lp.1
                   COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/make_manpage.sh $<TARGET_FILE:lp>
                           ${CMAKE_CURRENT_BINARY_DIR}/lp.1
                   DEPENDS lp ${PROJECT_SOURCE_DIR}/scripts/make_manpage.sh VERBATIM)
add_custom_target(lp_manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/lp.1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lp.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES lp-completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME lp)
