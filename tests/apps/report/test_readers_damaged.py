"""The report's readers on damaged sweep folders (docs/reliability.md, property
tests): a real sweep of the tooluse binary (TOOLUSE_BIN; CTest sets it),
copied and damaged by Hypothesis (tests/python/damage.py), is either read or
refused with a ReportError naming a damaged file; no other exception, no
hang. The readers: find_runs and a run's config, provenance and tables as
the report uses them, and sweep.json (the provenance section); then the
whole `tooluse report` on fewer examples."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib.figure
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from damage import Damage, damage_sets, no_hang, read_files  # noqa: E402

from tooluse_report import report, runs  # noqa: E402

ITERATIONS = 5000
CONDITIONS = ["H0-MB", "H1"]
SETTINGS = dict(deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])

# The pristine sweep's files, read once by the fixture; the strategies are
# deferred until then.
FILES: dict[str, bytes] = {}


@pytest.fixture(scope="session")
def pristine(tmp_path_factory) -> Path:
    """`tooluse sweep --conditions H0-MB,H1 --trials 2`: 4 finished runs and sweep.json."""
    binary = os.environ.get("TOOLUSE_BIN")
    if not binary:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it): the property tests need a real "
                    "sweep of the tooluse binary")
    out = tmp_path_factory.mktemp("pristine") / "sweep"
    r = subprocess.run([binary, "sweep", "--conditions", ",".join(CONDITIONS), "--trials", "2",
                        "--iterations", str(ITERATIONS), "--measure-every", "1000",
                        "--jobs", "2", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    FILES.update(read_files(out))
    return out


def damaged_copy(pristine: Path, damages: list[Damage]) -> Path:
    """A fresh copy per example (tmp_path would be shared by all of them)."""
    folder = Path(tempfile.mkdtemp(prefix="damaged-")) / "sweep"
    shutil.copytree(pristine, folder)
    for d in damages:
        d.apply(folder)
    return folder


def names_a_damaged_file(message: str, damages: list[Damage]) -> bool:
    """The message holds the path of a damaged file (e.g. H1/trial-00/config.json)."""
    return any(d.file in message for d in damages)


def read_everything(root: Path) -> list[runs.Run]:
    """What the report reads, as it reads it: the runs, their settings and
    labels, the provenance section (sweep.json, provenance.json), every table
    and the final exploration of each run, the median trial of each group."""
    found = runs.find_runs(root).runs
    groups = runs.group_by_setting(found)
    for label, by_condition in groups.items():
        for rs in by_condition.values():
            runs.median_trial(rs)
    report._provenance(found, root)
    for r in found:
        for name in runs.TABLES:
            r.tables[name]
        final = r.final_exploration()
        assert sorted(final) == sorted(runs.SPACES), final
        assert all(isinstance(v, float) for v in final.values()), final
    return found


def test_the_pristine_sweep_is_read(pristine, tmp_path):
    found = read_everything(pristine)
    assert len(found) == 4
    assert "sweep.json" in FILES
    assert report.main([str(pristine), "--out", str(tmp_path / "r")]) == 0


@settings(max_examples=300, **SETTINGS)
@given(damages=st.deferred(lambda: damage_sets(FILES)))
def test_a_damaged_sweep_is_read_or_refused_by_name(pristine, damages):
    folder = damaged_copy(pristine, damages)
    try:
        with no_hang():
            read_everything(folder)
        event("read")
    except runs.ReportError as e:
        assert names_a_damaged_file(str(e), damages), (str(e), damages)
        event("refused")
    finally:
        shutil.rmtree(folder.parent)


@pytest.fixture
def no_pngs(monkeypatch):
    """Figures drawn but not rendered to PNG: half of a report's time, and not
    a reader (the readers have refused non-finite numbers before)."""
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", lambda self, *a, **k: None)


@settings(max_examples=30, **SETTINGS)
@given(damages=st.deferred(lambda: damage_sets(FILES)))
def test_the_report_on_a_damaged_sweep_is_written_or_refused_by_name(pristine, no_pngs,
                                                                      damages, capsys):
    folder = damaged_copy(pristine, damages)
    try:
        capsys.readouterr()
        with no_hang(60):
            status = report.main([str(folder), "--out", str(folder.parent / "report")])
        err = capsys.readouterr().err
        assert status in (0, 1)
        event("written" if status == 0 else "refused")
        if status == 1:
            assert err.startswith("tooluse: error: "), err
            assert names_a_damaged_file(err, damages), (err, damages)
    finally:
        shutil.rmtree(folder.parent)


# The findings of the property tests, one example each (docs/reliability.md),
# on the generated sweep of conftest.py (no binary needed).

def refused(root: Path, match: str, capsys) -> None:
    """`tooluse report root` ends with exit 1 and the message; nothing is written."""
    assert report.main([str(root), "--out", str(root / "report")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tooluse: error: "), err
    assert re.search(match, err), err
    assert not (root / "report").exists()


def read_tables(root: Path) -> None:
    for r in runs.find_runs(root).runs:
        for name in runs.TABLES:
            r.tables[name]


def test_undecodable_bytes_in_a_table_or_a_json_file_are_refused_by_name(sweep, capsys):
    # Was: UnicodeDecodeError out of pandas and json (a traceback).
    root = sweep[0]
    trial = root / "H1" / "trial-00"
    table = trial / "babbling.csv"
    table.write_bytes(b"iteration,module\n1,mod\xff\n")
    with pytest.raises(runs.ReportError, match=r"babbling.csv: cannot read the table: 'utf-8' "
                                                r"codec can't decode byte 0xff"):
        read_tables(root)
    table.write_text("iteration,module\n")
    (trial / "config.json").write_bytes(b'{"condition": "H\xe9"}')
    refused(root, r"H1/trial-00/config.json: cannot read the run's configuration: 'utf-8' codec",
            capsys)


@pytest.mark.parametrize("content,match", [
    (b"{", r"provenance.json: cannot read the run's provenance: Expecting property name"),
    (b"null", r"provenance.json: cannot read the run's provenance: expected a JSON object, "
              r"found NoneType"),
    (b'{"seconds": "x"}', r"provenance.json: 'seconds' is \"x\", expected a number"),
    (b'{"seconds": [1, 2]}', r"provenance.json: 'seconds' is \[1, 2\], expected a number"),
    (None, r"provenance.json: cannot read the run's provenance: \[Errno 21\] Is a directory"),
], ids=["truncated", "null", "seconds-text", "seconds-list", "a-folder"])
def test_a_damaged_provenance_is_refused_by_name(sweep, capsys, content, match):
    # Was: JSONDecodeError, IsADirectoryError, AttributeError ('NoneType' has no
    # 'get'), ValueError or TypeError out of float() (a traceback).
    path = sweep[0] / "H1-CL" / "trial-02" / "provenance.json"
    if content is None:
        path.unlink()
        path.mkdir()
    else:
        path.write_bytes(content)
    refused(sweep[0], match, capsys)


@pytest.mark.parametrize("content,match", [
    (b"", r"sweep.json: cannot read the sweep's manifest: Expecting value"),
    (b"[]", r"sweep.json: cannot read the sweep's manifest: expected a JSON object, found list"),
    (b'{"command": "tooluse sweep", "wall_seconds": "x"}',
     r"sweep.json: 'wall_seconds' is \"x\", expected a number"),
    (b'{"command": "tooluse sweep", "wall_seconds": null}',
     r"sweep.json: 'wall_seconds' is null, expected a number"),
], ids=["empty", "list", "wall_seconds-text", "wall_seconds-null"])
def test_a_damaged_sweep_manifest_is_refused_by_name(sweep, capsys, content, match):
    # Was: JSONDecodeError, AttributeError ('list' has no 'get'), ValueError or
    # TypeError (float() of a string or of null).
    (sweep[0] / "sweep.json").write_bytes(content)
    refused(sweep[0], match, capsys)


@pytest.mark.parametrize("key,value,match", [
    ("motor_clip", [1, 2], r"'motor_clip' is \[1, 2\], expected str or null"),
    ("seed", "x", r"'seed' is \"x\", expected int"),
    ("condition", 3, r"'condition' is 3, expected str"),
    ("competence_floor", "0.1", r"'competence_floor' is \"0.1\", expected int or float or null"),
    ("iterations", True, r"'iterations' is true, expected int"),
], ids=["motor_clip-list", "seed-text", "condition-number", "floor-text", "iterations-bool"])
def test_a_config_value_of_the_wrong_type_is_refused_by_name(sweep, capsys, key, value, match):
    # Was: TypeError (unhashable list as a setting; sorting a number among
    # condition names) or ValueError (int('x'), format 'g' of a string).
    path = sweep[0] / "H0-GB" / "trial-01" / "config.json"
    config = json.loads(path.read_text())
    config[key] = value
    path.write_text(json.dumps(config))
    refused(sweep[0], r"H0-GB/trial-01/config.json: " + match, capsys)
    path.write_text("null")
    refused(sweep[0], r"H0-GB/trial-01/config.json: cannot read the run's configuration: "
                      r"expected a JSON object, found NoneType", capsys)


def test_a_table_with_a_wrong_header_or_cell_is_refused_by_name(sweep, capsys):
    # Was: KeyError ('goal_x', 'module', 'x') or AttributeError (np.hypot of a
    # string) from the figures and tables, after the report had begun.
    root = sweep[0]
    tools = root / "H1" / "trial-01" / "tool_choices.csv"
    pristine = tools.read_text()
    tools.write_text(pristine.replace("goal_x", "goal"))
    refused(root, r"H1/trial-01/tool_choices.csv: unexpected header \['iteration', 'tool', "
                  r"'goal', 'goal_y'\] \(expected \['iteration', 'tool', 'goal_x', 'goal_y'\]\)",
            capsys)
    lines = pristine.splitlines()
    lines[1] = ",".join(lines[1].split(",")[:2] + ["0x10", "0.5"])
    tools.write_text("\n".join(lines) + "\n")
    refused(root, r"H1/trial-01/tool_choices.csv: column 'goal_x' holds a value that is not a "
                  r"finite number", capsys)
    tools.write_text(pristine)
    # Fig. 4 draws the sphere positions of the median H1 trial, seed 2.
    spheres = root / "H1" / "trial-02" / "sphere_positions.csv"
    spheres.write_text(spheres.read_text().replace(",0.6,", ",inf,"))
    refused(root, r"H1/trial-02/sphere_positions.csv: column 'x' holds a value that is not a "
                  r"finite number", capsys)


def test_an_exploration_without_every_space_is_refused_by_name(sweep, capsys):
    # Was: KeyError ('boxes') or a TypeError from the final exploration of a
    # run whose last row was cut, and a silent NaN for a space named 'b'.
    root = sweep[0]
    e = root / "H0-MB" / "trial-00" / "exploration.csv"
    lines = e.read_text().splitlines()
    e.write_text("\n".join(lines[:-1]) + "\n")
    # The line named is the iteration's first that differs (here its last:
    # boxes is missing after it).
    refused(root, r"H0-MB/trial-00/exploration.csv:15: iteration 1000 has the spaces \['hand', "
                  r"'stick1', 'stick2', 'object'\] \(expected hand, stick1, stick2, object, "
                  r"boxes once each, then the condition's other goal spaces once each\)", capsys)
    e.write_text("\n".join(lines[:-1] + [lines[-1].replace("boxes", "b")]) + "\n")
    refused(root, r"exploration.csv:16: iteration 1000 has the spaces \[.*'b'\]", capsys)
    e.write_text(lines[0] + "\n")
    refused(root, r"H0-MB/trial-00/exploration.csv: no rows", capsys)


def test_a_run_folder_without_its_config_is_left_out_with_a_warning(sweep):
    # Was: left out without a word (find_runs looks for config.json files).
    root = sweep[0]
    (root / "H1" / "trial-01" / "config.json").unlink()
    result = runs.find_runs(root)
    found, warnings = result.runs, result.warnings
    assert len(found) == 11
    assert warnings == [f"{root / 'H1' / 'trial-01'}: holds exploration.csv but no config.json, "
                        "left out"]
    text = report.write_report(root, root / "report", tooluse=None).read_text()
    assert "trial-01: holds exploration.csv but no config.json, left out" in text
