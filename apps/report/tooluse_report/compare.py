"""The report's tests between conditions as a table, for a script or a
notebook (the Python module's tooluse.compare calls this): the runs under
one or several folders, grouped and counted as `tooluse report` does, and
the Mann-Whitney U tests of final exploration of the chosen pairs."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from . import tables
from .runs import ReportError, count_once, find_runs, group_by_setting


def compare(folders: list[Path], reference: str | None = None,
            pairs: list[tuple[str, str]] | None = None) -> pd.DataFrame:
    """One row per (setting, space, pair): the columns of mann_whitney.csv
    (a, b, n_a, n_b, median_a, median_b, U, p, p_holm, stars, stars_holm,
    rank_biserial, method) after `setting` and `space`. The pairs: `pairs`,
    or every condition against `reference`, or the draft's where its
    conditions ran and every pair with another condition. Holm over the
    pairs of each space of a setting."""
    found = [find_runs(Path(f)) for f in folders]
    runs, _ = count_once([r for f in found for r in f.runs])
    groups = group_by_setting(runs)
    known = {c for by in groups.values() for c in by}
    for name in [reference] + [c for p in pairs or [] for c in p]:
        if name is not None and name not in known:
            raise ReportError(f"'{name}' is not a condition of these runs (they hold: "
                              f"{', '.join(sorted(known))})")
    frames = []
    for label, by_condition in groups.items():
        chosen, _ = tables.choose_pairs(list(by_condition), reference, pairs)
        t = tables.condition_tests(by_condition, chosen, tables.spaces_of(by_condition))
        t.insert(0, "setting", label)
        frames.append(t)
    return pd.concat(frames, ignore_index=True)
