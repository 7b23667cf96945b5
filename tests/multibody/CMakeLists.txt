# SPDX-License-Identifier: GPL-3.0-or-later
# Multibody model tests: physics against values from mechanics (mb_cases.c),
# the release geometry, bad input and blow-ups through the CLI. mb_check.c:
# the failure count and set-up steps the test executables share.
add_library(lp_mbcases STATIC mb_cases.c mb_check.c)
target_include_directories(lp_mbcases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lp_mbcases PUBLIC lp_multibody lp_core m)

# The study driver (scripts/multibody_study.sh).
add_executable(mb_study mb_study.c)
target_link_libraries(mb_study PRIVATE lp_mbcases)

add_executable(test_mb_case test_mb_case.c)
target_link_libraries(test_mb_case PRIVATE lp_mbcases)

add_executable(test_mb_release test_mb_release.c)
target_link_libraries(test_mb_release PRIVATE lp_mbcases)

# Pure geometry and formulas.
add_test(NAME multibody.release_geometry COMMAND test_mb_release)

# The hypothesis switches (issue 13), each against an analytic case
# (test_mb_hypotheses.c says where each expected value comes from).
add_executable(test_mb_hypotheses test_mb_hypotheses.c)
target_link_libraries(test_mb_hypotheses PRIVATE lp_mbcases)
foreach(case pure bend_geometry drag_terminal drag_string elastic_spring thick_wrap_turns)
  add_test(NAME multibody.hypothesis_${case} COMMAND test_mb_hypotheses ${case})
endforeach()

# Physics against mechanics (mb_cases.c says where each expected value comes
# from). Smaller N or larger dt than the defaults where the suite's time
# budget needs it; results/multibody/ has the same cases at the defaults.
function(mb_case name case)
  add_test(NAME multibody.${name} COMMAND test_mb_case ${case} ${ARGN})
endfunction()
mb_case(atwood atwood)
mb_case(capstan_pi capstan_pi multibody.segments=120)
mb_case(capstan_3pi capstan_3pi multibody.segments=120)
# The end tensions, impulse over each output interval (the joint force at one
# instant carries the chain's chordal jerks; the means of its samples miss by 5-11%).
mb_case(atwood_tension atwood_tension)
mb_case(capstan_tension_ratio capstan_tension_ratio)
mb_case(hold_below_static hold)
mb_case(slip_above_static slip)
mb_case(pendulum_period pendulum)
mb_case(energy_drift energy)
# Convergence at a small size: dt against dt/2 on the default scenario's
# first 0.04 s, N against 2N on the capstan drape.
mb_case(convergence_dt convergence_dt)
mb_case(convergence_N convergence_N_drape)
# And the whole default looping run, as the issue states it: its final drop
# at N against 2N (about 2 minutes) and dt against dt/2.
mb_case(convergence_looping_N convergence_N_looping)
mb_case(convergence_looping_dt convergence_dt_looping)
# Auto-substepping: the Atwood machine at dt = 5e-4 s, nine times the taut
# chain's stable step (0.56 sqrt(m_seg s / T) = 5.8e-5 s at its 0.068 N), still
# gives g (M - m)/(M + m) within 1%; with a fixed step the same run blows up.
mb_case(auto_substep_atwood atwood multibody.dt=5e-4)
mb_case(fixed_step_atwood_blows_up atwood multibody.dt=5e-4 multibody.auto_substep=false)
# The capsule chain (capsule bodies, ball joints: the default until the bead
# chain) keeps its own validation on the cases that differ most between the
# two: the chordal action over the rod, the capstan, the swinging string.
mb_case(capsules_atwood atwood multibody.chain=capsules)
mb_case(capsules_capstan_pi capstan_pi multibody.segments=120 multibody.chain=capsules)
mb_case(capsules_pendulum_period pendulum multibody.chain=capsules)
# The 3D mode (capsules, segment self-contact, both friction directions) on
# the planar capstan case; its 3 pi helix is 3.2% off and stays in the study.
mb_case(mode3d_capstan_pi capstan_pi multibody.segments=120 multibody.planar=false
        multibody.chain=capsules)
set_tests_properties(multibody.fixed_step_atwood_blows_up
                     PROPERTIES PASS_REGULAR_EXPRESSION "FAIL atwood: .*exit 3.*blew up")

# Bad input: exit 2 naming file, line and key; nothing written.
set(LP $<TARGET_FILE:lp>)

# The hypothesis switches' bad input.
# An elastic chain still blows up where a rigid one does, and the guard says
# by how much its gaps exceed what the tensions explain.

# A blown-up chain: exit 3 naming the simulated time, nothing written. dt far
# above the string's zig-zag stability limit (see results/multibody/), with
# the auto-substepping that would otherwise rescue it off.

# The CLI writes docs/design.md's columns, then the extras, and runs cheaply at small N.
add_test(NAME multibody.cli_columns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_columns.sh ${LP})

get_property(mb_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${mb_tests} PROPERTIES LABELS multibody)

# The free light-side string's shape against the massive preset's straight
# string (a study driver, not a test; README: the massive string).
add_executable(mb_free_string mb_free_string.c)
if(LP_SANITIZE)
  target_sources(mb_free_string PRIVATE $<TARGET_OBJECTS:lp_lsan_suppressions>)
endif()
target_link_libraries(mb_free_string PRIVATE lp_mbcases lp_compare)

# A heavy string in the chain, against the exact ropes the reduced massive
# preset is tested on (tests/rope_exact.h).
add_executable(test_mb_heavy test_mb_heavy.c)
target_link_libraries(test_mb_heavy PRIVATE lp_mbcases)
target_include_directories(test_mb_heavy PRIVATE ${PROJECT_SOURCE_DIR}/tests)
foreach(case rope_cosh rope_capstan rope_hold rope_slip energy)
  add_test(NAME multibody.heavy_${case} COMMAND test_mb_heavy ${case})
  set_tests_properties(multibody.heavy_${case} PROPERTIES LABELS multibody)
endforeach()
