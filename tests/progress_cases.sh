#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Progress that fits where it goes: with stderr a file, lp fit, uncertainty,
# sweep, study and bench write no carriage return (no redrawn line), and on a
# terminal (script(1)'s pseudo-terminal) they draw one; --quiet silences it.
#   progress_cases.sh LP FIXTURES CASE
set -u
lp=$1 fx=$2 case=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 2
case $case in
  fit) args=(fit --data "$fx/fit_tracker.txt" --free rod.mu=0.1:0.5 --free data.t0=0:0.2) ;;
  uncertainty) args=(uncertainty --uncertain rod.mu=0.01 --samples 200 --out-dir u) ;;
  sweep) args=(sweep --vary bobs.mass_ratio=4:40:400 --out s.csv) ;;
  study) args=(study mass-ratio --set run.t_end=0.02 --out-dir st) ;;
  bench) args=(bench sweep --quick --out-dir b) ;;
  *) echo "progress_cases.sh: unknown case $case" >&2; exit 2 ;;
esac
fail() { echo "FAIL $case: $*"; exit 1; }
"$lp" "${args[@]}" > out.txt 2> err.txt || fail "exit $?: $(tail -3 err.txt)"
if grep -q $'\r' err.txt out.txt; then
  fail "a carriage return with stderr to a file: $(tr '\r' '|' < err.txt | head -c 300)"
fi
echo "ok   stderr to a file: no carriage return ($(wc -l < err.txt) plain lines)"
rm -rf u s.csv st b
# The terminal half needs script(1) and a pseudo-terminal to give it (a chroot
# without /dev/pts has none): without them only the file half is checked.
if ! command -v script > /dev/null; then
  echo "skip on a terminal: no script(1)"
elif ! script -qec true /dev/null > /dev/null 2>&1; then
  echo "skip on a terminal: script(1) cannot open a pseudo-terminal here"
else
  quoted=$(printf '%q ' "$lp" "${args[@]}")
  script -qec "$quoted > /dev/null" /dev/null > tty.txt 2>&1 || fail "on a terminal: exit $?"
  label="lp $case"
  [ "$case" = study ] && label="lp sweep" # the study's sweeps draw theirs
  grep -q $'\r'"$label" tty.txt || fail "no progress line on a terminal: $(tr '\r' '|' < tty.txt | head -c 300)"
  rm -rf u s.csv st b
  script -qec "$quoted --quiet > /dev/null" /dev/null > quiet.txt 2>&1 || fail "--quiet: exit $?"
  # A terminal ends its lines with CR LF; a redrawn line is a CR not before LF.
  if perl -0777 -ne 'exit(/\r(?!\n)/ ? 0 : 1)' quiet.txt; then
    fail "--quiet still draws: $(tr '\r' '|' < quiet.txt | head -c 300)"
  fi
  echo "ok   on a terminal: a progress line; --quiet: none"
fi
