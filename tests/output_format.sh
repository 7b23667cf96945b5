#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# lp reduced writes docs/design.md's trajectory columns in order and a JSON summary
# that a JSON parser (python3's) accepts, with the drop equal to the CSV's,
# and the file permissions fopen would give (0666 less the umask).
set -eu
lp=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
umask 027
"$lp" reduced --out t.csv --json s.json > /dev/null
"$lp" compare t.csv t.csv --plot p.png > /dev/null
for f in t.csv s.json p.png; do
  mode=$(stat -c %a "$f")
  [ "$mode" = 640 ] || { echo "FAIL $f has mode $mode, want 640 (0666 less umask 027)"; exit 1; }
done
echo "ok   output modes 640 under umask 027 (csv, json, png), as fopen would give"
header=$(head -1 t.csv | tr -d '"')
want="t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle,tension_heavy"
case $header in
  "$want"*) echo "ok   header starts with the required columns" ;;
  *) echo "FAIL header: $header"; exit 1 ;;
esac
python3 - <<'PY'
import csv, json
rows = list(csv.DictReader(open("t.csv")))
s = json.load(open("s.json"))
last = float(rows[-1]["heavy_y"])
assert abs(-last - s["final_drop"]) < 1e-9, (last, s["final_drop"])
assert abs(float(rows[-1]["t"]) - 0.3) < 1e-12
print("ok   json final_drop", s["final_drop"], "matches the csv's last heavy_y")
PY
