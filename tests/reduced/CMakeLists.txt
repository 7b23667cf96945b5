# SPDX-License-Identifier: GPL-3.0-or-later
# The reduced model's tests: physics against exact results, the published
# script's Octave run, SciPy's starting step, and the presets against each
# other. The fixtures stay in tests/fixtures; test_util.h and rope_exact.h in tests/.
set(LP_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests)
set(LP_FIXTURES ${LP_TESTS_DIR}/fixtures)
# reduced_check.c: what the tests share (one failure count, the workspace and
# method, the fixture tables, the closed forms and the checks that more than
# one preset makes); TEST_FAILURES_SHARED makes test_util.h's count its one.
add_library(lp_reduced_check STATIC reduced_check.c)
target_include_directories(lp_reduced_check PUBLIC ${LP_TESTS_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lp_reduced_check PUBLIC TEST_FAILURES_SHARED)
target_link_libraries(lp_reduced_check PUBLIC lp_reduced lp_core m)
function(lp_reduced_test name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE lp_reduced_check lp_compare lp_reduced lp_core)
endfunction()

lp_reduced_test(test_reduced_script)
add_test(NAME reduced.script_vs_octave COMMAND test_reduced_script
         ${LP_FIXTURES}/paper_code_octave.csv)
lp_reduced_test(test_initial_step)
add_test(NAME reduced.initial_step_vs_scipy COMMAND test_initial_step
         ${LP_FIXTURES}/initial_step_scipy.csv)
lp_reduced_test(test_reduced_analytic)
add_test(NAME reduced.analytic_limits COMMAND test_reduced_analytic cvode)
add_test(NAME reduced.analytic_limits_arkode_dp COMMAND test_reduced_analytic arkode-dp)
lp_reduced_test(test_reduced_hypotheses)
add_test(NAME reduced.hypotheses COMMAND test_reduced_hypotheses cvode)
add_test(NAME reduced.hypotheses_arkode_dp COMMAND test_reduced_hypotheses arkode-dp)
# CVODES' forward sensitivities, with the jump conditions at events, against
# central differences of the model at tight tolerances (1e-4 relative).
lp_reduced_test(test_reduced_sensitivity)
add_test(NAME reduced.sensitivity_vs_finite_differences COMMAND test_reduced_sensitivity)
# The massive preset against exact ropes, energy and the heavy string's static capstan.
lp_reduced_test(test_reduced_massive)
add_test(NAME reduced.massive_analytic COMMAND test_reduced_massive cvode)
add_test(NAME reduced.massive_analytic_arkode_dp COMMAND test_reduced_massive arkode-dp)
# The links preset: K = 1 against massive, energy at mu = 0, the rope's cosh,
# the heavy string's static capstan, convergence in K, the default
# integration against 1e-10 (test_reduced_links.c).
lp_reduced_test(test_reduced_links)
foreach(case massive_at_one_link energy rope static_capstan sensitivities_refused tolerance)
  add_test(NAME reduced.links_${case} COMMAND test_reduced_links ${case})
endforeach()
add_test(NAME reduced.links_energy_bdf COMMAND test_reduced_links energy cvode-bdf)
add_test(NAME reduced.links_tolerance_bdf COMMAND test_reduced_links tolerance cvode-bdf)
add_test(NAME reduced.links_convergence_in_k COMMAND test_reduced_links convergence)
set_tests_properties(reduced.links_convergence_in_k PROPERTIES TIMEOUT 600)

# The links' free string against the chain's nodes (scripts/links_shape.sh; not a test).
add_executable(links_shape links_shape.c)
if(LP_SANITIZE)
  target_sources(links_shape PRIVATE $<TARGET_OBJECTS:lp_lsan_suppressions>)
endif()
target_link_libraries(links_shape PRIVATE lp_compare lp_reduced lp_core)
target_include_directories(links_shape PRIVATE ${LP_TESTS_DIR})
