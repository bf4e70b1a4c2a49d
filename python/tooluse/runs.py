"""Trials: run one into a run folder (as ``tooluse run``) and read a run folder into pandas.

The folder's files are described in docs/run-outputs.md; :class:`Run` holds
each table as a DataFrame under the file's name.
"""

from __future__ import annotations

import json
import os
import tokenize
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np
import pandas as pd

from . import _checks, _tooluse

PathLike = Union[str, "os.PathLike[str]"]

#: The tables of a run folder (``<name>.csv``), in docs/run-outputs.md's order.
TABLES = ("exploration", "behaviours", "interests", "babbling", "tool_choices",
          "sphere_positions")

# Each table's columns (docs/run-outputs.md) and what they hold: "int"
# (integers), "real" (finite numbers) or "text". tool_choices.csv then holds
# the goal point: goal_x, goal_y, or goal_1..goal_n when the space is not 2-D.
_COLUMNS = {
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
_SPACES = ["hand", "stick1", "stick2", "object", "boxes"]
# competence.csv (docs/run-outputs.md): written by runs that evaluated test
# goals, absent from the others; its columns and their dtypes in Run.competence.
_COMPETENCE_COLUMNS = {"iteration": "int", "set": "text", "space": "text", "goal": "int",
                       "answer": "text", "error": "real", "module": "text", "tool": "text"}
_DTYPES = {"int": np.int64, "real": np.float64, "text": object}


@dataclass
class Run:
    """A finished run folder, read.

    ``config``: ``config.json`` (the resolved configuration); ``provenance``:
    ``provenance.json`` (version, host, timings); one DataFrame per table
    (columns as in the CSV header, docs/run-outputs.md):

    - ``exploration``: iteration, space, cells, total, fraction (in a scene
      of its own, each element's space instead of the study's five)
    - ``behaviours``: phase, iteration, hand, stick, object (no rows in a
      scene of its own, as ``sphere_positions``: see :attr:`classic`)
    - ``interests``: iteration, module, interest (empty for flat conditions)
    - ``babbling``: iteration, module (empty for flat conditions)
    - ``tool_choices``: iteration, tool, goal_x, goal_y
    - ``sphere_positions``: phase, iteration, x, y, box

    ``samples``: ``samples.npy`` (float64, (100 + N) x 68) when the run was
    made with ``log_samples=True``, else ``None``; :func:`load_samples` gives
    it as a DataFrame with named columns.

    ``competence``: ``competence.csv``, the errors on test goals at each
    checkpoint of a run that evaluated them: iteration (int64), set, space
    (str), goal (int64), answer (str: ``exploit`` or ``dataset``, the rule
    that answered the goal), error (float64, >= 0), module, tool (str; tool
    is ``""`` where the hierarchy chose no producer); empty, with these
    columns, when the run has no competence.csv. ``competence_config``:
    ``competence.json`` (what was evaluated: answers, evaluate_at, sets with
    the rules each was answered by, not_evaluated), or ``None``.
    """

    path: Path
    config: dict[str, Any]
    provenance: dict[str, Any]
    exploration: pd.DataFrame
    behaviours: pd.DataFrame
    interests: pd.DataFrame
    babbling: pd.DataFrame
    tool_choices: pd.DataFrame
    sphere_positions: pd.DataFrame
    samples: Optional[np.ndarray] = field(default=None, repr=False)
    competence: pd.DataFrame = field(default_factory=lambda: _empty_competence())
    competence_config: Optional[dict[str, Any]] = None

    @property
    def condition(self) -> str:
        return self.config["condition"]

    @property
    def seed(self) -> int:
        return int(self.config["seed"])

    @property
    def classic(self) -> bool:
        """Whether the run's scene is the 2016 study's (its profile has a
        sphere): its exploration holds the study's five spaces, its
        behaviours and sphere positions are measured. Another scene's run
        measures each of its element's spaces instead, and those two tables
        hold no rows (docs/run-outputs.md)."""
        return _classic_scene(self.config)

    def exploration_curves(self) -> pd.DataFrame:
        """Fraction of cells reached against iterations: one row per measured
        iteration, one column per space (hand, stick1, stick2, object, boxes,
        then the condition's other goal spaces; in another scene, its element
        spaces in the order exploration.csv lists them, then the condition's
        others; docs/run-outputs.md)."""
        curves = self.exploration.pivot(index="iteration", columns="space", values="fraction")
        if not self.classic:
            return curves[list(dict.fromkeys(self.exploration["space"]))]
        order = [s for s in ("hand", "stick1", "stick2", "object", "boxes") if s in curves]
        return curves[order + [s for s in curves.columns if s not in order]]

    def tables(self) -> dict[str, pd.DataFrame]:
        """The tables by name (TABLES)."""
        return {name: getattr(self, name) for name in TABLES}


def load_run(dir: PathLike) -> Run:
    """Read the run folder ``dir`` (written by :func:`run` or ``tooluse run``).

    Raises :class:`tooluse.InputError`, naming the file, if it is not a folder,
    holds no ``config.json``, is unfinished (a ``.checkpoint`` folder is left:
    resume it), ``config.json`` lacks its condition (text) or seed (an
    integer), a table is missing or unreadable or does not hold the columns of
    :class:`Run` (their names; integers or finite numbers; each measured
    iteration of ``exploration`` with the same spaces once each: in the
    classic scene the five first, in another scene those of its first
    measured iteration; the message names the line),
    ``samples.npy`` is not a whole 2-D float64 array, or ``competence.csv``
    (read when there is one, like ``competence.json``) holds a negative error.
    """
    path = Path(dir)
    if not path.is_dir():
        raise _tooluse.InputError(f"'{path}' is not a folder")
    config_path = path / "config.json"
    if not config_path.exists():
        raise _tooluse.InputError(f"'{path}' holds no config.json: not a tooluse run folder")
    if (path / ".checkpoint").exists():
        raise _tooluse.InputError(
            f"'{path}' holds an unfinished run (its .checkpoint folder is still there): "
            "continue it with run(..., resume=True)")
    config = _read_json(config_path)
    for key, kind, expected in (("condition", str, "text"), ("seed", int, "an integer")):
        value = config.get(key)
        if not isinstance(value, kind) or isinstance(value, bool):
            raise _tooluse.InputError(f"'{config_path}': '{key}' is {json.dumps(value)}, "
                                      f"expected {expected}")
    provenance_path = path / "provenance.json"
    provenance = _read_json(provenance_path) if provenance_path.exists() else {}
    tables = {}
    for name in TABLES:
        table = path / f"{name}.csv"
        try:
            tables[name] = pd.read_csv(table)
        except FileNotFoundError:
            raise _tooluse.InputError(f"'{table}' is missing: not a finished run") from None
        except (OSError, UnicodeDecodeError, pd.errors.ParserError,
                pd.errors.EmptyDataError) as e:
            raise _tooluse.InputError(f"'{table}': cannot read the table: {e}") from None
        _check_table(table, tables[name], _COLUMNS[name])
    _check_exploration(path / "exploration.csv", tables["exploration"], _classic_scene(config))
    samples_path = path / "samples.npy"
    samples = _read_samples(samples_path) if samples_path.exists() else None
    competence_path = path / "competence.csv"
    competence = (_read_competence(competence_path) if competence_path.exists() else
                  _empty_competence())
    competence_config_path = path / "competence.json"
    competence_config = (_read_json(competence_config_path) if competence_config_path.exists()
                         else None)
    return Run(path=path, config=config, provenance=provenance, samples=samples,
               competence=competence, competence_config=competence_config, **tables)


def run(condition: Union[str, PathLike], iterations: int, seed: int, out: PathLike, *,
        profile: str = "paper", engine: str = "analytic", contact: Optional[str] = None,
        interest: Optional[str] = None, learning_rule: Optional[str] = None,
        neighbour_ties: Optional[str] = None, choice_ties: Optional[str] = None,
        motor_clip: Optional[str] = None,
        competence_floor: Optional[float] = None, measure_every: int = 5000, checkpoint_every: int = 10000, resume: bool = False,
        log_samples: bool = False,
        evaluate_at: Optional[Sequence[int]] = None,
        goals: Optional[Sequence[Union[str, PathLike]]] = None,
        answer: Optional[Sequence[str]] = None,
        progress: Optional[Callable[[int, int, float], None]] = None,
        models: Optional[Mapping[str, Any]] = None,
        interests: Optional[Mapping[str, Any]] = None) -> Run:
    """One trial of ``condition`` into the folder ``out``, as ``tooluse run``, then
    :func:`load_run` of it.

    The arguments are ``tooluse run``'s options: the condition (a built-in
    name: ``tooluse conditions`` lists them; or a path to a condition file,
    docs/experiments.md: config.json then records its resolved modules), N iterations after the 100 of
    bootstrap, the seed, the folder (new or empty, or the run's own with
    ``resume=True``), the environment (``profile``, ``engine``, ``contact``),
    the learning rules (``None``: the profile's): ``interest`` (progress,
    deviation), ``learning_rule`` (informative, chain, all),
    ``neighbour_ties`` (oldest, rebuild), ``choice_ties`` (random, first),
    ``motor_clip`` (inverse, execution) and
    ``competence_floor`` (a number >= 0), ``measure_every`` (iterations between
    exploration rows), ``checkpoint_every`` (iterations between resume
    snapshots; 0: none) and ``log_samples`` (also write samples.npy). The
    same arguments give the same files as the CLI, byte for byte.

    ``evaluate_at`` (main iterations, ascending), ``goals`` (shipped goal
    set names or files; default the shipped ones) and ``answer``
    (``"exploit"``, ``"dataset"``) are ``--evaluate-at``, ``--goals`` and
    ``--answer``: competence on test goals, in the returned run's
    ``competence`` (docs/competence.md).

    ``progress(done, total, seconds)``, if given, is called about every
    0.2 s. The run releases the GIL; Ctrl-C stops it as a kill would (the
    folder keeps its last snapshot: ``resume=True`` continues it).

    Raises :class:`tooluse.InputError` with the CLI's messages, in which
    the parameters stand for the CLI's options: ``iterations=0: must be
    positive`` for ``--iterations must be positive (got 0)``, ``pass
    resume=True`` for ``pass --resume``.
    """
    for name, value in (("interest", interest), ("learning_rule", learning_rule),
                        ("neighbour_ties", neighbour_ties), ("choice_ties", choice_ties),
                        ("motor_clip", motor_clip)):
        if value is not None and (not isinstance(value, str) or not value):
            raise _tooluse.InputError(f"{name}={value!r}: expected a rule's name (or None: the "
                                      "profile's)")
    # In range, the library's own checks say the CLI's words (e.g. iterations 0).
    wide = (-_checks.INT64_MAX - 1, _checks.INT64_MAX)
    from .conditions import condition_source, in_dict_terms
    try:
        _tooluse.run(condition_source(condition), _checks.integer("iterations", iterations, *wide),
                 _checks.integer("seed", seed, 0, _checks.UINT64_MAX), os.fspath(out),
                 str(profile), engine, contact, interest, learning_rule, neighbour_ties,
                 choice_ties, motor_clip,
                 _checks.optional_real("competence_floor", competence_floor),
                 _checks.integer("measure_every", measure_every, *wide),
                 _checks.integer("checkpoint_every", checkpoint_every, *wide),
                 bool(resume), bool(log_samples),
                 _list_text("evaluate_at", evaluate_at, int), _list_text("goals", goals, None),
                 _list_text("answer", answer, str), progress,
                 _plugins(models), _plugins(interests))
    except _tooluse.InputError as e:
        raise _tooluse.InputError(in_dict_terms(str(e))) from None
    return load_run(out)


def _plugins(given: Any) -> Any:
    """A plug-in mapping as the binding takes it (anything else is refused there)."""
    if not given:
        return None
    return dict(given) if isinstance(given, Mapping) else given


def _list_text(name: str, values: Optional[Sequence[Any]], kind: Any) -> Optional[str]:
    """A list parameter as the CLI's comma-separated text (None: unset)."""
    if values is None:
        return None
    if isinstance(values, (str, bytes, os.PathLike)) or not hasattr(values, "__iter__"):
        values = [values]
    texts = []
    for v in values:
        if kind is int and (isinstance(v, bool) or not isinstance(v, (int, np.integer))):
            raise _tooluse.InputError(f"{name}: {v!r} is not a number of iterations")
        if kind is str and not isinstance(v, str):
            raise _tooluse.InputError(f"{name}: {v!r} is not a rule's name")
        text = str(int(v)) if kind is int else os.fspath(v) if kind is None else v
        if "," in text:
            raise _tooluse.InputError(f"{name}: {text!r} holds a comma; give one name a value")
        texts.append(text)
    if not texts:
        raise _tooluse.InputError(f"{name}: an empty list (None: no evaluation)")
    return ",".join(texts)


#: samples.npy's column names, one a line, beside it (docs/run-outputs.md).
SAMPLE_COLUMNS = "samples.columns.txt"


def load_samples(run: Union[Run, PathLike]) -> pd.DataFrame:
    """``samples.npy`` of a run made with ``log_samples=True`` (``tooluse run
    --log-samples``) as a DataFrame, one row per iteration, its columns named
    as ``samples.columns.txt`` beside it names them (docs/run-outputs.md):
    phase (0 bootstrap, 1 main) and iteration (integers), module, tool (NaN
    where none), the motor command ``m0``..``m11``, the sensory columns as
    :attr:`Environment.sensory_names` names them (``hand_x_12``, ...,
    ``box_distance``), the goal ``g0``..``g24`` and the point the tool was
    chosen for (``tool_goal_x``, ``tool_goal_y``).

    ``run`` is a run folder or the :class:`Run` that :func:`load_run` gives.
    Raises :class:`tooluse.InputError` if the folder holds no samples.npy,
    or its column names are missing, unreadable, repeated or not as many as
    the array's columns.
    """
    if isinstance(run, Run):
        path, samples = run.path, run.samples
    else:
        path = Path(run)
        if not path.is_dir():
            raise _tooluse.InputError(f"'{path}' is not a folder")
        npy = path / "samples.npy"
        samples = _read_samples(npy) if npy.exists() else None
    if samples is None:
        raise _tooluse.InputError(f"'{path}' holds no samples.npy (the run was made without "
                                  "log_samples=True)")
    columns_path = path / SAMPLE_COLUMNS
    try:
        names = columns_path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise _tooluse.InputError(f"'{columns_path}' is missing: samples.npy's columns are "
                                  "not named (a run made by an earlier tooluse?)") from None
    except (OSError, UnicodeDecodeError) as e:
        raise _tooluse.InputError(f"'{columns_path}': cannot read the column names: {e}") from None
    if len(names) != samples.shape[1]:
        raise _tooluse.InputError(f"'{columns_path}' names {len(names)} columns, samples.npy has "
                                  f"{samples.shape[1]}")
    if len(set(names)) != len(names) or not all(names):
        raise _tooluse.InputError(f"'{columns_path}': the column names must be distinct and "
                                  "not empty")
    frame = pd.DataFrame(samples, columns=names)
    for name in ("phase", "iteration"):
        column = frame[name] if name in frame else None
        if column is not None and (column.abs() < 2**53).all() and (column % 1 == 0).all():
            frame[name] = column.astype(np.int64)
    return frame


def _read_json(path: Path) -> dict[str, Any]:
    try:
        value = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise _tooluse.InputError(f"'{path}' is not valid JSON: {e}") from None
    if not isinstance(value, dict):
        raise _tooluse.InputError(f"'{path}': expected a JSON object, got {type(value).__name__}")
    return value


def _check_table(path: Path, df: pd.DataFrame, columns: dict[str, str]) -> None:
    """The header is `columns` (and the goal columns of tool_choices.csv); the
    integer and real columns hold integers and finite numbers."""
    names = list(df.columns)
    kinds = dict(columns)
    if path.name == "tool_choices.csv":
        goals = names[len(columns):]
        if not goals or goals != [f"goal_{j + 1}" for j in range(len(goals))]:
            goals = ["goal_x", "goal_y"]
        kinds.update({goal: "real" for goal in goals})
    if names != list(kinds):
        raise _tooluse.InputError(f"'{path}': unexpected header {names} (expected {list(kinds)})")
    for name, kind in kinds.items():
        column = df[name]
        if df.empty or kind == "text":
            continue
        if kind == "int" and column.dtype.kind not in "iu":
            raise _tooluse.InputError(f"'{path}': column '{name}' holds a value that is not an "
                                      f"integer ({_odd_value(column, integer=True)!r})")
        if kind == "real" and (column.dtype.kind not in "iuf" or
                               not np.isfinite(column.to_numpy(float)).all()):
            raise _tooluse.InputError(f"'{path}': column '{name}' holds a value that is not a "
                                      f"finite number ({_odd_value(column)!r})")


def _empty_competence() -> pd.DataFrame:
    return pd.DataFrame({name: pd.Series(dtype=_DTYPES[kind])
                         for name, kind in _COMPETENCE_COLUMNS.items()})


def _read_competence(path: Path) -> pd.DataFrame:
    """competence.csv, checked as the other tables (its header, integers and
    finite numbers where there are numbers) and its errors >= 0 (distances),
    in Run.competence's dtypes. Text is read as text: a set or a module
    named like a number or 'NA' stays a name, an empty tool ``""``."""
    text = [name for name, kind in _COMPETENCE_COLUMNS.items() if kind == "text"]
    try:
        df = pd.read_csv(path, dtype={name: str for name in text}, keep_default_na=False)
    except (OSError, UnicodeDecodeError, pd.errors.ParserError,
            pd.errors.EmptyDataError) as e:
        raise _tooluse.InputError(f"'{path}': cannot read the table: {e}") from None
    if len(df) and not isinstance(df.index, pd.RangeIndex):
        # pandas takes a first line with one field more than the header for
        # an index column, and would shift every value by one column.
        raise _tooluse.InputError(f"'{path}': line 2: more fields than the header's "
                                  f"{len(df.columns)}")
    _check_table(path, df, _COMPETENCE_COLUMNS)
    if df.empty:
        return _empty_competence()
    error = df["error"].to_numpy(float)
    if (error < 0).any():
        line = int(np.flatnonzero(error < 0)[0]) + 2  # the header is line 1
        raise _tooluse.InputError(f"'{path}': line {line}: column 'error' holds a negative "
                                  f"value ({df['error'].iloc[line - 2]!r}): an error is a "
                                  "distance, >= 0")
    return df.astype({name: _DTYPES[kind] for name, kind in _COMPETENCE_COLUMNS.items()})


def _odd_value(column: pd.Series, integer: bool = False) -> Any:
    """The first value of the column that is not a finite number (or an integer)."""
    for v in column:
        try:
            x = float(v)
        except (TypeError, ValueError):
            return v
        if not np.isfinite(x) or (integer and x != int(x)):
            return v
    return column.iloc[0]


def _classic_scene(config: dict[str, Any]) -> bool:
    """Whether the run's scene is the 2016 study's (a sphere, ten boxes), whose
    exploration.csv begins with its five grids: config.json's
    profile_values.environment has a ``sphere`` table (docs/scenes.md §1).
    Runs made before config.json recorded profile_values ran no other scene."""
    values = config.get("profile_values")
    environment = values.get("environment") if isinstance(values, dict) else None
    return not isinstance(environment, dict) or "sphere" in environment


def _check_exploration(path: Path, df: pd.DataFrame, classic: bool) -> None:
    """At least one measurement (iteration 0), each with the same spaces once
    each: in the classic scene the five, then the condition's other goal
    spaces; in another scene those of the first measured iteration (its
    element spaces, then the condition's others: the file is its own rule).
    A disagreeing iteration is named with its first line that differs."""
    if df.empty:
        raise _tooluse.InputError(f"'{path}': no rows (a run measures at least iteration 0)")
    expected = (f"expected {', '.join(_SPACES)} once each, then the condition's other goal "
                "spaces once each" if classic else
                "expected the spaces of the first measured iteration, once each")

    def first_difference(spaces: list[str], other: list[str]) -> int:
        return next((k for k, (a, b) in enumerate(zip(spaces, other)) if a != b),
                    min(len(spaces), len(other)) - 1)

    first = None
    for iteration, rows in df.groupby("iteration", sort=False)["space"]:
        spaces = list(map(str, rows))
        lines = [int(i) + 2 for i in rows.index]  # the header is line 1
        bad = None
        if classic and spaces[:len(_SPACES)] != _SPACES:
            bad = first_difference(spaces, _SPACES)
        else:
            bad = next((k for k, s in enumerate(spaces) if s in spaces[:k]), None)
        if bad is not None:
            raise _tooluse.InputError(f"'{path}': line {lines[bad]}: iteration {iteration} has "
                                      f"the spaces {spaces} ({expected})")
        if first is None:
            first = spaces
        elif spaces != first:
            raise _tooluse.InputError(f"'{path}': line {lines[first_difference(spaces, first)]}: "
                                      f"iteration {iteration} has the spaces {spaces}, the "
                                      f"first measured iteration {first}")


def _read_samples(path: Path) -> np.ndarray:
    """samples.npy, its header checked against the file's size before the array
    is read (a damaged shape could ask for petabytes)."""
    unreadable = (OSError, ValueError, EOFError, SyntaxError, tokenize.TokenError)
    try:
        with open(path, "rb") as f:
            version = np.lib.format.read_magic(f)
            if version != (1, 0):
                raise ValueError(f"format version {version}, expected (1, 0)")
            shape, _, dtype = np.lib.format.read_array_header_1_0(f)
            data_bytes = path.stat().st_size - f.tell()
    except unreadable as e:
        raise _tooluse.InputError(f"'{path}': not a readable samples.npy: {e}") from None
    if dtype != np.float64 or len(shape) != 2:
        raise _tooluse.InputError(f"'{path}': expected a 2-D float64 array, found {dtype} of "
                                  f"shape {shape}")
    if data_bytes != shape[0] * shape[1] * 8:
        raise _tooluse.InputError(f"'{path}': holds {data_bytes} bytes of data, a {shape} float64 "
                                  f"array takes {shape[0] * shape[1] * 8}")
    try:
        return np.load(path)
    except unreadable as e:
        raise _tooluse.InputError(f"'{path}': not a readable samples.npy: {e}") from None
