# SPDX-License-Identifier: GPL-3.0-or-later
"""fit, sensitivity, uncertainty and animate: the CLI's reports and files,
from the same inputs, and its messages on bad input."""
import csv
import filecmp
import json
import os
import threading
import time

import numpy as np
import pytest

import looping_pendulum as lp
from conftest import quick

TRACKER_FREE = {"rod.mu": (0.1, 0.5), "release.free_length": (0.3, 0.6), "data.t0": (0, 0.2)}
TRACKER_ARGS = ["--free", "rod.mu=0.1:0.5", "--free", "release.free_length=0.3:0.6",
                "--free", "data.t0=0:0.2"]


def without_wall(report):
    r = dict(report)
    r.pop("wall_seconds", None)
    if "starts" in r:
        r["starts"] = [{k: v for k, v in s.items() if k != "wall_seconds"} for s in r["starts"]]
    return r


def fixture(source_dir, name):
    return os.path.join(source_dir, "tests", "fixtures", name)


def test_fit_of_a_tracker_file_is_the_cli(cli, tmp_path, source_dir):
    data = fixture(source_dir, "fit_tracker.txt")
    f = lp.fit(data, TRACKER_FREE)
    cli("fit", "--data", data, *TRACKER_ARGS, "--quiet", "--json", tmp_path / "cli.json")
    assert without_wall(f.report) == without_wall(json.load(open(tmp_path / "cli.json")))
    # The values, errors and chi2 to the last digit, and what lp fit prints
    # (but for its cost line, which holds the wall time).
    assert f.values == {p["key"]: p["value"] for p in f.report["parameters"]}
    printed = cli("fit", "--data", data, *TRACKER_ARGS, "--quiet").stdout
    strip = lambda text: [l for l in text.splitlines() if not l.startswith("cost")]
    assert strip(f.text) == strip(printed)
    assert f.converged and f.dof == 45 - 3
    s = np.array([f.stderr[k] for k in f.keys])
    assert np.allclose(np.diag(f.covariance), s * s)
    assert np.allclose(np.diag(f.correlation), 1)
    assert len(f.residuals["residual"]) == 45
    assert set(f.residuals["channel"]) == {"light_x", "light_y", "heavy bob y (rod frame)"}
    f.plot(tmp_path / "fit.png")
    assert open(tmp_path / "fit.png", "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def test_fit_of_columns_is_the_fit_of_their_file(source_dir):
    path = fixture(source_dir, "fit_trajectory.csv")
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    columns = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    free = {"rod.mu": (0.05, 0.6), "release.free_length": (0.3, 0.6)}
    a, b = lp.fit(path, free), lp.fit(columns, free)
    assert a.values == b.values and a.stderr == b.stderr and a.chi2 == b.chi2
    # A column measured only at some times: NaN where it was not.
    partial = dict(columns)
    partial["light_x"] = columns["light_x"].copy()
    partial["light_x"][::2] = np.nan
    c = lp.fit(partial, free)
    assert len(c.residuals["t"]) == len(a.residuals["t"]) - (len(rows) + 1) // 2


def test_fit_of_the_drop_table_is_the_cli(cli, tmp_path, source_dir):
    table = os.path.join(source_dir, "reference", "paper_table.csv")
    f = lp.fit(table, {"rod.mu": (0.05, 0.6)}, reading="drop", starts=2)
    cli("fit", "--data", table, "--free", "rod.mu=0.05:0.6", "--reading", "drop", "--starts", 2,
        "--quiet", "--json", tmp_path / "cli.json")
    assert without_wall(f.report) == without_wall(json.load(open(tmp_path / "cli.json")))
    assert f.dof == 24 - 1  # the report's 24 trials


def test_sensitivity_is_the_cli(cli, tmp_path):
    s = lp.sensitivity(keys=["rod.mu", "bobs.M", "release.free_length"], check=True)
    cli("sensitivity", "--keys", "rod.mu,bobs.M,release.free_length", "--check", "--json",
        tmp_path / "cli.json")
    assert s.report == json.load(open(tmp_path / "cli.json"))
    assert s.derivative["rod.mu"] < 0 < s.derivative["bobs.M"]  # friction holds, weight pulls


def test_uncertainty_is_the_cli(cli, tmp_path):
    u = lp.uncertainty({"rod.mu": 0.01, "release.free_length": (0.002, "uniform")}, samples=200,
                       seed=7, threads=1)
    cli("uncertainty", "--uncertain", "rod.mu=0.01", "--uncertain",
        "release.free_length=0.002:uniform", "--samples", 200, "--seed", 7, "--quiet",
        "--out-dir", tmp_path / "cli")
    assert u.report == json.load(open(tmp_path / "cli" / "uncertainty.json"))
    u.write(tmp_path / "py")
    assert filecmp.cmp(tmp_path / "py" / "samples.csv", tmp_path / "cli" / "samples.csv",
                       shallow=False)
    assert len(u.samples["sample"]) == 200 and len(u.drops) == u.report["ran"]
    assert np.isclose(np.std(u.drops, ddof=1), u.report["drop_std"])
    two = lp.uncertainty({"rod.mu": 0.01, "release.free_length": (0.002, "uniform")},
                         samples=200, seed=7, threads=2)
    assert two.report == u.report  # the same numbers whatever the thread count
    band = u.band
    assert set(band) == {"t", "p05", "median", "p95"}
    assert np.all(band["p05"] <= band["median"]) and np.all(band["median"] <= band["p95"])


def test_animate_writes_the_clis_gif(cli, tmp_path):
    r = lp.run("reduced", preset="corrected")
    r.write_csv(tmp_path / "r.csv")
    frames = lp.animate(r, tmp_path / "py.gif", fps=10, slow=5, size=(200, 160))
    out = cli("animate", tmp_path / "r.csv", "--out", tmp_path / "cli.gif", "--fps", 10,
              "--slow", 5, "--size", "200x160").stdout
    assert out.startswith("wrote %s: %d frames" % (tmp_path / "cli.gif", frames))
    assert filecmp.cmp(tmp_path / "py.gif", tmp_path / "cli.gif", shallow=False)
    assert lp.animate(str(tmp_path / "r.csv"), tmp_path / "path.gif", fps=10, slow=5,
                      size=(200, 160)) == frames


@pytest.mark.parametrize("call,args", [
    (lambda d: lp.fit(d, {"rod.colour": (0, 1)}), ["--free", "rod.colour=0:1"]),
    (lambda d: lp.fit(d, {"rod.mu": (0.5, 0.1)}), ["--free", "rod.mu=0.5:0.1"]),
    (lambda d: lp.fit(d, {"rod.mu": (0.1, 0.5)}, track={"mass B": "light"}),
     ["--free", "rod.mu=0.1:0.5", "--track", "mass B=light"]),
])
def test_fit_bad_input_is_the_clis_message(cli, source_dir, call, args):
    data = fixture(source_dir, "fit_tracker.txt")
    with pytest.raises(lp.BadInput) as e:
        call(data)
    p = cli("fit", "--data", data, *args, check=False)
    assert p.returncode == 2 == e.value.exit_code
    assert p.stderr.strip() == "lp: error: " + e.value.message


def test_uncertainty_bad_input_is_the_clis_message(cli):
    with pytest.raises(lp.BadInput) as e:
        lp.uncertainty({"rod.mu": -1})
    p = cli("uncertainty", "--uncertain", "rod.mu=-1", check=False)
    assert p.stderr.strip() == "lp: error: " + e.value.message


def test_data_columns_need_a_time(source_dir):
    with pytest.raises(lp.BadInput, match="time column 't'"):
        lp.fit({"heavy_y": [0, -0.1]}, {"rod.mu": (0.1, 0.5)})


@quick
def test_a_fit_releases_the_gil(source_dir):
    """The main thread keeps ticking while a fit runs in another."""
    data = fixture(source_dir, "fit_tracker.txt")
    done, ticks = [], [0]
    worker = threading.Thread(target=lambda: done.append(lp.fit(data, TRACKER_FREE, starts=6)))
    start = time.perf_counter()
    worker.start()
    while worker.is_alive():
        ticks[0] += 1
        time.sleep(0.001)
    worker.join()
    wall = time.perf_counter() - start
    assert done and done[0].converged
    print("fit %.3f s in a thread; the main thread ticked %d times" % (wall, ticks[0]))
    assert wall < 0.01 or ticks[0] > 3
