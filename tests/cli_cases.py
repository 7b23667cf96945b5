#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The command line's cases, as one table: each runs lp in a fresh folder
and checks its exit code, a pattern (an extended regular expression, as
grep -E takes it) in a line of its stderr or stdout, and that a failed run
left nothing of its outputs behind.

    cli_cases.py --list                  the case names (ctest's)
    cli_cases.py LP SOURCE_DIR CASE      run one case

In a case's command and files, {lp} is the lp under test, {src} the source
tree and {fixtures} its tests/fixtures."""
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

HDR = "t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle,tension_heavy"
ROW0 = "0,0,0,0.5,0,-1.57,0,0.5,1.57,0.3"
ROW1 = "0.1,-0.01,-0.2,0.5,-0.1,-1.2,1,0.49,1.9,0.3"
HEAD = HDR + "\n" + ROW0 + "\n"
GOOD = HEAD + ROW1 + "\n"  # a valid two-row trajectory
# A Tracker #multi: export's header and first row, both bobs.
TRK = "#multi:\n\tlight bob\t\theavy bob\t\t\nt\tx\ty\tx\ty\t\n0\t0.5\t0\t-0.003\t-0.2\n"


def case(name, rc, pattern, cmd, files=None, absent=""):
    """cmd: lp's arguments as a string (split on white space) or a list; a
    list starting with sh runs a shell command instead."""
    return {"name": name, "rc": rc, "pattern": pattern, "files": files or {},
            "absent": absent.split(), "cmd": cmd.split() if isinstance(cmd, str) else cmd}


def bad_ini(name, pattern, ini, model="reduced"):
    """A scenario file the model must reject: exit 2, no trajectory."""
    return case(("multibody." if model == "multibody" else "") + name, 2, pattern,
                model + " --scenario s.ini --out t.csv", files={"s.ini": ini}, absent="t.csv")


def bad_csv(name, pattern, text):
    """A trajectory lp compare must reject: exit 2, no report."""
    return case("compare." + name, 2, pattern, "compare good.csv bad.csv --json r.json",
                files={"good.csv": GOOD, "bad.csv": text}, absent="r.json")


def fit_bad(name, pattern, cmd, files=None):
    """Input lp fit must reject before any run: exit 2, nothing written."""
    return case("fit.input." + name, 2, pattern, cmd, files=files,
                absent="out/fit.json out/fit.png")


def no_output(name, rc, pattern, cmd):
    """A run lp must refuse (exit 2) or fail (exit 3) without writing its
    trajectory: cmd is given --out t.csv, which must not appear."""
    return case(name, rc, pattern, cmd + " --out t.csv", absent="t.csv")


CASES = [
    bad_ini('input.unknown_section', r's.ini:3: \[bogus\] x: unknown section \[bogus\]', '[rod]\n[bogus]\nx = 1\n'),
    bad_ini('input.unknown_key', r's.ini:3: \[rod\] foo: unknown key', '[rod]\nradius = 0.003\nfoo = 1\n'),
    bad_ini('input.malformed_number', r"s.ini:2: \[rod\] mu: 'abc' is not a number", '[rod]\nmu = abc\n'),
    bad_ini('input.trailing_garbage', r"s.ini:2: \[bobs\] m: '0.01kg' is not a number", '[bobs]\nm = 0.01kg\n'),
    bad_ini('input.light_mass_zero', r's.ini:2: \[bobs\] m: light bob mass must be > 0', '[bobs]\nm = 0\n'),
    bad_ini('input.light_mass_negative', r's.ini:3: \[bobs\] m: light bob mass must be > 0', '[bobs]\n# comment\nm = -0.1\n'),
    bad_ini('input.heavy_mass_zero', r's.ini:2: \[bobs\] M: heavy bob mass must be > 0', '[bobs]\nM = 0\n'),
    bad_ini('input.heavy_mass_negative', r's.ini:2: \[bobs\] M: heavy bob mass must be > 0', '[bobs]\nM = -1\n'),
    bad_ini('input.string_mass_negative', r's.ini:2: \[string\] mass: string mass must be >= 0', '[string]\nmass = -0.001\n'),
    bad_ini('input.mu_negative', r's.ini:2: \[rod\] mu: friction coefficient must be >= 0', '[rod]\nmu = -0.1\n'),
    bad_ini('input.mu_static_negative', r's.ini:2: \[rod\] mu_static: static friction', '[rod]\nmu_static = -0.1\n'),
    bad_ini('input.rod_radius_zero', r's.ini:2: \[rod\] radius: rod radius must be > 0', '[rod]\nradius = 0\n'),
    bad_ini('input.rod_radius_negative', r's.ini:2: \[rod\] radius: rod radius must be > 0', '[rod]\nradius = -0.003\n'),
    bad_ini('input.free_length_zero', r's.ini:2: \[release\] free_length: free length must be > 0', '[release]\nfree_length = 0\n'),
    bad_ini('input.free_length_too_long', r's.ini:4: \[release\] free_length: free length 0.8 m is longer than the string', '[string]\nlength = 0.67\n[release]\nfree_length = 0.8\n'),
    bad_ini('input.t_end_zero', r's.ini:2: \[run\] t_end: t_end must be > 0', '[run]\nt_end = 0\n'),
    bad_ini('input.t_end_negative', r's.ini:2: \[run\] t_end: t_end must be > 0', '[run]\nt_end = -1\n'),
    bad_ini('input.output_dt_zero', r's.ini:2: \[run\] output_dt: output_dt must be > 0', '[run]\noutput_dt = 0\n'),
    bad_ini('input.output_dt_above_t_end', r's.ini:3: \[run\] output_dt: output_dt 0.5 s is larger than t_end', '[run]\nt_end = 0.3\noutput_dt = 0.5\n'),
    bad_ini('input.g_negative', r's.ini:2: \[run\] g: g must be >= 0', '[run]\ng = -9.8\n'),
    bad_ini('input.rtol_zero', r's.ini:2: \[reduced\] rtol: rtol must be in', '[reduced]\nrtol = 0\n'),
    bad_ini('input.unknown_preset', r"s.ini:2: \[reduced\] preset: 'best' is not one of: paper-code, paper, corrected", '[reduced]\npreset = best\n'),
    bad_ini('input.bad_bool', r"s.ini:2: \[reduced\] sticking: 'maybe' is not a boolean", '[reduced]\nsticking = maybe\n'),
    bad_ini('input.not_ini', 's.ini:1: malformed line', 'this is not ini\n'),
    bad_ini('input.light_mass_zero_needs_massive', r's.ini:2: \[bobs\] m: light bob mass must be > 0 kg \(got 0\). m = 0, a string with no light bob, needs reduced.preset = massive', '[bobs]\nm = 0\n'),
    bad_ini('input.heavy_mass_zero_needs_massive', r's.ini:2: \[bobs\] M: heavy bob mass must be > 0 kg \(got 0\). M = 0, a rope with no heavy bob, needs reduced.preset = massive', '[bobs]\nM = 0\n'),
    no_output('input.massive_light_mass_negative', 2, r'--set bobs.m \(argument 5\): light bob mass must be >= 0 kg \(got -1\)', 'reduced --preset massive --set bobs.m=-1'),
    no_output('input.massive_no_light_bob_no_string', 2, r'--set string.mass \(argument 7\): with bobs.m = 0 the string is the whole light side', 'reduced --preset massive --set bobs.m=0 --set string.mass=0 --set string.linear_density=0'),
    case('input.massive_no_bobs_runs', 0, r'reduced \(massive, arkode-dp\)', 'reduced --preset massive --set bobs.m=0 --set bobs.M=0 --set release.theta0=0 --set run.t_end=0.1 --out t.csv'),
    no_output('input.capsules_need_light_bob', 2, r'--set bobs.m \(argument 5\): bobs.m = 0 needs multibody.chain = beads', 'multibody --preset massive --set bobs.m=0 --set multibody.chain=capsules'),
    no_output('input.set_negative_mass', 2, r'--set bobs.m \(argument 3\): light bob mass must be > 0', 'reduced --set bobs.m=-1'),
    no_output('input.set_unknown_key', 2, r"--set rod.diameter \(argument 3\): unknown key 'diameter'", 'reduced --set rod.diameter=1'),
    no_output('input.set_malformed', 2, 'expected section.key=value', 'reduced --set radius=1'),
    case('input.set_overrides_file', 2, r'--set run.t_end \(argument 5\): t_end must be > 0', 'reduced --scenario s.ini --set run.t_end=0 --out t.csv', files={'s.ini': '[run]\nt_end = 0.3\n'}, absent='t.csv'),
    no_output('input.missing_scenario_file', 2, 'nope.ini: cannot read scenario file', 'reduced --scenario nope.ini'),
    case('input.unknown_option', 2, "unknown option '--bogus'", 'reduced --bogus'),
    case('input.unknown_command', 2, "unknown command 'frobnicate'", 'frobnicate'),
    no_output('input.bad_preset_option', 2, "--preset.*'best' is not one of", 'reduced --preset best'),
    case('input.unwritable_output', 2, 'no/such/dir/t.csv: cannot write output', 'reduced --out no/such/dir/t.csv'),
    case('input.sweep_threads_not_a_count', 2, "--threads '2x': expected an integer from 1 to 1024", 'sweep --vary bobs.mass_ratio=5:10:2 --threads 2x --out s.csv', absent='s.csv'),
    case('input.study_segments_not_a_count', 2, "--segments '150abc': expected an integer from 2 to 100000", 'study experiment --segments 150abc --out-dir r', absent='r'),
    no_output('sim.printed_mu_zero_fails', 3, 'failed at t = 0 s: eq. 21 as printed is 0/0 at mu = 0', 'reduced --set rod.mu=0'),
    no_output('sim.paper_wound_fails', 3, r'failed at t = 0\.[0-9]+ s: the light bob is fully wound', 'reduced --preset paper --set release.theta0=-1.5707963 --set bobs.M=0.4 --set rod.radius=0.003 --set release.free_length=0.15 --set run.t_end=0.6'),
    case('sim.dp_winds_up_with_cvode', 0, r'cvode_from +0\.399', 'reduced --preset corrected --set bobs.M=0.09296326529 --set rod.mu=0.1631578947 --out t.csv'),
    case('sim.dp_winds_up_with_cvode_ends_wound', 0, 'status +wound: the light bob reached the rod', 'reduced --preset corrected --set bobs.M=0.09296326529 --set rod.mu=0.1631578947 --out t.csv'),
    case('sim.corrected_wound_stops', 0, 'status +wound: the light bob reached the rod', 'reduced --preset corrected --set bobs.M=0.4 --set run.t_end=0.6 --out t.csv'),
    case('paper.reduced_columns', 0, 'wrote .*paper_table.md, paper_table.csv, paper_fig25.png', 'paper --no-multibody --out-dir p'),
    bad_csv('missing_column', "bad.csv:1: missing required column 'tension_heavy'", 't,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle\n0,0,0,0,0,0,0,0,0\n'),
    bad_csv('non_numeric', "bad.csv:3: column heavy_y: 'abc' is not a number", HEAD + '0.1,abc,0,0,0,0,0,0,0,0\n'),
    bad_csv('wrong_width', 'bad.csv:3: row has 9 fields, the header has 10', HEAD + '0.1,0,0,0,0,0,0,0,0\n'),
    bad_csv('time_not_increasing', "bad.csv:4: t 0.1 is not after the previous row's 0.1", GOOD + ROW1 + '\n'),
    bad_csv('nan_value', "bad.csv:3: column theta: non-finite value 'nan'", HEAD + '0.1,0,0,0,0,nan,0,0,0,0\n'),
    bad_csv('inf_value', "bad.csv:3: column free_length: non-finite value 'inf'", HEAD + '0.1,0,0,0,0,0,0,inf,0,0\n'),
    bad_csv('empty_file', 'bad.csv: empty file', ''),
    bad_csv('header_only', 'bad.csv: no data rows after the header', HDR + "\n"),
    bad_csv('truncated_row', 'bad.csv:3: row has 4 fields, the header has 10', HEAD + '0.1,-0.01,-0.2,0.'),
    bad_csv('no_overlap', 'do not overlap in time', HDR + "\n" + '5,0,0,0,0,0,0,0,0,0\n6,0,0,0,0,0,0,0,0,0\n'),
    case('compare.unreadable', 2, 'nope.csv: cannot read', 'compare nope.csv nope2.csv'),
    case('compare.unknown_tol_channel', 2, "--tol 'speed': unknown channel", 'compare a.csv a.csv --tol speed=1', files={'a.csv': GOOD}),
    case('compare.tolerance_exceeded_exits_1', 1, r'heavy_y \[m\].*EXCEEDED', 'compare a.csv b.csv --tol heavy_y=0.1', files={'a.csv': GOOD, 'b.csv': HDR + "\n0,0.5,0,0.5,0,-1.57,0,0.5,1.57,0.3\n0.1,0.49,-0.2,0.5,-0.1,-1.2,1,0.49,1.9,0.3\n"}),
    case('compare.writes_json_and_plot', 0, 'verdict +within', ['sh', '-c', '{lp} compare a.csv a.csv --json r.json --plot p.png && test -s r.json && test -s p.png'], files={'a.csv': GOOD}),
    case('validate.against_reference', 0, 'wrote ab/ablation.md and ablation.csv', ['sh', '-c', "{lp} reduced --preset paper --scenario {src}/scenarios/experiment.ini --out ref.csv >/dev/null && {lp} validate --reference ref.csv --out-dir v --ablate --ablation-dir ab && test -s v/validation.png && test -s v/report.json && grep -q 'omega = the script' ab/ablation.md"]),
    case('bench.sweep_quick', 0, r'ARKODE Dormand-Prince 5\(4\) \| 2 \|', 'bench sweep --quick --out-dir b'),
    case('sweep.bad_vary', 2, '--vary rod.mu: expected start:stop:count', 'sweep --vary rod.mu=1:2 --out s.csv'),
    case('sweep.unknown_vary_key', 2, '--vary rod.colour: unknown key', 'sweep --vary rod.colour=1,2 --out s.csv'),
    case('sweep.also_preset_columns', 0, 'massive_status,massive_final_drop', ['sh', '-c', '{lp} sweep --preset corrected --also-preset massive --vary string.mass_ratio=0.1,3 --out s.csv >/dev/null && head -1 s.csv']),
    case('sweep.also_preset_unknown', 2, "--also-preset 'best': not a preset", 'sweep --also-preset best --vary rod.mu=0.1,0.2 --out s.csv'),
    case('sweep.bad_shard', 2, "--shard '3/2': expected K/N", 'sweep --vary rod.mu=0.1,0.2 --shard 3/2 --out s.csv'),
    fit_bad('tracker_not_a_number', "t.txt:5: track 'light bob', column y: 'abc' is not a number", 'fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out', files={'t.txt': TRK + '0.0333\t0.49\tabc\t-0.003\t-0.21\n'}),
    fit_bad('tracker_time_backwards', "t.txt:5: t 0 is not after the previous row's 0", 'fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out', files={'t.txt': TRK + '0\t0.49\t0.01\t-0.003\t-0.21\n'}),
    fit_bad('tracker_half_a_mark', "t.txt:5: track 'light bob' has x but not y", 'fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out', files={'t.txt': TRK + '0.0333\t0.49\t\t-0.003\t-0.21\n'}),
    fit_bad('tracker_no_header', 't.txt:3: a Tracker #multi: export needs its column header', 'fit --data t.txt --free rod.mu=0.1:0.5 --out-dir out', files={'t.txt': '#multi:\n\ta\t\tb\t\t\n0\t1\t2\n'}),
    fit_bad('track_matches_no_bob', "fit_tracker_one_track.csv:1: track 'mass A' matches no bob", 'fit --data {fixtures}/fit_tracker_one_track.csv --free rod.mu=0.1:0.5 --out-dir out'),
    fit_bad('track_option_names_no_track', "--track 'mass B': no Tracker file has a track of that name", ['fit', '--data', '{fixtures}/fit_tracker.txt', '--track', 'mass B=light', '--free', 'rod.mu=0.1:0.5', '--out-dir', 'out']),
    fit_bad('track_option_malformed', "--track 'mass A': expected NAME=heavy or NAME=light", ['fit', '--data', '{fixtures}/fit_tracker.txt', '--track', 'mass A', '--free', 'rod.mu=0.1:0.5', '--out-dir', 'out']),
    fit_bad('free_unknown_key', '--free rod.colour: unknown key', 'fit --data {fixtures}/fit_trajectory.csv --free rod.colour=0:1 --out-dir out'),
    fit_bad('free_unbounded', '--free rod.mu: unbounded: give its bounds as rod.mu=lo:hi', 'fit --data {fixtures}/fit_trajectory.csv --free rod.mu=0.3 --out-dir out'),
    fit_bad('free_lo_above_hi', '--free rod.mu: lo 0.5 is not below hi 0.1', 'fit --data {fixtures}/fit_trajectory.csv --free rod.mu=0.5:0.1 --out-dir out'),
    fit_bad('free_not_real', '--free reduced.preset: only real-valued keys can be fitted', 'fit --data {fixtures}/fit_trajectory.csv --free reduced.preset=0:1 --out-dir out'),
    fit_bad('free_t0_without_series', '--free data.t0: the release time needs time series', 'fit --data {src}/reference/paper_table.csv --free data.t0=0:1 --out-dir out'),
    fit_bad('free_heavy_mass_with_table', '--free bobs.M: a drop table sets M = mass_ratio x m', 'fit --data {src}/reference/paper_table.csv --free bobs.M=0.01:0.1 --out-dir out'),
    fit_bad('trajectory_unknown_column', "d.csv:2: column 'speed': the reduced model writes no such column", 'fit --data d.csv --free rod.mu=0.1:0.5 --out-dir out', files={'d.csv': 't,speed\n0,1\n0.1,2\n'}),
    fit_bad('trajectory_bad_sigma', "d.csv:3: column heavy_y_sigma: '0' is not a sigma > 0", 'fit --data d.csv --free rod.mu=0.1:0.5 --out-dir out', files={'d.csv': 't,heavy_y,heavy_y_sigma\n0,0,0.001\n0.1,-0.05,0\n'}),
    fit_bad('trajectory_orphan_sigma', "d.csv:1: column 'theta_sigma' is the sigma of no column", 'fit --data d.csv --free rod.mu=0.1:0.5', files={'d.csv': 't,heavy_y,theta_sigma\n0,0,1\n'}),
    fit_bad('drop_table_ragged', 'd.csv:3: row has 2 fields, the header has 3', 'fit --data d.csv --free rod.mu=0.1:0.5 --out-dir out', files={'d.csv': 'mass_ratio,drop,sigma\n7.88,0.27,0.005\n12.92,0.36\n'}),
    fit_bad('drop_table_bad_ratio', "d.csv:2: column mass_ratio: '-3' is not a ratio > 0", 'fit --data d.csv --free rod.mu=0.1:0.5', files={'d.csv': 'mass_ratio,drop,sigma\n-3,0.27,0.005\n'}),
    fit_bad('too_few_values', 'the data hold 2 values for 2 free parameters', 'fit --data d.csv --free rod.mu=0.1:0.5 --free release.free_length=0.3:0.6 --out-dir out', files={'d.csv': 'mass_ratio,drop,sigma\n7.88,0.27,0.005\n12.92,0.36,0.005\n'}),
    fit_bad('not_data', 'd.txt:1: not measured data that lp fit reads', 'fit --data d.txt --free rod.mu=0.1:0.5 --out-dir out', files={'d.txt': 'hello\nworld\n'}),
    fit_bad('unwritable_out_dir', 'no/such/file/fit.json: cannot write output|cannot create directory', 'fit --data {fixtures}/fit_trajectory.csv --free rod.mu=0.1:0.5 --out-dir f/out', files={'f': 'x'}),
    case('fit.worked_example', 0, 'data.t0 +0.050', ['sh', '-c', '{lp} fit --data {fixtures}/fit_tracker.txt --free rod.mu=0.1:0.5 --free release.free_length=0.3:0.6 --free data.t0=0:0.2 --out-dir out --quiet && test -s out/fit.json && test -s out/fit.png']),
    no_output('input.thick_wrap_needs_drape', 2, r'--set string.thick_wrap \(argument 3\): thick_wrap needs reduced.wrap_geometry = drape', 'reduced --set string.thick_wrap=true'),
    case('sensitivity.unknown_key', 2, '--keys rod.colour: unknown key', 'sensitivity --keys rod.colour'),
    case('uncertainty.unknown_key', 2, '--uncertain rod.colour: unknown key', 'uncertainty --uncertain rod.colour=0.1 --out-dir u', absent='u'),
    case('uncertainty.bad_sigma', 2, "--uncertain rod.mu: sigma '-1' is not a number > 0", 'uncertainty --uncertain rod.mu=-1 --out-dir u', absent='u'),
    case('uncertainty.bad_distribution', 2, "distribution 'cauchy' is not normal or uniform", 'uncertainty --uncertain rod.mu=0.01:cauchy --out-dir u', absent='u'),
    case('animate.writes_gif_and_still', 0, 'wrote a.gif: 21 frames of 200x160 px', ['sh', '-c', '{lp} reduced --preset corrected --out r.csv >/dev/null && {lp} animate r.csv --out a.gif --size 200x160 --fps 10 --slow 5 --still s.png --still-time 0.2 && head -c 6 a.gif | grep -q GIF89a && test -s s.png']),
    case('animate.nodes_of_another_run', 2, 'node positions of chain: its light bob .* the nodes of another run', ['sh', '-c', '{lp} multibody --set run.t_end=0.004 --out m.csv --nodes n.csv >/dev/null && {lp} multibody --set run.t_end=0.004 --set release.free_length=0.4 --out m2.csv >/dev/null && {lp} animate m2.csv --nodes n.csv --out a.gif'], absent='a.gif'),
    case('animate.bad_size', 2, "--size '300': expected WIDTHxHEIGHT", 'animate nope.csv --size 300 --out a.gif', absent='a.gif'),
    case('animate.bad_fps', 2, r"--fps '0': expected a number in \[1, 50\]", 'animate r.csv --fps 0 --out a.gif', files={'r.csv': GOOD}, absent='a.gif'),
    case('animate.unreadable', 2, 'nope.csv: cannot read', 'animate nope.csv --out a.gif', absent='a.gif'),
    case('multibody.nodes_columns', 0, 't,x_0,y_0,x_1,y_1', ['sh', '-c', '{lp} multibody --set run.t_end=0.002 --nodes n.csv >/dev/null && head -1 n.csv | tr -d \'"\' | cut -c1-40']),
    bad_ini('multibody.input.segments_below_2', r's.ini:3: \[multibody\] segments: segments must be >= 2', '[multibody]\ndt = 4e-5\nsegments = 1\n', "multibody"),
    bad_ini('multibody.input.dt_zero', r's.ini:2: \[multibody\] dt: dt must be > 0', '[multibody]\ndt = 0\n', "multibody"),
    bad_ini('multibody.input.dt_negative', r's.ini:2: \[multibody\] dt: dt must be > 0', '[multibody]\ndt = -1e-4\n', "multibody"),
    bad_ini('multibody.input.dt_above_output_dt', r's.ini:4: \[multibody\] dt: dt 0.002 s is larger than output_dt', '[run]\noutput_dt = 0.001\n[multibody]\ndt = 0.002\n', "multibody"),
    bad_ini('multibody.input.string_radius_zero', r's.ini:2: \[string\] radius: string radius must be > 0', '[string]\nradius = 0\n', "multibody"),
    bad_ini('multibody.input.iterations_zero', r's.ini:3: \[multibody\] iterations: iterations must be >= 1', '[multibody]\nsolver = quick\niterations = 0\n', "multibody"),
    bad_ini('multibody.input.unknown_solver', r"s.ini:2: \[multibody\] solver: 'fast' is not one of: quick, step", '[multibody]\nsolver = fast\n', "multibody"),
    bad_ini('multibody.input.segments_not_integer', r"s.ini:2: \[multibody\] segments: '1.5e2' is not an integer", '[multibody]\nsegments = 1.5e2\n', "multibody"),
    bad_ini('multibody.input.beads_need_planar', r's.ini:2: \[multibody\] planar: chain = beads needs planar = true', '[multibody]\nplanar = false\n', "multibody"),
    bad_ini('multibody.input.beads_need_joint_contacts', r's.ini:3: \[multibody\] chain: chain = beads needs contact_point = joint', '[multibody]\ncontact_point = axis\nchain = beads\n', "multibody"),
    bad_ini('multibody.input.elastic_clashes_with_joint_stiffness', r's.ini:4: \[multibody\] joint_stiffness: clashes with string.elastic = true', '[string]\nelastic = true\n[multibody]\njoint_stiffness = 300\n', "multibody"),
    bad_ini('multibody.input.elastic_clashes_with_joint_damping', r's.ini:2: \[multibody\] joint_damping: clashes with string.elastic = true', '[multibody]\njoint_damping = 0.1\n[string]\nelastic = true\n', "multibody"),
    bad_ini('multibody.input.axial_stiffness_zero', r's.ini:2: \[string\] axial_stiffness: axial_stiffness must be > 0', '[string]\naxial_stiffness = 0\n', "multibody"),
    bad_ini('multibody.input.bend_negative', r's.ini:2: \[release\] bend: bend must be >= 0', '[release]\nbend = -0.01\n', "multibody"),
    bad_ini('multibody.input.bend_beyond_semicircle', r's.ini:2: \[release\] bend: bend 0.3 m must be below half the free length', '[release]\nbend = 0.3\n', "multibody"),
    bad_ini('multibody.input.air_density_negative', r's.ini:2: \[air\] density: air density must be >= 0', '[air]\ndensity = -1\n', "multibody"),
    bad_ini('multibody.input.bob_density_zero', r's.ini:2: \[bobs\] density: bob density must be > 0', '[bobs]\ndensity = 0\n', "multibody"),
    bad_ini('multibody.input.thick_wrap_needs_planar', r's.ini:5: \[string\] thick_wrap: thick_wrap needs multibody.planar', '[multibody]\nchain = capsules\nplanar = false\n[string]\nthick_wrap = true\n', "multibody"),

    no_output("multibody.input.set_segments", 2, r"--set multibody.segments \(argument 3\): segments must be >= 2", "multibody --set multibody.segments=0"),
    no_output("multibody.input.chain_cannot_wrap", 2, r"\[multibody\] segments: 40 segments of 0.0168 m cannot wrap", "multibody --set multibody.segments=40"),
    no_output("multibody.input.set_elastic_clash", 2, r"--set multibody.joint_stiffness \(argument 3\): clashes with string.elastic", "multibody --set multibody.joint_stiffness=300 --set string.elastic=true"),
    no_output("multibody.input.bend_vertical_free_side", 2, r"\[release\] bend: no bow of 0.01 m fits the free side .*vertical", "multibody --set release.theta0=0 --set release.bend=0.01"),
    no_output("multibody.input.thick_wrap_release_beyond_a_turn", 2, r"\[string\] thick_wrap: the release drape wraps 9.42478 rad", "multibody --set release.theta0=6.283185307179586 --set string.thick_wrap=true"),
    # An elastic chain still blows up where a rigid one does, and the guard
    # says by how much its gaps exceed what the tensions explain.
    no_output("multibody.sim.elastic_blowup_exit3", 3,
              r"failed at t = 0\.[0-9]+ s: the joints' gaps .* differ from the elastic stretch their tensions explain .*blew up",
              "multibody --set multibody.dt=1e-3 --set multibody.rotary_inertia_scale=1 --set multibody.auto_substep=false "
              "--set string.elastic=true"),
    # A blown-up chain: exit 3 naming the simulated time, nothing written; dt
    # far above the string's zig-zag stability limit (results/multibody/),
    # with the auto-substepping that would otherwise rescue it off.
    no_output("multibody.sim.blowup_exit3", 3, r"multibody model failed at t = 0\.[0-9]+ s: .*blew up",
              "multibody --set multibody.dt=1e-3 --set multibody.rotary_inertia_scale=1 --set multibody.auto_substep=false"),
    # The links preset's bad input: exit 2 naming the file or argument and the key.
    no_output("input.links_negative", 2,
              r"--set reduced.links \(argument 5\): links must be an integer from 1 to 64, or 0 for the "
              r"default by Ms / M \(got -1\)",
              "reduced --preset links --set reduced.links=-1"),
    no_output("input.links_too_many", 2,
              r"--set reduced.links \(argument 5\): links must be an integer from 1 to 64, or 0 for the "
              r"default by Ms / M \(got 1000000\)",
              "reduced --preset links --set reduced.links=1000000"),
    no_output("input.links_not_a_count", 2, r"--set reduced.links \(argument 5\): '8.5' is not an integer",
              "reduced --preset links --set reduced.links=8.5"),
    bad_ini("input.links_file_line",
            r"s.ini:3: \[reduced\] links: links must be an integer from 1 to 64, or 0 for the "
            r"default by Ms / M \(got -3\)",
            "[reduced]\npreset = links\nlinks = -3\n"),
    no_output("input.links_needs_preset", 2,
              r"--set reduced.links \(argument 5\): reduced.links is the links preset's; set "
              r"reduced.preset = links \(the preset is corrected\)",
              "reduced --preset corrected --set reduced.links=4"),
    no_output("input.links_no_thick_wrap", 2, r"--set string.thick_wrap \(argument 5\): the links preset has no thick wrap", "reduced --preset links --set string.thick_wrap=true"),
    case("input.links_no_sensitivities", 2, "the links preset has none",
         "sensitivity --preset links --keys rod.mu"),
    case("input.links_runs", 0, r"reduced \(links, arkode-dp\)",
         "reduced --preset links --set reduced.links=3 --set run.t_end=0.05 --out t.csv"),
    # The default K by Ms / M (reduced.links = 0): the report's string (Ms / M =
    # 0.013) runs straight, K = 1; a string half the heavy bob's mass, K = 8.
    case("input.links_default_straight", 0, r"^links +1 *$",
         "reduced --preset links --set run.t_end=0.05"),
    case("input.links_default_bent", 0, r"^links +8 *$",
         "reduced --preset links --set string.mass=0.0154 --set run.t_end=0.05"),
    no_output("input.links_atol_negative", 2,
              r"--set reduced.links_atol \(argument 5\): links_atol must be in \[0, 1\) \(got -1; 0: atol\)",
              "reduced --preset links --set reduced.links_atol=-1"),
    bad_ini("input.links_atol_file_line",
            r"s.ini:3: \[reduced\] links_atol: '1e-3rad' is not a number",
            "[reduced]\npreset = links\nlinks_atol = 1e-3rad\n"),
    no_output("input.links_atol_needs_preset", 2,
              r"--set reduced.links_atol \(argument 5\): reduced.links_atol is the links preset's; set "
              r"reduced.preset = links \(the preset is massive\)",
              "reduced --preset massive --set reduced.links_atol=1e-4"),
    # --also-preset repeated: each preset's columns in the order given; a --set
    # of a key one preset owns goes to that preset's runs alone.
    case("sweep.also_presets_columns", 0,
         "reduced_message,massive_status,.*,massive_message,links_status,links_final_drop",
         ["sh", "-c", "{lp} sweep --preset corrected --also-preset massive --also-preset links "
          "--vary string.mass_ratio=0.1,3 --set run.t_end=0.05 --out s.csv >/dev/null && head -1 s.csv"]),
    case("sweep.also_presets_comma", 0, "massive_message,links_status",
         ["sh", "-c", "{lp} sweep --also-preset massive,links --vary string.mass_ratio=0.1 "
          "--set run.t_end=0.05 --out s.csv >/dev/null && head -1 s.csv"]),
    case("sweep.also_preset_twice", 2, "--also-preset links: given twice",
         "sweep --also-preset links --also-preset links --vary rod.mu=0.1 --out s.csv", absent="s.csv"),
    case("sweep.also_preset_key_routed", 0, "1 point .* 0 failed",
         "sweep --preset corrected --also-preset links --set reduced.links=2 --vary bobs.mass_ratio=5 "
         "--set run.t_end=0.05 --out s.csv"),
    case("sweep.also_preset_key_checked", 2,
         r"--set reduced.links \(argument [0-9]+\): links must be an integer from 1 to 64",
         "sweep --preset corrected --also-preset links --set reduced.links=100 --vary bobs.mass_ratio=5 "
         "--out s.csv", absent="s.csv"),
    case("sweep.also_preset_key_no_run", 2,
         r"--set reduced.links \(argument [0-9]+\): reduced.links is the links preset's; set "
         r"reduced.preset = links \(the preset is corrected\)",
         "sweep --preset corrected --also-preset massive --set reduced.links=4 --vary bobs.mass_ratio=5 "
         "--out s.csv", absent="s.csv"),
    # Dormand-Prince's first step after the arrest overshoots into a stage the
    # links cannot be solved at, two output times past the last row written:
    # the run goes on with CVODE from that row and arrests (it used to fail,
    # CVODE refusing to start ahead of an output time still to be written).
    case("sim.links_fallback_with_output", 0, r"^status +arrested",
         "reduced --preset links --set bobs.M=0.078 --set string.mass=0.0039 "
         "--set string.linear_density=0.0058208955223880597 --out t.csv"),
]


def run(lp, src, c):
    subst = {"{lp}": shlex.quote(lp), "{src}": src, "{fixtures}": os.path.join(src, "tests", "fixtures")}

    def fill(text):
        for k, v in subst.items():
            text = text.replace(k, v)
        return text

    with tempfile.TemporaryDirectory() as d:
        for name, text in c["files"].items():
            with open(os.path.join(d, name), "w", newline="") as f:
                f.write(fill(text))
        cmd = [fill(a) for a in c["cmd"]]
        if cmd[0] != "sh":
            cmd = [lp] + cmd
        p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, errors="replace")
        ok = True
        if p.returncode != c["rc"]:
            print("FAIL: exit code %d, want %d" % (p.returncode, c["rc"]))
            ok = False
        lines = (p.stderr + "\n" + p.stdout).splitlines()
        if not any(re.search(c["pattern"], line) for line in lines):
            print("FAIL: no line of the output matches: %s" % c["pattern"])
            ok = False
        for f in c["absent"]:
            if glob.glob(os.path.join(d, f) + "*"):
                print("FAIL: %s left on disk after a failed run" % f)
                ok = False
        print("--- stderr:\n" + p.stderr, end="")
        if ok:
            print("ok: exit %d, message matches" % p.returncode)
        return 0 if ok else 1


def main():
    if sys.argv[1:] == ["--list"]:
        print("\n".join(c["name"] for c in CASES))
        return 0
    lp, src, name = sys.argv[1:4]
    matches = [c for c in CASES if c["name"] == name]
    if len(matches) != 1:
        print("cli_cases.py: %d cases named %s" % (len(matches), name))
        return 2
    return run(lp, src, matches[0])


if __name__ == "__main__":
    sys.exit(main())
