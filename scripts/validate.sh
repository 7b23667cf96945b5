#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job: installs what is missing, builds, and runs a validation of the
# default (experiment) scenario: both models, the divergence report, the plot.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
mkdir -p "$root/build"
"$root/scripts/build.sh" release > "$root/build/release.build.log" 2>&1 \
  || { cat "$root/build/release.build.log"; exit 1; }
exec "$root/build/release/app/lp" validate --out-dir "${1:-$root/results/validation}"
