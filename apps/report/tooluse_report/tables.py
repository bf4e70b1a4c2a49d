"""The report's tables: final exploration per condition and space, the
Mann-Whitney U tests between conditions (the pairs the draft discusses, all
pairs, every condition against a reference, or pairs a user names), the
babbling and tool-choice counts, and the Fig. 5 statistic."""

from __future__ import annotations

import itertools
import math
import re

import numpy as np
import pandas as pd

from . import stats
from .figures import ordered_conditions
from .runs import SPACES, Run

# The pairs the draft discusses (docs/model.md §7), in its order (first vs second).
PAIRS = [("H0-MB", "H0-GB"), ("H0-MB", "H0-TR"), ("H0-MB", "H1"), ("H0-MB", "H1-GR"),
         ("H0-MB", "H1-CL"), ("H0-MB", "H1-RMB"), ("H0-GB", "H0-TR"), ("H1", "H0-GB"),
         ("H1", "H0-TR"), ("H1", "H1-GR"), ("H1", "H1-CL"), ("H1-GR", "H0-GB"),
         ("H1-GR", "H0-TR")]
# Goals within this distance of the base can be reached by both sticks'
# far ends (arm reach 1 + short stick 0.3); farther ones only by the long stick.
BOTH_STICKS_REACH = 1.3


def spaces_of(by_condition: dict[str, list[Run]]) -> list[str]:
    """The spaces measured: in the classic scene the study's five, in another
    its element spaces (every trial measures them, first in its
    exploration.csv), then every other goal space of the conditions in the
    order they first appear (a condition that does not babble in one has no
    value there)."""
    classic = all(r.classic for rs in by_condition.values() for r in rs)
    out = list(SPACES) if classic else []
    for cond in ordered_conditions(by_condition):
        for r in by_condition[cond]:
            out += [s for s in r.spaces if s not in out]
    return out


def other_grids(by_condition: dict[str, list[Run]], space: str) -> list[str]:
    """The conditions whose trials measured `space` on another grid than the
    conditions final_values() keeps: their cells are not comparable."""
    kept = final_values(by_condition, space)
    return [c for c in ordered_conditions(by_condition) if c not in kept and
            any(space in r.final_exploration() for r in by_condition[c])]


def final_values(by_condition: dict[str, list[Run]], space: str) -> dict[str, list[float]]:
    """Per condition that measured `space` (every trial of it), the final
    fractions; a space measured on other grids by other conditions is kept
    only for the conditions of the first grid (their cells are not the same)."""
    values, grid = {}, None
    for cond in ordered_conditions(by_condition):
        rs = by_condition[cond]
        if not all(space in r.final_exploration() for r in rs):
            continue
        g = rs[0].grid_of(space)
        if grid is None:
            grid = g
        if g != grid or any(r.grid_of(space) != g for r in rs):
            continue
        values[cond] = [r.final_exploration()[space] for r in rs]
    return values


def exploration_summary(by_condition: dict[str, list[Run]],
                        spaces: list[str] | None = None) -> pd.DataFrame:
    rows = []
    for space in spaces or SPACES:
        finals = final_values(by_condition, space)
        for cond in ordered_conditions(by_condition):
            if cond not in finals:
                continue
            v = np.array(finals[cond]) * 100
            rows.append({"condition": cond, "space": space, "trials": len(v),
                         "mean": v.mean(), "std": v.std(ddof=0), "median": np.median(v)})
    return pd.DataFrame(rows, columns=["condition", "space", "trials", "mean", "std", "median"])


def choose_pairs(conditions: list[str], reference: str | None = None,
                 pairs: list[tuple[str, str]] | None = None) -> tuple[list[tuple[str, str]], str]:
    """The pairs to test among `conditions` and a sentence saying which they
    are: `pairs` as given (those whose two conditions are here); every
    condition against `reference`; else the draft's pairs among its
    conditions and every pair with any other condition (all pairs when none
    of the draft's conditions ran)."""
    ordered = ordered_conditions(conditions)
    if pairs:
        # A:B and B:A are one test (one member of the Holm family).
        once = list({frozenset(p): p for p in reversed(pairs)}.values())[::-1]
        pairs = once
        here = [p for p in pairs if p[0] in ordered and p[1] in ordered]
        return here, "the pairs given (--pairs)" + (
            "" if len(here) == len(pairs) else ", those whose two conditions ran here")
    if reference is not None:
        if reference not in ordered:
            return [], f"every condition against {reference} (--reference), which did not run here"
        return ([(reference, c) for c in ordered if c != reference],
                f"every condition against {reference} (--reference)")
    draft = {c for pair in PAIRS for c in pair}
    chosen = [p for p in PAIRS if p[0] in ordered and p[1] in ordered]
    others = [p for p in itertools.combinations(ordered, 2) if not set(p) <= draft]
    if chosen and others:
        how = "the pairs the draft discusses, and every pair with a condition it does not name"
    elif chosen:
        how = "the pairs the draft discusses"
    else:
        how = "every pair of conditions"
    return chosen + others, how


def mann_whitney_table(groups: dict[str, list[float]] | dict[str, dict[str, list[float]]],
                       pairs: list[tuple[str, str]], holm_over: str = "pairs",
                       scale: float = 100.0) -> pd.DataFrame:
    """groups: space -> condition -> values. One row per (space, pair) present.
    Holm's adjustment runs over the pairs of one space (holm_over="pairs":
    one family per space), or over every row of the table (holm_over="all",
    e.g. the spaces of one pair). The medians are the values' times `scale`
    (fractions of cells in %; 1 for values that are not fractions)."""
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
                           "median_a": float(np.median(values[a])) * scale,
                           "median_b": float(np.median(values[b])) * scale,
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


def settings_tests(labelled: dict[str, dict[str, list[Run]]],
                   spaces: list[str] | None = None) -> pd.DataFrame:
    """Mann-Whitney U tests of final exploration between every two settings
    (label -> condition -> runs), per condition both ran and per space (the
    study's five unless `spaces` are given: settings of one scene); Holm over
    the spaces of one condition and pair of settings."""
    rows = []
    for (la, a), (lb, b) in itertools.combinations(labelled.items(), 2):
        for cond in ordered_conditions(set(a) & set(b)):
            groups = {space: {la: [r.final_exploration()[space] for r in a[cond]],
                              lb: [r.final_exploration()[space] for r in b[cond]]}
                      for space in spaces or SPACES}
            t = mann_whitney_table(groups, [(la, lb)], holm_over="all")
            t.insert(0, "condition", cond)
            rows.append(t)
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()


def tests_markdown(tests: pd.DataFrame, how: str) -> list[str]:
    """report.md's lines of the U tests of final exploration between
    conditions (`how`: which pairs they are)."""
    return ["### Mann-Whitney U tests (final exploration)", "",
            f"Pairs: {how}. "
            "Two-sided, `scipy.stats.mannwhitneyu(a, b, alternative='two-sided')`; the `method` "
            "column says which one scipy used (exact for small samples without ties, otherwise "
            "the normal approximation with tie and continuity corrections). `p_holm`: "
            "Holm-adjusted over the pairs of one space. `rank_biserial` = 2U/(n_a n_b) - 1 "
            "(+1: every trial of a explored more than every trial of b). Stars: **** < 1e-4, "
            "*** < 1e-3, ** < 0.01, * < 0.05. Medians in % of cells.", "",
            markdown(tests), ""]


def condition_tests(by_condition: dict[str, list[Run]], pairs=None,
                    spaces: list[str] | None = None) -> pd.DataFrame:
    """Mann-Whitney U tests of final exploration for `pairs` (default: the
    draft's), in every space both conditions measured; Holm over the pairs
    of each space."""
    groups = {space: final_values(by_condition, space) for space in spaces or SPACES}
    return mann_whitney_table(groups, PAIRS if pairs is None else pairs)


def babbling_counts(by_condition: dict[str, list[Run]]) -> pd.DataFrame:
    """Mean number of iterations each module babbled per trial, per condition."""
    rows = []
    for cond in ordered_conditions(by_condition):
        counts = [r.tables["babbling"]["module"].value_counts() for r in by_condition[cond]]
        if all(c.empty for c in counts):
            continue
        mean = pd.concat(counts, axis=1).fillna(0).mean(axis=1)
        row = {"condition": cond}
        row.update({m: float(mean.get(m, 0)) for m in sorted(mean.index, key=_numbered)})
        rows.append(row)
    return pd.DataFrame(rows)


def _numbered(name: str) -> tuple:
    """A sort key that puts mod2 before mod10 (a scene's architecture has
    15 modules), and names alike but for their digits in their numbers' order."""
    return tuple((0, int(part), "") if part.isdigit() else (1, 0, part)
                 for part in re.split(r"([0-9]+)", str(name)) if part)


def tool_counts(by_condition: dict[str, list[Run]],
                tools: tuple | None = ("stick1", "stick2")) -> pd.DataFrame:
    """Mean number of choices of each producer (`tools`: the study's two
    sticks; None: every producer some trial chose, as another scene's
    producers are its own) per trial, per condition."""
    rows = []
    for cond in ordered_conditions(by_condition):
        per_trial = [r.tables["tool_choices"]["tool"].value_counts() for r in by_condition[cond]]
        if all(c.empty for c in per_trial):
            continue
        names = tools or sorted({str(t) for c in per_trial for t in c.index})
        rows.append({"condition": cond,
                     **{t: float(np.mean([c.get(t, 0) for c in per_trial])) for t in names}})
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
