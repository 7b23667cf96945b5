#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates results/reliability.md: what was thrown at the harness (fuzzed
# inputs, randomized physics runs, output faults, memory checks) and what
# survived. Usage: scripts/reliability.sh [FUZZ_SECONDS] [RANDOM_RUNS]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
fuzz_seconds=${1:-120}
random_runs=${2:-10000}
"$root/scripts/setup.sh" fuzz
"$root/scripts/build.sh" release > "$root/build/release.build.log" 2>&1
"$root/scripts/build.sh" asan > "$root/build/asan.build.log" 2>&1
out="$root/results/reliability.md"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
lp="$root/build/release/app/lp"
{
  echo "# Reliability: what was tried and what survived"
  echo
  echo "Regenerate with \`scripts/reliability.sh $fuzz_seconds $random_runs\` ($(date -u +%Y-%m-%d), $(nproc) cores)."
  echo
  echo "## Randomized physics runs (ASan + UBSan build)"
  echo
  echo "Scenarios drawn across and beyond the valid ranges (tests/test_random_reduced.c): masses over"
  echo "four decades and some zero or negative, mu 0..1.5 and some negative, rod radius 1e-5..1e-2 m"
  echo "and some zero, theta0 over and past the full circle, t_end up to 5 s, all presets and methods."
  echo "Each must end with exit 0 and finite output whose string length (free + wound - heavy side's"
  echo "growth) is conserved, or exit 2/3 with a message; never a crash, a hang or a NaN."
  echo
  line=$("$root/build/asan/tests/test_random_reduced" "$random_runs" 777 | grep TALLY)
  echo "| runs | completed | rejected (exit 2) | failed with a message (exit 3) | light bob wound | heavy bob arrested | slowest run (CPU s, ASan) | worst string-length residual |"
  echo "|---|---|---|---|---|---|---|---|"
  echo "$line" | sed -E 's/TALLY runs=([0-9]+) completed=([0-9]+) bad_input=([0-9]+) failed=([0-9]+) wound=([0-9]+) arrested=([0-9]+) max_cpu=([0-9.]+) geometry_residual=(.*)/| \1 | \2 | \3 | \4 | \5 | \6 | \7 | \8 |/'
  echo
  if [ -x "$root/build/asan/tests/test_random_multibody" ]; then
    line=$("$root/build/asan/tests/test_random_multibody" 200 99 | grep TALLY || true)
    echo "Multibody chain (small N): $line"
    echo
  fi
  echo "## Fuzzing (libFuzzer, ASan + UBSan, $fuzz_seconds s per target)"
  echo
  echo "| target | inputs executed | new coverage units | crashes, leaks, hangs |"
  echo "|---|---|---|---|"
} > "$tmp"
for kind in scenario csv; do
  work=$(mktemp -d)
  cp "$root/tests/fuzz/corpus/$kind/"* "$work/"
  cmake -S "$root" -B "$root/build/fuzz" -DCMAKE_C_COMPILER=clang -DLP_FUZZ=ON -DLP_OPENMP=OFF \
    -DCMAKE_BUILD_TYPE=Debug > /dev/null
  cmake --build "$root/build/fuzz" -j "$(nproc)" --target "fuzz_$kind" > /dev/null
  result="none"
  (cd "$work" && "$root/build/fuzz/tests/fuzz/fuzz_$kind" -max_total_time="$fuzz_seconds" -timeout=10 \
     -print_final_stats=1 "$work" > fuzz.log 2>&1) || result="**found** (see scripts/fuzz.sh)"
  runs=$(grep -o "number_of_executed_units: *[0-9]*" "$work/fuzz.log" | grep -o "[0-9]*$")
  units=$(grep -o "new_units_added: *[0-9]*" "$work/fuzz.log" | grep -o "[0-9]*$")
  echo "| $kind | ${runs:-?} | ${units:-?} | $result |" >> "$tmp"
  rm -rf "$work"
done
{
  echo
  echo "## Faults and bad input (ctest, Release build)"
  echo
  echo "| group | cases | passed |"
  echo "|---|---|---|"
  for group in input compare sim fault sweep valgrind fuzz; do
    log=$( (cd "$root/build/release" && ctest -R "^$group\\." 2>&1) || true)
    total=$(echo "$log" | grep -oE "tests passed, [0-9]+ tests failed out of [0-9]+" | grep -oE "[0-9]+$")
    failed=$(echo "$log" | grep -oE "[0-9]+ tests failed" | grep -oE "^[0-9]+")
    echo "| $group | ${total:-0} | $(( ${total:-0} - ${failed:-0} )) |"
  done
  echo
  echo "- input: one case per bad-input rule (unknown section or key, malformed numbers, impossible"
  echo "  values), each exit 2 naming file, line and key, with no output file."
  echo "- compare: every rejection rule of the trajectory reader (missing columns, non-numeric cells,"
  echo "  ragged or truncated rows, time not increasing, NaN/inf, empty files)."
  echo "- fault: a full disk (16 KiB tmpfs) and a read-only file system give exit 2 and leave earlier"
  echo "  results untouched; a sweep killed by SIGTERM keeps its finished rows and --resume completes it."
  echo "- valgrind: the CLI and library tests under memcheck, no invalid access or definite leak"
  echo "  (tests/valgrind.supp lists the font-stack caches under PLplot's cairo driver)."
} >> "$tmp"
mv "$tmp" "$out"
trap - EXIT
cat "$out"
