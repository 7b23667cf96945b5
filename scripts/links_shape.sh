#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The links preset's free string against the chain's at two points of
# free_string.md (Ms/m 3.16, M/m 5 and Ms/m 10, M/m 10; the experiment,
# lambda = Ms / length): the chain's joints (lp multibody --nodes) and the
# links' nodes (tests/reduced/links_shape) every 0.05 s to the links' arrest,
# one picture per point, and a row of each's lead and bow; writes
# results/sweeps/massive_string/links_shape.md and links_shape_*.png. Two
# chain runs, about a minute.
#   scripts/links_shape.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/release}
lp=$build/app/lp
drv=$build/tests/reduced/links_shape
chain_drv=$build/tests/multibody/mb_free_string
out=$here/results/sweeps/massive_string
for x in "$lp" "$drv" "$chain_drv"; do
  [ -x "$x" ] || { echo "no $x: build first (scripts/build.sh)" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
m=0.0039 S=0.67
rows=""
for pt in "3.16227766 5 3.16_5" "10 10 10_10"; do
  set -- $pt
  M=$(awk -v r="$2" -v m=$m 'BEGIN { printf "%.10g", r * m }')
  Ms=$(awk -v x="$1" -v m=$m 'BEGIN { printf "%.10g", x * m }')
  lam=$(awk -v x="$1" -v m=$m -v S=$S 'BEGIN { printf "%.10g", x * m / S }')
  sets=(bobs.M="$M" string.mass="$Ms" string.linear_density="$lam")
  "$lp" multibody --set "${sets[0]}" --set "${sets[1]}" --set "${sets[2]}" --nodes "$tmp/nodes.csv" \
    --out "$tmp/m.csv" > /dev/null
  label=$(awk -v x="$1" -v r="$2" 'BEGIN { printf "%.3g, %d", x, r }')
  links_row=$("$drv" --row "$label" --chain "$tmp/nodes.csv" --plot "$out/links_shape_$3.png" "${sets[@]}")
  chain_row=$("$chain_drv" --every 2 --row "$label" "${sets[@]}")
  rows="$rows$links_row
"
  chain_rows="${chain_rows:-}$chain_row
"
done
{
  cat <<'MD'
# The links' free string against the chain's

Regenerate with `scripts/links_shape.sh`. The experiment's setup, lambda = Ms / length; the
links preset at its defaults (K = 8 at both points by Ms/M, nodes at (j / K)^2 of the free
length; links_atol = 1e-3) and the chain at N = 250. `links_shape_3.16_5.png` and
`links_shape_10_10.png` draw the links' string (solid, its 9 nodes) over the chain's joints
(dashed, all 251, the wound ones on the rod) every 0.05 s up to the links' arrest.

Lead: the first link's direction (where the string leaves the rod) ahead of the chord from
the tangent point to the light bob, rad, report convention; bow: the largest distance of a
node from that chord over the free length (free_string.md measures the chain's the same
way).

### links

| Ms/m, M/m | links' arrest (time, drop) | largest lead (rad) | largest bow |
|---|---|---|---|
MD
  printf '%s' "$rows"
  cat <<'MD'

### the chain (tests/multibody/mb_free_string, as free_string.md)

| Ms/m, M/m | chain's arrest (time, drop) | lead at arrest (rad) | largest lead (rad) | bow at arrest | largest bow | smallest I ratio | smallest B ratio |
|---|---|---|---|---|---|---|---|
MD
  printf '%s' "$chain_rows"
} > "$tmp/links_shape.md"
mv "$tmp/links_shape.md" "$out/links_shape.md"
echo "wrote $out/links_shape.md, links_shape_3.16_5.png, links_shape_10_10.png"
