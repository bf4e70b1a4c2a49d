"""The report's tables: final exploration per condition and space, the
Mann-Whitney U tests of the pairs the draft discusses, the babbling and
tool-choice counts, and the Fig. 5 statistic."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pandas as pd

from . import stats
from .figures import ordered_conditions
from .runs import SPACES, Run

# The pairs of docs/model.md §7, in its order (first vs second).
PAIRS = [("H0-MB", "H0-GB"), ("H0-MB", "H0-TR"), ("H0-MB", "H1"), ("H0-MB", "H1-GR"),
         ("H0-MB", "H1-CL"), ("H0-MB", "H1-RMB"), ("H0-GB", "H0-TR"), ("H1", "H0-GB"),
         ("H1", "H0-TR"), ("H1", "H1-GR"), ("H1", "H1-CL"), ("H1-GR", "H0-GB"),
         ("H1-GR", "H0-TR")]
# Goals within this distance of the base can be reached by both sticks'
# far ends (arm reach 1 + short stick 0.3); farther ones only by the long stick.
BOTH_STICKS_REACH = 1.3


def final_values(by_condition: dict[str, list[Run]], space: str) -> dict[str, list[float]]:
    return {c: [r.final_exploration()[space] for r in rs] for c, rs in by_condition.items()}


def exploration_summary(by_condition: dict[str, list[Run]]) -> pd.DataFrame:
    rows = []
    for cond in ordered_conditions(by_condition):
        for space in SPACES:
            v = np.array([r.final_exploration()[space] for r in by_condition[cond]]) * 100
            rows.append({"condition": cond, "space": space, "trials": len(v),
                         "mean": v.mean(), "std": v.std(ddof=0), "median": np.median(v)})
    return pd.DataFrame(rows)


def mann_whitney_table(groups: dict[str, list[float]] | dict[str, dict[str, list[float]]],
                       pairs: list[tuple[str, str]], holm_over: str = "pairs") -> pd.DataFrame:
    """groups: space -> condition -> values. One row per (space, pair) present.
    Holm's adjustment runs over the pairs of one space (holm_over="pairs":
    one family per space), or over every row of the table (holm_over="all",
    e.g. the spaces of one pair)."""
    if holm_over not in ("pairs", "all"):
        raise ValueError(f"holm_over: 'pairs' or 'all', not {holm_over!r}")
    rows = []
    for space, values in groups.items():
        family = []
        for a, b in pairs:
            if a not in values or b not in values:
                continue
            r = stats.mann_whitney(values[a], values[b])
            family.append({"space": space, "a": a, "b": b, "n_a": r.n1, "n_b": r.n2,
                           "median_a": float(np.median(values[a])) * 100,
                           "median_b": float(np.median(values[b])) * 100,
                           "U": r.u, "p": r.p, "method": r.method,
                           "rank_biserial": r.rank_biserial})
        rows.extend(family)
        if holm_over == "pairs":
            _adjust(family)
    if holm_over == "all":
        _adjust(rows)
    columns = ["space", "a", "b", "n_a", "n_b", "median_a", "median_b", "U", "p", "p_holm",
               "stars", "stars_holm", "rank_biserial", "method"]
    return pd.DataFrame(rows, columns=columns)


def _adjust(family: list[dict]) -> None:
    """Holm-adjusts one family of test rows in place."""
    adjusted = stats.holm([row["p"] for row in family])
    for row, p_holm in zip(family, adjusted):
        row["p_holm"] = p_holm
        row["stars"] = stats.stars(row["p"])
        row["stars_holm"] = stats.stars(p_holm)


def settings_tests(labelled: dict[str, dict[str, list[Run]]]) -> pd.DataFrame:
    """Mann-Whitney U tests of final exploration between every two settings
    (label -> condition -> runs), per condition both ran and per space; Holm
    over the spaces of one condition and pair of settings."""
    rows = []
    for (la, a), (lb, b) in itertools.combinations(labelled.items(), 2):
        for cond in ordered_conditions(set(a) & set(b)):
            groups = {space: {la: [r.final_exploration()[space] for r in a[cond]],
                              lb: [r.final_exploration()[space] for r in b[cond]]}
                      for space in SPACES}
            t = mann_whitney_table(groups, [(la, lb)], holm_over="all")
            t.insert(0, "condition", cond)
            rows.append(t)
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()


def condition_tests(by_condition: dict[str, list[Run]]) -> pd.DataFrame:
    groups = {space: final_values(by_condition, space) for space in SPACES}
    return mann_whitney_table(groups, PAIRS)


def babbling_counts(by_condition: dict[str, list[Run]]) -> pd.DataFrame:
    """Mean number of iterations each module babbled per trial, per condition."""
    rows = []
    for cond in ordered_conditions(by_condition):
        counts = [r.tables["babbling"]["module"].value_counts() for r in by_condition[cond]]
        if all(c.empty for c in counts):
            continue
        mean = pd.concat(counts, axis=1).fillna(0).mean(axis=1)
        row = {"condition": cond}
        row.update({m: float(mean.get(m, 0)) for m in sorted(mean.index)})
        rows.append(row)
    return pd.DataFrame(rows)


def tool_counts(by_condition: dict[str, list[Run]]) -> pd.DataFrame:
    rows = []
    for cond in ordered_conditions(by_condition):
        per_trial = [r.tables["tool_choices"]["tool"].value_counts() for r in by_condition[cond]]
        if all(c.empty for c in per_trial):
            continue
        rows.append({"condition": cond,
                     "stick1": float(np.mean([c.get("stick1", 0) for c in per_trial])),
                     "stick2": float(np.mean([c.get("stick2", 0) for c in per_trial]))})
    return pd.DataFrame(rows)


def long_stick_share(run: Run) -> float:
    """Share of long-stick choices among the tool choices whose goal both
    sticks can reach (|goal| <= 1.3); NaN when there is none."""
    t = run.tables["tool_choices"]
    near = t[np.hypot(t["goal_x"], t["goal_y"]) <= BOTH_STICKS_REACH]
    return float((near["tool"] == "stick1").mean()) if len(near) else math.nan


def far_long_stick_share(run: Run) -> float:
    """Share of long-stick choices among goals only the long stick can reach
    (|goal| > 1.3); NaN when there is none."""
    t = run.tables["tool_choices"]
    far = t[np.hypot(t["goal_x"], t["goal_y"]) > BOTH_STICKS_REACH]
    return float((far["tool"] == "stick1").mean()) if len(far) else math.nan


def fig5_statistic(by_condition: dict[str, list[Run]],
                   conditions=("H1", "H1-CL")) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per trial share of long-stick choices (of `conditions`) among goals both
    sticks reach, and among far goals; the draft's U test of the first, H1
    against H1-CL, when both ran."""
    rows = []
    for cond in conditions:
        for r in by_condition.get(cond, []):
            rows.append({"condition": cond, "seed": r.seed, "long_stick_share": long_stick_share(r),
                         "far_long_stick_share": far_long_stick_share(r)})
    per_trial = pd.DataFrame(rows, columns=["condition", "seed", "long_stick_share",
                                            "far_long_stick_share"])
    values = {c: [v for v in per_trial[per_trial["condition"] == c]["long_stick_share"]
                  if not math.isnan(v)] for c in ("H1", "H1-CL")}
    test = pd.DataFrame()
    if values["H1"] and values["H1-CL"]:
        test = mann_whitney_table({"long_stick_share": values}, [("H1", "H1-CL")])
    return per_trial, test


def markdown(df: pd.DataFrame, floatfmt: str = ".4g") -> str:
    """A GitHub-flavoured Markdown table (no tabulate dependency)."""
    if df.empty:
        return "(none)\n"
    def cell(v):
        if isinstance(v, float):
            return "" if math.isnan(v) else format(v, floatfmt)
        return str(v)
    head = "| " + " | ".join(map(str, df.columns)) + " |"
    rule = "|" + "|".join("---" for _ in df.columns) + "|"
    body = ["| " + " | ".join(cell(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join([head, rule] + body) + "\n"
