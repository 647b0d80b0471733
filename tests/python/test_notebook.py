"""examples/notebook.ipynb runs headless: with jupyter nbconvert where Debian's packages are
installed, else its code cells as one script. Its own asserts check the Fig. 7 chattering."""

import importlib.util
import json
import os
import subprocess
import sys

from conftest import SOURCE_DIR

NOTEBOOK = SOURCE_DIR / "examples" / "notebook.ipynb"
FIGURES = ["fig7_e_theta.png", "own_controller_paths.png"]


def has(module):
    return importlib.util.find_spec(module) is not None


def test_the_notebook_runs(tmp_path, monkeypatch):
    # The kernel starts in examples/: the module's path must not be relative.
    module_path = os.pathsep.join(os.path.abspath(p) for p in sys.path if p)
    env = dict(os.environ, WMR_NOTEBOOK_OUT=str(tmp_path / "figures"), MPLBACKEND="Agg",
               PYTHONPATH=module_path)
    if has("nbconvert") and has("ipykernel"):
        done = subprocess.run(
            [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
             "--ExecutePreprocessor.timeout=60", "--output-dir", str(tmp_path), str(NOTEBOOK)],
            env=env, capture_output=True, text=True, timeout=120, check=False)
        assert done.returncode == 0, done.stderr[-3000:]
        executed = json.loads((tmp_path / "notebook.ipynb").read_text())
        printed = "".join("".join(o.get("text", "")) for c in executed["cells"]
                          for o in c.get("outputs", []))
        assert "RMS cross-track" in printed
    else:
        cells = json.loads(NOTEBOOK.read_text())["cells"]
        script = "\n\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        monkeypatch.setenv("WMR_NOTEBOOK_OUT", env["WMR_NOTEBOOK_OUT"])
        monkeypatch.chdir(NOTEBOOK.parent)
        exec(compile(script, str(NOTEBOOK), "exec"), {"__name__": "__notebook__"})
    for figure in FIGURES:
        assert (tmp_path / "figures" / figure).stat().st_size > 1000, figure
