#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Configures and builds one flavour: release (build/release) or asan
# (build/asan, AddressSanitizer + UndefinedBehaviorSanitizer).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
flavour=${1:-release}
case $flavour in
  release) opts=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan) opts=(-DCMAKE_BUILD_TYPE=Debug -DLP_SANITIZE=ON) ;;
  *) echo "build.sh: unknown flavour $flavour (release|asan)" >&2; exit 2 ;;
esac
# The log goes beside the build tree, so the folder must exist before cmake makes it.
mkdir -p "$root/build"
cmake -S "$root" -B "$root/build/$flavour" "${opts[@]}" > "$root/build/$flavour.configure.log" 2>&1 \
  || { cat "$root/build/$flavour.configure.log"; exit 1; }
cmake --build "$root/build/$flavour" -j "$(nproc)"
