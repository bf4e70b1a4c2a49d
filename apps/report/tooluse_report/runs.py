"""Finding and reading the run folders of a sweep (docs/run-outputs.md)."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

SPACES = ["hand", "stick1", "stick2", "object", "boxes"]
TABLES = ["exploration", "behaviours", "interests", "babbling", "tool_choices",
          "sphere_positions"]
# What makes runs comparable: runs that differ in any of these are different settings.
SETTING_KEYS = ["profile", "engine", "contact", "learning_rule", "interest", "iterations"]
# Rules added later (issue #7): absent from older runs' config.json (None),
# where they had the first specified values.
RULE_KEYS = ["neighbour_ties", "choice_ties", "competence_floor", "motor_clip"]
REQUIRED_KEYS = ["condition", "seed"] + SETTING_KEYS


class ReportError(Exception):
    """Bad input for the report: an empty or foreign folder, a broken run."""


class Tables(dict):
    """A run's tables, each read from its CSV file on first use: a report on
    hundreds of runs reads only the tables it draws from."""

    def __init__(self, path: Path):
        super().__init__()
        self.path = path

    def __missing__(self, name: str) -> pd.DataFrame:
        if name not in TABLES:
            raise KeyError(name)
        table = self.path / f"{name}.csv"
        try:
            df = pd.read_csv(table)
        except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
            raise ReportError(f"{table}: cannot read the table: {e}")
        self[name] = df
        return df


@dataclass
class Run:
    path: Path
    config: dict
    provenance: dict
    tables: dict[str, pd.DataFrame] = field(default_factory=dict)
    _final: dict[str, float] | None = field(default=None, repr=False)

    @property
    def condition(self) -> str:
        return self.config["condition"]

    @property
    def seed(self) -> int:
        return int(self.config["seed"])

    @property
    def setting(self) -> tuple:
        return tuple(self.config.get(k) for k in SETTING_KEYS + RULE_KEYS)

    def final_exploration(self) -> dict[str, float]:
        """Fraction of cells reached at the last measurement row, per space
        (computed once: every table and test of the report asks for it)."""
        if self._final is None:
            e = self.tables["exploration"]
            last = e[e["iteration"] == e["iteration"].max()]
            self._final = {row.space: float(row.fraction) for row in last.itertuples()}
        return self._final


def setting_label(setting: tuple) -> str:
    """A short human label: 'paper, analytic, informative/progress, N=300000',
    with the later rules where a run records them: 'ties oldest/random, floor 0.1'
    (and 'clip at execution' where the motor clip is not the first specified)."""
    values = dict(zip(SETTING_KEYS + RULE_KEYS, setting))
    engine = values["engine"] if not values["contact"] else f"{values['engine']}-{values['contact']}"
    rules = ""
    if values["neighbour_ties"] is not None:
        rules = f", ties {values['neighbour_ties']}/{values['choice_ties']}"
        if values["competence_floor"] is not None:  # the deviation measure's
            rules += f", floor {values['competence_floor']:g}"
        if values["motor_clip"] not in (None, "inverse"):
            rules += f", clip at {values['motor_clip']}"
    return (f"{values['profile']}, {engine}, {values['learning_rule']}/{values['interest']}"
            f"{rules}, N={values['iterations']}")


def _read_run(path: Path) -> Run:
    try:
        config = json.loads((path / "config.json").read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ReportError(f"{path / 'config.json'}: cannot read the run's configuration: {e}")
    for key in REQUIRED_KEYS:
        if key not in config:
            raise ReportError(f"{path / 'config.json'}: missing key '{key}' (not a tooluse run?)")
    prov_path = path / "provenance.json"
    provenance = json.loads(prov_path.read_text()) if prov_path.exists() else {}
    run = Run(path=path, config=config, provenance=provenance, tables=Tables(path))
    for name in TABLES:
        if not (path / f"{name}.csv").is_file():
            raise ReportError(f"{path / (name + '.csv')}: cannot read the table: no such file")
    columns = list(run.tables["exploration"].columns)
    if columns != ["iteration", "space", "cells", "total", "fraction"]:
        raise ReportError(f"{path / 'exploration.csv'}: unexpected header {columns}")
    return run


def find_runs(root: Path) -> tuple[list[Run], list[str]]:
    """Every finished run under root (a folder holding config.json and
    exploration.csv). Returns the runs and warnings about unfinished ones."""
    root = Path(root)
    if not root.is_dir():
        raise ReportError(f"{root}: not a folder")
    runs, warnings = [], []
    for config in sorted(root.rglob("config.json")):
        folder = config.parent
        if folder.name.startswith("."):
            continue
        if (folder / ".checkpoint").exists() or not (folder / "exploration.csv").exists():
            warnings.append(f"{folder}: unfinished run, left out")
            continue
        runs.append(_read_run(folder))
    if not runs:
        raise ReportError(f"{root}: no finished tooluse runs found (a run folder holds "
                          "config.json and exploration.csv; run `tooluse sweep` first)")
    return runs, warnings


def group_by_setting(runs: list[Run]) -> dict[tuple, dict[str, list[Run]]]:
    """setting -> condition -> runs sorted by seed."""
    groups: dict[tuple, dict[str, list[Run]]] = {}
    for run in runs:
        groups.setdefault(run.setting, {}).setdefault(run.condition, []).append(run)
    for by_condition in groups.values():
        for rs in by_condition.values():
            rs.sort(key=lambda r: r.seed)
    return groups


def median_trial(runs: list[Run], space: str = "object") -> Run:
    """The stated rule for the single trial shown in Figs. 4 and the waves:
    the trial whose final exploration of `space` is the median (the lower
    median for an even count), ties broken by the smaller seed."""
    ordered = sorted(runs, key=lambda r: (r.final_exploration().get(space, math.nan), r.seed))
    return ordered[(len(ordered) - 1) // 2]
