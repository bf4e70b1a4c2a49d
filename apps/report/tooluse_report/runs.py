"""Finding and reading the run folders of a sweep (docs/run-outputs.md)."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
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
# What each key of config.json the report reads holds (None: may be null).
CONFIG_TYPES = {"condition": (str,), "seed": (int,), "profile": (str,), "engine": (str,),
                "contact": (str, None), "learning_rule": (str,), "interest": (str,),
                "iterations": (int,), "neighbour_ties": (str, None), "choice_ties": (str, None),
                "competence_floor": (int, float, None), "motor_clip": (str, None)}
# Each table's columns (docs/run-outputs.md) and what they hold: "int"
# (integers), "real" (finite numbers) or "text". tool_choices.csv then holds
# the goal point: goal_x, goal_y, or goal_1..goal_n when the space is not 2-D.
COLUMNS = {
    "exploration": {"iteration": "int", "space": "text", "cells": "int", "total": "int",
                    "fraction": "real"},
    "behaviours": {"phase": "text", "iteration": "int", "hand": "int", "stick": "int",
                   "object": "int"},
    "interests": {"iteration": "int", "module": "text", "interest": "real"},
    "babbling": {"iteration": "int", "module": "text"},
    "tool_choices": {"iteration": "int", "tool": "text"},
    "sphere_positions": {"phase": "text", "iteration": "int", "x": "real", "y": "real",
                         "box": "int"},
}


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
        except (OSError, UnicodeDecodeError, pd.errors.ParserError,
                pd.errors.EmptyDataError) as e:
            raise ReportError(f"{table}: cannot read the table: {e}")
        _check_table(table, df, COLUMNS[name])
        self[name] = df
        return df


def _check_table(path: Path, df: pd.DataFrame, columns: dict[str, str]) -> None:
    """The header is `columns` (and the goal columns of tool_choices.csv); the
    integer and real columns hold integers and finite numbers; each
    exploration row's iteration holds the five spaces, once each."""
    names = list(df.columns)
    kinds = dict(columns)
    if path.name == "tool_choices.csv":
        goals = names[len(columns):]
        if not goals or goals != [f"goal_{j + 1}" for j in range(len(goals))]:
            goals = ["goal_x", "goal_y"]
        kinds.update({goal: "real" for goal in goals})
    if names != list(kinds):
        raise ReportError(f"{path}: unexpected header {names} (expected {list(kinds)})")
    for name, kind in kinds.items():
        column = df[name]
        if df.empty or kind == "text":
            continue
        if kind == "int" and column.dtype.kind not in "iu":
            raise ReportError(f"{path}: column '{name}' holds a value that is not an integer")
        if kind == "real" and (column.dtype.kind not in "iuf" or
                               not np.isfinite(column.to_numpy(float)).all()):
            raise ReportError(f"{path}: column '{name}' holds a value that is not a finite "
                              "number")
    if path.name == "exploration.csv":
        if df.empty:
            raise ReportError(f"{path}: no rows (a run measures at least iteration 0)")
        for iteration, spaces in df.groupby("iteration", sort=False)["space"]:
            if sorted(map(str, spaces)) != sorted(SPACES):
                raise ReportError(f"{path}: iteration {iteration} has the spaces {list(spaces)} "
                                  f"(expected {', '.join(SPACES)} once each)")


def read_json(path: Path, what: str) -> dict:
    """A JSON object from path (`what` it is, for the message)."""
    try:
        value = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ReportError(f"{path}: cannot read {what}: {e}")
    if not isinstance(value, dict):
        raise ReportError(f"{path}: cannot read {what}: expected a JSON object, found "
                          f"{type(value).__name__}")
    return value


def check_number(path: Path, doc: dict, key: str, nullable: bool = True) -> None:
    """doc[key], when present (and not null if nullable), is a number."""
    if key not in doc or (nullable and doc[key] is None):
        return
    value = doc[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ReportError(f"{path}: '{key}' is {json.dumps(value)}, expected a number")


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
    config = read_json(path / "config.json", "the run's configuration")
    for key in REQUIRED_KEYS:
        if key not in config:
            raise ReportError(f"{path / 'config.json'}: missing key '{key}' (not a tooluse run?)")
    for key, types in CONFIG_TYPES.items():
        value = config.get(key)
        if value is None and None in types:
            continue
        if isinstance(value, bool) or not isinstance(value, tuple(t for t in types if t)):
            raise ReportError(f"{path / 'config.json'}: '{key}' is {json.dumps(value)}, expected "
                              + " or ".join("null" if t is None else t.__name__ for t in types))
    prov_path = path / "provenance.json"
    provenance = read_json(prov_path, "the run's provenance") if prov_path.exists() else {}
    check_number(prov_path, provenance, "seconds")
    run = Run(path=path, config=config, provenance=provenance, tables=Tables(path))
    for name in TABLES:
        if not (path / f"{name}.csv").is_file():
            raise ReportError(f"{path / (name + '.csv')}: cannot read the table: no such file")
    run.tables["exploration"]  # read now: a run without a readable exploration is refused
    return run


def find_runs(root: Path) -> tuple[list[Run], list[str]]:
    """Every finished run under root (a folder holding config.json and
    exploration.csv), not counting what lies in a report folder. Returns the runs and warnings about unfinished ones and
    about folders with tables but no config.json."""
    from .output import inside_a_report  # output.py imports this module
    root = Path(root)
    if not root.is_dir():
        raise ReportError(f"{root}: not a folder")
    runs, warnings = [], []
    for config in sorted(root.rglob("config.json")):
        folder = config.parent
        if folder.name.startswith(".") or inside_a_report(folder, root):
            continue
        if (folder / ".checkpoint").exists() or not (folder / "exploration.csv").exists():
            warnings.append(f"{folder}: unfinished run, left out")
            continue
        runs.append(_read_run(folder))
    for table in sorted(root.rglob("exploration.csv")):
        folder = table.parent
        if (not folder.name.startswith(".") and not (folder / "config.json").is_file()
                and not inside_a_report(folder, root)):
            warnings.append(f"{folder}: holds exploration.csv but no config.json, left out")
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
