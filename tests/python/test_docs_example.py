"""The worked example of docs/python.md runs as written (with fewer steps) and draws its
three figures."""

import os
import pathlib
import re
import subprocess
import sys

from conftest import SOURCE

MARKER = "<!-- example: tests/python/test_docs_example.py extracts the next python block -->"
PNG = b"\x89PNG\r\n\x1a\n"


def example_source():
    text = pathlib.Path(SOURCE, "docs", "python.md").read_text()
    assert MARKER in text, "docs/python.md lost its example marker"
    block = re.search(r"```python\n(.*?)```", text[text.index(MARKER):], re.S)
    return block.group(1)


def test_docs_example_runs_and_draws(tmp_path):
    script = tmp_path / "example.py"
    script.write_text(example_source())
    env = dict(os.environ, GRANPIPE_EXAMPLE_STEPS="2000", GRANPIPE_EXAMPLE_OUT=str(tmp_path / "out"),
               MPLCONFIGDIR=str(tmp_path / "mpl"))
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count("mu = ") == 4
    for name in ["energy.png", "spacetime.png", "sweep.png"]:
        png = tmp_path / "out" / name
        data = png.read_bytes()
        assert data.startswith(PNG) and len(data) > 10_000, name
    assert (tmp_path / "out" / "run" / "summary.json").is_file()
