"""`cmake --install` puts an importable package under the prefix, with the
assets it needs (python/CMakeLists.txt, python/tooluse/__init__.py)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import tooluse

BUILD_DIR = Path(tooluse.__file__).resolve().parents[2]

CHECK = """
import numpy as np, tooluse
print(tooluse.__file__)
print(tooluse.assets_dir())
env = tooluse.Environment("cogsci2016", "box2d")
s, f = env.execute(np.zeros(12))
assert s.shape == (25,)
assert env.render(size=(32, 32)).shape == (32, 32, 3)
import tooluse.gym  # the gym environments, their goals from the installed test goal sets
goal = tooluse.gym.GoalMovementEnv()
assert goal.goal_set.points.shape == (1000, 2) and goal.reset(seed=0)[0]["desired_goal"].shape == (2,)
assert goal.goal_set.file.startswith(tooluse.assets_dir()), goal.goal_set.file
print(tooluse.known_profiles())
"""


needs_build_tree = [
    pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake not on PATH"),
    pytest.mark.skipif(not (BUILD_DIR / "cmake_install.cmake").exists(),
                       reason="tooluse is not imported from a build tree"),
]


def install(tmp_path: Path) -> Path:
    """`cmake --install` of the build tree into a new prefix under tmp_path."""
    prefix = tmp_path / "prefix"
    r = subprocess.run(["cmake", "--install", str(BUILD_DIR), "--prefix", str(prefix)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return prefix


@needs_build_tree[0]
@needs_build_tree[1]
def test_installed_package_imports_and_finds_its_assets(tmp_path):
    prefix = install(tmp_path)
    site = prefix / "lib" / "python3" / "dist-packages"
    assert (site / "tooluse" / "__init__.py").exists()
    assert (site / "tooluse" / "py.typed").exists()
    assert (prefix / "share" / "tooluse" / "assets" / "profiles" / "paper.toml").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("TOOLUSE_ASSETS", "PYTHONPATH")}
    env["PYTHONPATH"] = str(site)
    r = subprocess.run([sys.executable, "-c", CHECK], env=env, cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    where, assets, profiles = r.stdout.splitlines()
    assert Path(where).resolve().is_relative_to(site.resolve())
    assert Path(assets).resolve() == (prefix / "share" / "tooluse" / "assets").resolve()
    assert profiles == "['cogsci2016', 'iros2016', 'paper']"
    # tooluse.compare finds the installed report's code, not the source tree's.
    runs = tmp_path / "runs"
    compare = ("import tooluse, tooluse.compare as c\n"
               f"for s in range(2): tooluse.run('H1', 200, seed=s, out='{runs}/H1/t%d' % s)\n"
               f"for s in range(2): tooluse.run('H0-GB', 200, seed=s, out='{runs}/H0-GB/t%d' % s)\n"
               f"t = tooluse.compare('{runs}')\n"
               "import tooluse_report; print(tooluse_report.__file__); print(len(t))\n")
    r = subprocess.run([sys.executable, "-c", compare], env=env, cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    report_file, rows = r.stdout.splitlines()
    assert Path(report_file).resolve().is_relative_to((prefix / "share" / "tooluse").resolve())
    assert rows == "5"  # the draft's pair H1 : H0-GB in the five spaces
    # $TOOLUSE_ASSETS still wins.
    env["TOOLUSE_ASSETS"] = str(tmp_path / "elsewhere")
    r = subprocess.run([sys.executable, "-c", "import tooluse; print(tooluse.assets_dir())"],
                       env=env, cwd=tmp_path, capture_output=True, text=True)
    assert r.stdout.strip() == str(tmp_path / "elsewhere")


@needs_build_tree[0]
@needs_build_tree[1]
def test_installed_command_reads_the_installed_assets_and_report(tmp_path):
    prefix = install(tmp_path)
    tool = prefix / "bin" / "tooluse"
    assert tool.exists()
    assert (prefix / "share" / "tooluse" / "report" / "tooluse_report" / "report.py").exists()
    # A profile that only the installed assets hold: found only if they are read.
    profiles = prefix / "share" / "tooluse" / "assets" / "profiles"
    shutil.copy(profiles / "paper.toml", profiles / "installed-only.toml")
    env = {k: v for k, v in os.environ.items() if k not in ("TOOLUSE_ASSETS",
                                                            "TOOLUSE_REPORT_PATH")}
    r = subprocess.run([str(tool), "execute", "--profile", "installed-only"], env=env,
                       input="0,0,0,0,0,0,0,0,0,0,0,0\n", capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert len(r.stdout.strip().split(",")) == 25
