"""The ``tooluse`` console script of a pip-installed package (setup.py): runs
the command installed inside the package (``tooluse/bin/tooluse``), whose
assets and report's code lie beside it there.

An installed package's ``_installed.py`` (python/CMakeLists.txt) says where
the command is relative to the package: ``bin/tooluse`` in a wheel,
``../../../../bin/tooluse`` (``/usr/bin/tooluse``) in the Debian package.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path


def main() -> None:
    try:
        from ._installed import COMMAND_FROM_PACKAGE
    except ImportError:
        sys.exit("tooluse: error: this tooluse package is not an installed one "
                 "(no _installed.py): run the build tree's bin/tooluse")
    command = (Path(__file__).resolve().parent / COMMAND_FROM_PACKAGE).resolve()
    if not os.access(command, os.X_OK):
        sys.exit(f"tooluse: error: the tooluse command is not installed at {command}")
    # argv[0] "tooluse": the name the command's help and errors print.
    os.execv(command, ["tooluse", *sys.argv[1:]])
