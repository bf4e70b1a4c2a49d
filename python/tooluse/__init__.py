"""tooluse: the simulator, renderer and trial runner of the `tooluse` command, from Python.

The same C++ code as the command line (a pybind11 extension, ``_tooluse``),
so the same numbers and the same error messages::

    import tooluse
    env = tooluse.Environment(profile="paper", engine="analytic")
    sensory, final = env.execute(m)            # one motor vector (12 values in [-1, 1])
    S, F = env.execute_batch(M)                # N x 12 -> N x 25, N x 10 (GIL released)
    traj = env.trajectory(m)                   # every element's position at every step
    image = env.render(m, snapshots=8)         # H x W x 3 uint8
    run = tooluse.run("H1", 5000, seed=1, out="runs/h1")   # pandas tables
    run.exploration.head()
    tests = tooluse.compare("sweeps/mine", reference="H1")   # the report's U tests, a DataFrame

``tooluse.gym`` (``import tooluse.gym``) poses the scene as gymnasium-style
environments: ``MovementEnv``, ``GoalMovementEnv``, ``StepEnv``.

Bad input raises :class:`InputError` (a ``ValueError``) whose message is what
``tooluse`` prints after ``tooluse: error:``. See docs/python.md.
"""

from __future__ import annotations

from pathlib import Path as _Path

from . import _tooluse
from ._tooluse import InputError, known_profiles
from .environment import Environment, Execution
from .goal_sets import TestGoalSet
from .trajectory import Sticks, Trajectory
from .runs import TABLES, Run, load_run, load_samples, run
from .compare import compare
from .conditions import condition_file
from .agent import Agent, Production

__version__: str = _tooluse.__version__


def assets_dir() -> str:
    """The folder the profiles and the render style are read from
    ($TOOLUSE_ASSETS if set, else the installed or source tree's assets)."""
    return _tooluse.assets_dir()


def _use_installed_assets() -> None:
    # An installed package carries _installed.py (python/CMakeLists.txt): the
    # assets were installed with it, at a fixed place relative to it. In the
    # build tree there is no such file and the source tree's assets are used.
    try:
        from ._installed import ASSETS_FROM_PACKAGE
    except ImportError:
        return
    assets = (_Path(__file__).resolve().parent / ASSETS_FROM_PACKAGE).resolve()
    if (assets / "profiles").is_dir():
        _tooluse.set_default_assets_dir(str(assets))


_use_installed_assets()

__all__ = [
    "Agent",
    "Environment",
    "Execution",
    "InputError",
    "Run",
    "Sticks",
    "TABLES",
    "Production",
    "TestGoalSet",
    "Trajectory",
    "assets_dir",
    "compare",
    "condition_file",
    "known_profiles",
    "load_run",
    "load_samples",
    "run",
]
