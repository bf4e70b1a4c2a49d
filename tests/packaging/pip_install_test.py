#!/usr/bin/python3
"""`pip install --no-build-isolation .` into a venv made with
`/usr/bin/python3 -m venv --system-site-packages`, then the package used
from there, and `pip uninstall` (docs/python.md, "Installing").

Usage: pip_install_test.py SOURCE_DIR; it runs only when asked:

    TOOLUSE_TEST_PIP=1 ctest -R pip_install

because pip builds the whole library again with CMake (setup.py), which
costs minutes (several on two cores), too much for every CI run; without
TOOLUSE_TEST_PIP=1 it exits 77, which CTest reports as skipped. The build
folder setup.py uses (build-pip/ in the source tree) is kept between runs,
so a second run compiles only what changed.

What it proves: Debian's setuptools, wheel and pip build and install the
package with no download (pip is given no index); the venv's python3
imports it from the venv's site-packages, with the assets and the
report's code installed inside the package; the `tooluse` console script
runs the command installed there, which finds those assets; `pip
uninstall` removes every file. What it does not: another Python than
/usr/bin/python3, a venv without --system-site-packages (setup.py refuses
it, saying why), an editable install (not supported).
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SKIP = 77
MOTOR = "0,0,0,0,0,0,0,0,0,0,0,0\n"


def run(args, what, **kw):
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        print(f"pip_install: FAILED: {what}: exit {r.returncode}\n$ {' '.join(map(str, args))}\n"
              f"{r.stdout[-4000:]}{r.stderr[-4000:]}", file=sys.stderr)
        sys.exit(1)
    return r


def fail(message: str) -> None:
    print(f"pip_install: FAILED: {message}", file=sys.stderr)
    sys.exit(1)


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: pip_install_test.py SOURCE_DIR", file=sys.stderr)
        return 2
    source = Path(sys.argv[1]).resolve()
    if os.environ.get("TOOLUSE_TEST_PIP") != "1":
        print("pip_install: skipped: set TOOLUSE_TEST_PIP=1 to run it (pip rebuilds the whole "
              "library: minutes)")
        return SKIP
    for module in ("venv", "pip", "setuptools", "wheel"):
        if subprocess.run(["/usr/bin/python3", "-c", f"import {module}"],
                          capture_output=True).returncode != 0:
            fail(f"/usr/bin/python3 lacks {module} (scripts/install-deps installs "
                 "python3-venv, python3-pip, python3-setuptools, python3-wheel)")
    started = time.monotonic()
    tmp = Path(tempfile.mkdtemp(prefix="tooluse-pip-"))
    try:
        venv = tmp / "venv"
        run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)], "venv")
        env = {k: v for k, v in os.environ.items()
               if k not in ("PYTHONPATH", "TOOLUSE_ASSETS", "TOOLUSE_REPORT_PATH")}
        env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        run([str(venv / "bin/pip"), "install", "--no-build-isolation", "--no-index", str(source)],
            "pip install --no-build-isolation --no-index .", env=env, cwd=source)
        print(f"pip install: {time.monotonic() - started:.0f} s", flush=True)
        site = Path(run([str(venv / "bin/python3"), "-c",
                         "import sysconfig; print(sysconfig.get_paths()['platlib'])"],
                        "the venv's site-packages").stdout.strip())
        package = site / "tooluse"
        code = ("import sys, numpy as np, tooluse, tooluse.compare\n"
                "print(tooluse.__file__)\n"
                "print(tooluse.assets_dir())\n"
                "print(sys.modules['tooluse.compare']._report_code().__file__)\n"
                "env = tooluse.Environment('cogsci2016', 'box2d')\n"
                "assert env.execute(np.zeros(12)).sensory.shape == (25,)\n"
                "assert env.render(size=(32, 32)).shape == (32, 32, 3)\n"
                f"r = tooluse.run('H1', 200, seed=1, out='{tmp}/py-run', measure_every=100)\n"
                "assert len(r.exploration) > 0\n")
        r = run([str(venv / "bin/python3"), "-c", code], "the venv's python3 imports tooluse",
                env=env, cwd=tmp)
        init, assets, report = r.stdout.splitlines()[:3]
        if Path(init).resolve() != (package / "__init__.py").resolve():
            fail(f"tooluse was imported from {init}, not {package}")
        if Path(assets).resolve() != (package / "share/tooluse/assets").resolve():
            fail(f"the installed module reads the assets in {assets}")
        if not Path(report).resolve().is_relative_to((package / "share/tooluse/report").resolve()):
            fail(f"the installed module runs the report's code in {report}")
        tool = venv / "bin/tooluse"
        r = run([str(tool), "--version"], "the console script tooluse --version", env=env)
        if not r.stdout.startswith("tooluse "):
            fail(f"tooluse --version printed {r.stdout!r}")
        # A profile only the installed assets hold: found only if they are the ones read.
        profiles = package / "share/tooluse/assets/profiles"
        shutil.copy(profiles / "paper.toml", profiles / "pip-only.toml")
        r = run([str(tool), "execute", "--profile", "pip-only"], "tooluse execute", env=env,
                input=MOTOR, cwd=tmp)
        if len(r.stdout.strip().split(",")) != 25:
            fail(f"execute printed {r.stdout!r}")
        (profiles / "pip-only.toml").unlink()
        run([str(tool), "run", "--condition", "H1", "--iterations", "200", "--seed", "1",
             "--out", str(tmp / "run")], "tooluse run", env=env, cwd=tmp)
        run([str(tool), "report", str(tmp / "run"), "--out", str(tmp / "report")],
            "tooluse report", env=env, cwd=tmp)
        run([str(venv / "bin/pip"), "uninstall", "-y", "tooluse"], "pip uninstall", env=env)
        left = [str(p) for p in site.iterdir() if p.name.startswith("tooluse")]
        if left or tool.exists():
            fail(f"pip uninstall left {left + ([str(tool)] if tool.exists() else [])}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"pip_install: passed ({time.monotonic() - started:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
