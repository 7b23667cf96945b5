# Tests assert physics; see tests/README.md for where each expected value comes from.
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
# Bad input: exit 2, a message naming file, line and key, and no output file.
set(LP $<TARGET_FILE:lp>)
function(lp_cli_case name rc pattern)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_case.sh ${LP} ${rc} ${pattern}
                                ${ARGN})
endfunction()
function(lp_bad_ini name pattern ini)
  lp_cli_case(${name} 2 ${pattern} --ini ${ini} --absent t.csv --
              reduced --scenario s.ini --out t.csv)
endfunction()
# The reduced model's own tests (tests/reduced/CMakeLists.txt).
add_subdirectory(reduced)
lp_bad_ini(input.unknown_section "s.ini:3: \\[bogus\\] x: unknown section \\[bogus\\]" "[rod]\\n[bogus]\\nx = 1")
lp_bad_ini(input.unknown_key "s.ini:3: \\[rod\\] foo: unknown key" "[rod]\\nradius = 0.003\\nfoo = 1")
lp_bad_ini(input.malformed_number "s.ini:2: \\[rod\\] mu: 'abc' is not a number" "[rod]\\nmu = abc")
lp_bad_ini(input.trailing_garbage "s.ini:2: \\[bobs\\] m: '0.01kg' is not a number" "[bobs]\\nm = 0.01kg")
lp_bad_ini(input.light_mass_zero "s.ini:2: \\[bobs\\] m: light bob mass must be > 0" "[bobs]\\nm = 0")
lp_bad_ini(input.light_mass_negative "s.ini:3: \\[bobs\\] m: light bob mass must be > 0" "[bobs]\\n# comment\\nm = -0.1")
lp_bad_ini(input.heavy_mass_zero "s.ini:2: \\[bobs\\] M: heavy bob mass must be > 0" "[bobs]\\nM = 0")
lp_bad_ini(input.heavy_mass_negative "s.ini:2: \\[bobs\\] M: heavy bob mass must be > 0" "[bobs]\\nM = -1")
lp_bad_ini(input.string_mass_negative "s.ini:2: \\[string\\] mass: string mass must be >= 0" "[string]\\nmass = -0.001")
lp_bad_ini(input.mu_negative "s.ini:2: \\[rod\\] mu: friction coefficient must be >= 0" "[rod]\\nmu = -0.1")
lp_bad_ini(input.mu_static_negative "s.ini:2: \\[rod\\] mu_static: static friction" "[rod]\\nmu_static = -0.1")
lp_bad_ini(input.rod_radius_zero "s.ini:2: \\[rod\\] radius: rod radius must be > 0" "[rod]\\nradius = 0")
lp_bad_ini(input.rod_radius_negative "s.ini:2: \\[rod\\] radius: rod radius must be > 0" "[rod]\\nradius = -0.003")
lp_bad_ini(input.free_length_zero "s.ini:2: \\[release\\] free_length: free length must be > 0" "[release]\\nfree_length = 0")
lp_bad_ini(input.free_length_too_long "s.ini:4: \\[release\\] free_length: free length 0.8 m is longer than the string" "[string]\\nlength = 0.67\\n[release]\\nfree_length = 0.8")
lp_bad_ini(input.t_end_zero "s.ini:2: \\[run\\] t_end: t_end must be > 0" "[run]\\nt_end = 0")
lp_bad_ini(input.t_end_negative "s.ini:2: \\[run\\] t_end: t_end must be > 0" "[run]\\nt_end = -1")
lp_bad_ini(input.output_dt_zero "s.ini:2: \\[run\\] output_dt: output_dt must be > 0" "[run]\\noutput_dt = 0")
lp_bad_ini(input.output_dt_above_t_end "s.ini:3: \\[run\\] output_dt: output_dt 0.5 s is larger than t_end" "[run]\\nt_end = 0.3\\noutput_dt = 0.5")
lp_bad_ini(input.g_negative "s.ini:2: \\[run\\] g: g must be >= 0" "[run]\\ng = -9.8")
lp_bad_ini(input.rtol_zero "s.ini:2: \\[reduced\\] rtol: rtol must be in" "[reduced]\\nrtol = 0")
lp_bad_ini(input.unknown_preset "s.ini:2: \\[reduced\\] preset: 'best' is not one of: paper-code, paper, corrected" "[reduced]\\npreset = best")
lp_bad_ini(input.bad_bool "s.ini:2: \\[reduced\\] sticking: 'maybe' is not a boolean" "[reduced]\\nsticking = maybe")
lp_bad_ini(input.not_ini "s.ini:1: malformed line" "this is not ini")
# bobs.m = 0 and bobs.M = 0: a regular case of the massive preset only.
lp_bad_ini(input.light_mass_zero_needs_massive "s.ini:2: \\[bobs\\] m: light bob mass must be > 0 kg \\(got 0\\). m = 0, a string with no light bob, needs reduced.preset = massive" "[bobs]\\nm = 0")
lp_bad_ini(input.heavy_mass_zero_needs_massive "s.ini:2: \\[bobs\\] M: heavy bob mass must be > 0 kg \\(got 0\\). M = 0, a rope with no heavy bob, needs reduced.preset = massive" "[bobs]\\nM = 0")
lp_cli_case(input.massive_light_mass_negative 2 "--set bobs.m \\(argument 5\\): light bob mass must be >= 0 kg \\(got -1\\)"
            --absent t.csv -- reduced --preset massive --set bobs.m=-1 --out t.csv)
lp_cli_case(input.massive_no_light_bob_no_string 2 "--set string.mass \\(argument 7\\): with bobs.m = 0 the string is the whole light side"
            --absent t.csv -- reduced --preset massive --set bobs.m=0 --set string.mass=0 --set string.linear_density=0 --out t.csv)
lp_cli_case(input.massive_no_bobs_runs 0 "reduced \\(massive, arkode-dp\\)" --
            reduced --preset massive --set bobs.m=0 --set bobs.M=0 --set release.theta0=0 --set run.t_end=0.1 --out t.csv)
lp_cli_case(input.capsules_need_light_bob 2 "--set bobs.m \\(argument 5\\): bobs.m = 0 needs multibody.chain = beads"
            --absent t.csv -- multibody --preset massive --set bobs.m=0 --set multibody.chain=capsules --out t.csv)
lp_cli_case(input.set_negative_mass 2 "--set bobs.m \\(argument 3\\): light bob mass must be > 0"
            --absent t.csv -- reduced --set bobs.m=-1 --out t.csv)
lp_cli_case(input.set_unknown_key 2 "--set rod.diameter \\(argument 3\\): unknown key 'diameter'"
            --absent t.csv -- reduced --set rod.diameter=1 --out t.csv)
lp_cli_case(input.set_malformed 2 "expected section.key=value" --absent t.csv --
            reduced --set radius=1 --out t.csv)
lp_cli_case(input.set_overrides_file 2 "--set run.t_end \\(argument 5\\): t_end must be > 0"
            --ini "[run]\\nt_end = 0.3" --absent t.csv -- reduced --scenario s.ini --set run.t_end=0 --out t.csv)
lp_cli_case(input.missing_scenario_file 2 "nope.ini: cannot read scenario file" --absent t.csv --
            reduced --scenario nope.ini --out t.csv)
lp_cli_case(input.unknown_option 2 "unknown option '--bogus'" -- reduced --bogus)
lp_cli_case(input.unknown_command 2 "unknown command 'frobnicate'" -- frobnicate)
lp_cli_case(input.bad_preset_option 2 "--preset.*'best' is not one of" --absent t.csv --
            reduced --preset best --out t.csv)
lp_cli_case(input.unwritable_output 2 "no/such/dir/t.csv: cannot write output" --
            reduced --out no/such/dir/t.csv)
# Counts are whole numbers in range, not a number's leading digits.
lp_cli_case(input.sweep_threads_not_a_count 2 "--threads '2x': expected an integer from 1 to 1024"
            --absent s.csv -- sweep --vary bobs.mass_ratio=5:10:2 --threads 2x --out s.csv)
lp_cli_case(input.study_segments_not_a_count 2
            "--segments '150abc': expected an integer from 2 to 100000" --absent r --
            study experiment --segments 150abc --out-dir r)
# Every writing command checks its outputs before its run: exit 2 at once, nothing written.
foreach(case reduced multibody compare validate paper sweep study bench fit uncertainty)
  add_test(NAME output.unwritable_${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_probe.sh ${LP} ${case})
endforeach()
# A failed simulation: exit 3, what happened and when, nothing at --out.
lp_cli_case(sim.printed_mu_zero_fails 3 "failed at t = 0 s: eq. 21 as printed is 0/0 at mu = 0"
            --absent t.csv -- reduced --set rod.mu=0 --out t.csv)
lp_cli_case(sim.paper_wound_fails 3 "failed at t = 0\\.[0-9]+ s: the light bob is fully wound"
            --absent t.csv -- reduced --preset paper --set release.theta0=-1.5707963 --set bobs.M=0.4
            --set rod.radius=0.003 --set release.free_length=0.15 --set run.t_end=0.6 --out t.csv)
# Dormand-Prince (the default) cannot take back a stage that overshoots past
# a fully wound string (l < 0); the run goes on with CVODE and ends wound,
# as CVODE's does (8.9% of a 1000-point M/m x mu grid failed before).
lp_cli_case(sim.dp_winds_up_with_cvode 0 "cvode_from +0\\.399" --
            reduced --preset corrected --set bobs.M=0.09296326529 --set rod.mu=0.1631578947 --out t.csv)
# The same run's status line (cli_case.sh greps line by line, so one case each).
lp_cli_case(sim.dp_winds_up_with_cvode_ends_wound 0 "status +wound: the light bob reached the rod" --
            reduced --preset corrected --set bobs.M=0.09296326529 --set rod.mu=0.1631578947 --out t.csv)
lp_cli_case(sim.corrected_wound_stops 0 "status +wound: the light bob reached the rod" --
            reduced --preset corrected --set bobs.M=0.4 --set run.t_end=0.6 --out t.csv)
lp_test(test_scenario_files)
add_test(NAME scenario.files_match_builtins COMMAND test_scenario_files
         ${PROJECT_SOURCE_DIR}/scenarios/script.ini ${PROJECT_SOURCE_DIR}/scenarios/experiment.ini)
# The trajectory CSV has DESIGN.md's columns in order; the JSON summary parses.
add_test(NAME output.csv_columns_and_json COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_format.sh ${LP})
lp_test(test_paper_table)
add_test(NAME paper.published_column COMMAND test_paper_table
         ${PROJECT_SOURCE_DIR}/reference/paper_table.csv
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/paper_table_octave.csv)
add_test(NAME paper.published_column_cvode COMMAND test_paper_table
         ${PROJECT_SOURCE_DIR}/reference/paper_table.csv
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/paper_table_octave.csv cvode)
lp_cli_case(paper.reduced_columns 0 "wrote .*paper_table.md, paper_table.csv, paper_fig25.png" --
            paper --no-multibody --out-dir p)

lp_test(test_compare)
add_test(NAME compare.known_divergences COMMAND test_compare)
# lp compare rejects bad trajectories with file and line, exit 2.
set(HDR "t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle,tension_heavy")
set(ROW0 "0,0,0,0.5,0,-1.57,0,0.5,1.57,0.3")
set(ROW1 "0.1,-0.01,-0.2,0.5,-0.1,-1.2,1,0.49,1.9,0.3")
function(lp_bad_csv name pattern text)
  lp_cli_case(${name} 2 ${pattern} --file good.csv "${HDR}\\n${ROW0}\\n${ROW1}\\n"
              --file bad.csv "${text}" --absent r.json -- compare good.csv bad.csv --json r.json)
endfunction()
lp_bad_csv(compare.missing_column "bad.csv:1: missing required column 'tension_heavy'"
  "t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle\\n0,0,0,0,0,0,0,0,0\\n")
lp_bad_csv(compare.non_numeric "bad.csv:3: column heavy_y: 'abc' is not a number"
  "${HDR}\\n${ROW0}\\n0.1,abc,0,0,0,0,0,0,0,0\\n")
lp_bad_csv(compare.wrong_width "bad.csv:3: row has 9 fields, the header has 10"
  "${HDR}\\n${ROW0}\\n0.1,0,0,0,0,0,0,0,0\\n")
lp_bad_csv(compare.time_not_increasing "bad.csv:4: t 0.1 is not after the previous row's 0.1"
  "${HDR}\\n${ROW0}\\n${ROW1}\\n${ROW1}\\n")
lp_bad_csv(compare.nan_value "bad.csv:3: column theta: non-finite value 'nan'"
  "${HDR}\\n${ROW0}\\n0.1,0,0,0,0,nan,0,0,0,0\\n")
lp_bad_csv(compare.inf_value "bad.csv:3: column free_length: non-finite value 'inf'"
  "${HDR}\\n${ROW0}\\n0.1,0,0,0,0,0,0,inf,0,0\\n")
lp_bad_csv(compare.empty_file "bad.csv: empty file" "<empty>")
lp_bad_csv(compare.header_only "bad.csv: no data rows after the header" "${HDR}\\n")
lp_bad_csv(compare.truncated_row "bad.csv:3: row has 4 fields, the header has 10"
  "${HDR}\\n${ROW0}\\n0.1,-0.01,-0.2,0.")
lp_bad_csv(compare.no_overlap "do not overlap in time" "${HDR}\\n5,0,0,0,0,0,0,0,0,0\\n6,0,0,0,0,0,0,0,0,0\\n")
lp_cli_case(compare.unreadable 2 "nope.csv: cannot read" -- compare nope.csv nope2.csv)
lp_cli_case(compare.unknown_tol_channel 2 "--tol 'speed': unknown channel" --file a.csv "${HDR}\\n${ROW0}\\n${ROW1}\\n"
            -- compare a.csv a.csv --tol speed=1)
lp_cli_case(compare.tolerance_exceeded_exits_1 1 "heavy_y \\[m\\].*EXCEEDED"
            --file a.csv "${HDR}\\n${ROW0}\\n${ROW1}\\n"
            --file b.csv "${HDR}\\n0,0.5,0,0.5,0,-1.57,0,0.5,1.57,0.3\\n0.1,0.49,-0.2,0.5,-0.1,-1.2,1,0.49,1.9,0.3\\n"
            -- compare a.csv b.csv --tol heavy_y=0.1)
lp_cli_case(compare.writes_json_and_plot 0 "verdict +within" --file a.csv "${HDR}\\n${ROW0}\\n${ROW1}\\n"
            -- sh -c "${LP} compare a.csv a.csv --json r.json --plot p.png && test -s r.json && test -s p.png")
# lp validate against a given reference trajectory, and its ablation table.
lp_cli_case(validate.against_reference 0 "wrote ab/ablation.md and ablation.csv" --
            sh -c "${LP} reduced --preset paper --scenario ${PROJECT_SOURCE_DIR}/scenarios/experiment.ini --out ref.csv >/dev/null && ${LP} validate --reference ref.csv --out-dir v --ablate --ablation-dir ab && test -s v/validation.png && test -s v/report.json && grep -q 'omega = the script' ab/ablation.md")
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
# lp bench sweep runs both reduced methods on 1 and 2 threads (no timing asserted).
lp_cli_case(bench.sweep_quick 0 "ARKODE Dormand-Prince 5\\(4\\) \\| 2 \\|" -- bench sweep --quick --out-dir b)
lp_cli_case(sweep.bad_vary 2 "--vary rod.mu: expected start:stop:count" -- sweep --vary rod.mu=1:2 --out s.csv)
lp_cli_case(sweep.unknown_vary_key 2 "--vary rod.colour: unknown key" -- sweep --vary rod.colour=1,2 --out s.csv)
lp_cli_case(sweep.also_preset_columns 0 "massive_status,massive_final_drop" --
            sh -c "${LP} sweep --preset corrected --also-preset massive --vary string.mass_ratio=0.1,3 --out s.csv >/dev/null && head -1 s.csv")
lp_cli_case(sweep.also_preset_unknown 2 "--also-preset 'best': not a preset" --
            sweep --also-preset best --vary rod.mu=0.1,0.2 --out s.csv)
lp_cli_case(sweep.bad_shard 2 "--shard '3/2': expected K/N" -- sweep --vary rod.mu=0.1,0.2 --shard 3/2 --out s.csv)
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
# lp fit's bad input: exit 2, the file, line and key named, nothing written.
set(FX ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(TRK "#multi:\n\tlight bob\t\theavy bob\t\t\nt\tx\ty\tx\ty\t\n0\t0.5\t0\t-0.003\t-0.2\n")
function(lp_fit_bad name pattern)
  lp_cli_case(fit.input.${name} 2 ${pattern} --absent out/fit.json --absent out/fit.png ${ARGN})
endfunction()
lp_fit_bad(tracker_not_a_number "t.txt:5: track 'light bob', column y: 'abc' is not a number"
           --file t.txt "${TRK}0.0333\t0.49\tabc\t-0.003\t-0.21\n" --
           fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(tracker_time_backwards "t.txt:5: t 0 is not after the previous row's 0"
           --file t.txt "${TRK}0\t0.49\t0.01\t-0.003\t-0.21\n" --
           fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(tracker_half_a_mark "t.txt:5: track 'light bob' has x but not y"
           --file t.txt "${TRK}0.0333\t0.49\t\t-0.003\t-0.21\n" --
           fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(tracker_no_header "t.txt:3: a Tracker #multi: export needs its column header"
           --file t.txt "#multi:\n\ta\t\tb\t\t\n0\t1\t2\n" --
           fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(track_matches_no_bob "fit_tracker_one_track.csv:1: track 'mass A' matches no bob" --
           fit --data ${FX}/fit_tracker_one_track.csv --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(track_option_names_no_track "--track 'mass B': no Tracker file has a track of that name" --
           fit --data ${FX}/fit_tracker.txt --track "mass B=light" --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(track_option_malformed "--track 'mass A': expected NAME=heavy or NAME=light" --
           fit --data ${FX}/fit_tracker.txt --track "mass A" --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(free_unknown_key "--free rod.colour: unknown key" --
           fit --data ${FX}/fit_trajectory.csv --free rod.colour=0:1 --out-dir out)
lp_fit_bad(free_unbounded "--free rod.mu: unbounded: give its bounds as rod.mu=lo:hi" --
           fit --data ${FX}/fit_trajectory.csv --free rod.mu=0.3 --out-dir out)
lp_fit_bad(free_lo_above_hi "--free rod.mu: lo 0.5 is not below hi 0.1" --
           fit --data ${FX}/fit_trajectory.csv --free rod.mu=0.5:0.1 --out-dir out)
lp_fit_bad(free_not_real "--free reduced.preset: only real-valued keys can be fitted" --
           fit --data ${FX}/fit_trajectory.csv --free reduced.preset=0:1 --out-dir out)
lp_fit_bad(free_t0_without_series "--free data.t0: the release time needs time series" --
           fit --data ${PROJECT_SOURCE_DIR}/reference/paper_table.csv --free data.t0=0:1 --out-dir out)
lp_fit_bad(free_heavy_mass_with_table "--free bobs.M: a drop table sets M = mass_ratio x m" --
           fit --data ${PROJECT_SOURCE_DIR}/reference/paper_table.csv --free bobs.M=0.01:0.1 --out-dir out)
lp_fit_bad(trajectory_unknown_column "d.csv:2: column 'speed': the reduced model writes no such column"
           --file d.csv "t,speed\n0,1\n0.1,2\n" -- fit --data d.csv --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(trajectory_bad_sigma "d.csv:3: column heavy_y_sigma: '0' is not a sigma > 0"
           --file d.csv "t,heavy_y,heavy_y_sigma\n0,0,0.001\n0.1,-0.05,0\n" --
           fit --data d.csv --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(trajectory_orphan_sigma "d.csv:1: column 'theta_sigma' is the sigma of no column"
           --file d.csv "t,heavy_y,theta_sigma\n0,0,1\n" -- fit --data d.csv --free rod.mu=0.1:0.5)
lp_fit_bad(drop_table_ragged "d.csv:3: row has 2 fields, the header has 3"
           --file d.csv "mass_ratio,drop,sigma\n7.88,0.27,0.005\n12.92,0.36\n" --
           fit --data d.csv --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(drop_table_bad_ratio "d.csv:2: column mass_ratio: '-3' is not a ratio > 0"
           --file d.csv "mass_ratio,drop,sigma\n-3,0.27,0.005\n" -- fit --data d.csv --free rod.mu=0.1:0.5)
lp_fit_bad(too_few_values "the data hold 2 values for 2 free parameters"
           --file d.csv "mass_ratio,drop,sigma\n7.88,0.27,0.005\n12.92,0.36,0.005\n" --
           fit --data d.csv --free rod.mu=0.1:0.5 --free release.free_length=0.3:0.6 --out-dir out)
lp_fit_bad(not_data "d.txt:1: not measured data that lp fit reads" --file d.txt "hello\nworld\n" --
           fit --data d.txt --free rod.mu=0.1:0.5 --out-dir out)
lp_fit_bad(unwritable_out_dir "no/such/file/fit.json: cannot write output|cannot create directory" --file f "x" --
           fit --data ${FX}/fit_trajectory.csv --free rod.mu=0.1:0.5 --out-dir f/out)
lp_cli_case(fit.worked_example 0 "data.t0 +0.050" --
            sh -c "${LP} fit --data ${FX}/fit_tracker.txt --free rod.mu=0.1:0.5 --free release.free_length=0.3:0.6 --free data.t0=0:0.2 --out-dir out --quiet && test -s out/fit.json && test -s out/fit.png")
lp_cli_case(input.thick_wrap_needs_drape 2 "--set string.thick_wrap \\(argument 3\\): thick_wrap needs reduced.wrap_geometry = drape"
            --absent t.csv -- reduced --set string.thick_wrap=true --out t.csv)
lp_cli_case(sensitivity.unknown_key 2 "--keys rod.colour: unknown key" -- sensitivity --keys rod.colour)
lp_cli_case(uncertainty.unknown_key 2 "--uncertain rod.colour: unknown key" --absent u --
            uncertainty --uncertain rod.colour=0.1 --out-dir u)
lp_cli_case(uncertainty.bad_sigma 2 "--uncertain rod.mu: sigma '-1' is not a number > 0" --absent u --
            uncertainty --uncertain rod.mu=-1 --out-dir u)
lp_cli_case(uncertainty.bad_distribution 2 "distribution 'cauchy' is not normal or uniform" --absent u --
            uncertainty --uncertain rod.mu=0.01:cauchy --out-dir u)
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
lp_cli_case(animate.writes_gif_and_still 0 "wrote a.gif: 21 frames of 200x160 px" --
            sh -c "${LP} reduced --preset corrected --out r.csv >/dev/null && ${LP} animate r.csv --out a.gif --size 200x160 --fps 10 --slow 5 --still s.png --still-time 0.2 && head -c 6 a.gif | grep -q GIF89a && test -s s.png")
lp_cli_case(animate.nodes_of_another_run 2 "node positions of chain: its light bob .* the nodes of another run" --absent a.gif --
            sh -c "${LP} multibody --set run.t_end=0.004 --out m.csv --nodes n.csv >/dev/null && ${LP} multibody --set run.t_end=0.004 --set release.free_length=0.4 --out m2.csv >/dev/null && ${LP} animate m2.csv --nodes n.csv --out a.gif")
lp_cli_case(animate.bad_size 2 "--size '300': expected WIDTHxHEIGHT" --absent a.gif --
            animate nope.csv --size 300 --out a.gif)
lp_cli_case(animate.bad_fps 2 "--fps 0: must be in 1..50" --file r.csv "${HDR}\\n${ROW0}\\n${ROW1}\\n" --absent a.gif --
            animate r.csv --fps 0 --out a.gif)
lp_cli_case(animate.unreadable 2 "nope.csv: cannot read" --absent a.gif -- animate nope.csv --out a.gif)
lp_cli_case(multibody.nodes_columns 0 "t,x_0,y_0,x_1,y_1" --
            sh -c "${LP} multibody --set run.t_end=0.002 --nodes n.csv >/dev/null && head -1 n.csv | tr -d '\"' | cut -c1-40")
# cmake --install into a temporary prefix: the C example (pkg-config, CMake) and
# the pytest suite on the installed package (not in sanitizer builds).
if(NOT LP_SANITIZE AND NOT LP_FUZZ)
  add_test(NAME install.prefix COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_case.sh ${CMAKE_BINARY_DIR}
                                       ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE} ${LP_PYTHON_INSTALL_DIR})
  set_tests_properties(install.prefix PROPERTIES LABELS python)
endif()
