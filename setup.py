"""`pip install --no-build-isolation .`: the tooluse Python package, built by
CMake (docs/python.md, "Installing").

The build backend is Debian's setuptools (pyproject.toml); it does not
compile anything itself: build_ext configures the whole project with CMake
(Release, without the tests and benchmarks), builds the extension and the
`tooluse` command, and installs them with CMake's own install rules into a
staging prefix whose layout puts everything inside the package folder:

    tooluse/                    the Python files, _tooluse*.so, _installed.py
    tooluse/bin/tooluse         the command (the console script `tooluse` runs it)
    tooluse/share/tooluse/      its assets and the report's code
    tooluse/share/man/man1/     its man page

`_installed.py`, written by python/CMakeLists.txt from those install
folders, tells the package where its assets, report and command are
relative to itself, as in the Debian package; and the command finds its
assets in ../share/tooluse/assets beside itself, as an installed command
does. So the package works wherever pip puts it.

Debian 12 has no scikit-build-core, hence this small setuptools bridge.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
# The staging prefix's folders: the package's folder is <prefix>/wheel/tooluse.
LAYOUT = {
    "TOOLUSE_PYTHON_INSTALL_DIR": "wheel",
    "CMAKE_INSTALL_BINDIR": "wheel/tooluse/bin",
    "CMAKE_INSTALL_DATAROOTDIR": "wheel/tooluse/share",
}


def project_version() -> str:
    """The version of project() in CMakeLists.txt: one version for the command,
    the module and every package."""
    text = (HERE / "CMakeLists.txt").read_text(encoding="utf-8")
    m = re.search(r"project\(\s*tooluse\s+VERSION\s+([0-9][0-9.]*)", text)
    if not m:
        sys.exit("setup.py: error: no 'project(tooluse VERSION ...)' in CMakeLists.txt")
    return m.group(1)


def check_interpreter() -> None:
    """The module needs numpy and pandas, the report scipy and matplotlib; in a
    venv they come from Debian only if it sees the system's site-packages."""
    missing = []
    for name in ("numpy", "pandas", "scipy", "matplotlib"):
        r = subprocess.run([sys.executable, "-c", f"import {name}"], capture_output=True)
        if r.returncode != 0:
            missing.append(name)
    if missing:
        sys.exit(f"setup.py: error: {sys.executable} cannot import {', '.join(missing)}: make "
                 "the venv with `/usr/bin/python3 -m venv --system-site-packages` (they come "
                 "from Debian: scripts/install-deps)")


class CMakeExtension(Extension):
    def __init__(self) -> None:
        super().__init__("tooluse._tooluse", sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        if self.inplace:
            sys.exit("setup.py: error: no editable (in-place) install: the package is "
                     "assembled by CMake's install rules; for development use a build tree "
                     "(PYTHONPATH=build/python, docs/python.md)")
        check_interpreter()
        build = Path(self.build_temp).resolve() / "cmake"
        staging = Path(self.build_temp).resolve() / "staging"
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        configure = ["cmake", "-S", str(HERE), "-B", str(build), *generator,
                     "-DCMAKE_BUILD_TYPE=Release",
                     "-DTOOLUSE_BUILD_TESTS=OFF", "-DTOOLUSE_BUILD_BENCHMARKS=OFF",
                     # The interpreter pip runs: the extension is built for its ABI, and
                     # `tooluse report` runs the report's code with it.
                     f"-DTOOLUSE_PYTHON={sys.executable}",
                     *(f"-D{key}={value}" for key, value in LAYOUT.items())]
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        for command in (configure,
                        ["cmake", "--build", str(build), "-j", jobs],
                        ["cmake", "--install", str(build), "--prefix", str(staging)]):
            print("setup.py:", " ".join(command), flush=True)
            subprocess.run(command, check=True)
        package = staging / "wheel" / "tooluse"
        if not (package / "_installed.py").exists():
            sys.exit(f"setup.py: error: CMake installed no Python package into {package} "
                     "(is pybind11-dev installed? scripts/install-deps)")
        # The whole package folder, as CMake installed it, where setuptools puts
        # what goes into the wheel.
        target = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        if not target.is_relative_to(Path(self.build_lib).resolve()):
            sys.exit(f"setup.py: error: unexpected build folder {target}")
        if target.exists():
            shutil.rmtree(target)
        shutil.copytree(package, target, symlinks=True)


BUILD_BASE = "build-pip"
os.makedirs(HERE / BUILD_BASE, exist_ok=True)

setup(
    version=project_version(),
    # No packages for setuptools to find or copy: build_ext puts the whole
    # package in place.
    packages=[],
    py_modules=[],
    ext_modules=[CMakeExtension()],
    cmdclass={"build_ext": CMakeBuild},
    # Not in the source tree's build/ (the usual CMake build folder), and
    # the metadata setuptools writes there too rather than beside setup.py.
    options={"build": {"build_base": BUILD_BASE}, "egg_info": {"egg_base": BUILD_BASE}},
    zip_safe=False,
)
