#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# lp multibody writes docs/design.md's required columns in order, then its extras,
# one row per output time, and a JSON summary.
set -u
lp=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 2
"$lp" multibody --set multibody.segments=120 --set run.t_end=0.01 --out t.csv --json s.json > out.txt 2>&1
rc=$?
[ $rc = 0 ] || { echo "FAIL: exit $rc"; cat out.txt; exit 1; }
want="t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,wrap_angle,tension_heavy,energy,friction_work,stretch,rod_contacts,max_penetration,tension_light,tension_heavy_instant,tension_light_instant"
head=$(head -1 t.csv | tr -d '"\r')
[ "$head" = "$want" ] || { echo "FAIL: header $head"; exit 1; }
rows=$(($(wc -l < t.csv) - 1))
[ "$rows" = 11 ] || { echo "FAIL: $rows rows, want 11 (t = 0..0.01 s every 0.001 s)"; exit 1; }
grep -q '"model"' s.json || { echo "FAIL: no JSON summary"; exit 1; }
echo "ok: columns, $rows rows, JSON summary"
