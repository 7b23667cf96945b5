#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the Release and the
# ASan+UBSan flavours, and runs ctest in both.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
mkdir -p "$root/build"
status=0
for flavour in release asan; do
  echo "== $flavour build"
  "$root/scripts/build.sh" "$flavour"
  echo "== $flavour tests"
  (cd "$root/build/$flavour" && ctest --output-on-failure -j "$(nproc)" --timeout 900) || status=1
done
[ $status = 0 ] && echo "test.sh: all tests passed in both builds" || echo "test.sh: FAILURES (see above)"
exit $status
