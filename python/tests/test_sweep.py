# SPDX-License-Identifier: GPL-3.0-or-later
"""sweep(): lp sweep's rows as arrays."""
import csv
import math

import numpy as np
import pytest

import looping_pendulum as lp


def cli_sweep(cli, tmp_path, *args):
    cli("sweep", *args, "--out", "s.csv", cwd=tmp_path)
    rows = list(csv.reader(open(tmp_path / "s.csv")))
    return rows[0], rows[1:]


def same(arrays, header, rows):
    assert list(arrays) == header
    for c, name in enumerate(header):
        col = arrays[name]
        assert len(col) == len(rows)
        for r, row in enumerate(rows):
            cell, v = row[c], col[r]
            if col.dtype.kind == "f":
                assert (math.isnan(v) and cell == "") or v == float(cell), (name, r)
            else:
                assert str(v) == cell, (name, r)


def test_reduced_grid_is_the_cli(cli, tmp_path):
    got = lp.sweep({"bobs.mass_ratio": "4:40:7", "rod.mu": [0.1, 0.257, 0.4]}, preset="corrected",
                   threads=2)
    header, rows = cli_sweep(cli, tmp_path, "--preset", "corrected", "--vary",
                             "bobs.mass_ratio=4:40:7", "--vary", "rod.mu=0.1,0.257,0.4")
    same(got, header, rows)
    assert got["point"].dtype == np.int64 and list(got["point"]) == list(range(21))
    assert got["reduced_status"].dtype.kind == "U"
    assert np.all(np.isfinite(got["reduced_final_drop"]))


def test_both_models_with_a_failing_point(cli, tmp_path):
    sets = {"run.t_end": 0.02}
    got = lp.sweep({"bobs.mass_ratio": [5, 10], "rod.mu": [-1, 0.2]}, model="both", set=sets,
                   threads=1)
    header, rows = cli_sweep(cli, tmp_path, "--model", "both", "--set", "run.t_end=0.02",
                             "--vary", "bobs.mass_ratio=5,10", "--vary", "rod.mu=-1,0.2",
                             "--threads", "1")
    same(got, header, rows)
    assert list(got["reduced_status"][::2]) == ["bad-input", "bad-input"]
    assert np.isnan(got["heavy_y_rms"][0]) and np.isfinite(got["heavy_y_rms"][1])


def test_bad_vary(cli):
    with pytest.raises(lp.BadInput) as e:
        lp.sweep({"rod.colour": [1, 2]})
    p = cli("sweep", "--vary", "rod.colour=1,2", "--out", "s.csv", check=False)
    assert p.returncode == 2 and p.stderr == "lp: error: %s\n" % e.value
