# SPDX-License-Identifier: GPL-3.0-or-later
"""compare(): the report lp compare --json writes."""
import json

import pytest

import looping_pendulum as lp


def assert_close(got, want, path=""):
    if isinstance(want, dict):
        assert set(got) == set(want), path
        for k in want:
            assert_close(got[k], want[k], path + "." + k)
    elif isinstance(want, float) and not isinstance(want, bool):
        # The time of a maximum may move to a neighbouring grid point where
        # two are equal to 12 digits.
        near = 0.005 if path.endswith(".t_max") else 1e-9
        assert got == pytest.approx(want, rel=1e-8, abs=near), path
    else:
        assert got == want, path


@pytest.fixture(scope="module")
def runs():
    return lp.run("reduced", preset="corrected"), lp.run("reduced", preset="corrected",
                                                          set={"rod.mu": 0.2})


def test_files_give_the_cli_report(cli, tmp_path, monkeypatch, runs):
    a, b = runs
    a.write_csv(tmp_path / "a.csv")
    b.write_csv(tmp_path / "b.csv")
    cli("compare", "a.csv", "b.csv", "--json", "r.json", cwd=tmp_path)
    want = json.load(open(tmp_path / "r.json"))
    monkeypatch.chdir(tmp_path)
    assert lp.compare("a.csv", "b.csv") == want
    # Results directly, named by their model: from the full doubles, as lp
    # validate compares, so within the CSV's 12 digits of the files' report.
    got = lp.compare(a, b)
    assert got["a"] == "reduced" and got["b"] == "reduced"
    for d in (got, want):
        d.pop("a"), d.pop("b")
    assert_close(got, want)
    assert want["channels"]["heavy_y"]["rms"] > 0


def test_tolerances(cli, tmp_path, runs):
    a, b = runs
    rep = lp.compare(a, b, tol={"heavy_y": 1e-6})
    assert rep["channels"]["heavy_y"]["exceeded"] is True
    with pytest.raises(lp.ToleranceExceeded):
        lp.compare(a, b, tol={"heavy_y": 1e-6}, check=True)
    a.write_csv(tmp_path / "a.csv")
    with pytest.raises(lp.BadInput) as e:
        lp.compare(a, a, tol={"speed": 1})
    p = cli("compare", "a.csv", "a.csv", "--tol", "speed=1", cwd=tmp_path, check=False)
    assert p.stderr == "lp: error: %s\n" % e.value


def test_unreadable_file(cli, tmp_path):
    with pytest.raises(lp.BadInput, match="nope.csv: cannot read"):
        lp.compare(tmp_path / "nope.csv", tmp_path / "nope.csv")
