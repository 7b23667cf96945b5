#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every command that writes files checks that it can write them before its
# first step (lp_output_probe): with one output unwritable it exits 2 naming
# it, writes none of its other outputs, and has not started its run. Runs
# that would take minutes or hours (t_end = 100 s for the chain, the paper
# table with the chain, a study) must fail within the 20 s timeout; as root
# permissions are no obstacle, so the unwritable paths go through a regular
# file ("file/out.csv": not a directory) or a directory that does not exist.
#   output_probe.sh LP CASE
set -u
lp=$1 case=$2
# shellcheck source=tests/case_lib.sh
. "$(dirname "$0")/case_lib.sh"
in_temp_dir
echo "not a directory" > file
hdr="t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle,tension_heavy"
printf '%s\n0,0,0,0.5,0,-1.57,0,0.5,1.57,0.3\n0.1,-0.01,-0.2,0.5,-0.1,-1.2,1,0.49,1.9,0.3\n' \
  "$hdr" > a.csv
long=(--set run.t_end=100)
# expect PATTERN ARGS...: exit 2 within 20 s, PATTERN in stderr, nothing new on disk.
expect() {
  local pattern=$1
  shift
  local before after start end rc
  before=$(find . | sort)
  start=$(date +%s%N)
  timeout 20 "$lp" "$@" > out.txt 2> err.txt
  rc=$?
  end=$(date +%s%N)
  rm -f out.txt
  after=$(find . -name err.txt -prune -o -print | sort)
  cat err.txt
  [ $rc = 124 ] && fail "lp $* was still running after 20 s: the run started"
  [ $rc = 2 ] || fail "lp $*: exit $rc, want 2"
  grep -Eq -- "$pattern" err.txt || fail "lp $*: message does not match: $pattern"
  [ "$before" = "$after" ] || fail "lp $* left files: $(comm -13 <(echo "$before") <(echo "$after"))"
  rm -f err.txt
  echo "ok: lp $1 ... exit 2 in $(((end - start) / 1000000)) ms, nothing written"
}
case $case in
  reduced)
    expect "file/t.csv: cannot write output: Not a directory" reduced --out file/t.csv --json s.json
    expect "file/s.json: cannot write output" reduced --out t.csv --json file/s.json
    expect "no_such_dir/t.csv: cannot write output: No such file or directory" \
      reduced --out no_such_dir/t.csv
    expect "\\.: cannot write output: Is a directory" reduced --out . ;;
  multibody)
    expect "/nonexistent_dir/m.csv: cannot write output: No such file or directory" \
      multibody "${long[@]}" --out /nonexistent_dir/m.csv
    expect "file/m.json: cannot write output" multibody "${long[@]}" --out m.csv --json file/m.json ;;
  compare)
    expect "file/r.json: cannot write output" compare a.csv a.csv --plot p.png --json file/r.json
    expect "file/p.png: cannot write output" compare a.csv a.csv --json r.json --plot file/p.png ;;
  validate)
    expect "file/v: cannot create directory: Not a directory" validate "${long[@]}" --out-dir file/v
    mkdir v
    expect "file/ab: cannot create directory" validate "${long[@]}" --out-dir v --ablate \
      --ablation-dir file/ab ;;
  paper)
    expect "file/p: cannot create directory: Not a directory" paper --out-dir file/p ;;
  sweep)
    expect "file/s.csv: cannot write output: Not a directory" sweep --model multibody \
      "${long[@]}" --vary bobs.mass_ratio=4:40:100 --out file/s.csv
    lp_ok=$("$lp" sweep --vary rod.mu=0.1,0.2 --out s1.csv > /dev/null && echo yes)
    [ "$lp_ok" = yes ] || fail "a small sweep"
    expect "file/m.csv: cannot write output" sweep merge --out file/m.csv s1.csv ;;
  study)
    expect "file/st: cannot create directory" study mass-ratio --out-dir file/st ;;
  bench)
    expect "file/b: cannot create directory" bench multibody --out-dir file/b ;;
  fit)
    printf 'mass_ratio,drop,sigma\n7.88,0.27,0.005\n12.92,0.36,0.005\n' > d.csv
    expect "file/f.json: cannot write output" fit --model multibody "${long[@]}" --data d.csv \
      --free rod.mu=0.1:0.5 --json file/f.json
    expect "file/fo: cannot create directory" fit --data d.csv --free rod.mu=0.1:0.5 --out-dir file/fo
    expect "file/st: cannot create directory" study experiment --out-dir file/st ;;
  uncertainty)
    expect "file/u: cannot create directory" uncertainty --model multibody "${long[@]}" \
      --uncertain rod.mu=0.01 --out-dir file/u
    expect "file/u.json: cannot write output" uncertainty --uncertain rod.mu=0.01 --json file/u.json
    expect "file/s.json: cannot write output" sensitivity --model multibody "${long[@]}" \
      --json file/s.json ;;
  *) fail "unknown case $case" ;;
esac
