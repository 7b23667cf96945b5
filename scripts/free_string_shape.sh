#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The chain's free light-side string against the straight one the massive
# preset assumes, over the massive-string grid (the experiment, lambda =
# Ms / length, as lp study massive-string): per point the chain's arrest, how
# far its string leaves the rod ahead of the chord (the lead), how far it bows,
# its moment of inertia and first moment against the straight string's, and
# the massive preset's drop error there. Writes
# results/sweeps/massive_string/free_string.md and the node shapes of two
# points (free_string_*.png). One chain at a time; about 5 minutes.
#   scripts/free_string_shape.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/release}
drv=$build/tests/multibody/mb_free_string
lp=$build/app/lp
out=$here/results/sweeps/massive_string
for x in "$drv" "$lp"; do
  [ -x "$x" ] || { echo "no $x: build first (scripts/build.sh)" >&2; exit 2; }
done
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
m=0.0039 S=0.67

massive_drop() { # M Ms lambda: the massive preset's drop at arrest (else at the end)
  "$lp" reduced --preset massive --set bobs.M="$1" --set string.mass="$2" \
    --set string.linear_density="$3" --json "$tmp/r.json" > /dev/null
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
print(s["arrest_drop"] if s["arrested"] else s["final_drop"])' "$tmp/r.json"
}

{
  cat <<'EOF'
# The chain's free string against a straight one

Regenerate with `scripts/free_string_shape.sh` (the chain's node positions,
`tests/multibody/mb_free_string`). The massive preset takes the free light-side
string as straight from its tangent point to the light bob (assumption A4 in
`reduced_model/reduced_massive.c`); here is what the chain's string does on the
massive-string grid (the experiment's setup, lambda = Ms / length), from release
to the heavy bob's arrest:

- lead: the direction in which the string leaves the rod (its first free link)
  minus the chord's, rad, report convention; the wrap the capstan holds with is
  larger than a straight string's by this much, so the rod grips e^{mu lead}
  times harder (1.15 at 0.55 rad);
- bow: the largest distance of a free joint from the chord, over the free length;
- I, B: the free side's moment of inertia about the tangent point and its
  first moment along the chord, over the straight string's (m l^2 + lambda l^3 / 3,
  m l + lambda l^2 / 2), their smallest values;
- massive: the massive preset's drop at arrest against the chain's.

| Ms/m, M/m | chain's arrest (time, drop) | lead at arrest (rad) | largest lead (rad) | bow at arrest | largest bow | smallest I ratio | smallest B ratio | massive's drop (m), error |
|---|---|---|---|---|---|---|---|---|
EOF
  for ms in 0.1 0.316227766 1 3.16227766 10; do
    for r in 5 10 20 40; do
      M=$(awk -v r=$r -v m=$m 'BEGIN { printf "%.10g", r * m }')
      Ms=$(awk -v x=$ms -v m=$m 'BEGIN { printf "%.10g", x * m }')
      lam=$(awk -v x=$ms -v m=$m -v S=$S 'BEGIN { printf "%.10g", x * m / S }')
      label=$(awk -v x=$ms -v r=$r 'BEGIN { printf "%.3g, %d", x, r }')
      plot=()
      case "$ms,$r" in
        3.16227766,5) plot=(--plot "$out/free_string_3.16_5.png") ;;
        10,10) plot=(--plot "$out/free_string_10_10.png") ;;
      esac
      rowtxt=$("$drv" --every 2 --row "$label" "${plot[@]}" bobs.M="$M" string.mass="$Ms" \
        string.linear_density="$lam")
      chain=$(printf '%s\n' "$rowtxt" | awk -F'|' '{ print $3 }' | awk -F', ' '{ print $2 }' | tr -d ' m')
      red=$(massive_drop "$M" "$Ms" "$lam")
      err=$(awk -v a="$red" -v b="$chain" 'BEGIN { if (b + 0 > 0) printf "%+.1f%%", 100 * (a - b) / b }')
      printf '%s %.5f, %s |\n' "$rowtxt" "$red" "$err"
    done
  done
  cat <<'EOF'

`free_string_3.16_5.png` and `free_string_10_10.png` draw the chain's free
string every 0.05 s up to the arrest with its chord: the part beyond a bend
stays horizontal and falls freely at g (its height follows g t^2 / 2), the bend
travels out from the rod, and only the string inside it swings round, steeper
than the chord where it leaves the rod. README's "The massive string" says what
this means for the straight-string model and why it carries no correction.
EOF
} > "$tmp/free_string.md"
mv "$tmp/free_string.md" "$out/free_string.md"
echo "wrote $out/free_string.md"
