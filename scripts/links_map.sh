#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The links preset on the massive-string map (the experiment's setup, Ms/m
# 0.01-10 log x M/m 5, 10, 20, 40, lambda = Ms / length: lp study
# massive-string's grid) against the chain, massive and corrected of that
# study's sweep.csv, and off the map against chain runs of its own; writes
# results/sweeps/massive_string/links.md and links_sweep.csv. The chain's
# convergence in N at the points where links misses 3% comes from
# chain_convergence.csv beside them (--chain reruns those chains at N = 500:
# about 2 minutes each, one at a time). Without --chain: a few seconds.
#   scripts/links_map.sh [--chain] [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
rerun=0
if [ "${1:-}" = --chain ]; then rerun=1; shift; fi
build=${1:-$here/build/release}
lp=$build/app/lp
out=$here/results/sweeps/massive_string
[ -x "$lp" ] || { echo "no $lp: build first (scripts/build.sh)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
m=0.0039 S=0.67

chain_drop() { # Ms/m M/m N: the chain's drop at arrest (else at the end)
  local M Ms lam
  M=$(awk -v r="$2" -v m=$m 'BEGIN { printf "%.10g", r * m }')
  Ms=$(awk -v x="$1" -v m=$m 'BEGIN { printf "%.10g", x * m }')
  lam=$(awk -v x="$1" -v m=$m -v S=$S 'BEGIN { printf "%.10g", x * m / S }')
  "$lp" multibody --set bobs.M="$M" --set string.mass="$Ms" --set string.linear_density="$lam" \
    --set multibody.segments="$3" --json "$tmp/c.json" > /dev/null
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
print(s["arrest_drop"] if s["arrested"] else s["final_drop"], s["status"])' "$tmp/c.json"
}

start=$(date +%s.%N)
"$lp" sweep --preset links --vary string.mass_ratio=0.01:10:7:log --vary bobs.mass_ratio=5,10,20,40 \
  --out "$tmp/links_sweep.csv" > /dev/null
end=$(date +%s.%N)
map_seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
cp "$tmp/links_sweep.csv" "$out/links_sweep.csv"

# Off the map: points no choice was made on (K, the grading), the chain at N = 250.
offmap="2 7.5
5 15
0.5 30
6.5 8"
: > "$tmp/offmap.txt"
while read -r x r; do
  M=$(awk -v r="$r" -v m=$m 'BEGIN { printf "%.10g", r * m }')
  Ms=$(awk -v x="$x" -v m=$m 'BEGIN { printf "%.10g", x * m }')
  lam=$(awk -v x="$x" -v m=$m -v S=$S 'BEGIN { printf "%.10g", x * m / S }')
  for p in links massive corrected; do
    "$lp" reduced --preset "$p" --set bobs.M="$M" --set string.mass="$Ms" \
      --set string.linear_density="$lam" --json "$tmp/r.json" > /dev/null
    python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
print(sys.argv[2], sys.argv[3], sys.argv[4], s["arrest_drop"] if s["arrested"] else s["final_drop"])' \
      "$tmp/r.json" "$x" "$r" "$p" >> "$tmp/offmap.txt"
  done
  if [ -f "$out/chain_offmap.csv" ] && grep -q "^$x,$r," "$out/chain_offmap.csv" && [ $rerun = 0 ]; then
    :
  else
    read -r d st < <(chain_drop "$x" "$r" 250)
    grep -v "^$x,$r," "$out/chain_offmap.csv" 2> /dev/null > "$tmp/co.csv" || true
    echo "$x,$r,250,$d,$st" >> "$tmp/co.csv"
    { echo "string.mass_ratio,bobs.mass_ratio,segments,drop,status"; grep -v '^string' "$tmp/co.csv"; } > "$out/chain_offmap.csv"
  fi
done <<< "$offmap"
if [ $rerun = 1 ]; then
  { echo "string.mass_ratio,bobs.mass_ratio,segments,drop,source"
    for pt in "1 5" "3.16227766 5" "10 5" "3.16227766 10" "10 10" "10 20"; do
      set -- $pt
      read -r d st < <(chain_drop "$1" "$2" 500)
      echo "$1,$2,500,$d,lp multibody --set multibody.segments=500 ($st)"
    done; } > "$tmp/cc.csv"
  mv "$tmp/cc.csv" "$out/chain_convergence.csv"
fi
python3 "$here/scripts/links_table.py" "$out/sweep.csv" "$out/links_sweep.csv" \
  "$out/chain_convergence.csv" "$out/chain_offmap.csv" "$tmp/offmap.txt" "$map_seconds" \
  > "$tmp/links.md"
mv "$tmp/links.md" "$out/links.md"
echo "wrote $out/links.md, links_sweep.csv (the map took $map_seconds s)"
