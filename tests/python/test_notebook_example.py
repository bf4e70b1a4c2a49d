"""docs/notebook_example.py runs headless and draws its figures (so the
example in the docs cannot rot)."""

from __future__ import annotations

import os
import subprocess
import sys

from pathlib import Path

import matplotlib.image

import tooluse
from conftest import SOURCE_DIR


def test_the_example_runs_and_saves_its_figures(tmp_path):
    # As written: the 5000-iteration trial takes about a second.
    env = dict(os.environ, MPLBACKEND="Agg", TOOLUSE_EXAMPLE_OUT=str(tmp_path / "out"),
               PYTHONPATH=str(Path(tooluse.__file__).resolve().parents[1]))
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "docs" / "notebook_example.py")],
                       env=env, cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "figures written to" in r.stdout
    for name in ("exploration.png", "snapshot.png"):
        image = matplotlib.image.imread(tmp_path / "out" / name)
        assert image.shape[0] > 300 and image.shape[1] > 300, name
    assert (tmp_path / "out" / "h1-seed1" / "exploration.csv").exists()
    # Run again: the finished trial is read back, not refused.
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "docs" / "notebook_example.py")],
                       env=env, cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
