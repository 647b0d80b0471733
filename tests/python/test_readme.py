"""The README's Python block, as written, in a fresh interpreter."""

import re
import subprocess
import sys
from pathlib import Path

from conftest import SOURCE_DIR

import wmr


def test_the_readmes_python_block_runs_as_written(tmp_path):
    readme = (Path(SOURCE_DIR) / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert len(blocks) == 1, "the README has one Python block"
    # From a folder of its own that sees the repository's scenarios, so that its output folder
    # is not written into the source tree.
    (tmp_path / "scenarios").symlink_to(Path(SOURCE_DIR) / "scenarios")
    # The package this test imports, wherever PYTHONPATH found it (it may be relative).
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(Path(wmr.__file__).resolve().parents[1]),
           "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run([sys.executable, "-c", blocks[0]], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) == 2, done.stdout
    assert 0.0 < float(lines[0]) < 0.5  # a cross-track error in metres
    errors = [float(x) for x in lines[1].strip("[]").split(",")]
    assert len(errors) == 3 and all(0.0 < e < 1.0 for e in errors)
    assert (tmp_path / "renders/python_mixed/summary.json").is_file()
    assert (tmp_path / "renders/python_mixed/bullet.csv").is_file()
