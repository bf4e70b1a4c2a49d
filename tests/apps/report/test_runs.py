"""The report pools only what is the same experiment (tooluse_report/runs.py):
real run folders of the tooluse binary (TOOLUSE_BIN; CTest sets it), put
together the ways a user does, and what the report makes of them: trials
grouped by what they ran (the profile's values, the condition's content),
never by a name; a trial found twice counted once and named; seeds with
their gaps; the manifests' trials that never finished counted; links to run
folders followed."""

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from tooluse_report import report, runs

ROOT = Path(__file__).resolve().parents[3]
ITERATIONS = "300"


@pytest.fixture(scope="module")
def tooluse():
    binary = os.environ.get("TOOLUSE_BIN")
    if not binary:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it): these tests run real trials")

    def call(*args, ok=True):
        r = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if ok:
            assert r.returncode == 0, r.stderr
        return r
    return call


def sweep(tooluse, out, conditions="H1", trials=2, *extra):
    tooluse("sweep", "--conditions", conditions, "--trials", trials, "--iterations", ITERATIONS,
            "--jobs", "2", "--out", out, *extra)


def report_of(root, out=None, *args):
    """(report.md's text, stderr, the Mann-Whitney table) of `tooluse report`."""
    out = out or root / "report"
    binary = os.environ["TOOLUSE_BIN"]
    r = subprocess.run([binary, "report", str(root), "--out", str(out), *map(str, args)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    tests = out / "mann_whitney.csv"
    return (out / "report.md").read_text(), r.stderr, (
        pd.read_csv(tests) if tests.exists() else pd.DataFrame())


def test_overlapping_seeds_are_one_trial_each(tooluse, tmp_path):
    # Seeds 0-1 in ext/a and 1-2 in ext/b: seed 1 ran twice, byte for byte.
    ext = tmp_path / "ext"
    sweep(tooluse, ext / "a", "H1,H0-GB")
    sweep(tooluse, ext / "b", "H1,H0-GB", 2, "--seed-base", "1")
    text, err, tests = report_of(ext)
    assert "H1 x 3" in text and "H0-GB x 3" in text
    assert "Seeds: 0-2." in text
    assert (tests["n_a"] == 3).all() and (tests["n_b"] == 3).all()
    for cond in ("H1", "H0-GB"):
        line = f"{ext / 'b' / cond / 'trial-00'}: ran what {ext / 'a' / cond / 'trial-01'} ran"
        assert line in text
        assert f"tooluse report: left out a duplicate: {line}" in err
    # Was: "H1 x 4, seeds 0..2", tested with n = 4.


def test_a_user_file_named_like_a_built_in_is_another_condition(tooluse, tmp_path):
    ext = tmp_path / "ext"
    mine = tmp_path / "mine" / "H1.toml"
    mine.parent.mkdir()
    text = (ROOT / "assets/conditions/H1.toml").read_text()
    mine.write_text(text.replace("epsilon = 0.1", "epsilon = 0.9")
                        .replace('architecture = "hierarchy"',
                                 f'architecture = "{ROOT / "assets/architectures/hierarchy.toml"}"')
                        .replace("description = \"", "description = \"mine: "))
    sweep(tooluse, ext / "builtin", "H1")
    sweep(tooluse, ext / "file", str(mine))
    report_md, _, tests = report_of(ext)
    labels = sorted({*tests["a"], *tests["b"]})
    assert len(labels) == 2 and "H1" in labels, labels
    other = next(c for c in labels if c != "H1")
    assert re.fullmatch(r"H1 \[[0-9a-f]{6}\]", other), other
    assert "H1 x 2" in report_md and f"{other} x 2" in report_md
    # Each under its own description, the file's named.
    assert "| H1 | six modules, epsilon-prop module choice, tool by local interest" in report_md
    assert f"| {other} | mine: six modules" in report_md and str(mine) in report_md
    # The two records differ in what makes the condition.
    a = json.loads((ext / "builtin/H1/trial-00/config.json").read_text())
    b = json.loads((ext / "file/H1/trial-00/config.json").read_text())
    assert a["condition_fingerprint"] != b["condition_fingerprint"]
    assert (a["module_epsilon"], b["module_epsilon"]) == (0.1, 0.9)
    # Was: "H1 x 4", under the file's description.


def test_a_copy_of_a_built_in_condition_is_the_same_condition(tooluse, tmp_path):
    """What makes the condition, not its comments, name or description."""
    copy = tmp_path / "H1-copy.toml"
    copy.write_text((ROOT / "assets/conditions/H1.toml").read_text()
                    .replace('architecture = "hierarchy"',
                             f'architecture = "{ROOT / "assets/architectures/hierarchy.toml"}"')
                    .replace("description = \"", "description = \"a copy: ") + "# a comment\n")
    tooluse("run", "--condition", "H1", "--iterations", ITERATIONS, "--seed", 1, "--out",
            tmp_path / "a")
    tooluse("run", "--condition", copy, "--iterations", ITERATIONS, "--seed", 1, "--out",
            tmp_path / "b")
    a = json.loads((tmp_path / "a/config.json").read_text())
    b = json.loads((tmp_path / "b/config.json").read_text())
    assert a["condition_fingerprint"] == b["condition_fingerprint"]
    for table in ("exploration", "interests", "tool_choices"):
        assert (tmp_path / f"a/{table}.csv").read_bytes() == \
            (tmp_path / f"b/{table}.csv").read_bytes()


def test_two_profiles_of_one_name_are_two_settings(tooluse, tmp_path):
    paper = (ROOT / "assets/profiles/paper.toml").read_text()
    assert "grasp_tolerance = 0.1 " in paper
    one = tmp_path / "mine.toml"
    other = tmp_path / "other" / "mine.toml"
    other.parent.mkdir()
    one.write_text(paper.replace("grasp_tolerance = 0.1 ", "grasp_tolerance = 0.2 "))
    other.write_text(paper.replace("grasp_tolerance = 0.1 ", "grasp_tolerance = 0.02"))
    ext = tmp_path / "ext"
    tooluse("run", "--condition", "H1", "--profile", one, "--iterations", ITERATIONS,
            "--seed", 0, "--out", ext / "one")
    tooluse("run", "--condition", "H1", "--profile", other, "--iterations", ITERATIONS,
            "--seed", 0, "--out", ext / "other")
    # The run folder alone says which environment ran.
    tolerances = [json.loads((ext / f / "config.json").read_text())["profile_values"]
                  ["environment"]["arm"]["grasp_tolerance"] for f in ("one", "other")]
    assert tolerances == [0.2, 0.02]
    text, _, _ = report_of(ext)
    assert "in 2 setting(s)" in text
    headings = re.findall(r"^## (mine \[[0-9a-f]{6}\], analytic.*)$", text, re.M)
    assert len(set(headings)) == 2, headings
    assert text.count("H1 x 1") == 2
    # Was: one setting "mine", "H1 x 2".


def test_the_seeds_line_shows_its_gaps():
    assert runs.seeds_text([0, 1, 10, 11]) == "0, 1, 10, 11"
    assert runs.seeds_text(range(10)) == "0-9"
    assert runs.seeds_text([3, 0, 1, 2, 20, 21, 22, 9, 9]) == "0-3, 9, 20-22"
    assert runs.seeds_text([]) == ""


def test_seeds_with_gaps_in_a_report(tooluse, tmp_path):
    ext = tmp_path / "ext"
    sweep(tooluse, ext / "a", "H1")
    sweep(tooluse, ext / "b", "H1", 2, "--seed-base", "10")
    text, _, _ = report_of(ext)
    assert "Seeds: 0, 1, 10, 11." in text
    # Was: "Seeds: 0..11."


def test_an_interrupted_sweep_says_what_is_missing(tooluse, tmp_path):
    ext = tmp_path / "ext"
    sweep(tooluse, ext, "H1,H0-MB", 3)
    manifest = json.loads((ext / "sweep.json").read_text())
    # As a sweep killed early leaves it: one trial never started, one unfinished.
    shutil.rmtree(ext / "H1" / "trial-02")
    for r in manifest["runs"]:
        if r["folder"].endswith("H1/trial-02"):
            r["status"] = "pending"
    (ext / "sweep.json").write_text(json.dumps(manifest))
    (ext / "H0-MB" / "trial-01" / ".checkpoint").mkdir()
    text, err, _ = report_of(ext)
    assert ("tooluse report: 2 trial(s) missing or unfinished (never started, failed or "
            "interrupted; listed in report.md): the report counts the finished ones") in err
    assert "Missing or unfinished: 2 trial(s)" in text
    assert f"{ext / 'H1' / 'trial-02'}: never started" in text
    assert f"{ext / 'H0-MB' / 'trial-01'}: unfinished" in text
    assert "H1 x 2" in text and "H0-MB x 2" in text


def test_links_to_run_folders_are_followed_and_counted_once(tooluse, tmp_path):
    ext = tmp_path / "ext"
    sweep(tooluse, ext / "a", "H1")
    sweep(tooluse, ext / "b", "H1", 2, "--seed-base", "5")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "first").symlink_to(ext / "a" / "H1" / "trial-00")
    (mine / "b").symlink_to(ext / "b")
    (mine / "again").symlink_to(mine)  # a cycle: not followed twice
    text, err, _ = report_of(mine, tmp_path / "report")
    assert "H1 x 3" in text and "Seeds: 0, 5, 6." in text
    # The same folder twice (a link beside the real one) is one trial, said.
    (mine / "first-again").symlink_to(ext / "a" / "H1" / "trial-00")
    text, err, _ = report_of(mine, tmp_path / "report")
    assert "H1 x 3" in text
    assert f"{mine / 'first-again'}: the same folder as {mine / 'first'}" in err


def test_runs_of_an_earlier_tooluse_are_not_pooled_with_new_ones_by_name(tooluse, tmp_path):
    """A run folder without condition_fingerprint (an earlier tooluse): what
    its config.json records decides its condition; two such runs of
    different files of one name stay apart."""
    ext = tmp_path / "ext"
    one = tmp_path / "x" / "C.toml"
    two = tmp_path / "y" / "C.toml"
    for path, goals in ((one, "random"), (two, "sagg-riac")):
        path.parent.mkdir()
        path.write_text(f'description = "flat {goals}"\n'
                        f'architecture = "{ROOT / "assets/architectures/flat.toml"}"\n'
                        f'goals = "{goals}"\n')
        tooluse("run", "--condition", path, "--iterations", ITERATIONS, "--seed", 0, "--out",
                ext / path.parent.name)
        config_path = ext / path.parent.name / "config.json"
        config = json.loads(config_path.read_text())
        for key in ("condition_fingerprint", "profile_values", "rule_options"):
            del config[key]
        config_path.write_text(json.dumps(config))
    text, err, _ = report_of(ext)
    assert text.count(" x 1") == 2 and "left out a duplicate" not in err


def strip_newer_keys(folder: Path) -> None:
    """config.json as a tooluse from before condition fingerprints wrote it."""
    path = folder / "config.json"
    config = json.loads(path.read_text())
    for key in ("condition_fingerprint", "profile_values", "rule_options", "architecture",
                "goals", "module_epsilon", "choice_epsilon", "condition_learning",
                "exploration_noise", "deviation_neighbours", "local_interest_neighbours",
                "sagg_riac", "exploration_grids"):
        config.pop(key, None)
    path.write_text(json.dumps(config))


def test_a_built_in_s_older_runs_pool_with_its_newer_ones(tooluse, tmp_path):
    """A sweep made by an earlier tooluse and grown by this one is one experiment."""
    ext = tmp_path / "ext"
    sweep(tooluse, ext, "H1,H0-MB", 3)
    for cond in ("H1", "H0-MB"):
        for k in (0, 1):
            strip_newer_keys(ext / cond / f"trial-{k:02d}")
    text, err, tests = report_of(ext)
    assert "H1 x 3" in text and "H0-MB x 3" in text
    assert set(zip(tests["a"], tests["b"])) == {("H0-MB", "H1")}  # the draft's pair, by name
    # Was: H1 [..] x 2, H1 [..] x 1, H0-MB [..] x 2, H0-MB [..] x 1, every pair tested.


def deviation_condition(tmp_path: Path) -> Path:
    path = tmp_path / "D.toml"
    path.write_text((ROOT / "assets/conditions/H1.toml").read_text().replace(
        'architecture = "hierarchy"',
        f'architecture = "{ROOT / "assets/architectures/hierarchy.toml"}"') +
        '\n[learning]\ninterest = "deviation"\n')
    return path


def test_a_floor_given_to_some_runs_is_never_pooled(tooluse, tmp_path):
    """A condition file switching to the deviation measure, run with and
    without --competence-floor 0.5: two experiments. Was: one group, seeds
    0-2 twice."""
    d = deviation_condition(tmp_path)
    sweep(tooluse, tmp_path / "s" / "a", str(d), 3)
    sweep(tooluse, tmp_path / "s" / "b", str(d), 3, "--competence-floor", "0.5")
    text, err, _ = report_of(tmp_path / "s")
    assert "left out a duplicate" not in err
    assert text.count("D x 3") == 2 and "D x 6" not in text
    assert "floor 0.5" in text


def test_one_trial_reached_by_two_options_is_counted_once(tooluse, tmp_path):
    """The same file and seed with --interest deviation given, or not (the
    file sets it): the same trial, byte for byte, counted once."""
    d = deviation_condition(tmp_path)
    for out, extra in (("a", []), ("b", ["--interest", "deviation"])):
        tooluse("run", "--condition", d, "--iterations", ITERATIONS, "--seed", 4, "--out",
                tmp_path / "s" / out, *extra)
    assert (tmp_path / "s/a/exploration.csv").read_bytes() == \
        (tmp_path / "s/b/exploration.csv").read_bytes()
    text, err, _ = report_of(tmp_path / "s")
    assert f"{tmp_path / 's' / 'b'}: ran what {tmp_path / 's' / 'a'} ran" in err
    assert text.count("D x 1") == 1
