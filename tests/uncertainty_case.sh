#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# lp uncertainty's Monte Carlo against linear propagation: at sigmas small
# enough for the drop to be linear in the inputs (rod.mu 0.002, L 2 mm, m
# 1% normal; theta0 0.01 rad uniform), the sample standard deviation of 4000
# samples must match sqrt(sum (d drop/d key sigma)^2) from CVODES'
# sensitivities within 5% (the sample sd's own error is 1.1%), its mean the
# unperturbed drop within a tenth of the spread (the curvature shifts it by
# about two standard errors of the mean); and the run is the same on 1 and 2
# threads, byte for byte.
set -u
lp=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 2
args=(--uncertain rod.mu=0.002 --uncertain release.free_length=0.002 --uncertain bobs.m=3.9e-5
      --uncertain release.theta0=0.01:uniform --samples 4000 --seed 7)
"$lp" uncertainty "${args[@]}" --threads 1 --json one.json --out-dir one > one.txt || { cat one.txt; exit 1; }
"$lp" uncertainty "${args[@]}" --threads 2 --json two.json --out-dir two > two.txt || exit 1
cat one.txt
cmp one.json two.json && cmp one/samples.csv two/samples.csv || { echo "FAIL: 1 and 2 threads differ"; exit 1; }
drop=$("$lp" reduced --preset corrected | sed -n 's/.*after a drop of \([0-9.]*\) m.*/\1/p')
python3 - "$drop" <<'PY'
import json, sys
d = json.load(open("one.json"))
mc, lin, mean, n = d["drop_std"], d["drop_std_linear"], d["drop_mean"], d["ran"]
drop = float(sys.argv[1])
ratio = mc / lin
print(f"MC std {mc:.6g} m, linear {lin:.6g} m, ratio {ratio:.4f}; mean {mean:.6f} m against {drop:.6f} m "
      f"({(mean - drop) / (mc / n ** 0.5):+.2f} standard errors of the mean)")
ok = abs(ratio - 1) < 0.05 and abs(mean - drop) < 0.1 * mc and n == 4000
print("ok" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
