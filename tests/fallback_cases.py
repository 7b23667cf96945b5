#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Dormand-Prince's hand-over to CVODE changes no physics. Where the light
bob winds fully, an explicit stage lands at l < 0 and the run goes on with
CVODE (the summary's cvode_from). The wound time and the trajectory must be
those of a run integrated with CVODE alone at rtol = atol = 1e-12, an
independent integration of the same equations: the winding within 5 us,
heavy_y within 1e-6 m and the light bob within 1e-4 m on every row, and no
row after the winding. It used to go on from the state ERK returned with
its failure, which could lie past the output time being written: the
winding came 0.2 to 0.3 ms late, and the last row held a later state than
its time.

    fallback_cases.py LP"""
import csv
import json
import os
import subprocess
import sys
import tempfile

LP = sys.argv[1]
# (M, mu) of the corrected preset on the report's experiment: light bobs that
# wind fully before the heavy one stops for good.
POINTS = [(0.093, 0.16), (0.095, 0.16), (0.099, 0.16), (0.103, 0.16)]
TIGHT = ["--set", "reduced.method=cvode", "--set", "reduced.rtol=1e-12", "--set",
         "reduced.atol=1e-12"]


def run(d, name, sets, *extra):
    out, js = os.path.join(d, name + ".csv"), os.path.join(d, name + ".json")
    p = subprocess.run([LP, "reduced", "--preset", "corrected", *sets, *extra, "--out", out,
                        "--json", js], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("FAIL %s: exit %d: %s" % (name, p.returncode, p.stderr))
    rows = list(csv.DictReader(open(out)))
    return json.load(open(js)), rows


failures = 0
with tempfile.TemporaryDirectory() as d:
    for M, mu in POINTS:
        sets = ["--set", "bobs.M=%g" % M, "--set", "rod.mu=%g" % mu]
        dp, dp_rows = run(d, "dp", sets)
        ref, ref_rows = run(d, "ref", sets, *TIGHT)
        what = "M = %g, mu = %g" % (M, mu)
        if "cvode_from" not in dp["extra"]:
            print("FAIL %s: no hand-over to CVODE (the case no longer tests it)" % what)
            failures += 1
            continue
        if not (dp["wound"] and ref["wound"]):
            print("FAIL %s: wound %s and %s" % (what, dp["wound"], ref["wound"]))
            failures += 1
            continue
        dt = dp["wound_time"] - ref["wound_time"]
        heavy = max(abs(float(a["heavy_y"]) - float(b["heavy_y"]))
                    for a, b in zip(dp_rows, ref_rows))
        light = max(((float(a["light_x"]) - float(b["light_x"])) ** 2 +
                     (float(a["light_y"]) - float(b["light_y"])) ** 2) ** 0.5
                    for a, b in zip(dp_rows, ref_rows))
        last = float(dp_rows[-1]["t"])
        ok = (abs(dt) < 5e-6 and heavy < 1e-6 and light < 1e-4 and len(dp_rows) == len(ref_rows)
              and last <= dp["wound_time"])
        print("%s %s: cvode_from %.6f s, wound %.6f s (CVODE at 1e-12: %.6f, %+.2e s), "
              "rows %d and %d, last %.3f s, max |heavy_y diff| %.2e m, light bob %.2e m"
              % ("ok  " if ok else "FAIL", what, dp["extra"]["cvode_from"], dp["wound_time"],
                 ref["wound_time"], dt, len(dp_rows), len(ref_rows), last, heavy, light))
        failures += not ok
sys.exit(1 if failures else 0)
