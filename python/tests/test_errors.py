# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input and failed runs raise with the CLI's message and exit code."""
import pytest

import looping_pendulum as lp

CASES = [
    (dict(set={"bobs.m": -1}), ["--set", "bobs.m=-1"]),
    (dict(set={"rod.diameter": 1}), ["--set", "rod.diameter=1"]),
    (dict(set={"bobs.M": 0.05, "run.t_end": 0}), ["--set", "bobs.M=0.05", "--set", "run.t_end=0"]),
    (dict(set=["radius=1"]), ["--set", "radius=1"]),
    (dict(preset="best"), ["--preset", "best"]),
    (dict(preset="corrected", set={"rod.mu": "abc"}),
     ["--preset", "corrected", "--set", "rod.mu=abc"]),
    (dict(scenario="nope.ini"), ["--scenario", "nope.ini"]),
]


@pytest.mark.parametrize("kwargs,args", CASES)
def test_bad_input_is_the_cli_message(cli, kwargs, args):
    with pytest.raises(lp.BadInput) as e:
        lp.run("reduced", **kwargs)
    p = cli("reduced", *args, check=False)
    assert p.returncode == e.value.exit_code == 2
    assert p.stderr == "lp: error: %s\n" % e.value


def test_bad_scenario_file_names_file_and_line(cli, tmp_path):
    ini = tmp_path / "s.ini"
    ini.write_text("[rod]\nradius = 0.003\nfoo = 1\n")
    with pytest.raises(lp.BadInput, match=r"s.ini:3: \[rod\] foo: unknown key") as e:
        lp.run("reduced", scenario=ini)
    assert cli("reduced", "--scenario", ini, check=False).stderr == "lp: error: %s\n" % e.value


def test_failed_simulation(cli):
    with pytest.raises(lp.SimulationFailed) as e:
        lp.run("reduced", set={"rod.mu": 0})
    p = cli("reduced", "--set", "rod.mu=0", check=False)
    assert p.returncode == e.value.exit_code == 3
    assert p.stderr == "lp: simulation failed: %s\n" % e.value
    assert "failed at t = 0 s" in str(e.value)
    assert e.value.result.summary["status"] == "failed"


def test_unknown_model():
    with pytest.raises(lp.BadInput):
        lp.run("rigid")
