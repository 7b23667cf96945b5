#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite: installs what is missing, builds the Release and the
# ASan+UBSan flavours and runs ctest in both (the valgrind-labelled subset,
# the Slurm one (label cluster) and the long chain fits (label long) in the
# Release build only), then fuzzes the scenario loader and the CSV reader for
# FUZZ_SECONDS each (default 60) with libFuzzer. The Release ctest also runs
# the pytest suite and installs into a temporary prefix (install.prefix).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" fuzz python cluster
mkdir -p "$root/build"
jobs=$(nproc)
status=0
for flavour in release asan; do
  echo "== $flavour build"
  "$root/scripts/build.sh" "$flavour" > "$root/build/$flavour.build.log" 2>&1 \
    || { tail -40 "$root/build/$flavour.build.log"; exit 1; }
  echo "== $flavour tests"
  exclude=()
  [ "$flavour" = asan ] && exclude=(-LE 'valgrind|cluster|long')
  (cd "$root/build/$flavour" && ctest --output-on-failure -j "$jobs" --timeout 900 "${exclude[@]}") \
    || status=1
done
echo "== fuzzing"
"$root/scripts/fuzz.sh" "${FUZZ_SECONDS:-60}" || status=1
[ $status = 0 ] && echo "test.sh: all tests passed in both builds, fuzzers clean" \
  || echo "test.sh: FAILURES (see above)"
exit $status
