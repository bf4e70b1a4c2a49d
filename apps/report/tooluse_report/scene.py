"""The exploration part of a setting whose scene is not the 2016 study's
(docs/scenes.md §5): a scene of its own measures each of its element's
spaces by the default grid, then the condition's other goal spaces, and
none of the classic measures (the study's five grids, behaviours, sphere
positions). Per condition and space, the median and the IQR over trials of
the fraction of cells reached at each measured iteration; at the last, the
same as a table and the U tests between conditions of the classic report
(tables.condition_tests: Holm over the pairs of one space, the rank-biserial
effect size)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from . import tables
from .figures import DPI, colour_of, ordered_conditions, plt
from .runs import Run

# What the classic report has and a scene without a sphere cannot: said in
# report.md, so that a reader does not look for it.
LEFT_OUT = ("Left out, being the classic scene's: this scene has no sphere (config.json's "
            "`profile_values.environment` has no `sphere` table), so the draft's claims "
            "(comparisons of its conditions in its five spaces), Fig. 4 (the module interests "
            "beside the sphere's final positions), Fig. 5 (the tool chosen against the goal "
            "among the boxes), the behaviour waves (`behaviours.csv` and "
            "`sphere_positions.csv` hold their header only) and the comparison with the "
            "authors' 2016 runs are not made. What is measured instead: each element's space "
            "on the default grid (docs/model.md §6.4), then the conditions' other goal spaces.")
# Panels a row in the figure: a scene has a space per element (15 in iros2016).
COLUMNS = 5


def element_spaces(by_condition: dict[str, list[Run]]) -> list[str]:
    """The spaces every trial measured, in the order of the first trial's
    exploration.csv: the scene's element spaces (and a goal space every
    condition has)."""
    runs = [r for c in ordered_conditions(by_condition) for r in by_condition[c]]
    common = set.intersection(*(set(r.spaces) for r in runs))
    return [s for s in runs[0].spaces if s in common]


def _spread(values) -> dict:
    """The median and the IQR (numpy's linear percentiles, as the competence part's)."""
    q25, median, q75 = np.percentile(np.asarray(values, float), [25, 50, 75])
    return {"median": float(median), "q25": float(q25), "q75": float(q75)}


def curves(label: str, by_condition: dict[str, list[Run]], spaces: list[str]) -> pd.DataFrame:
    """Per space, condition and measured iteration: the trials measured there
    and the median and IQR of their fractions of cells (in %). A condition
    counts in a space where the final table keeps it (tables.final_values:
    every trial measured it, on one grid)."""
    rows = []
    for space in spaces:
        for cond in tables.final_values(by_condition, space):
            e = pd.concat([r.tables["exploration"] for r in by_condition[cond]])
            e = e[e["space"] == space]
            for it, v in e.groupby("iteration")["fraction"]:
                rows.append({"setting": label, "condition": cond, "space": space,
                             "iteration": int(it), "trials": len(v),
                             **_spread(v.to_numpy() * 100)})
    return pd.DataFrame(rows, columns=["setting", "condition", "space", "iteration", "trials",
                                       "median", "q25", "q75"])


def final_table(by_condition: dict[str, list[Run]], spaces: list[str]) -> pd.DataFrame:
    """exploration_final.csv's rows: per condition and space, at the last
    measurement row, the trials and the mean, std, median and IQR of the
    fraction of cells reached (in %)."""
    rows = []
    for space in spaces:
        for cond, values in tables.final_values(by_condition, space).items():
            v = np.array(values) * 100
            rows.append({"condition": cond, "space": space, "trials": len(v), "mean": v.mean(),
                         "std": v.std(ddof=0), **_spread(v)})
    return pd.DataFrame(rows, columns=["condition", "space", "trials", "mean", "std", "median",
                                       "q25", "q75"])


def cells_of(by_condition: dict[str, list[Run]], space: str) -> int | None:
    """The cells of the space's grid (its `total`), as the first trial that
    measured it has it."""
    for c in ordered_conditions(by_condition):
        for r in by_condition[c]:
            e = r.tables["exploration"]
            total = e[e["space"] == space]["total"]
            if len(total):
                return int(total.iloc[0])
    return None


def figure(curve: pd.DataFrame, spaces: list[str], cells: dict[str, int | None], path: Path,
           title: str) -> None:
    """A panel per space, COLUMNS a row: a line per condition, the median over
    trials of the fraction of cells reached, the IQR as a band."""
    columns = min(COLUMNS, len(spaces))
    rows = -(-len(spaces) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.6 * columns, 3.0 * rows + 0.4),
                             squeeze=False)
    axes = axes.ravel()
    for ax, space in zip(axes, spaces):
        mine = curve[curve["space"] == space]
        for cond in ordered_conditions(set(mine["condition"])):
            c = mine[mine["condition"] == cond].sort_values("iteration")
            colour = colour_of(cond)
            # Markers where the measurements are few (a short sweep's default
            # --measure-every gives two): a line between them hides where they are.
            ax.plot(c["iteration"], c["median"], label=cond, color=colour, lw=1.6,
                    marker="o" if len(c) <= 20 else None, ms=3)
            ax.fill_between(c["iteration"], c["q25"], c["q75"], color=colour, alpha=0.18, lw=0)
        n = cells.get(space)
        ax.set_title(space + (f" ({n} cells)" if n else ""), fontsize=9)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.ticklabel_format(axis="x", style="sci", scilimits=(3, 3))
    for ax in axes[len(spaces):]:
        fig.delaxes(ax)
    for ax in axes[::columns][:rows]:
        ax.set_ylabel("exploration (% of cells)")
    for ax in axes[max(0, len(spaces) - columns):len(spaces)]:
        ax.set_xlabel("iterations")
    max(axes[:len(spaces)], key=lambda ax: len(ax.get_lines())).legend(loc="best", fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def _all_equal(by_condition: dict[str, list[Run]], space: str) -> bool:
    """Whether every trial kept in the space (tables.final_values) ended with
    the same fraction of its cells."""
    values = [v for vs in tables.final_values(by_condition, space).values() for v in vs]
    return len(set(values)) <= 1


def _cell(row: pd.Series) -> str:
    return f"{row['median']:.3g} [{row['q25']:.3g}, {row['q75']:.3g}]"


def section(label: str, slug: str, by_condition: dict[str, list[Run]], out: Path,
            fig_dir: Path, choice: dict | None) -> tuple[list[str], dict[str, pd.DataFrame]]:
    """report.md's lines of the setting's exploration and its tables
    (exploration_curves, exploration_final, mann_whitney)."""
    conds = ordered_conditions(by_condition)
    spaces = tables.spaces_of(by_condition)
    elements = element_spaces(by_condition)
    others = [s for s in spaces if s not in elements]
    curve = curves(label, by_condition, spaces)
    cells = {s: cells_of(by_condition, s) for s in spaces}
    fig = fig_dir / f"exploration-{slug}.png"
    figure(curve, spaces, cells, fig, f"Exploration of each space ({label})")
    bootstraps = sorted({int(r.config.get("bootstrap_iterations", 100))
                         for rs in by_condition.values() for r in rs})
    md = [LEFT_OUT, "",
          "### Exploration of each space", "",
          "Median over trials of the fraction of the space's cells reached, with the IQR "
          "(25th-75th percentile) as a band; a panel per space, a curve per condition "
          "(`exploration_curves.csv`): where curves coincide (a space no condition changed) "
          "the last drawn hides the others. The scene's spaces: " +
          ", ".join(f"`{s}`" for s in elements) + "." +
          (" Then the conditions' other goal spaces (" + ", ".join(f"`{s}`" for s in others) +
           "), each on its own grid, with the conditions that measured it." if others else "") +
          " Iterations count after the " + "/".join(map(str, bootstraps)) +
          " bootstrap iterations.", "",
          f"![Exploration]({fig.relative_to(out)})", ""]

    final = final_table(by_condition, spaces)
    last = sorted({int(r.tables["exploration"]["iteration"].max())
                   for rs in by_condition.values() for r in rs})
    wide = pd.DataFrame({"space": spaces, "cells": [cells[s] for s in spaces]})
    for cond in conds:
        mine = final[final["condition"] == cond].set_index("space")
        wide[f"{cond} (n={len(by_condition[cond])})"] = [
            _cell(mine.loc[s]) if s in mine.index else "" for s in spaces]
    md += ["### Exploration at the last measurement (% of cells)", "",
           "At iteration " + "/".join(map(str, last)) + ": each condition's median over its "
           "trials [IQR] (`exploration_final.csv`, with the mean and std); empty where a "
           "condition did not measure the space.", ""]
    for space in others:
        apart = tables.other_grids(by_condition, space)
        if apart:
            md.append(f"`{space}`: left empty for {', '.join(apart)}, whose trials measured it "
                      "on another grid (or not all of them measured it).")
    md += [tables.markdown(wide), ""]

    choice = choice or {}
    pairs, how = tables.choose_pairs(conds, choice.get("reference"), choice.get("pairs"))
    tests = tables.condition_tests(by_condition, pairs, spaces)
    if not tests.empty:
        # A scene's spaces are many, and those no trial moved in (a static
        # object's, one cell from the first iteration) fill the table with
        # p = 1: they are named instead, their rows kept in the CSV.
        still = [s for s in dict.fromkeys(tests["space"]) if _all_equal(by_condition, s)]
        shown = tests[~tests["space"].isin(still)]
        md += tables.tests_markdown(shown, how)[:-1]
        if still:
            md += [("Not shown: " if len(shown) else "None shown: ") +
                   ", ".join(f"`{s}`" for s in still) + ", where every trial of every condition "
                   "reached the same number of cells (p = 1; their rows are in "
                   "`mann_whitney.csv`).", ""]
        else:
            md += [""]
    elif len(conds) > 1:
        md += ["### Mann-Whitney U tests (final exploration)", "",
               f"Pairs: {how}: none could be tested.", ""]
    return md, {"exploration_curves": curve, "exploration_final": final, "mann_whitney": tests}
