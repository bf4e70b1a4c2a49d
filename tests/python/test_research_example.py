"""docs/research_example.py runs headless, trains its agents, plays its goal
loop and draws its figures (so the example in the docs cannot rot)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import matplotlib.image

import tooluse
from conftest import SOURCE_DIR


def test_the_research_example_runs_and_saves_its_figures(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg", TOOLUSE_EXAMPLE_OUT=str(tmp_path / "out"),
               TOOLUSE_EXAMPLE_ITERATIONS="1500",
               PYTHONPATH=str(Path(tooluse.__file__).resolve().parents[1]))
    script = str(SOURCE_DIR / "docs" / "research_example.py")
    r = subprocess.run([sys.executable, script], env=env, cwd=tmp_path, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "plug-ins: {'interests': {}, 'models': {'mod2': '__main__.KnnAverage'}}" in r.stdout
    m = re.search(r"hand goals: median distance (\d+\.\d+), (\d+)% within 0.05", r.stdout)
    assert m and 0 < float(m[1]) < 1.5, r.stdout
    for name in ("stick1-exploration.png", "frame.png"):
        image = matplotlib.image.imread(tmp_path / "out" / name)
        assert image.shape[0] > 300 and image.shape[1] > 300, name
    # The agent's folder is tooluse run's, finished.
    assert tooluse.load_run(tmp_path / "out" / "h1-python").config["condition"] == "H1"
    # Run again: the finished runs are read back, not refused.
    again = subprocess.run([sys.executable, script], env=env, cwd=tmp_path,
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stdout + again.stderr
    assert m[0] in again.stdout
