# SPDX-License-Identifier: GPL-3.0-or-later
"""keys(): what lp keys lists."""
import re

import looping_pendulum as lp


def test_keys_are_lp_keys(cli):
    listed, section = {}, None
    for line in cli("keys").stdout.splitlines():
        m = re.match(r"\[(\w+)\]$", line)
        if m:
            section = m.group(1)
        elif line.strip():
            name, rest = line.split("=", 1)
            value = rest.split(";", 1)[0].strip()
            listed["%s.%s" % (section, name.strip())] = value
    keys = lp.keys()
    assert list(keys) == list(listed)
    assert {k: v["default"] for k, v in keys.items()} == listed
    assert keys["reduced.method"]["choices"] == ["cvode", "cvode-bdf", "arkode-dp"]
    assert keys["reduced.method"]["default"] == "arkode-dp"
    assert keys["bobs.M"]["type"] == "double" and "kg" in keys["bobs.M"]["doc"]
