"""The report's figures (matplotlib, Agg backend): Figs. 3, 4, 5 of the
draft, the behaviour waves and the comparison of settings."""

from __future__ import annotations

import zlib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .runs import SPACES, Run  # noqa: E402

CONDITION_ORDER = ["H0-MB", "H0-GB", "H0-TR", "H1", "H1-GR", "H1-CL", "H1-RMB",
                   "F-RmB", "F-RGB", "F-AGB", "H-RGB-P-AMB", "H-RGB-GR-AMB", "H-RGB-RMB",
                   "H-RGB-P-AMB-PGITC", "H-RGB-P-AMB-RTC", "RmB", "F-NN", "M-NN-RMB",
                   "M-NN-LP-AMB", "F-LWLR", "M-LWLR-RMB", "M-LWLR-LP-AMB"]
# The authors' conditions that equal ours share their colour.
COLOURS = {"H0-MB": "#7f7f7f", "H0-GB": "#1f77b4", "H0-TR": "#17becf", "H1": "#d62728",
           "H1-GR": "#ff7f0e", "H1-CL": "#2ca02c", "H1-RMB": "#9467bd",
           "F-RmB": "#7f7f7f", "F-RGB": "#6baed6", "F-AGB": "#9edae5", "H-RGB-P-AMB": "#2ca02c",
           "H-RGB-GR-AMB": "#e6a000", "H-RGB-RMB": "#9467bd", "H-RGB-P-AMB-PGITC": "#e377c2",
           "H-RGB-P-AMB-RTC": "#8c564b",
           # The authors' IROS 2016 conditions (set iros2016): a hash of their
           # names gave two of them one colour. An LWLR learner has the lighter
           # shade of its nearest-neighbour twin.
           "RmB": "#7f7f7f", "F-NN": "#1f77b4", "M-NN-RMB": "#9467bd", "M-NN-LP-AMB": "#d62728",
           "F-LWLR": "#6baed6", "M-LWLR-RMB": "#c5b0d5", "M-LWLR-LP-AMB": "#ff9896"}
# Other names (user conditions) get one of these, by a hash of the name: the
# same colour in every report.
PALETTE = ["#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#31a354",
           "#756bb1", "#636363", "#e6550d"]
SPACE_TITLES = {"hand": "$S_{Hand}$", "stick1": "$S_{Stick_1}$", "stick2": "$S_{Stick_2}$",
                "object": "$S_{Object}$", "boxes": "$S_{Boxes}$"}
TOOL_COLOURS = {"stick1": "#1f4fd8", "stick2": "#d62728"}  # blue = long, red = short
DPI = 110


def colour_of(condition: str) -> str:
    if condition in COLOURS:
        return COLOURS[condition]
    return PALETTE[zlib.crc32(condition.encode()) % len(PALETTE)]


def ordered_conditions(names) -> list[str]:
    known = [c for c in CONDITION_ORDER if c in names]
    return known + sorted(set(names) - set(known))


def exploration_curves(runs: list[Run]) -> pd.DataFrame:
    """iteration x space -> mean, std (in %), n over the trials given."""
    frames = []
    for r in runs:
        e = r.tables["exploration"][["iteration", "space", "fraction"]].copy()
        e["seed"] = r.seed
        frames.append(e)
    e = pd.concat(frames)
    g = e.groupby(["space", "iteration"])["fraction"]
    out = pd.DataFrame({"mean": g.mean() * 100, "std": g.std(ddof=0) * 100, "n": g.count()})
    return out.reset_index()


def fig3_exploration(by_condition: dict[str, list[Run]], path: Path, title: str,
                     spaces: list[str] | None = None) -> None:
    """One panel per space: the study's five, then the conditions' other goal
    spaces (`spaces`), each with the conditions that measured it."""
    spaces = spaces or SPACES
    fig, axes = plt.subplots(1, len(spaces), figsize=(4.0 * len(spaces), 3.4), squeeze=False)
    axes = axes[0]
    for ax, space in zip(axes, spaces):
        for cond in ordered_conditions(by_condition):
            if not all(space in r.final_exploration() for r in by_condition[cond]):
                continue  # as in the tables: a space every trial of the condition measured
            c = exploration_curves(by_condition[cond])
            c = c[c["space"] == space]
            colour = colour_of(cond)
            ax.plot(c["iteration"], c["mean"], label=cond, color=colour, lw=1.6)
            ax.fill_between(c["iteration"], c["mean"] - c["std"], c["mean"] + c["std"],
                            color=colour, alpha=0.18, lw=0)
        ax.set_title(SPACE_TITLES.get(space, space))
        ax.set_xlabel("iterations")
        ax.grid(alpha=0.3)
        ax.ticklabel_format(axis="x", style="sci", scilimits=(3, 3))
    axes[0].set_ylabel("exploration (% of cells)")
    # The legend where every condition has a curve (a goal space of some
    # conditions only comes after the five).
    max(axes, key=lambda ax: len(ax.get_lines())).legend(loc="best", fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def _draw_boxes(ax, boxes=None) -> None:
    centres = boxes or [(-1.4, 0), (-1.1, 1.1), (0, 1.4), (1.1, 1.1), (1.4, 0), (-0.9, 0),
                        (-0.6, 0.6), (0, 0.9), (0.6, 0.6), (0.9, 0)]
    for i, (x, y) in enumerate(centres):
        ax.add_patch(plt.Rectangle((x - 0.1, y - 0.1), 0.2, 0.2, fill=False, lw=0.8,
                                   ec="#555555"))
        ax.text(x, y, str(i + 1), ha="center", va="center", fontsize=6, color="#555555")


def fig4_trial(run: Run, path: Path) -> None:
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [1.6, 1]})
    i = run.tables["interests"]
    for module, rows in i.groupby("module", sort=True):
        a.plot(rows["iteration"], rows["interest"], label=module, lw=1.2)
    a.set_xlabel("iterations")
    a.set_ylabel("interest")
    a.set_title(f"(a) interest of each module, {run.condition} seed {run.seed}")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    s = run.tables["sphere_positions"]
    _draw_boxes(b)
    b.scatter(s["x"], s["y"], s=3, color="#b8860b", alpha=0.5, lw=0)
    b.plot([0], [1.2], marker="o", color="#e6b800", ms=8, mec="k", mew=0.5)
    b.set_xlim(-2, 2)
    b.set_ylim(-2, 2)
    b.set_aspect("equal")
    b.set_title(f"(b) final sphere positions ({len(s)} movements)")
    b.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def fig5_tools(runs: dict[str, Run], path: Path, max_points: int = 20000) -> None:
    names = list(runs)
    fig, axes = plt.subplots(1, len(names), figsize=(4.6 * len(names), 4.4), squeeze=False)
    for ax, cond in zip(axes[0], names):
        t = runs[cond].tables["tool_choices"]
        if len(t) > max_points:
            t = t.iloc[np.linspace(0, len(t) - 1, max_points).astype(int)]
        for tool, rows in t.groupby("tool"):
            label = "long stick (stick 1)" if tool == "stick1" else "short stick (stick 2)"
            # Dots large and opaque enough to read at the page's size (at s=2,
            # alpha 0.35 they vanished against the boxes).
            ax.scatter(rows["goal_x"], rows["goal_y"], s=7, alpha=0.6, lw=0,
                       color=TOOL_COLOURS.get(tool, "k"), label=label)
        _draw_boxes(ax)
        ax.add_patch(plt.Circle((0, 0), 1.3, fill=False, ls="--", lw=0.8, ec="k"))
        ax.set_xlim(-2, 2)
        ax.set_ylim(-2, 2)
        ax.set_aspect("equal")
        ax.set_title(f"{cond} (seed {runs[cond].seed}): tool chosen for each goal")
        ax.legend(fontsize=7, loc="lower left", markerscale=2)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def behaviour_waves(runs: dict[str, Run], path: Path, smooth: int = 10) -> None:
    names = ordered_conditions(runs)
    fig, axes = plt.subplots(len(names), 1, figsize=(9, 2.3 * len(names)), squeeze=False,
                             sharex=True)
    for ax, cond in zip(axes[:, 0], names):
        b = runs[cond].tables["behaviours"]
        b = b[b["phase"] == "main"]
        total = (b["hand"] + b["stick"] + b["object"]).replace(0, np.nan)
        for kind, colour in (("hand", "#1f77b4"), ("stick", "#2ca02c"), ("object", "#d62728")):
            share = (b[kind] / total * 100).rolling(smooth, min_periods=1).mean()
            ax.plot(b["iteration"], share, label=kind, color=colour, lw=1.2)
        ax.set_ylabel("% of iterations")
        ax.set_title(f"{cond} (seed {runs[cond].seed})", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel(f"iterations (windows of 100, rolling mean over {smooth})")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def settings_comparison(curves: dict[str, dict[str, list[Run]]], path: Path,
                        spaces: list[str] | None = None) -> None:
    """Final exploration per condition under each setting (labels -> condition
    -> runs), a panel per space: the study's five, or `spaces` (settings of
    one other scene), five panels a row."""
    spaces = spaces or SPACES
    labels = list(curves)
    conditions = ordered_conditions({c for by in curves.values() for c in by})
    columns = min(5, len(spaces))
    rows = -(-len(spaces) // columns)
    # Room below the panels for the legend, one line per setting (inches).
    legend_height = 0.25 + 0.17 * len(labels)
    height = 3.4 * rows + legend_height
    fig, axes = plt.subplots(rows, columns, figsize=(4.0 * columns, height), squeeze=False)
    axes = axes.ravel()
    width = 0.8 / max(1, len(labels))
    for ax, space in zip(axes, spaces):
        for k, label in enumerate(labels):
            means, stds = [], []
            for cond in conditions:
                values = [r.final_exploration()[space] * 100 for r in curves[label].get(cond, [])]
                means.append(np.mean(values) if values else np.nan)
                stds.append(np.std(values) if values else np.nan)
            x = np.arange(len(conditions)) + (k - (len(labels) - 1) / 2) * width
            ax.bar(x, means, width, yerr=stds, label=label, capsize=2)
        ax.set_xticks(np.arange(len(conditions)))
        ax.set_xticklabels(conditions, rotation=45, fontsize=8)
        ax.set_title(SPACE_TITLES.get(space, space))
        ax.grid(alpha=0.3, axis="y")
    for ax in axes[len(spaces):]:
        fig.delaxes(ax)
    for ax in axes[::columns]:
        ax.set_ylabel("final exploration (% of cells)")
    # Below the panels: setting labels are long, and inside a panel the
    # legend hid its bars.
    handles, names = axes[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncol=1, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, legend_height / height, 1, 1))
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
