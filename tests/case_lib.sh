# SPDX-License-Identifier: GPL-3.0-or-later
# shellcheck shell=bash
# What the shell test scripts share; they source it before their cases:
#   . "$(dirname "$0")/case_lib.sh"
# It expects $lp (the lp under test) set by the script.

# fail MESSAGE: the case fails, saying why.
fail() { echo "FAIL: $*"; exit 1; }

# in_temp_dir: the case works in a temporary directory $dir, removed on exit.
in_temp_dir() {
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  cd "$dir" || exit 2
}

# interrupt_sweep SIGNAL OUT ROWS SWEEP_ARGS...: lp sweep SWEEP_ARGS on two
# threads into OUT in the background, sent SIGNAL once OUT's journal holds
# more than ROWS lines (or after 5 s, for the case to find out what it left);
# sets rc to the sweep's exit status.
# shellcheck disable=SC2034,SC2154 # rc is the caller's; lp is set by the script
interrupt_sweep() {
  local signal=$1 out=$2 rows=$3 pid
  shift 3
  "$lp" sweep "$@" --threads 2 --out "$out" > /dev/null &
  pid=$!
  for _ in $(seq 100); do
    [ -f "$out.journal" ] && [ "$(wc -l < "$out.journal")" -gt "$rows" ] && break
    sleep 0.05
  done
  kill -"$signal" $pid
  wait $pid
  rc=$?
}
