"""Shared fixtures of the Python module's tests: the `tooluse` binary of the
same build (to compare with), the source tree, motor vectors.

CTest (python/CMakeLists.txt) sets PYTHONPATH to <build>/python, TOOLUSE_BIN
to <build>/bin/tooluse and TOOLUSE_SOURCE_DIR. By hand:

    PYTHONPATH=build/python TOOLUSE_BIN=build/bin/tooluse \
        /usr/bin/python3 -m pytest -q tests/python
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import tooluse

SOURCE_DIR = Path(os.environ.get("TOOLUSE_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def _tooluse_bin() -> Path:
    if "TOOLUSE_BIN" in os.environ:
        return Path(os.environ["TOOLUSE_BIN"])
    # The binary beside the package: <build>/python/tooluse -> <build>/bin/tooluse.
    return Path(tooluse.__file__).resolve().parents[2] / "bin" / "tooluse"


@pytest.fixture(scope="session")
def tooluse_bin() -> Path:
    path = _tooluse_bin()
    if not path.exists():
        pytest.fail(f"{path}: the tooluse binary of this build is missing (set TOOLUSE_BIN)")
    return path


@pytest.fixture(scope="session")
def cli(tooluse_bin):
    """cli(*args, input=None) -> CompletedProcess of `tooluse args...` (text)."""
    def run(*args: str, input: str | None = None) -> subprocess.CompletedProcess:
        return subprocess.run([str(tooluse_bin), *map(str, args)], input=input,
                              capture_output=True, text=True)
    return run


@pytest.fixture(scope="session")
def cli_error(cli):
    """cli_error(*args, input=None) -> the message after 'tooluse: error: ' (exit 1)."""
    def error(*args: str, input: str | None = None) -> str:
        r = cli(*args, input=input)
        assert r.returncode == 1, (r.returncode, r.stdout, r.stderr)
        line = r.stderr.strip()
        assert line.startswith("tooluse: error: "), line
        return line[len("tooluse: error: "):]
    return error


def read_motor_csv(path: Path) -> np.ndarray:
    return np.loadtxt(path, delimiter=",", comments="#", ndmin=2)


@pytest.fixture(scope="session")
def tool_movements() -> np.ndarray:
    """The 350 paper-profile movements that grasp a stick (150 move the sphere)."""
    return read_motor_csv(SOURCE_DIR / "tests" / "data" / "tool_movements_paper.csv")


@pytest.fixture(scope="session")
def random_movements() -> np.ndarray:
    """200 uniform draws in [-1.2, 1.2]^12: some outside [-1, 1], to be clipped."""
    return np.random.default_rng(7).uniform(-1.2, 1.2, size=(200, 12))


def motor_text(M: np.ndarray) -> str:
    """Motor vectors as `tooluse execute` reads them, exactly (17 digits)."""
    return "".join(",".join(f"{v:.17g}" for v in row) + "\n" for row in M)
