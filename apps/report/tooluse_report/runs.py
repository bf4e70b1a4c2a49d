"""Finding and reading the run folders of a sweep (docs/run-outputs.md)."""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

# The study's five grids, in every run of its scene (classic_scene); a
# condition's other goal spaces follow them in exploration.csv
# (docs/run-outputs.md). A run of another scene has its element spaces instead.
SPACES = ["hand", "stick1", "stick2", "object", "boxes"]
TABLES = ["exploration", "behaviours", "interests", "babbling", "tool_choices",
          "sphere_positions"]
# What makes runs comparable: runs that differ in any of these are different settings.
SETTING_KEYS = ["profile", "engine", "contact", "learning_rule", "interest", "iterations"]
# Rules added later: absent from older runs' config.json (None), where they
# had the first specified values.
RULE_KEYS = ["neighbour_ties", "choice_ties", "competence_floor", "motor_clip"]
# The run's rule options as given (config.json's rule_options; null: unset,
# the profile's value), what a sweep's flags choose.
OPTION_KEYS = ["learning_rule", "interest", "neighbour_ties", "choice_ties", "motor_clip",
               "competence_floor"]
# Keys of config.json that describe a condition without deciding its
# numbers, or that are the setting's or the trial's: what is left decides
# the condition (for runs made before config.json held condition_fingerprint).
NOT_CONDITION_KEYS = {"condition", "condition_description", "condition_file", "seed",
                      "log_samples", "measure_every", "profile", "profile_values", "engine",
                      "contact", "iterations", "rule_options", "learning_rule", "interest",
                      "interest_window", "competence_floor", "neighbour_ties", "choice_ties",
                      "motor_clip", "exploration_steps"}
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


# The marker file of a report folder (output.py writes it).
REPORT_MARKER = ".tooluse-report"


class ReportError(Exception):
    """Bad input for the report: an empty or foreign folder, a broken run."""


class Tables(dict):
    """A run's tables, each read from its CSV file on first use: a report on
    hundreds of runs reads only the tables it draws from."""

    def __init__(self, path: Path, classic: bool = True):
        super().__init__()
        self.path = path
        self.classic = classic

    def __missing__(self, name: str) -> pd.DataFrame:
        if name not in TABLES:
            raise KeyError(name)
        table = self.path / f"{name}.csv"
        try:
            df = pd.read_csv(table)
        except (OSError, UnicodeDecodeError, pd.errors.ParserError,
                pd.errors.EmptyDataError) as e:
            raise ReportError(f"{table}: cannot read the table: {e}")
        _check_table(table, df, COLUMNS[name], self.classic)
        self[name] = df
        return df


def _check_table(path: Path, df: pd.DataFrame, columns: dict[str, str],
                 classic: bool = True) -> None:
    """The header is `columns` (and the goal columns of tool_choices.csv); the
    integer and real columns hold integers and finite numbers; exploration.csv
    as _check_exploration() says (`classic`: the run's scene is the study's)."""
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
        _check_exploration(path, df, classic)


def _check_exploration(path: Path, df: pd.DataFrame, classic: bool) -> None:
    """At least one measured iteration, each with the same spaces, once each:
    in the classic scene the study's five then the condition's other goal
    spaces; in another scene whatever the first measured iteration lists (the
    scene's element spaces, then the condition's others: the file is its own
    rule). A disagreeing iteration is named with its first line that differs."""
    if df.empty:
        raise ReportError(f"{path}: no rows (a run measures at least iteration 0)")
    expected = (f"expected {', '.join(SPACES)} once each, then the condition's other goal "
                "spaces once each" if classic else
                "expected the spaces of the first measured iteration, once each")
    first = None
    for iteration, rows in df.groupby("iteration", sort=False)["space"]:
        spaces = list(map(str, rows))
        lines = [int(i) + 2 for i in rows.index]  # the header is line 1
        if classic and spaces[:len(SPACES)] != SPACES:
            k = next((k for k, (a, b) in enumerate(zip(spaces, SPACES)) if a != b),
                     min(len(spaces), len(SPACES)) - 1)
            raise ReportError(f"{path}:{lines[k]}: iteration {iteration} has the spaces "
                              f"{spaces} ({expected})")
        twice = next((k for k, s in enumerate(spaces) if s in spaces[:k]), None)
        if twice is not None:
            raise ReportError(f"{path}:{lines[twice]}: iteration {iteration} has the spaces "
                              f"{spaces} ({expected})")
        if first is None:
            first = spaces
        elif spaces != first:
            k = next((k for k, (a, b) in enumerate(zip(spaces, first)) if a != b),
                     min(len(spaces), len(first)) - 1)
            raise ReportError(f"{path}:{lines[k]}: iteration {iteration} has the spaces "
                              f"{spaces}, the first measured iteration {first}")


def classic_scene(config: dict) -> bool:
    """Whether the run's scene is the 2016 study's (a sphere that either stick
    moves, ten boxes), where exploration.csv begins with the study's five
    grids and behaviours.csv and sphere_positions.csv are measured: its
    profile_values' environment has a `sphere` table (docs/scenes.md §1).
    Runs made before config.json recorded profile_values ran no other scene."""
    values = config.get("profile_values")
    environment = values.get("environment") if isinstance(values, dict) else None
    return not isinstance(environment, dict) or "sphere" in environment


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
    _identity: tuple | None = field(default=None, repr=False)

    @property
    def condition(self) -> str:
        return self.config["condition"]

    @property
    def seed(self) -> int:
        return int(self.config["seed"])

    @property
    def setting(self) -> tuple:
        """What the run's setting is: the profile (its name and values), engine,
        contact, N and the rules of the setting (setting_rules: what the run's
        options and the profile chose, before a condition file's own), and
        whether its scene is the classic one: runs of one profile's fingerprint
        that disagree on it (a damaged config.json) are never pooled."""
        c = self.config
        return ((c.get("profile"), self.profile_identity, c.get("engine"), c.get("contact"),
                 c.get("iterations")) + tuple(setting_rules(self).values()) + (self.classic,))

    @property
    def profile_identity(self) -> str | None:
        """What the profile's values were: the fingerprint provenance.json
        records (every run since profiles could be edited between runs), else
        one of config.json's profile_values, else None (very old runs)."""
        value = self.provenance.get("profile_fingerprint")
        if isinstance(value, str):
            return value
        values = self.config.get("profile_values")
        return "values:" + fingerprint(values) if isinstance(values, dict) else None

    @property
    def condition_identity(self) -> tuple:
        """The condition's name and what it is: config.json's
        condition_fingerprint, or for older runs a fingerprint of the keys that
        decide it (the architecture, the policy, ...), unless count_once()
        found the built-in it ran (_identity)."""
        if self._identity is not None:
            return self._identity
        fp = self.config.get("condition_fingerprint")
        if not isinstance(fp, str):
            rest = {k: v for k, v in self.config.items() if k not in NOT_CONDITION_KEYS}
            fp = "config:" + fingerprint(rest)
        return (self.condition, fp)

    @property
    def builtin(self) -> bool:
        """A run of a built-in condition (named, not a user's file)."""
        return "condition_file" not in self.config

    @property
    def in_force_key(self) -> tuple:
        """What decides the trial's numbers, whatever options chose it: the
        profile's values, engine, contact, N, the condition, the rules in
        force (two runs equal in these ran the same trial for one seed)."""
        c = self.config
        return ((c.get("profile"), self.profile_identity, c.get("engine"), c.get("contact"),
                 c.get("iterations")) + self.condition_identity + self.rules_in_force)

    @property
    def rules_in_force(self) -> tuple:
        """The rules the run ran with: its setting's, or a condition file's own."""
        return tuple(self.config.get(k) for k in ["learning_rule", "interest",
                                                  "interest_window"] + RULE_KEYS)

    @property
    def classic(self) -> bool:
        """A run of the study's scene (classic_scene)."""
        return classic_scene(self.config)

    @property
    def spaces(self) -> list[str]:
        """The spaces of exploration.csv: in the classic scene the five, then the
        condition's others; in another, the scene's element spaces, then the
        condition's others."""
        e = self.tables["exploration"]
        return list(map(str, e[e["iteration"] == e["iteration"].iloc[0]]["space"]))

    def grid_of(self, space: str):
        """What the space's cells are (comparable only between equal grids): the
        study's for the five of the classic scene, else the run's declared grid
        or its total (another scene's element spaces are on default grids)."""
        if space in SPACES and self.classic:
            return "study"
        for g in self.config.get("exploration_grids") or []:
            if isinstance(g, dict) and g.get("space") == space:
                return json.dumps({"cells": g.get("cells"), "bounds": g.get("bounds")},
                                  sort_keys=True)
        e = self.tables["exploration"]
        return int(e[e["space"] == space]["total"].iloc[0])

    def final_exploration(self) -> dict[str, float]:
        """Fraction of cells reached at the last measurement row, per space
        (computed once: every table and test of the report asks for it)."""
        if self._final is None:
            e = self.tables["exploration"]
            last = e[e["iteration"] == e["iteration"].max()]
            self._final = {row.space: float(row.fraction) for row in last.itertuples()}
        return self._final


def fingerprint(value) -> str:
    """A short stable hash of a JSON value (sorted keys)."""
    text = json.dumps(value, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def setting_rules(run: Run) -> dict:
    """The rules of the run's setting: its options where given, else the
    profile's defaults (config.json's profile_values); for older runs, the
    rules in force. Keys: learning_rule, interest, neighbour_ties,
    choice_ties, competence_floor, motor_clip."""
    c = run.config
    options = c.get("rule_options")
    values = c.get("profile_values")
    if isinstance(options, dict) and isinstance(values, dict):
        profile = values.get("learning", {})
        names = {"learning_rule": "rule"}
        out = {k: options.get(k) if options.get(k) is not None else
               profile.get(names.get(k, k)) for k in OPTION_KEYS}
        # The profile's floor counts only under its deviation measure; a
        # floor given as an option is the setting's whatever the measure (a
        # condition file may switch to deviation).
        if out["interest"] != "deviation" and options.get("competence_floor") is None:
            out["competence_floor"] = None
        return out
    return {k: c.get(k) for k in OPTION_KEYS}


def setting_label(run: Run, profile_tag: str = "") -> str:
    """A short human label of a run's setting: 'paper, analytic,
    informative/progress, ties oldest/random, N=300000' ('floor 0.1' with
    the deviation measure, 'clip at execution' where the motor clip is not the
    first specified). `profile_tag` tells apart two profiles of one name."""
    c = run.config
    r = setting_rules(run)
    engine = c["engine"] if not c.get("contact") else f"{c['engine']}-{c['contact']}"
    rules = ""
    if r["neighbour_ties"] is not None:
        rules = f", ties {r['neighbour_ties']}/{r['choice_ties']}"
        if r["competence_floor"] is not None:  # the deviation measure's
            rules += f", floor {r['competence_floor']:g}"
        if r["motor_clip"] not in (None, "inverse"):
            rules += f", clip at {r['motor_clip']}"
    profile = c["profile"] + (f" [{profile_tag}]" if profile_tag else "")
    return (f"{profile}, {engine}, {r['learning_rule']}/{r['interest']}{rules}, "
            f"N={c['iterations']}")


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
    run = Run(path=path, config=config, provenance=provenance,
              tables=Tables(path, classic_scene(config)))
    for name in TABLES:
        if not (path / f"{name}.csv").is_file():
            raise ReportError(f"{path / (name + '.csv')}: cannot read the table: no such file")
    run.tables["exploration"]  # read now: a run without a readable exploration is refused
    return run


@dataclass
class Found:
    """What a folder holds: the finished runs kept, and what was left out."""
    runs: list[Run]
    warnings: list[str]        # unfinished runs, tables without config.json
    duplicates: list[str]      # trials that ran what a kept one ran, with its seed
    missing: list[str]         # the manifests' trials with no finished run, and why


def _folders(root: Path) -> list[tuple[Path, set[str]]]:
    """Every folder under root with the names of its files, symbolic links
    followed (a folder of links to the runs of several sweeps), a folder on
    its own path once (a link to an ancestor is not followed again), hidden
    folders (.checkpoint) and report folders skipped, in path order."""
    out = []

    def walk(folder: Path, ancestors: frozenset) -> None:
        try:
            st = folder.stat()
            entries = sorted(os.scandir(folder), key=lambda e: e.name)
        except OSError:
            return
        here = ancestors | {(st.st_dev, st.st_ino)}
        files, subfolders = set(), []
        for e in entries:
            try:
                if e.is_file():  # links followed
                    files.add(e.name)
                elif e.is_dir() and not e.name.startswith("."):
                    subfolders.append(e)
            except OSError:
                continue
        if REPORT_MARKER in files and folder != root:
            return  # a report's own files are never runs
        out.append((folder, files))
        for e in subfolders:
            try:
                sub = os.stat(e.path)
            except OSError:
                continue
            if (sub.st_dev, sub.st_ino) not in here:
                walk(Path(e.path), here)

    walk(root, frozenset())
    return out


def _manifest_gaps(manifests: list[Path], finished: set) -> list[str]:
    """The manifests' trials whose folder holds no finished run: never
    started, unfinished or failed."""
    gaps = []
    for manifest in manifests:
        folder = manifest.parent
        m = read_json(manifest, "the sweep's manifest")
        entries = m.get("runs")
        if not isinstance(entries, list):
            continue
        for e in entries:
            if not isinstance(e, dict) or not isinstance(e.get("folder"), str):
                continue
            # The manifest's folder is as the sweep was given it (maybe relative
            # to where it ran): the layout under the manifest is fixed.
            trial = folder.joinpath(*Path(e["folder"]).parts[-2:])
            if os.path.realpath(trial) in finished:
                continue
            status = e.get("status", "?")
            if status == "failed":
                why = "failed"
            elif not trial.exists():
                why = ("never started" if status in ("pending", "prepared", "running") else
                       "missing (its folder is gone)")
            else:
                why = "unfinished"
            gaps.append(f"{trial}: {why} (sweep {folder}, status '{status}')")
    return gaps


def find_runs(root: Path) -> Found:
    """Every finished run under root (a folder holding config.json and
    exploration.csv, links followed). A trial found twice (two sweeps with
    overlapping seeds, a copy, a link to a run also found directly) is kept
    once: the first in path order; the others are named in `duplicates`."""
    root = Path(root)
    if not root.is_dir():
        raise ReportError(f"{root}: not a folder")
    runs, warnings, manifests = [], [], []
    for folder, files in _folders(root):
        if "sweep.json" in files:
            manifests.append(folder / "sweep.json")
        if "config.json" not in files:
            if "exploration.csv" in files:
                warnings.append(f"{folder}: holds exploration.csv but no config.json, left out")
            continue
        if (folder / ".checkpoint").exists() or "exploration.csv" not in files:
            warnings.append(f"{folder}: unfinished run, left out")
            continue
        runs.append(_read_run(folder))
    if not runs:
        raise ReportError(f"{root}: no finished tooluse runs found (a run folder holds "
                          "config.json and exploration.csv; run `tooluse sweep` first)")
    kept, duplicates = count_once(runs)
    missing = _manifest_gaps(manifests, {os.path.realpath(r.path) for r in runs})
    return Found(kept, warnings, duplicates, missing)


def _reconcile_builtins(runs: list[Run]) -> None:
    """A built-in's runs made before config.json held condition_fingerprint
    are taken as that built-in where every newer run of its name agrees on
    one fingerprint: the built-ins give the same files across versions
    (tests/learning/agents/builtin_identity_test.py), so an older sweep grown
    by a newer tooluse is one experiment, not two."""
    newer: dict[str, set] = {}
    for r in runs:
        if r.builtin and isinstance(r.config.get("condition_fingerprint"), str):
            newer.setdefault(r.condition, set()).add(r.config["condition_fingerprint"])
    for r in runs:
        fps = newer.get(r.condition, set())
        if (r.builtin and not isinstance(r.config.get("condition_fingerprint"), str)
                and len(fps) == 1):
            r._identity = (r.condition, next(iter(fps)))


def count_once(runs: list[Run]) -> tuple[list[Run], list[str]]:
    """The runs with each trial once (the first of those that ran the same
    thing with the same seed, whatever options chose it), and a sentence for
    each one left out."""
    _reconcile_builtins(runs)
    kept, duplicates, seen = [], [], {}
    for run in runs:
        key = run.in_force_key + (run.seed,)
        if key in seen:
            first = seen[key]
            same = os.path.realpath(first.path) == os.path.realpath(run.path)
            duplicates.append(f"{run.path}: {'the same folder as' if same else 'ran what'} "
                              f"{first.path} {'' if same else 'ran '}(condition "
                              f"{run.condition}, seed {run.seed}): counted once")
            continue
        seen[key] = run
        kept.append(run)
    return kept, duplicates


def scene_of(run: Run) -> tuple:
    """Which scene the run ran: ("classic",) for the study's (every profile of
    it, whose spaces are the same five), else ("scene", its profile's name,
    its values' identity)."""
    if run.classic:
        return ("classic",)
    return ("scene", run.config["profile"], run.profile_identity)


def condition_labels(runs: list[Run]) -> dict[tuple, str]:
    """A label per condition identity: its name, unless several conditions
    of one name ran (a user's H1.toml beside the built-in H1, one file edited
    between two sweeps): then each gets a short tag of what it is, but for
    a single built-in one, which keeps its name."""
    by_name: dict[str, dict[tuple, bool]] = {}
    for r in runs:
        by_name.setdefault(r.condition, {})[r.condition_identity] = (
            "condition_file" not in r.config)
    labels = {}
    for name, identities in by_name.items():
        builtin = [k for k, b in identities.items() if b]
        for key in identities:
            if len(identities) == 1 or (len(builtin) == 1 and key == builtin[0]):
                labels[key] = name
            else:
                labels[key] = f"{name} [{fingerprint(list(key))[:6]}]"
    return labels


def group_by_setting(runs: list[Run]) -> dict[str, dict[str, list[Run]]]:
    """setting label -> condition label -> runs sorted by seed. Runs are
    grouped by what they ran, never by a name alone: two profiles of one
    name, or two conditions of one name, are told apart in their labels."""
    settings: dict[tuple, list[Run]] = {}
    for run in runs:
        settings.setdefault(run.setting, []).append(run)
    # Setting labels: a tag of the profile's values where one name has several.
    profiles: dict[str, set] = {}
    for key, rs in settings.items():
        profiles.setdefault(rs[0].config["profile"], set()).add(rs[0].profile_identity)
    labels: dict[str, tuple] = {}
    for key, rs in settings.items():
        r = rs[0]
        tag = ""
        if len(profiles[r.config["profile"]]) > 1:
            tag = fingerprint(r.profile_identity)[:6]
        label = setting_label(r, tag)
        if label in labels:  # the same label, another setting: told apart
            label += f" [{fingerprint(list(key))[:6]}]"
        labels[label] = key
    # Conditions are labelled among the runs of one scene: a built-in on
    # another scene is the same condition on other columns (another
    # fingerprint), never in a table beside its runs of the classic scene.
    scenes: dict[tuple, list[Run]] = {}
    for run in runs:
        scenes.setdefault(scene_of(run), []).append(run)
    conditions = {(scene, key): label for scene, rs in scenes.items()
                  for key, label in condition_labels(rs).items()}
    groups: dict[str, dict[str, list[Run]]] = {}
    for label, key in sorted(labels.items()):
        # One condition under one setting runs with one set of rules, unless
        # an option equal to the profile's default was given to some runs and
        # a condition file sets its own: then they are told apart.
        variants: dict[str, set] = {}
        for run in settings[key]:
            variants.setdefault(conditions[(scene_of(run), run.condition_identity)],
                                set()).add(run.rules_in_force)
        by_condition: dict[str, list[Run]] = {}
        for run in settings[key]:
            name = conditions[(scene_of(run), run.condition_identity)]
            if len(variants[name]) > 1:
                name += " (" + _rules_that_differ(run, variants[name]) + ")"
            by_condition.setdefault(name, []).append(run)
        for rs in by_condition.values():
            rs.sort(key=lambda r: (r.seed, str(r.path)))
        groups[label] = by_condition
    return groups


def _rules_that_differ(run: Run, variants: set) -> str:
    """'interest deviation, competence_floor 0.5': the run's values of the
    rules in force that differ among `variants` (tuples of rules_in_force)."""
    names = ["learning_rule", "interest", "interest_window"] + RULE_KEYS
    mine = run.rules_in_force
    return ", ".join(f"{n} {mine[i]}" for i, n in enumerate(names)
                     if len({v[i] for v in variants}) > 1)


def seeds_text(seeds) -> str:
    """Seeds as a reader needs them, gaps shown: '0-9, 20-29', '0, 1, 10, 11'
    (runs of three or more as a range)."""
    seeds = sorted(set(int(s) for s in seeds))
    parts, k = [], 0
    while k < len(seeds):
        j = k
        while j + 1 < len(seeds) and seeds[j + 1] == seeds[j] + 1:
            j += 1
        if j - k >= 2:
            parts.append(f"{seeds[k]}-{seeds[j]}")
        else:
            parts.extend(str(seeds[i]) for i in range(k, j + 1))
        k = j + 1
    return ", ".join(parts)


def median_trial(runs: list[Run], space: str = "object") -> Run:
    """The stated rule for the single trial shown in Figs. 4 and the waves:
    the trial whose final exploration of `space` is the median (the lower
    median for an even count), ties broken by the smaller seed."""
    ordered = sorted(runs, key=lambda r: (r.final_exploration().get(space, math.nan), r.seed))
    return ordered[(len(ordered) - 1) // 2]
