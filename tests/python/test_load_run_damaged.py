"""tooluse.load_run on damaged run folders (docs/reliability.md, property tests):
a real run folder of the tooluse binary, copied and damaged by Hypothesis
(tests/python/damage.py), is either read into a Run that keeps its promises
or refused with a tooluse.InputError naming a damaged file; no other
exception, no hang."""

from __future__ import annotations

import json
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

import tooluse
from damage import Damage, damage_sets, no_hang, read_files

ITERATIONS = 5000
# Run's promise (its docstring, docs/run-outputs.md): each table's columns,
# and those that hold numbers.
COLUMNS = {"exploration": ["iteration", "space", "cells", "total", "fraction"],
           "behaviours": ["phase", "iteration", "hand", "stick", "object"],
           "interests": ["iteration", "module", "interest"],
           "babbling": ["iteration", "module"],
           "tool_choices": ["iteration", "tool"],
           "sphere_positions": ["phase", "iteration", "x", "y", "box"]}
NUMBERS = {"exploration": ["iteration", "cells", "total", "fraction"],
           "behaviours": ["iteration", "hand", "stick", "object"],
           "interests": ["iteration", "interest"], "babbling": ["iteration"],
           "tool_choices": ["iteration"], "sphere_positions": ["iteration", "x", "y", "box"]}
SETTINGS = settings(max_examples=300, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture,
                                           HealthCheck.too_slow])


# The pristine folder's files, read once by the fixture; the strategy is
# deferred until then (Hypothesis draws the first example inside the test).
FILES: dict[str, bytes] = {}


@pytest.fixture(scope="session")
def pristine(tooluse_bin, tmp_path_factory) -> Path:
    """A finished H1 run with every file: `tooluse run ... --log-samples`."""
    out = tmp_path_factory.mktemp("pristine") / "run"
    r = subprocess.run([str(tooluse_bin), "run", "--condition", "H1", "--iterations",
                        str(ITERATIONS), "--seed", "1", "--measure-every", "1000",
                        "--log-samples", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    FILES.update(read_files(out))
    return out


def check_load(folder: Path, damaged: list[Damage]) -> tooluse.Run | None:
    """The property: a Run that keeps Run's promises, or an InputError naming a
    damaged file. Any other exception fails the test as it is."""
    try:
        run = tooluse.load_run(folder)
    except tooluse.InputError as e:
        names = [Path(d.file).name for d in damaged]
        assert any(name in str(e) for name in names), (str(e), names)
        return None
    assert isinstance(run.condition, str)
    assert isinstance(run.seed, int)
    assert isinstance(run.config, dict) and isinstance(run.provenance, dict)
    curves = run.exploration_curves()
    assert list(curves.columns) == ["hand", "stick1", "stick2", "object", "boxes"]
    assert curves.notna().all().all()
    for name, table in run.tables().items():
        assert isinstance(table, pd.DataFrame), name
        assert list(table.columns[:len(COLUMNS[name])]) == COLUMNS[name], name
        if table.empty:
            continue
        for column in NUMBERS[name] + [c for c in table.columns if c.startswith("goal_")]:
            assert table[column].dtype.kind in "iuf", (name, column)
            assert np.isfinite(table[column].to_numpy(float)).all(), (name, column)
    if run.samples is not None:
        assert run.samples.dtype == np.float64 and run.samples.ndim == 2
        try:
            samples = tooluse.load_samples(run)
        except tooluse.InputError as e:
            names = [Path(d.file).name for d in damaged]
            assert any(name in str(e) for name in names), (str(e), names)
        else:
            assert samples.shape == run.samples.shape
            assert samples.columns.is_unique
    return run


def test_the_pristine_folder_is_read(pristine):
    run = check_load(pristine, [])
    assert run is not None and run.samples.shape == (100 + ITERATIONS, 68)
    assert sorted(FILES) == sorted(
        ["config.json", "provenance.json", "samples.npy", "samples.columns.txt"] +
        [f"{t}.csv" for t in tooluse.TABLES])


def damaged_copy(pristine: Path, damages: list[Damage]) -> Path:
    """A fresh copy per example (tmp_path would be shared by all of them)."""
    folder = Path(tempfile.mkdtemp(prefix="damaged-")) / "run"
    shutil.copytree(pristine, folder)
    for d in damages:
        d.apply(folder)
    return folder


@SETTINGS
@given(damages=st.deferred(lambda: damage_sets(FILES)))
def test_a_damaged_run_folder_is_read_or_refused_by_name(pristine, damages):
    folder = damaged_copy(pristine, damages)
    try:
        with no_hang():
            event("refused" if check_load(folder, damages) is None else "read")
    finally:
        shutil.rmtree(folder.parent)


# The findings of the property test, one example each (docs/reliability.md).

@pytest.fixture
def copy(pristine, tmp_path) -> Path:
    folder = tmp_path / "run"
    shutil.copytree(pristine, folder)
    return folder


def refused(folder: Path, match: str) -> None:
    with pytest.raises(tooluse.InputError, match=match):
        tooluse.load_run(folder)


def edit_lines(path: Path, edit) -> None:
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(edit(lines)))


def test_a_repeated_or_missing_exploration_row_is_refused(copy):
    # Was: load_run read it and exploration_curves() raised pandas' ValueError
    # (duplicate entries), or gave NaN for the missing space.
    e = copy / "exploration.csv"
    edit_lines(e, lambda lines: lines[:2] + lines[1:])
    refused(copy, r"exploration.csv': line 3: iteration 0 has the spaces \['hand', 'hand', "
                  r"'stick1', 'stick2', 'object', 'boxes'\] \(expected hand, stick1, stick2, object, "
                  r"boxes once each, then the condition's other goal spaces once each\)")
    edit_lines(e, lambda lines: lines[:1] + lines[3:-1])
    refused(copy, r"exploration.csv': line 2: iteration 0 has the spaces \['stick1', 'stick2', "
                  r"'object', 'boxes'\]")
    e.write_text("iteration,space,cells,total,fraction\n")
    refused(copy, r"exploration.csv': no rows")


def test_every_tables_header_is_checked(copy):
    # Was: only exploration.csv's; a behaviours.csv without its header was read
    # with its first row as column names.
    edit_lines(copy / "behaviours.csv", lambda lines: lines[1:])
    refused(copy, r"behaviours.csv': unexpected header \['bootstrap', '100', .*\] \(expected "
                  r"\['phase', 'iteration', 'hand', 'stick', 'object'\]\)")


def test_a_tool_choices_header_without_its_goal_columns_is_refused(copy):
    edit_lines(copy / "tool_choices.csv",
               lambda lines: [",".join(line.split(",")[:3]) + "\n" for line in lines])
    refused(copy, r"tool_choices.csv': unexpected header \['iteration', 'tool', 'goal_x'\] "
                  r"\(expected \['iteration', 'tool', 'goal_x', 'goal_y'\]\)")


@pytest.mark.parametrize("file,column,text,match", [
    ("sphere_positions.csv", 2, "inf", r"sphere_positions.csv': column 'x' holds a value that is "
                                       r"not a finite number \(inf\)"),
    ("tool_choices.csv", 3, "nan", r"tool_choices.csv': column 'goal_y' holds a value that is "
                                   r"not a finite number \(nan\)"),
    ("exploration.csv", 4, "x", r"exploration.csv': column 'fraction' holds a value that is not "
                                r"a finite number \('x'\)"),
    ("exploration.csv", 2, "1.5", r"exploration.csv': column 'cells' holds a value that is not an "
                                  r"integer \(1.5\)"),
    ("behaviours.csv", 2, "", r"behaviours.csv': column 'hand' holds a value that is not an "
                              r"integer \(nan\)"),
], ids=["x-inf", "goal_y-nan", "fraction-text", "cells-1.5", "hand-empty"])
def test_a_table_cell_that_is_not_a_number_is_refused(copy, file, column, text, match):
    # Was: read as it was (NaN, inf, or a column of strings).
    def edit(lines):
        cells = lines[2].rstrip("\n").split(",")
        cells[column] = text
        return lines[:2] + [",".join(cells) + "\n"] + lines[3:]
    edit_lines(copy / file, edit)
    refused(copy, match)


@pytest.mark.parametrize("edit,match", [
    (lambda c: c.pop("condition"), r"config.json': 'condition' is null, expected text"),
    (lambda c: c.update(condition=["H1"]), r"config.json': 'condition' is \[\"H1\"\], expected "
                                            r"text"),
    (lambda c: c.pop("seed"), r"config.json': 'seed' is null, expected an integer"),
    (lambda c: c.update(seed=float("inf")), r"config.json': 'seed' is Infinity, expected an "
                                            r"integer"),
    (lambda c: c.update(seed="1"), r"config.json': 'seed' is \"1\", expected an integer"),
    (lambda c: c.update(seed=True), r"config.json': 'seed' is true, expected an integer"),
], ids=["no-condition", "condition-list", "no-seed", "seed-inf", "seed-text", "seed-bool"])
def test_a_config_without_its_condition_or_seed_is_refused(copy, edit, match):
    # Was: read; then run.condition raised KeyError, run.seed KeyError,
    # OverflowError or ValueError.
    config = json.loads((copy / "config.json").read_text())
    edit(config)
    (copy / "config.json").write_text(json.dumps(config))
    refused(copy, match)


def npy_header_edit(path: Path, old: bytes, new: bytes) -> None:
    """Replace old by new in the .npy header (version 1.0), its length kept."""
    data = path.read_bytes()
    end = 10 + int.from_bytes(data[8:10], "little")
    header = data[10:end].replace(old, new, 1).rstrip(b" \n")
    path.write_bytes(data[:10] + header.ljust(end - 11) + b"\n" + data[end:])


def test_a_damaged_samples_header_is_refused(copy):
    samples = copy / "samples.npy"
    pristine = samples.read_bytes()
    shape = f"({100 + ITERATIONS}, 68)".encode()
    data_bytes = (100 + ITERATIONS) * 68 * 8
    # Was: tokenize.TokenError out of numpy's header parser.
    npy_header_edit(samples, shape, shape[:-1] + b" ")
    refused(copy, r"samples.npy': not a readable samples.npy: \('EOF in multi-line statement'")
    # Was: MemoryError (numpy allocates the header's shape: petabytes).
    samples.write_bytes(pristine)
    npy_header_edit(samples, shape, b"(10000000000000, 68)")
    refused(copy, rf"samples.npy': holds {data_bytes} bytes of data, a \(10000000000000, 68\) "
                  r"float64 array takes 5440000000000000")
    # Was: read as float32 or as a 1-D array.
    samples.write_bytes(pristine)
    npy_header_edit(samples, b"'<f8'", b"'<f4'")
    refused(copy, r"samples.npy': expected a 2-D float64 array, found float32 of shape")
    samples.write_bytes(pristine)
    npy_header_edit(samples, shape, f"({(100 + ITERATIONS) * 68},)".encode())
    refused(copy, r"samples.npy': expected a 2-D float64 array, found float64 of shape "
                  rf"\({(100 + ITERATIONS) * 68},\)")
    # Truncated data: as before, refused.
    samples.write_bytes(pristine[:-8])
    refused(copy, rf"samples.npy': holds {data_bytes - 8} bytes of data")


def test_the_report_reads_the_tables_by_the_same_columns():
    """The report (apps/report, which runs without this module) keeps its own
    copy of the tables' columns and spaces: the two must not drift apart."""
    import importlib.util
    import sys
    from conftest import SOURCE_DIR
    path = SOURCE_DIR / "apps" / "report" / "tooluse_report" / "runs.py"
    spec = importlib.util.spec_from_file_location("report_runs", path)
    report_runs = importlib.util.module_from_spec(spec)
    sys.modules["report_runs"] = report_runs  # dataclasses look their module up
    spec.loader.exec_module(report_runs)
    from tooluse import runs
    assert report_runs.COLUMNS == runs._COLUMNS
    assert report_runs.SPACES == runs._SPACES
