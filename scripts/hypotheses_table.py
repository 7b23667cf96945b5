# SPDX-License-Identifier: GPL-3.0-or-later
"""The table of scripts/hypotheses.sh: reads the runs' --json summaries and
writes results/multibody/hypotheses.md on stdout.
    hypotheses_table.py WORK_DIR PAPER_TABLE_CSV "RATIOS"
WORK_DIR holds `rows` (label|settings per line) and I-RATIO.json per run."""
import csv
import json
import sys

work, table, ratios = sys.argv[1], sys.argv[2], sys.argv[3].split()
rows = [line.rstrip("\n").split("|", 1) for line in open(f"{work}/rows")]
by_ratio = {f"{float(r['mass_ratio']):.2f}": (float(r["experiment_mean"]),
                                               float(r["experiment_uncertainty"]))
            for r in csv.DictReader(open(table))}
exp = [by_ratio[f"{float(r):.2f}"] for r in ratios]


def load(i, r):
    try:
        with open(f"{work}/{i}-{r}.json") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


runs = [[load(i, r) for r in ratios] for i in range(len(rows))]
drops = [[s["arrest_drop"] if s and s.get("arrest_drop") is not None else None for s in row]
         for row in runs]


def rise(v):
    return f"{v[-1] - v[0]:+.3f}" if v[0] is not None and v[-1] is not None else "n/a"


def settings(sets):
    return " ".join(f"`{x}`" for x in sets.split()) if sets.strip() else "(none)"


print("# The multibody chain's hypotheses at the report's mass ratios")
print()
print("Regenerate with `scripts/hypotheses.sh` (from the repository root, after "
      "`scripts/build.sh`; about 10 minutes on 2 cores).")
print()
print("The chain (bead chain, N = 250, dt = 4e-5 s) on the report's experiment "
      "(`scenarios/experiment.ini`: rod 3 mm, string 0.67 m, L = 0.5 m, released "
      "horizontally, mu = 0.257), M = (M/m) x 3.9 g, run to 0.4 s; each issue-13 switch on "
      "alone at its plausible default (`lp keys` and the README give each value's source), "
      "then all four together. The value is the heavy bob's drop when it first stops (the "
      "arrest), m; in brackets its change from the baseline, mm.")
print()
print("| hypothesis | settings | " + " | ".join(f"M/m {r}" for r in ratios)
      + " | rise 7.88 to 29.03 |")
print("|---|---|" + "---|" * len(ratios) + "---|")
print("| the report's experiment (mean +- uncertainty) | | "
      + " | ".join(f"{m:.3f} +- {u:.4f}" for m, u in exp) + f" | {rise([m for m, _ in exp])} |")
notes = []
for i, (label, sets) in enumerate(rows):
    cells = []
    for j, r in enumerate(ratios):
        s, d, b = runs[i][j], drops[i][j], drops[0][j]
        if d is None:
            cells.append(f"n/a ({s['status'] if s else 'no result'})")
            continue
        cells.append(f"{d:.4f}" + (f" ({1000 * (d - b):+.1f})" if i > 0 and b is not None else ""))
        if s["status"] != "arrested":
            notes.append(f"{label}, M/m {r}: status {s['status']}, final drop "
                         f"{s['final_drop']:.4f} m, drift after the arrest "
                         f"{s['extra'].get('drift_after_arrest', float('nan')):+.4f} m")
    print(f"| {label} | {settings(sets)} | " + " | ".join(cells) + f" | {rise(drops[i])} |")
print()
print("Deviation from the experiment's mean, %, and chi^2 over the four rows with the "
      "experiment's uncertainty as sigma:")
print()
print("| hypothesis | " + " | ".join(f"M/m {r}" for r in ratios) + " | chi^2 |")
print("|---|" + "---|" * len(ratios) + "---|")
for i, (label, _) in enumerate(rows):
    cells, chi2 = [], 0.0
    for j in range(len(ratios)):
        d, (m, u) = drops[i][j], exp[j]
        if d is None:
            cells.append("n/a")
            chi2 = float("nan")
            continue
        cells.append(f"{100 * (d / m - 1):+.1f}")
        chi2 += ((d - m) / u) ** 2
    print(f"| {label} | " + " | ".join(cells) + f" | {chi2:.0f} |")
print()
if notes:
    print("Runs whose heavy bob did not stay within 1 mm of its arrest to 0.4 s (the table "
          "gives the first stop; an elastic string lets the heavy bob rebound):")
    print()
    for n in notes:
        print(f"- {n}")
    print()


def wrap_at_arrest(i, r, s):
    """The wrap angle at the arrest time, interpolated in the run's CSV."""
    if not s or s.get("arrest_time") is None:
        return None
    try:
        with open(f"{work}/{i}-{r}.csv") as f:
            rows_ = [(float(x["t"]), float(x["wrap_angle"])) for x in csv.DictReader(f)]
    except (OSError, ValueError, KeyError):
        return None
    t = s["arrest_time"]
    for (t0, w0), (t1, w1) in zip(rows_, rows_[1:]):
        if t0 <= t <= t1:
            return w0 + (w1 - w0) * (t - t0) / (t1 - t0)
    return None


print("Wrap angle at the arrest, rad (2 pi = 6.283: the wound string's second layer starts "
      "there, so string.thick_wrap cannot move an arrest that comes before it):")
print()
print("| hypothesis | " + " | ".join(f"M/m {r}" for r in ratios) + " |")
print("|---|" + "---|" * len(ratios))
for i, (label, _) in enumerate(rows):
    cells = []
    for j, r in enumerate(ratios):
        w = wrap_at_arrest(i, r, runs[i][j])
        cells.append(f"{w:.3f}" if w is not None else "n/a")
    print(f"| {label} | " + " | ".join(cells) + " |")
print()
print("Wall time per run, s (one core each, two runs at a time on a shared 2-core machine):")
print()
print("| hypothesis | " + " | ".join(f"M/m {r}" for r in ratios) + " |")
print("|---|" + "---|" * len(ratios))
for i, (label, _) in enumerate(rows):
    print(f"| {label} | " + " | ".join(f"{s['wall_seconds']:.0f}" if s else "n/a"
                                       for s in runs[i]) + " |")
