"""Statistics for any conditions (tooluse_report/tables.py): which pairs the
report tests (the draft's, all pairs, every condition against a reference,
pairs a user names), Holm over the pairs of each space, the effect size
beside every p, a condition file's own [learning] keys making it a
condition of the same setting, and every goal space measured."""

import os
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from tooluse_report import report, stats, tables
from conftest import write_run

ROOT = Path(__file__).resolve().parents[3]
EXAMPLES = ROOT / "assets" / "examples" / "conditions"


def test_the_draft_s_pairs_where_its_conditions_ran():
    pairs, how = tables.choose_pairs(["H1", "H0-GB", "H0-TR", "H1-CL"])
    assert pairs == [("H0-GB", "H0-TR"), ("H1", "H0-GB"), ("H1", "H0-TR"), ("H1", "H1-CL")]
    assert how == "the pairs the draft discusses"


def test_all_pairs_where_none_of_the_draft_s_pairs_ran():
    pairs, how = tables.choose_pairs(["H1", "mine", "yours"])
    assert pairs == [("H1", "mine"), ("H1", "yours"), ("mine", "yours")]
    assert how == "every pair of conditions"
    # Was: PAIRS only, so none of these.


def test_a_user_condition_beside_the_draft_s_is_tested_against_every_one():
    pairs, how = tables.choose_pairs(["H0-GB", "H1", "mine"])
    assert pairs == [("H1", "H0-GB"), ("H0-GB", "mine"), ("H1", "mine")]
    assert "every pair with a condition it does not name" in how


def test_a_reference_or_named_pairs():
    assert tables.choose_pairs(["H1", "a", "b"], reference="b")[0] == [("b", "H1"), ("b", "a")]
    pairs, how = tables.choose_pairs(["H1", "a", "b"], pairs=[("a", "b"), ("a", "b")])
    assert pairs == [("a", "b")] and how == "the pairs given (--pairs)"
    # A pair whose conditions did not both run under a setting is left to the others.
    pairs, how = tables.choose_pairs(["H1", "a"], pairs=[("a", "b"), ("H1", "a")])
    assert pairs == [("H1", "a")] and "those whose two conditions ran here" in how
    assert tables.choose_pairs(["H1", "a"], reference="b")[0] == []


def user_sweep(root: Path):
    """H1 and two users' conditions, three trials each, final exploration known."""
    finals = {"H1": [0.30, 0.31, 0.32], "mine": [0.10, 0.11, 0.12], "yours": [0.5, 0.6, 0.7]}
    for cond, hands in finals.items():
        for k, hand in enumerate(hands):
            write_run(root / cond / f"trial-{k:02d}", cond, k,
                      {"hand": hand, "stick1": 0.01, "stick2": 0.02, "object": 0.01 * (k + 1),
                       "boxes": 0.0})
    return finals


def test_any_conditions_get_their_tests_with_holm_and_effect_sizes(tmp_path):
    finals = user_sweep(tmp_path / "s")
    text = report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None).read_text()
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    hand = t[t["space"] == "hand"]
    assert list(zip(hand["a"], hand["b"])) == [("H1", "mine"), ("H1", "yours"),
                                               ("mine", "yours")]
    expected = [stats.mann_whitney(finals[a], finals[b]) for a, b in zip(hand["a"], hand["b"])]
    assert list(hand["p"]) == pytest.approx([e.p for e in expected])
    assert list(hand["rank_biserial"]) == pytest.approx([e.rank_biserial for e in expected])
    assert list(hand["p_holm"]) == pytest.approx(stats.holm([e.p for e in expected]))
    assert "Pairs: every pair of conditions." in text
    assert "rank_biserial" in text  # the effect size beside every p
    assert "The draft's claims" not in text


def test_reference_and_pairs_through_the_command(tmp_path):
    binary = os.environ.get("TOOLUSE_BIN")
    if not binary:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it)")
    user_sweep(tmp_path / "s")

    def run(*args):
        return subprocess.run([binary, "report", str(tmp_path / "s"), "--out",
                               str(tmp_path / "r"), *args], capture_output=True, text=True)
    assert run("--reference", "yours").returncode == 0
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    assert set(zip(t["a"], t["b"])) == {("yours", "H1"), ("yours", "mine")}
    assert run("--pairs", "mine:H1").returncode == 0
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    assert set(zip(t["a"], t["b"])) == {("mine", "H1")}
    assert len(t) == 5  # one row per space
    for args, message in ((["--reference", "H2"], "--reference: 'H2' is not a condition of the "
                                                    "runs under"),
                          (["--pairs", "mine"], "--pairs: 'mine' is not a pair A:B"),
                          (["--pairs", "mine:mine"], "compares a condition with itself"),
                          (["--pairs", "mine:H1", "--reference", "H1"], "excludes")):
        r = run(*args)
        assert r.returncode == 1, args
        assert r.stderr.startswith("tooluse: error: ") and message in r.stderr, r.stderr
        assert r.stderr.count("\n") == 1


def test_a_condition_s_own_learning_rule_makes_it_a_condition_of_the_setting(tmp_path):
    """H1 and a file with [learning] interest = "deviation", swept together:
    one setting (what the sweep's flags chose), two conditions, tested."""
    binary = os.environ.get("TOOLUSE_BIN")
    if not binary:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it)")
    mine = tmp_path / "H1-deviation.toml"
    mine.write_text((ROOT / "assets/conditions/H1.toml").read_text().replace(
        'architecture = "hierarchy"',
        f'architecture = "{ROOT / "assets/architectures/hierarchy.toml"}"') +
        '\n[learning]\ninterest = "deviation"\n')
    r = subprocess.run([binary, "sweep", "--conditions", f"H1,{mine}", "--trials", "2",
                        "--iterations", "300", "--jobs", "2", "--out", str(tmp_path / "s")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None).read_text()
    assert "in 1 setting(s)" in text  # was: 2, H1-deviation compared with H1 in a bar chart
    assert '| interest = "deviation" |' in text
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    assert set(zip(t["a"], t["b"])) == {("H1", "H1-deviation")}


def test_a_goal_space_beyond_the_five_is_measured_and_tested(tmp_path):
    """F-RGB and F-AGB babble in hand+stick1: its grid's column, curves and tests."""
    binary = os.environ.get("TOOLUSE_BIN")
    if not binary:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it)")
    r = subprocess.run([binary, "sweep", "--conditions", "F-RGB,F-AGB,F-RmB", "--trials", "3",
                        "--iterations", "300", "--profile", "cogsci2016", "--jobs", "2",
                        "--out", str(tmp_path / "s")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None).read_text()
    summary = pd.read_csv(tmp_path / "r" / "exploration_final.csv")
    assert set(summary[summary["space"] == "hand+stick1"]["condition"]) == {"F-RGB", "F-AGB"}
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    assert set(zip(t[t["space"] == "hand+stick1"]["a"], t[t["space"] == "hand+stick1"]["b"])) \
        == {("F-RGB", "F-AGB")}
    assert "`hand+stick1`" in text
