"""Comparison with the authors' own runs (January 2016, 100 trials per
condition; assets/reference/authors-2016): for each of their conditions
present in a `cogsci2016` setting, the object cells at each of their
checkpoints, ours beside theirs, and the share of trials that had moved the
object by 1k, 5k, 10k and 20k iterations (docs/fidelity.md).

Our object cells at a checkpoint are computed from sphere_positions.csv
(every movement that left the sphere away from rest, bootstrap included),
so that any checkpoint is available whatever --measure-every was; where
exploration.csv has the same row, the two must agree, or the run is
reported as damaged."""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats as sps

from . import stats
from .runs import ReportError, Run

REFERENCE = Path("reference") / "authors-2016" / "object_cells.csv"  # under the assets folder
PROFILE = "cogsci2016"
# The built-in conditions named after the authors' (learning/agents/condition.cc).
CONDITIONS = ["F-RmB", "F-RGB", "F-AGB", "H-RGB-P-AMB", "H-RGB-GR-AMB", "H-RGB-RMB",
              "H-RGB-P-AMB-PGITC", "H-RGB-P-AMB-RTC"]
MOVED_BY = [1000, 5000, 10000, 20000]
FIGURE_CHECKPOINTS = [20000, 50000, 100000]
BOOTSTRAP = 100  # runs made before config.json recorded bootstrap_iterations
# The object grid of docs/model.md §6 (learning/experiment/exploration_measure.h), with the
# cogsci2016 profile's sphere bounds.
GRID, GRID_MIN, CELL, SPHERE_BOUNDS, REST = 100, -2.0, 0.04, (-2.0, 2.0), (0.0, 1.2)


def load_reference(assets: Path) -> pd.DataFrame:
    path = Path(assets) / REFERENCE
    try:
        ref = pd.read_csv(path)
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        raise ReportError(f"{path}: cannot read the authors' reference data: {e}")
    expected = ["condition", "trial", "iteration", "object_cells", "object_moved"]
    if list(ref.columns) != expected:
        raise ReportError(f"{path}: unexpected header {list(ref.columns)} (expected {expected})")
    return ref


def _cells(v: np.ndarray) -> np.ndarray:
    """trunc((v - min) / 0.04) clipped to the grid, in the C++ operation order."""
    v = np.clip(v, *SPHERE_BOUNDS)
    return np.clip(np.trunc((v - GRID_MIN) / CELL), 0, GRID - 1).astype(int)


@dataclass
class ObjectHistory:
    cells: dict[int, int]      # main iteration -> object cells reached by then
    first_move: float          # first main iteration that moved the sphere (inf: never)


def object_history(run: Run, checkpoints: list[int]) -> ObjectHistory:
    s = run.tables["sphere_positions"]
    bootstrap = int(run.config.get("bootstrap_iterations", BOOTSTRAP))
    main = (s["phase"] == "main").to_numpy()
    # Movements 1..100 of the bootstrap, then 100 + i for main iteration i.
    when = np.where(main, s["iteration"].to_numpy() + bootstrap, s["iteration"].to_numpy())
    keys = _cells(s["x"].to_numpy(float)) * GRID + _cells(s["y"].to_numpy(float))
    rest = int(_cells(np.array([REST[0]]))[0] * GRID + _cells(np.array([REST[1]]))[0])
    order = np.argsort(when, kind="stable")
    when, keys = when[order], keys[order]
    # When each cell was first reached (a movement number), in time order.
    distinct, first = np.unique(keys, return_index=True)
    first_when = np.sort(when[first])
    rest_moved_first = when[first[distinct == rest]] if (distinct == rest).any() else None
    cells = {}
    for c in checkpoints:
        end = c + bootstrap  # movements 1..end
        n = int(np.searchsorted(when, end, side="right"))  # of them, moved the sphere
        count = int(np.searchsorted(first_when, end, side="right"))
        # Some movement up to c left the sphere at rest: the rest cell, unless a
        # move already landed in it.
        if n < end and (rest_moved_first is None or rest_moved_first[0] > end):
            count += 1
        cells[c] = count
    moves = s["iteration"].to_numpy()[main]
    first = float(moves.min()) if len(moves) else math.inf
    # exploration.csv holds the same measure at its rows: they must agree.
    e = run.tables["exploration"]
    e = e[e["space"] == "object"].set_index("iteration")["cells"]
    for c, v in cells.items():
        if c in e.index and int(e.loc[c]) != v:
            raise ReportError(f"{run.path}: exploration.csv has {int(e.loc[c])} object cells at "
                              f"iteration {c}, sphere_positions.csv gives {v} (a damaged run?)")
    return ObjectHistory(cells=cells, first_move=first)


def _builtin(runs: list[Run]) -> bool:
    """Runs of the built-in condition of that name (not a user's file named so)."""
    return all("condition_file" not in r.config for r in runs)


def applies(setting_profile: str, by_condition: dict[str, list[Run]],
            reference: pd.DataFrame) -> list[str]:
    """The authors' conditions of a setting that the reference data cover:
    the built-ins of their names (a user's file of that name is another
    condition)."""
    if setting_profile != PROFILE:
        return []
    known = set(reference["condition"])
    return [c for c, rs in by_condition.items() if c in known and _builtin(rs)]


def without_reference(by_condition: dict[str, list[Run]], reference: pd.DataFrame) -> list[str]:
    """The authors' conditions of a setting that their published data do not
    cover (F-AGB and H-RGB-P-AMB-RTC: configurations saved, no results)."""
    known = set(reference["condition"])
    return [c for c in CONDITIONS if c in by_condition and c not in known]


def _iqr(v: np.ndarray) -> str:
    q1, q3 = np.percentile(v, [25, 75])
    return f"{q1:.0f}-{q3:.0f}"


def compare(by_condition: dict[str, list[Run]], reference: pd.DataFrame,
            conditions: list[str]) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Returns the checkpoint table, the moved-by table, and per condition the
    per-trial object cells at every checkpoint (for the figure)."""
    rows, moved_rows, samples = [], [], {}
    for cond in conditions:
        runs = by_condition[cond]
        n_iter = min(int(r.config["iterations"]) for r in runs)
        theirs = reference[reference["condition"] == cond]
        checkpoints = sorted(c for c in theirs["iteration"].unique() if c <= n_iter)
        if not checkpoints:  # shorter than their first checkpoint
            continue
        histories = [object_history(r, checkpoints) for r in runs]
        samples[cond] = {c: np.array([h.cells[c] for h in histories]) for c in checkpoints}
        family = []
        for c in checkpoints:
            ours = samples[cond][c]
            ref = theirs[theirs["iteration"] == c]["object_cells"].to_numpy(float)
            mw = stats.mann_whitney(ours, ref)
            median = float(np.median(ours))
            ref_median = float(np.median(ref))
            q1, q3 = np.percentile(ref, [25, 75])
            family.append({
                "condition": cond, "iteration": c, "n": len(ours), "median": median,
                "iqr": _iqr(ours), "n_authors": len(ref), "median_authors": ref_median,
                "iqr_authors": _iqr(ref),
                "percentile": float(sps.percentileofscore(ref, median, kind="mean")),
                "inside_iqr": bool(q1 <= median <= q3),
                "U": mw.u, "p": mw.p, "method": mw.method, "rank_biserial": mw.rank_biserial})
        for row, p_holm in zip(family, stats.holm([r["p"] for r in family])):
            row["p_holm"] = p_holm
            row["stars_holm"] = stats.stars(p_holm)
        rows += family
        for c in MOVED_BY:
            if c > n_iter:
                continue
            ours = sum(h.first_move <= c for h in histories)
            ref = theirs[theirs["iteration"] == c]["object_moved"].to_numpy()
            theirs_moved = int((ref > 0).sum())
            _, p = sps.fisher_exact([[ours, len(histories) - ours],
                                     [theirs_moved, len(ref) - theirs_moved]])
            moved_rows.append({"condition": cond, "iteration": c,
                               "share": ours / len(histories),
                               "share_authors": theirs_moved / len(ref),
                               "n": len(histories), "n_authors": len(ref),
                               "p_fisher": float(p), "stars": stats.stars(float(p))})
    return pd.DataFrame(rows), pd.DataFrame(moved_rows), samples


def distance(table: pd.DataFrame) -> dict:
    """How far a setting is from the authors over its (condition, checkpoint)
    rows: the mean |percentile of our median - 50|, the rows whose median is
    inside the authors' IQR, and those that differ (Holm p < 0.05)."""
    if table.empty:
        return {}
    return {"conditions": ", ".join(dict.fromkeys(table["condition"])), "rows": len(table),
            "mean_abs_percentile_gap": float((table["percentile"] - 50).abs().mean()),
            "inside_iqr": int(table["inside_iqr"].sum()),
            "differ_holm_005": int((table["p_holm"] < 0.05).sum())}


def figure(samples: dict, reference: pd.DataFrame, path: Path, title: str) -> None:
    """Box plots in the style of the authors' figures: per checkpoint (20k, 50k,
    100k, or the last one of a shorter sweep), each condition's trials, ours
    (colour) beside theirs (grey)."""
    import matplotlib.pyplot as plt

    from .figures import DPI, colour_of

    conditions = list(samples)
    checkpoints = [c for c in FIGURE_CHECKPOINTS if any(c in samples[k] for k in conditions)]
    if not checkpoints:  # a short sweep: its last checkpoint
        available = [c for k in conditions for c in samples[k]]
        if not available:
            return
        checkpoints = [max(available)]
    width = max(7.0, 1.2 + 1.5 * len(conditions) * len(checkpoints))
    fig, axes = plt.subplots(1, len(checkpoints), figsize=(width, 4.4), squeeze=False)
    for ax, c in zip(axes[0], checkpoints):
        data, positions, colours = [], [], []
        for k, cond in enumerate(conditions):
            if c not in samples[cond]:
                continue
            ref = reference[(reference["condition"] == cond) & (reference["iteration"] == c)]
            data += [samples[cond][c], ref["object_cells"].to_numpy()]
            positions += [3 * k, 3 * k + 1]
            colours += [colour_of(cond), "#bbbbbb"]
        boxes = ax.boxplot(data, positions=positions, widths=0.8, patch_artist=True,
                           medianprops={"color": "k"}, flierprops={"markersize": 2})
        for patch, colour in zip(boxes["boxes"], colours):
            patch.set_facecolor(colour)
        ax.set_xticks([3 * k + 0.5 for k in range(len(conditions))])
        ax.set_xticklabels(conditions, rotation=30, ha="right", fontsize=8)
        ax.set_title(f"{c} iterations")
        ax.grid(alpha=0.3, axis="y")
    axes[0, 0].set_ylabel("object cells (ours: colour, the authors': grey)")
    fig.suptitle(textwrap.fill(title, int(width * 11)), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
