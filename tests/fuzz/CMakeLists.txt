# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: replayed over the committed corpus in every build; with
# LP_FUZZ (clang) also built as libFuzzer binaries for scripts/fuzz.sh.
foreach(target fuzz_scenario fuzz_csv)
  add_executable(${target}_replay ${target}.c replay_main.c)
  target_link_libraries(${target}_replay PRIVATE lp_compare lp_core)
  string(REPLACE "fuzz_" "" kind ${target})
  file(GLOB corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind}/*)
  add_test(NAME fuzz.replay_${kind} COMMAND ${target}_replay ${corpus})
  if(LP_FUZZ)
    add_executable(${target} ${target}.c)
    target_link_libraries(${target} PRIVATE lp_compare lp_core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
