#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzes the scenario loader and the trajectory CSV reader with libFuzzer
# (clang, ASan + UBSan) for SECONDS each (default 60), starting from the
# committed corpus in tests/fuzz/corpus/. A crash, leak, hang (10 s per input)
# or failed property stops with the reproducer printed; add it to the corpus
# as a regression file once fixed.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
"$root/scripts/setup.sh" fuzz
cmake -S "$root" -B "$root/build/fuzz" -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=Debug \
  -DLP_FUZZ=ON -DLP_OPENMP=OFF > "$root/build/fuzz.configure.log" 2>&1 \
  || { cat "$root/build/fuzz.configure.log"; exit 1; }
cmake --build "$root/build/fuzz" -j "$(nproc)" --target fuzz_scenario fuzz_csv > "$root/build/fuzz.build.log" 2>&1 \
  || { tail -30 "$root/build/fuzz.build.log"; exit 1; }
status=0
for kind in scenario csv; do
  work=$(mktemp -d)
  cp "$root/tests/fuzz/corpus/$kind/"* "$work/"
  echo "== fuzz_$kind for ${seconds} s from $(ls "$work" | wc -l) seeds"
  if ! (cd "$work" && "$root/build/fuzz/tests/fuzz/fuzz_$kind" -max_total_time="$seconds" \
        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$work" > fuzz.log 2>&1); then
    status=1
    tail -40 "$work/fuzz.log"
    ls "$work"/crash-* "$work"/leak-* "$work"/timeout-* 2>/dev/null | head
    for f in "$work"/crash-* "$work"/leak-* "$work"/timeout-*; do
      [ -f "$f" ] && { echo "--- reproducer $f:"; od -c "$f" | head -20; }
    done
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$work/fuzz.log" || true
  fi
  rm -rf "$work"
done
exit $status
