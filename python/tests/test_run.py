# SPDX-License-Identifier: GPL-3.0-or-later
"""run(): the CLI's numbers, bytes and summary, from the same scenario."""
import filecmp
import json
import os

import numpy as np
import pytest

import looping_pendulum as lp
from conftest import quick


def same_summary(py, cli_json):
    """The --json summary, but for the wall time."""
    a, b = dict(py), dict(cli_json)
    for s in (a, b):
        s.pop("wall_seconds")
        s["extra"].pop("wall_per_step", None)
    assert a == b


def check_against_cli(cli, tmp_path, model, args, **kwargs):
    r = lp.run(model, **kwargs)
    r.write_csv(tmp_path / "py.csv")
    cli(model, *args, "--out", tmp_path / "cli.csv", "--json", tmp_path / "cli.json")
    assert filecmp.cmp(tmp_path / "py.csv", tmp_path / "cli.csv", shallow=False)
    same_summary(r.summary, json.load(open(tmp_path / "cli.json")))
    return r


def test_reduced_default_is_the_cli(cli, tmp_path):
    r = check_against_cli(cli, tmp_path, "reduced", [])
    assert r.summary["variant"] == "paper-code, arkode-dp"
    y = r["heavy_y"]
    assert isinstance(y, np.ndarray) and y.dtype == np.float64 and y.shape == (301,)
    assert y[-1] == -r.summary["final_drop"]  # the same double
    assert r.columns[:10] == ["t", "heavy_y", "heavy_vy", "light_x", "light_y", "theta",
                              "theta_dot", "free_length", "wrap_angle", "tension_heavy"]
    assert r.summary_text.startswith("model            reduced (paper-code, arkode-dp)")


def test_preset_and_sets_in_order(cli, tmp_path):
    sets = {"bobs.M": 0.05, "reduced.method": "cvode", "rod.mu": "0.3", "reduced.sticking": True}
    args = ["--preset", "corrected", "--set", "bobs.M=0.05", "--set", "reduced.method=cvode",
            "--set", "rod.mu=0.3", "--set", "reduced.sticking=true"]
    r = check_against_cli(cli, tmp_path, "reduced", args, preset="corrected", set=sets)
    assert r.summary["variant"] == "corrected, cvode"


def test_scenario_file(cli, tmp_path, source_dir):
    ini = os.path.join(source_dir, "scenarios", "experiment.ini")
    check_against_cli(cli, tmp_path, "reduced", ["--scenario", ini, "--preset", "paper"],
                      scenario=ini, preset="paper")


def test_multibody_short_run_is_the_cli(cli, tmp_path):
    sets = {"run.t_end": 0.02}
    check_against_cli(cli, tmp_path, "multibody", ["--set", "run.t_end=0.02"], set=sets)


@quick
def test_multibody_default_and_nodes_are_the_cli(cli, tmp_path):
    r = lp.run("multibody", nodes=True)
    r.write_csv(tmp_path / "py.csv")
    r.nodes.write_csv(tmp_path / "py_nodes.csv")
    cli("multibody", "--out", tmp_path / "cli.csv", "--nodes", tmp_path / "cli_nodes.csv",
        "--json", tmp_path / "cli.json")
    assert filecmp.cmp(tmp_path / "py.csv", tmp_path / "cli.csv", shallow=False)
    assert filecmp.cmp(tmp_path / "py_nodes.csv", tmp_path / "cli_nodes.csv", shallow=False)
    same_summary(r.summary, json.load(open(tmp_path / "cli.json")))


def test_nodes_are_the_chain(tmp_path):
    r = lp.run("multibody", set={"run.t_end": 0.01}, nodes=True)
    n = r.nodes
    segments = int(lp.keys()["multibody.segments"]["default"])
    assert n.columns[:3] == ["t", "x_0", "y_0"] and len(n.columns) == 1 + 2 * (segments + 1)
    np.testing.assert_array_equal(n["t"], r["t"])
    # The last node is the light bob; node 0 the heavy bob, which hangs at
    # the release's heavy length below the rod (experiment: 0.67 - 0.5 - 0.003 pi/2).
    np.testing.assert_array_equal(n["x_%d" % segments], r["light_x"])
    np.testing.assert_array_equal(n["y_%d" % segments], r["light_y"])
    np.testing.assert_allclose(n["y_0"] - n["y_0"][0], r["heavy_y"], atol=1e-12)
    assert n["y_0"][0] == pytest.approx(-(0.67 - 0.5 - 0.003 * np.pi / 2), abs=2e-3)
    # Neighbouring nodes one segment apart (rigid links).
    x = n.data[-1, 1::2]
    y = n.data[-1, 2::2]
    np.testing.assert_allclose(np.hypot(np.diff(x), np.diff(y)), 0.67 / segments, rtol=1e-3)


def test_reduced_has_no_nodes():
    assert lp.run("reduced", nodes=True).nodes is None


def test_unknown_column():
    with pytest.raises(KeyError, match="no column 'speed'"):
        lp.run("reduced")["speed"]
