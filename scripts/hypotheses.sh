#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The multibody chain's drop at arrest at the report's four mass ratios
# (scenarios/experiment.ini) with each hypothesis switch of issue 13 on alone
# at its plausible default, then all together: results/multibody/hypotheses.md.
#   scripts/hypotheses.sh [BUILD_DIR] [JOBS]
# BUILD_DIR defaults to build/release, JOBS (parallel runs, GNU parallel) to 2.
# 36 chain runs of 10-40 s each (N = 250); about 10 minutes on 2 cores.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build/release}" && pwd)
jobs=${2:-2}
lp=$build/app/lp
[ -x "$lp" ] || { echo "no $lp: build first (scripts/build.sh)" >&2; exit 2; }
command -v parallel > /dev/null || { echo "needs GNU parallel (scripts/setup.sh)" >&2; exit 2; }
out=$here/results/multibody/hypotheses.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# label|settings (space-separated section.key=value); the first row is the
# chain as it is.
cat > "$work/rows" <<'EOF'
baseline (every switch off)|
air drag (air 1.204 kg/m^3, bob_cd 0.47, string_cd 1.2, clay bobs 1700 kg/m^3)|air.drag=true
elastic string (EA 1400 N, damping 0.13 N s)|string.elastic=true
elastic string, soft (EA 300 N, damping 0.13 N s)|string.elastic=true string.axial_stiffness=300
bent release, bow 0.01 m|release.bend=0.01
bent release, bow 0.03 m|release.bend=0.03
bent release, bow 0.05 m|release.bend=0.05
thick wrap (string diameter 1 mm per turn)|string.thick_wrap=true
all four (drag, elastic 1400 N, bow 0.03 m, thick wrap)|air.drag=true string.elastic=true release.bend=0.03 string.thick_wrap=true
EOF
ratios="7.88 12.92 18.16 29.03"
m=0.0039 # the report's light bob, kg

row=0
while IFS='|' read -r label sets; do
  for r in $ratios; do
    M=$(python3 -c "print(repr($r * $m))")
    args="--scenario $here/scenarios/experiment.ini --set bobs.M=$M"
    for s in $sets; do args="$args --set $s"; done
    echo "$lp multibody $args --json $work/$row-$r.json --out $work/$row-$r.csv > $work/$row-$r.txt 2>&1 || true"
  done
  row=$((row + 1))
done < "$work/rows" > "$work/commands"
parallel -j "$jobs" < "$work/commands"

python3 "$here/scripts/hypotheses_table.py" "$work" "$here/reference/paper_table.csv" "$ratios" \
  > "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
