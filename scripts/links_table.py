#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""links.md from the study's sweep.csv (chain, corrected, massive), the links
sweep, the chain's N = 500 runs and the off-map runs (scripts/links_map.sh)."""
import csv
import sys


def drop(row, prefix):
    a = row.get(prefix + "_arrest_drop", "")
    return float(a) if a else float(row[prefix + "_final_drop"])


def key(x, r):
    return (round(float(x), 4), round(float(r), 4))


study, links_csv, conv_csv, off_csv, off_txt, seconds = sys.argv[1:7]
chain, massive, corrected, chain_status = {}, {}, {}, {}
for row in csv.DictReader(open(study)):
    k = key(row["string.mass_ratio"], row["bobs.mass_ratio"])
    chain[k] = drop(row, "multibody")
    corrected[k] = drop(row, "reduced")
    massive[k] = drop(row, "massive")
    chain_status[k] = row["multibody_status"]
links, links_status = {}, {}
for row in csv.DictReader(open(links_csv)):
    k = key(row["string.mass_ratio"], row["bobs.mass_ratio"])
    links[k] = drop(row, "reduced")
    links_status[k] = row["reduced_status"]
n500 = {}
for row in csv.DictReader(open(conv_csv)):
    n500[key(row["string.mass_ratio"], row["bobs.mass_ratio"])] = (float(row["drop"]), row["source"])

xs = sorted({k[0] for k in chain})
ys = sorted({k[1] for k in chain})


def pct(a, b):
    return 100 * (a - b) / b


print("# The links preset on the massive-string map\n")
print("Regenerate with `scripts/links_map.sh` (the links sweep; the chain, corrected and massive")
print("columns are `lp study massive-string`'s `sweep.csv` beside this file, the chain at its")
print("default N = 250). The experiment's setup, lambda = Ms / length, drop at arrest (else at")
print("the end), links at its defaults (K = 8, nodes at (j / K)^2 of l, rtol = atol = 1e-8,")
print("Dormand-Prince); `docs/reduced_links.md` derives the model.\n")
print(f"The 28 links runs took {seconds} s (lp sweep, 2 threads, this machine).\n")
print("| Ms/m | M/m | chain (m) | links (m) | links | massive | corrected | chain N = 500 (m) | links against N = 500 |")
print("|---|---|---|---|---|---|---|---|---|")
within, missed = 0, []
for x in xs:
    for y in ys:
        k = (x, y)
        c, l = chain[k], links[k]
        e = pct(l, c)
        conv = ""
        if k in n500:
            d5, src = n500[k]
            conv = f"{d5:.4f} ({pct(d5, c):+.1f}% from N = 250; {src}) | {pct(l, d5):+.1f}%"
        else:
            conv = " | "
        ok = abs(e) <= 3
        within += ok
        if not ok:
            missed.append((x, y, e, k in n500 and abs(pct(l, n500[k][0])) <= 3))
        print(f"| {x:g} | {y:g} | {c:.5f} | {l:.5f} | {e:+.1f}%{'' if ok else ' *'} | "
              f"{pct(massive[k], c):+.1f}% | {pct(corrected[k], c):+.1f}% | {conv} |")
print(f"\n{within} of {len(chain)} points within 3% of the chain at N = 250 (massive: "
      f"{sum(abs(pct(massive[k], chain[k])) <= 3 for k in chain)}, corrected: "
      f"{sum(abs(pct(corrected[k], chain[k])) <= 3 for k in chain)}). The others (*):\n")
for x, y, e, fixed in missed:
    print(f"- Ms/m = {x:g}, M/m = {y:g}: {e:+.1f}%" +
          (" of N = 250; within 3% of the chain at N = 500, which moved by more than links' miss"
           if fixed else ""))
print("\nThe chain is not converged in N there: from N = 250 to 500 its drop moves by the")
print("amount in the table, the same sign as links' difference and of its size. The links")
print("preset's own limit in K (Richardson from K = 16, 32: 0.08847 m at Ms/m 3.16, M/m 5;")
print("0.01441 m at 10, 5) lies within 0.5% and 0.8% of the chain at N = 500 there.\n")

print("## Off the map\n")
print("Points between and beyond the map's rows and columns, chosen after the default (K, the")
print("nodes' grading) was fixed; the chain at N = 250 (`chain_offmap.csv`).\n")
print("| Ms/m | M/m | chain (m) | links (m) | links | massive | corrected |")
print("|---|---|---|---|---|---|---|")
off = {}
for line in open(off_txt):
    x, r, p, d = line.split()
    off.setdefault(key(x, r), {})[p] = float(d)
finer = []
for row in csv.DictReader(open(off_csv)):
    k = key(row["string.mass_ratio"], row["bobs.mass_ratio"])
    if k not in off:
        continue
    if row["segments"] != "250":
        finer.append((k, int(row["segments"]), float(row["drop"])))
        continue
    c = float(row["drop"])
    o = off[k]
    print(f"| {k[0]:g} | {k[1]:g} | {c:.5f} | {o['links']:.5f} | {pct(o['links'], c):+.1f}% | "
          f"{pct(o['massive'], c):+.1f}% | {pct(o['corrected'], c):+.1f}% |")
base = {key(r["string.mass_ratio"], r["bobs.mass_ratio"]): float(r["drop"])
        for r in csv.DictReader(open(off_csv)) if r["segments"] == "250"}
for k, n, d in finer:
    print(f"\nAt Ms/m = {k[0]:g}, M/m = {k[1]:g} the chain at N = {n} gives {d:.5f} m "
          f"({pct(d, base[k]):+.1f}% from N = 250): links is {pct(off[k]['links'], d):+.1f}% of it.")
