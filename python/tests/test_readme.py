# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's Python example runs as printed (both models, compare, plot)."""
import os
import re

from conftest import quick


@quick
def test_readme_example(source_dir, tmp_path, monkeypatch, capsys):
    readme = open(os.path.join(source_dir, "README.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    example = [b for b in blocks if "import looping_pendulum" in b]
    assert len(example) == 1
    monkeypatch.chdir(tmp_path)
    exec(compile(example[0], "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "m apart at most" in out and "arrest drops:" in out
    assert (tmp_path / "heavy_y.png").stat().st_size > 10000
