"""Where `tooluse report` writes (tooluse_report/output.py): it creates
--out, or replaces a report folder it wrote; every other --out is refused
with one `tooluse: error:` line, exit 1, and every file that was there left
as it was, byte for byte (a snapshot of the whole test folder before and
after), no staging folder left either.

Each refusal runs the whole command as a user types it, from the folder the
case needs: through the build's binary (`tooluse report`, TOOLUSE_BIN, which
CTest sets), else through the report's own entry point (`python -m
tooluse_report`, what the binary runs)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import write_run
from tooluse_report import output, report
from tree import snapshot

PACKAGE = Path(report.__file__).resolve().parents[1]  # the folder holding tooluse_report
FINAL = {"hand": 0.3, "stick1": 0.01, "stick2": 0.02, "object": 0.001, "boxes": 0.1}


def tooluse_report(*args, cwd: Path) -> subprocess.CompletedProcess:
    env = os.environ | {"MPLBACKEND": "Agg", "PYTHONPATH": str(PACKAGE),
                        "TOOLUSE_REPORT_PATH": str(PACKAGE)}
    binary = os.environ.get("TOOLUSE_BIN")
    command = ([os.path.abspath(binary), "report"] if binary
               else [sys.executable, "-m", "tooluse_report"])
    return subprocess.run(command + [str(a) for a in args], cwd=cwd, env=env,
                          capture_output=True, text=True)


def make_sweep(folder: Path, conditions=("H0-MB", "H1"), trials=2) -> Path:
    """A sweep's folder as `tooluse sweep` leaves it: run folders and sweep.json."""
    for condition in conditions:
        for k in range(trials):
            write_run(folder / condition / f"trial-{k:02d}", condition, k, FINAL)
    (folder / "sweep.json").write_text(json.dumps({"command": "tooluse sweep ...",
                                                   "wall_seconds": 1.0}))
    return folder


def assert_refused(tmp_path: Path, args: list, cwd: Path, why: str) -> str:
    """`tooluse report args` from cwd: exit 1, one error line saying `why`,
    and the tree under tmp_path exactly as before."""
    before = snapshot(tmp_path)
    r = tooluse_report(*args, cwd=cwd)
    assert r.returncode == 1, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("tooluse: error: "), r.stderr
    assert why in lines[0], lines[0]
    assert r.stdout == ""
    assert snapshot(tmp_path) == before
    return lines[0]


# -- the five cases a user lost files to -------------------------------------

def test_the_input_folder_as_out_is_refused(tmp_path):
    """`tooluse report ext2 --out ext2` deleted every run folder of the sweep."""
    make_sweep(tmp_path / "ext2")
    line = assert_refused(tmp_path, ["ext2", "--out", "ext2"], tmp_path, "is the input folder")
    assert "--out 'ext2'" in line


def test_a_folder_containing_the_input_folder_is_refused(tmp_path):
    """`tooluse report ext3/a --out ext3` deleted the sibling sweep ext3/b."""
    make_sweep(tmp_path / "ext3" / "a")
    make_sweep(tmp_path / "ext3" / "b", conditions=("H1",))
    assert_refused(tmp_path, ["ext3/a", "--out", "ext3"], tmp_path,
                   "contains the input folder 'ext3/a'")


def test_the_working_folder_by_its_absolute_path_is_refused(tmp_path):
    """`cd sub; tooluse report ext --out "$(pwd)"` deleted ext/ and keep.txt."""
    sub = tmp_path / "sub"
    make_sweep(sub / "ext")
    (sub / "keep.txt").write_text("the user's\n")
    assert_refused(tmp_path, ["ext", "--out", str(sub)], sub, "contains the input folder 'ext'")


def test_a_users_folder_is_refused(tmp_path):
    """`--out victim`, a folder of the user's notes.txt and three.toml: both were deleted."""
    make_sweep(tmp_path / "ext")
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "notes.txt").write_text("my notes\n")
    (victim / "three.toml").write_bytes(b"[x]\ny = 3\n")
    line = assert_refused(tmp_path, ["ext", "--out", "victim"], tmp_path,
                          "exists and is not a report folder")
    assert "delete it yourself, or choose another --out" in line


@pytest.mark.parametrize("where", ["inside the input folder", "above it"])
def test_out_dot_is_an_error_line_not_a_traceback(tmp_path, where):
    """`--out .` raised `ValueError: PosixPath('.') has an empty name`, exit 1."""
    work = tmp_path / "work"
    make_sweep(work / "ext")
    (work / "keep.txt").write_text("kept\n")
    if where == "inside the input folder":
        assert_refused(tmp_path, [".", "--out", "."], work / "ext", "is the input folder '.'")
    else:
        assert_refused(tmp_path, ["ext", "--out", "."], work, "contains the input folder 'ext'")


# -- the other refusals --------------------------------------------------------

def test_the_input_folder_spelt_otherwise_is_refused(tmp_path):
    """Paths are compared resolved: `..` from a run folder, a symbolic link."""
    make_sweep(tmp_path / "ext")
    (tmp_path / "link").symlink_to("ext")
    assert_refused(tmp_path, ["..", "--out", "../../ext"], tmp_path / "ext" / "H1",
                   "is the input folder")
    assert_refused(tmp_path, ["ext", "--out", "link"], tmp_path, "is the input folder")
    assert_refused(tmp_path, ["link", "--out", "./ext/"], tmp_path, "is the input folder")


def test_a_folder_inside_a_run_folder_is_refused(tmp_path):
    make_sweep(tmp_path / "ext")
    line = assert_refused(tmp_path, ["ext", "--out", "ext/H1/trial-00/report"], tmp_path,
                          "lies inside the run folder")
    assert str(tmp_path / "ext" / "H1" / "trial-00") in line


def test_another_program_s_config_json_above_is_not_a_run_folder(tmp_path):
    """A project folder with a config.json of its own (an editor's, a
    tool's) holding a sweep: the report is written as usual."""
    project = tmp_path / "project"
    make_sweep(project / "ext")
    (project / "config.json").write_text('{"editor": "vim"}')
    r = tooluse_report("ext", "--out", "ext/report", cwd=project)
    assert r.returncode == 0, r.stderr
    assert (project / "ext" / "report" / "report.md").exists()


def test_a_run_folder_as_out_is_refused(tmp_path):
    make_sweep(tmp_path / "ext")
    write_run(tmp_path / "other" / "H1", "H1", 7, FINAL)
    assert_refused(tmp_path, ["ext", "--out", "other/H1"], tmp_path,
                   "exists and is not a report folder")


def test_a_report_folder_holding_a_run_is_refused(tmp_path):
    """A report folder a run was put into: replacing it would delete the run."""
    make_sweep(tmp_path / "ext")
    assert tooluse_report("ext", "--out", "rep", cwd=tmp_path).returncode == 0
    write_run(tmp_path / "rep" / "kept-run", "H1", 7, FINAL)
    assert_refused(tmp_path, ["ext", "--out", "rep"], tmp_path, "contains the run folder")


def test_a_report_from_before_the_marker_is_refused_with_what_to_do(tmp_path):
    """An old report folder (report.md, figures, no marker) is not replaced."""
    make_sweep(tmp_path / "ext")
    old = tmp_path / "ext" / "report"
    (old / "figures").mkdir(parents=True)
    (old / "report.md").write_text("# tooluse report\n")
    (old / "figures" / "fig3.png").write_bytes(b"\x89PNG old")
    line = assert_refused(tmp_path, ["ext"], tmp_path, "--out 'ext/report' exists and is not "
                          "a report folder")
    assert "a report written before tooluse did so has none either" in line
    assert "delete it yourself, or choose another --out" in line


def test_a_report_folder_with_a_users_file_or_edit_is_refused(tmp_path):
    make_sweep(tmp_path / "ext")
    assert tooluse_report("ext", cwd=tmp_path).returncode == 0
    rep = tmp_path / "ext" / "report"
    (rep / "notes.txt").write_text("mine\n")
    assert_refused(tmp_path, ["ext"], tmp_path, "notes.txt' was not written there by the report")
    (rep / "notes.txt").unlink()
    with open(rep / "report.md", "a") as f:
        f.write("my remark\n")
    assert_refused(tmp_path, ["ext"], tmp_path, "report.md' was not written there by the report")


def test_a_folder_inside_a_report_folder_or_a_file_is_refused(tmp_path):
    make_sweep(tmp_path / "ext")
    assert tooluse_report("ext", cwd=tmp_path).returncode == 0
    assert_refused(tmp_path, ["ext", "--out", "ext/report/figures/sub"], tmp_path,
                   "lies inside the report folder")
    (tmp_path / "file").write_text("a file\n")
    assert_refused(tmp_path, ["ext", "--out", "file"], tmp_path, "exists and is not a folder")


def test_a_forged_marker_does_not_make_a_report_folder(tmp_path):
    """The marker must be the report's JSON, listing what the folder holds."""
    make_sweep(tmp_path / "ext")
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "notes.txt").write_text("my notes\n")
    (victim / output.MARKER).write_text("")
    assert_refused(tmp_path, ["ext", "--out", "victim"], tmp_path, "is not a report folder")


# -- what is written ------------------------------------------------------------

def test_a_report_replaces_its_own_folder_whole(tmp_path):
    """The default DIR/report, inside the input folder: created, then replaced
    (the old files gone, no staging folder left beside it), the runs intact."""
    ext = make_sweep(tmp_path / "ext")
    runs_before = snapshot(ext)
    r = tooluse_report("ext", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rep = ext / "report"
    marker = json.loads((rep / output.MARKER).read_text())
    assert marker["written_by"] == "tooluse report"
    assert "report.md" in marker["files"] and "figures" in marker["folders"]
    assert set(marker["files"]) == {p.relative_to(rep).as_posix() for p in rep.rglob("*")
                                    if p.is_file() and p.name != output.MARKER}
    stale = rep / "figures" / "fig3-old.png"  # as if an earlier report had drawn it
    stale.write_bytes(b"old figure")
    marker["files"]["figures/fig3-old.png"] = output._sha256(stale)
    (rep / output.MARKER).write_text(json.dumps(marker))
    r = tooluse_report("ext", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert not stale.exists()
    assert "Runs read from `ext`: 4 in 1 setting(s)." in (rep / "report.md").read_text()
    assert sorted(p.name for p in ext.iterdir()) == ["H0-MB", "H1", "report", "sweep.json"]
    after = snapshot(ext)
    assert {k: v for k, v in after.items() if not k.startswith("report")} == runs_before


def test_a_new_or_empty_folder_is_written(tmp_path):
    ext = make_sweep(tmp_path / "ext")
    (tmp_path / "empty").mkdir()
    for out in ["empty", "new/deeper/rep"]:
        r = tooluse_report("ext", "--out", out, cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        assert r.stdout == f"{out}/report.md\n"
        assert output.is_report_folder(tmp_path / out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty", "ext", "new"]
    assert not (ext / "report").exists()


def test_runs_in_a_report_folder_are_not_read(tmp_path):
    """A report folder under DIR is not read as runs, whatever it holds."""
    ext = make_sweep(tmp_path / "ext")
    assert tooluse_report("ext", "--out", "ext/old-report", cwd=tmp_path).returncode == 0
    write_run(ext / "old-report" / "copied-run", "H1", 9, FINAL)
    r = tooluse_report("ext", "--out", "rep", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "Runs read from `ext`: 4 in 1 setting(s)." in (tmp_path / "rep" / "report.md").read_text()


def test_a_failed_report_leaves_nothing(tmp_path):
    """A run refused while the report is made: no staging folder, no parents."""
    ext = make_sweep(tmp_path / "ext")
    (ext / "H1" / "trial-01" / "babbling.csv").write_text("not,the,header\n")
    before = snapshot(tmp_path)
    r = tooluse_report("ext", "--out", "new/rep", cwd=tmp_path)
    assert r.returncode == 1 and r.stderr.startswith("tooluse: error: "), r.stderr
    assert len(r.stderr.splitlines()) == 1, r.stderr
    assert snapshot(tmp_path) == before


def test_a_single_run_folder_gets_its_report_beside_it(tmp_path):
    """`tooluse report runs/h1`: nothing is written inside a run folder, so the
    default --out is runs/h1-report."""
    write_run(tmp_path / "runs" / "h1", "H1", 1, FINAL)
    before = snapshot(tmp_path / "runs" / "h1")
    r = tooluse_report("runs/h1", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "runs" / "h1-report" / "report.md").exists()
    assert snapshot(tmp_path / "runs" / "h1") == before


def test_a_file_written_into_the_old_report_while_it_is_replaced_is_kept(tmp_path, monkeypatch,
                                                                         capsys):
    """The old report is checked once more after the swap: a file that
    appeared in it in between is kept, with the old folder, not deleted."""
    make_sweep(tmp_path / "ext")
    out = tmp_path / "ext" / "report"
    report.write_report(tmp_path / "ext", out, tooluse=None)
    real = output._exchange

    def exchange_after_a_user_wrote(a, b):
        (Path(b) / "late-notes.txt").write_text("written while the report ran\n")
        return real(a, b)
    monkeypatch.setattr(output, "_exchange", exchange_after_a_user_wrote)
    report.write_report(tmp_path / "ext", out, tooluse=None)
    err = capsys.readouterr().err
    assert "the old report folder held a file it did not write" in err
    kept = [p for p in (tmp_path / "ext").iterdir() if (p / "late-notes.txt").exists()]
    assert len(kept) == 1 and kept[0] != out
    assert (kept[0] / "late-notes.txt").read_text() == "written while the report ran\n"
    assert (out / "report.md").exists() and not (out / "late-notes.txt").exists()
