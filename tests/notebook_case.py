#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""examples/fit_your_video.ipynb runs from a clean kernel (nbconvert
--execute, in a scratch folder), shows its figures, and prints the CLI's
numbers: the fit's values and errors as `lp fit --json` gives them, the
drop's spread as `lp uncertainty --json`. The committed notebook holds no
outputs (nothing stale).

    notebook_case.py LP NOTEBOOK PYTHON"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

lp, notebook, python = sys.argv[1:4]
fail = lambda why: sys.exit("FAIL " + why)

committed = json.load(open(notebook))
for cell in committed["cells"]:
    if cell["cell_type"] == "code" and (cell.get("outputs") or cell.get("execution_count")):
        fail("the committed notebook holds outputs (strip them: they go stale)")

with tempfile.TemporaryDirectory() as d:
    shutil.copy(notebook, d)
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)  # the kernel's own inline backend draws the figures
    p = subprocess.run([python, "-m", "nbconvert", "--to", "notebook", "--execute",
                        "--ExecutePreprocessor.timeout=600", "--output", "ran.ipynb",
                        os.path.join(d, os.path.basename(notebook))],
                       cwd=d, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        fail("nbconvert --execute exited %d:\n%s" % (p.returncode, p.stderr[-3000:]))
    ran = json.load(open(os.path.join(d, "ran.ipynb")))
    text, images = "", 0
    for cell in ran["cells"]:
        for out in cell.get("outputs", []):
            if out["output_type"] == "error":
                fail("a cell raised %s: %s" % (out["ename"], out["evalue"]))
            if out["output_type"] == "stream":
                text += "".join(out["text"])
            images += "image/png" in out.get("data", {})
    if images < 5:
        fail("%d figures shown, want the data, the fit with its band, the CLI's fit.png, the "
             "drops' histogram and the animation's frame" % images)

    tracker = re.search(r"^(/.*fit_tracker\.txt)$", text, re.M).group(1)
    args = ["--free", "rod.mu=0.1:0.5", "--free", "release.free_length=0.3:0.6",
            "--free", "data.t0=0:0.2"]
    subprocess.run([lp, "fit", "--data", tracker, *args, "--quiet", "--json", "f.json"], cwd=d,
                   check=True, capture_output=True)
    cli = json.load(open(os.path.join(d, "f.json")))
    for par in cli["parameters"]:
        want = "%-20s = %.8g +- %.4g" % (par["key"], par["value"], par["stderr"])
        if want not in text:
            fail("the notebook does not print the CLI's fit: %r not in\n%s" % (want, text))
    mu, L = cli["parameters"][0], cli["parameters"][1]
    subprocess.run([lp, "uncertainty", "--uncertain", "rod.mu=%r" % mu["stderr"],
                    "--uncertain", "release.free_length=%r" % L["stderr"], "--samples", "500",
                    "--seed", "1", "--set", "rod.mu=%r" % mu["value"],
                    "--set", "release.free_length=%r" % L["value"], "--quiet", "--json",
                    "u.json"], cwd=d, check=True, capture_output=True)
    u = json.load(open(os.path.join(d, "u.json")))
    want = "mean %.5f m, std %.3g m" % (u["drop_mean"], u["drop_std"])
    if want not in text:
        fail("the notebook's drop is not the CLI's: %r not in\n%s" % (want, text))
    print("ok   the notebook ran from a clean kernel: %d figures; its fit and drop are the CLI's"
          % images)
