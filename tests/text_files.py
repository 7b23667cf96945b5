#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Files as they arrive: every reader of user files takes a leading UTF-8
byte-order mark (Excel's "CSV UTF-8", Windows Notepad) and gives exactly
what the same file without it gives; a Windows-style Tracker export (mark,
CRLF, semicolons, decimal commas) fits as the tab-delimited original does;
UTF-16 text and NUL bytes are exit 2 naming the file and line.

    text_files.py LP SOURCE_DIR CASE   (CASE: scenario, trajectory, tracker,
                                        drop_table, utf16, nul)"""
import json
import os
import subprocess
import sys
import tempfile

BOM = b"\xef\xbb\xbf"


def lp(*args, cwd):
    return subprocess.run([LP, *args], cwd=cwd, capture_output=True)


def same_run(a, b, what):
    if a.returncode != 0 or b.returncode != 0:
        sys.exit("FAIL %s: exit %d and %d\n%s%s" % (what, a.returncode, b.returncode,
                                                    a.stderr.decode(), b.stderr.decode()))


def fit_values(report):
    r = json.load(open(report))
    return [(p["key"], p["value"], p["stderr"]) for p in r["parameters"]], r["chi2"], r["dof"]


def same_fit(d, plain, other, free, what, otherwise):
    """Fits the plain data file and the other one alike; their fits must be
    equal, every value exactly. Returns the fit's values."""
    a = lp("fit", "--data", plain, *free, "--json", "a.json", cwd=d)
    b = lp("fit", "--data", other, *free, "--json", "b.json", cwd=d)
    same_run(a, b, what)
    va, vb = fit_values(os.path.join(d, "a.json")), fit_values(os.path.join(d, "b.json"))
    if va != vb:
        sys.exit("FAIL %s fits otherwise: %s against %s" % (otherwise, vb, va))
    return va


def scenario(d):
    text = b"[rod]\nmu = 0.3\n[release]\nfree_length = 0.45\n"
    open(os.path.join(d, "plain.ini"), "wb").write(text)
    open(os.path.join(d, "bom.ini"), "wb").write(BOM + text.replace(b"\n", b"\r\n"))
    a = lp("reduced", "--scenario", "plain.ini", "--out", "a.csv", cwd=d)
    b = lp("reduced", "--scenario", "bom.ini", "--out", "b.csv", cwd=d)
    same_run(a, b, "scenario")
    if open(os.path.join(d, "a.csv"), "rb").read() != open(os.path.join(d, "b.csv"), "rb").read():
        sys.exit("FAIL a scenario file with a BOM and CRLF runs otherwise than without")
    print("ok   a scenario INI with a BOM and CRLF line ends gives the same trajectory, byte for byte")


def trajectory(d):
    a = lp("reduced", "--preset", "corrected", "--out", "a.csv", cwd=d)
    text = open(os.path.join(d, "a.csv"), "rb").read()
    open(os.path.join(d, "b.csv"), "wb").write(BOM + text)
    r = lp("compare", "a.csv", "b.csv", "--json", "r.json", "--tol", "heavy_y=1e-15", cwd=d)
    same_run(a, r, "trajectory")
    rep = json.load(open(os.path.join(d, "r.json")))
    worst = max(ch["max_abs"] for ch in rep["channels"].values())
    if worst != 0:
        sys.exit("FAIL a trajectory CSV with a BOM differs from itself by %g" % worst)
    print("ok   a trajectory CSV with a BOM compares identical to the same file without it")


def tracker(d):
    src = open(os.path.join(SRC, "tests", "fixtures", "fit_tracker.txt"), "rb").read()
    windows = BOM + src.replace(b".", b",").replace(b"\t", b";").replace(b"\n", b"\r\n")
    open(os.path.join(d, "plain.txt"), "wb").write(src)
    open(os.path.join(d, "windows.txt"), "wb").write(windows)
    free = ["--free", "rod.mu=0.1:0.5", "--free", "release.free_length=0.3:0.6",
            "--free", "data.t0=0:0.2", "--quiet"]
    va = same_fit(d, "plain.txt", "windows.txt", free, "tracker",
                  "the Windows-style Tracker export")
    print("ok   a Windows-style Tracker export (BOM, CRLF, semicolons, decimal commas) fits as "
          "the original: %s" % ", ".join("%s %.6g" % (k, v) for k, v, _ in va[0]))


def drop_table(d):
    src = open(os.path.join(SRC, "reference", "paper_table.csv"), "rb").read()
    open(os.path.join(d, "plain.csv"), "wb").write(src)
    open(os.path.join(d, "bom.csv"), "wb").write(BOM + src)
    free = ["--free", "rod.mu=0.05:0.6", "--quiet"]
    va = same_fit(d, "plain.csv", "bom.csv", free, "drop table", "the drop table with a BOM")
    print("ok   a drop table with a BOM fits as without it (%d dof)" % va[2])


def refused(d, make, want):
    """Every reader refuses the file with exit 2 and names its file and line."""
    readers = {
        "scenario": ("s.ini", ["reduced", "--scenario", "s.ini", "--out", "t.csv"]),
        "trajectory": ("a.csv", ["compare", "a.csv", "a.csv"]),
        "measured data": ("d.csv", ["fit", "--data", "d.csv", "--free", "rod.mu=0.1:0.5"]),
        "Tracker export": ("d.txt", ["fit", "--data", "d.txt", "--free", "rod.mu=0.1:0.5"]),
    }
    texts = {"s.ini": "[rod]\nmu = 0.3\n",
             "a.csv": "t,heavy_y,heavy_vy,light_x,light_y,theta,theta_dot,free_length,"
                      "wrap_angle,tension_heavy\n0,0,0,0.5,0,-1.57,0,0.5,1.57,0.3\n",
             "d.csv": "mass_ratio,drop,sigma\n7.88,0.27,0.005\n12.92,0.36,0.005\n",
             "d.txt": "#multi:\n\tlight bob\t\theavy bob\t\t\nt\tx\ty\tx\ty\t\n0\t0.5\t0\t0\t-0.2\n"}
    for what, (name, args) in readers.items():
        open(os.path.join(d, name), "wb").write(make(texts[name]))
        p = lp(*args, cwd=d)
        err = p.stderr.decode()
        if p.returncode != 2 or not any(name + ":" + line in err for line in want):
            sys.exit("FAIL %s %s: exit %d, %s" % (what, name, p.returncode, err))
        if os.path.exists(os.path.join(d, "t.csv")):
            sys.exit("FAIL %s: an output was left behind" % what)
        print("ok   %s: exit 2, %s" % (what, err.strip()))


def utf16(d):
    refused(d, lambda t: t.encode("utf-16"), ["1: the file is UTF-16 text"])


def nul(d):
    refused(d, lambda t: t.replace("\n", "\n\0", 1).encode(), ["2: a NUL byte"])


if __name__ == "__main__":
    LP, SRC, case = sys.argv[1:4]
    with tempfile.TemporaryDirectory() as tmp:
        globals()[case](tmp)
