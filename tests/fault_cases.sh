#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Output faults: a full disk (a 16 KiB tmpfs), a read-only file system and a
# sweep stopped by SIGTERM. Each must give a clear error (exit 2), leave no
# partial or temporary file, and leave an earlier result untouched.
# Needs root for mount; exits 77 (skipped) where mounting is impossible.
set -u
lp=$1 case=$2
# shellcheck source=tests/case_lib.sh
. "$(dirname "$0")/case_lib.sh"
dir=$(mktemp -d)
mnt="$dir/mnt"
mkdir -p "$mnt"
cd "$dir" || exit 2
cleanup() { umount "$mnt" 2>/dev/null; rm -rf "$dir"; }
trap cleanup EXIT
mount_tmpfs() {
  mount -t tmpfs -o "$1" tmpfs "$mnt" 2>/dev/null || { echo "skipped: cannot mount a tmpfs here"; exit 77; }
}
case $case in
  disk_full)
    mount_tmpfs size=16k
    echo "earlier result" > "$mnt/old.csv"
    before=$(md5sum < "$mnt/old.csv")
    "$lp" reduced --set run.output_dt=1e-4 --out "$mnt/old.csv" > /dev/null 2> err.txt
    rc=$?
    cat err.txt
    [ $rc = 2 ] || fail "exit $rc, want 2"
    grep -q "old.csv: cannot write output: No space left on device" err.txt || fail "message"
    [ "$(md5sum < "$mnt/old.csv")" = "$before" ] || fail "the earlier result was changed"
    [ "$(ls "$mnt")" = old.csv ] || fail "left behind: $(ls "$mnt")"
    "$lp" reduced --out "$mnt/new.csv" --json "$mnt/new.json" > /dev/null 2>&1
    [ -e "$mnt/new.json" ] && [ ! -e "$mnt/new.csv" ] && fail "json written although the csv failed"
    echo "ok: full disk gives exit 2, no partial file, the earlier result intact" ;;
  read_only)
    mount_tmpfs size=1m
    echo "earlier result" > "$mnt/old.csv"
    mount -o remount,ro "$mnt" || { echo "skipped: cannot remount read-only"; exit 77; }
    "$lp" reduced --out "$mnt/old.csv" > /dev/null 2> err.txt
    rc=$?
    cat err.txt
    [ $rc = 2 ] || fail "exit $rc, want 2"
    grep -q "old.csv: cannot write output: Read-only file system" err.txt || fail "message"
    [ "$(cat "$mnt/old.csv")" = "earlier result" ] || fail "the earlier result was changed"
    "$lp" paper --no-multibody --out-dir "$mnt/paper" > /dev/null 2> err.txt
    [ $? = 2 ] && grep -q "cannot create directory: Read-only file system" err.txt || fail "paper"
    echo "ok: read-only output gives exit 2 and changes nothing" ;;
  sweep_sigterm)
    grid=(--preset corrected --vary bobs.mass_ratio=3:40:100 --vary rod.mu=0.05:0.5:100)
    interrupt_sweep TERM s.csv 500 "${grid[@]}"
    [ "$rc" -ne 0 ] || fail "the sweep finished before SIGTERM"
    [ -e s.csv ] && fail "partial s.csv after SIGTERM"
    ls s.csv.tmp* 2> /dev/null && fail "temporary output left behind"
    rows=$(($(wc -l < s.csv.journal) - 1))
    "$lp" sweep "${grid[@]}" --threads 2 --resume --out s.csv > /dev/null || fail "resume"
    [ "$(wc -l < s.csv)" = 10001 ] || fail "resumed sweep is incomplete"
    echo "ok: SIGTERM after $rows rows (exit $rc), resumed to all 10000" ;;
  *) fail "unknown case $case" ;;
esac
