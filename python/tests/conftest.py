# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: the lp executable the package is compared with (LP_CLI),
the source tree these tests lie in, and LP_PYTEST_QUICK=1 to skip the long runs
(the installed-prefix pass of the test command)."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("LP_CLI")
    if not path:
        pytest.fail("set LP_CLI to the lp executable (ctest does)")

    def run(*args, cwd=None, check=True):
        p = subprocess.run([path, *map(str, args)], cwd=cwd, capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError("lp %s: exit %d\n%s" % (" ".join(map(str, args)), p.returncode,
                                                          p.stderr))
        return p

    return run


@pytest.fixture(scope="session")
def source_dir():
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


quick = pytest.mark.skipif(os.environ.get("LP_PYTEST_QUICK") == "1",
                           reason="long run (LP_PYTEST_QUICK=1)")
