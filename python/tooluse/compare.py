"""Statistics between conditions, as ``tooluse report`` makes them, as a DataFrame.

The report's own code does it (``tooluse_report``: the source tree's
``apps/report`` beside a build tree, ``<prefix>/share/tooluse/report``
beside an installed package, or ``$TOOLUSE_REPORT_PATH``), so the numbers
are the report's, to the last digit.
"""

from __future__ import annotations

import importlib
import os
import sys
from pathlib import Path
from typing import Iterable, Optional, Sequence, Union

import pandas as pd

from . import _tooluse
from .runs import PathLike, Run


def _report_code():
    """The report's `compare` module, from the first folder that holds it."""
    here = Path(__file__).resolve().parent
    candidates = []
    if os.environ.get("TOOLUSE_REPORT_PATH"):
        candidates.append(Path(os.environ["TOOLUSE_REPORT_PATH"]))
    try:
        from ._installed import REPORT_FROM_PACKAGE
        candidates.append((here / REPORT_FROM_PACKAGE).resolve())
    except ImportError:
        pass
    try:
        from ._report_dir import REPORT_DIR
        candidates.append(Path(REPORT_DIR))
    except ImportError:
        pass
    for folder in candidates:
        if (folder / "tooluse_report" / "compare.py").is_file():
            if str(folder) not in sys.path:
                sys.path.insert(0, str(folder))
            return importlib.import_module("tooluse_report.compare")
    raise _tooluse.InputError("the report's code (tooluse_report) is not found in "
                              f"{', '.join(map(str, candidates)) or 'any known folder'}: set "
                              "TOOLUSE_REPORT_PATH to the folder holding it")


def compare(runs: Union[PathLike, Run, Iterable[Union[PathLike, Run]]], *,
            reference: Optional[str] = None,
            pairs: Optional[Sequence[tuple[str, str]]] = None) -> pd.DataFrame:
    """Two-sided Mann-Whitney U tests of final exploration between conditions.

    ``runs``: a folder (every finished run under it, as ``tooluse report``
    reads it), a :class:`Run`, or a list of either. The runs are grouped and
    counted as the report does: by setting (the profile's values, engine,
    contact, the run options' rules, N), conditions told apart by what they
    are (two of one name get a tag), a trial found twice counted once.

    The pairs: ``pairs`` (``[("H1", "mine")]``), or every condition against
    ``reference``, or by default the draft's pairs where its conditions ran
    and every pair with any other condition. One row per setting, space and
    pair, with the columns of the report's ``mann_whitney.csv``: ``setting``,
    ``space``, ``a``, ``b``, ``n_a``, ``n_b``, ``median_a``, ``median_b`` (in %
    of cells), ``U``, ``p``, ``p_holm`` (Holm over the pairs of each space),
    ``stars``, ``stars_holm``, ``rank_biserial`` (the effect size: +1 when every
    trial of a explored more than every trial of b) and ``method`` (scipy's).

    Raises :class:`tooluse.InputError` for a folder without runs, a damaged
    run, or a ``reference`` or pair naming a condition the runs do not hold.
    """
    if isinstance(runs, (str, os.PathLike, Run)):
        runs = [runs]
    folders = [Path(r.path if isinstance(r, Run) else os.fspath(r)) for r in runs]
    if not folders:
        raise _tooluse.InputError("runs=[]: give a folder of runs, a Run, or a list of them")
    if reference is not None and pairs is not None:
        raise _tooluse.InputError("reference= and pairs=: give one of them")
    if pairs is not None:
        for p in pairs:
            if isinstance(p, str) or len(p) != 2 or p[0] == p[1] or \
                    not all(isinstance(c, str) for c in p):
                raise _tooluse.InputError(f"pairs: {p!r} is not a pair of two conditions' "
                                          "names, such as ('H1', 'mine')")
        pairs = [tuple(p) for p in pairs]
    code = _report_code()
    try:
        return code.compare(folders, reference=reference, pairs=pairs)
    except code.ReportError as e:
        raise _tooluse.InputError(str(e)) from None
