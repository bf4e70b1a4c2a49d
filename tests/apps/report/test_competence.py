"""Competence on test goals in the report (tooluse_report/competence.py): the
curves' numbers computed by hand on a tiny sweep, the tests against scipy
with Holm over the pairs, a unit per goal set and answer rule, goal sets of
one name that differ never pooled, a set not answered by a rule without data
for it, trials evaluated at other checkpoints left out of the comparison and
named, the rest of the report unchanged by it, damaged files refused by
name, and real run folders of the tooluse binary (TOOLUSE_BIN)."""

import json
import os
import re
import subprocess
from pathlib import Path

import matplotlib.figure
import numpy as np
import pandas as pd
import pytest
from matplotlib import image
from scipy import stats as sps

from conftest import fingerprint_of, write_competence, write_run
from test_unchanged import expected, normalised
from tooluse_report import figures, report

FINAL = {"hand": 0.3, "stick1": 0.01, "stick2": 0.02, "object": 0.01, "boxes": 0.1}
# Per trial and checkpoint, the errors of a set's three goals; their medians
# are the second value, said beside each.
ERRORS = {
    "H1": [{0: [0.9, 0.7, 0.5], 1000: [0.1, 0.2, 0.4]},      # medians 0.7, 0.2
           {0: [1.0, 0.8, 0.6], 1000: [0.5, 0.3, 0.3]},      # 0.8, 0.3
           {0: [0.2, 0.4, 0.6], 1000: [0.0, 0.05, 0.1]}],    # 0.4, 0.05
    "H1-CL": [{0: [0.3, 0.6, 0.9], 1000: [0.1, 0.1, 0.2]},   # 0.6, 0.1
              {0: [0.5, 0.5, 0.5], 1000: [0.8, 0.2, 0.1]},   # 0.5, 0.2
              {0: [0.7, 0.9, 0.8], 1000: [0.4, 0.9, 0.3]},   # 0.8, 0.4
              {0: [1.0, 0.9, 0.1], 1000: [0.8, 1.0, 0.2]}],  # 0.9, 0.8
}


def tiny_sweep(root: Path) -> None:
    """H1 x 3 and H1-CL x 4 with the errors above in set 'object'; H0-MB x 2
    without competence files."""
    for cond, trials in ERRORS.items():
        for k, errors in enumerate(trials):
            folder = root / cond / f"trial-{k:02d}"
            write_run(folder, cond, k, FINAL)
            write_competence(folder, {"object": errors})
    for k in range(2):
        write_run(root / "H0-MB" / f"trial-{k:02d}", "H0-MB", k, FINAL)


def test_the_curves_are_the_median_and_iqr_of_the_per_trial_medians(tmp_path):
    tiny_sweep(tmp_path / "s")
    text = report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None).read_text()
    curves = pd.read_csv(tmp_path / "r" / "competence_curves.csv")
    assert list(curves.columns) == ["setting", "condition", "set", "answer", "space",
                                    "iteration", "trials", "median", "q25", "q75"]
    got = {(r.condition, r.iteration): (r.trials, r.median, r.q25, r.q75)
           for r in curves.itertuples()}
    # H1 at 0: medians 0.7, 0.8, 0.4 -> sorted 0.4, 0.7, 0.8: the median 0.7, the
    # 25th percentile halfway from 0.4 to 0.7, the 75th halfway from 0.7 to 0.8.
    assert got[("H1", 0)] == (3, pytest.approx(0.7), pytest.approx(0.55), pytest.approx(0.75))
    # at 1000: 0.05, 0.2, 0.3.
    assert got[("H1", 1000)] == (3, pytest.approx(0.2), pytest.approx(0.125),
                                 pytest.approx(0.25))
    # H1-CL at 0: 0.5, 0.6, 0.8, 0.9: the median between 0.6 and 0.8; the 25th
    # percentile at rank 0.75 (0.5 + 0.75 x 0.1), the 75th at rank 2.25.
    assert got[("H1-CL", 0)] == (4, pytest.approx(0.7), pytest.approx(0.575),
                                 pytest.approx(0.825))
    # at 1000: 0.1, 0.2, 0.4, 0.8.
    assert got[("H1-CL", 1000)] == (4, pytest.approx(0.3), pytest.approx(0.175),
                                    pytest.approx(0.5))
    assert len(got) == 4, "H0-MB has no competence data: no curve"
    assert set(curves["set"]) == {"object"} and set(curves["space"]) == {"object"}
    assert set(curves["answer"]) == {"exploit"}
    per_trial = pd.read_csv(tmp_path / "r" / "competence_per_trial.csv")
    h1 = per_trial[(per_trial["condition"] == "H1") & (per_trial["iteration"] == 1000)]
    assert list(h1["median"]) == pytest.approx([0.2, 0.3, 0.05])
    assert list(h1["seed"]) == [0, 1, 2] and set(per_trial["goals"]) == {3}
    # The last checkpoint's table, in report.md too.
    final = pd.read_csv(tmp_path / "r" / "competence_final.csv")
    assert list(zip(final["condition"], final["iteration"], final["trials"])) == [
        ("H1", 1000, 3), ("H1-CL", 1000, 4)]
    assert "| object | exploit | object | 1000 | H1 | 3 | 0.2 [0.125, 0.25] |" in text
    assert "| object | exploit | object | 1000 | H1-CL | 4 | 0.3 [0.175, 0.5] |" in text
    assert "Trials with competence data: H0-MB 0 of 2, H1 3 of 3, H1-CL 4 of 4." in text
    assert (f"- `object (exploit)`: 3 goals in `object` (`{fingerprint_of('object')}`); "
            "exploit: the learner's own models, without exploration noise. Trials with data: "
            "H0-MB 0 of 2, H1 3 of 3, H1-CL 4 of 4.") in text
    assert "**Lower error is better.**" in text


def test_the_figure_has_a_panel_per_set_and_a_line_per_condition(tmp_path, monkeypatch):
    root = tmp_path / "s"
    tiny_sweep(root)
    for cond, trials in ERRORS.items():  # both rules, and a second set answered by one
        for k, errors in enumerate(trials):
            write_competence(root / cond / f"trial-{k:02d}",
                             {"object": {"exploit": errors, "dataset": errors},
                              "hand": {"dataset": {0: [0.3, 0.2], 1000: [0.1, 0.1]}}},
                             spaces={"hand": "hand_end"})
    drawn = []
    monkeypatch.setattr(figures.plt, "close", lambda fig: drawn.append(fig))
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    png = next((tmp_path / "r" / "figures").glob("competence-*.png"))
    assert f"figures/{png.name}" in text
    pixels = image.imread(png)
    assert pixels.shape[0] > 200 and pixels.std() > 0.01
    fig = next(f for f in drawn if f.texts and "Competence on test goals" in f.texts[0].get_text())
    # A row per set, a column per rule; hand has no exploit panel.
    assert [ax.get_title() for ax in fig.axes] == [
        "object (exploit): $S_{Object}$", "object (dataset): $S_{Object}$",
        "hand (dataset): hand_end"]
    assert [ax.get_subplotspec().get_geometry()[2] for ax in fig.axes] == [0, 1, 3]
    for ax in fig.axes:
        lines = {line.get_label(): line for line in ax.get_lines()}
        assert sorted(lines) == ["H1", "H1-CL"]
        for cond, line in lines.items():
            assert line.get_color() == figures.colour_of(cond)
        assert len(ax.collections) == 2, "an IQR band per condition"
    h1 = {line.get_label(): line for line in fig.axes[0].get_lines()}["H1"]
    assert list(h1.get_xdata()) == [0, 1000]
    assert list(h1.get_ydata()) == pytest.approx([0.7, 0.2])


def three_conditions(root: Path, medians: dict) -> None:
    """One trial per value of medians[condition], set 'object' of one goal
    (so the value is the trial's median) at checkpoints 0 and 1000."""
    for cond, values in medians.items():
        for k, v in enumerate(values):
            folder = root / cond / f"trial-{k:02d}"
            write_run(folder, cond, k, FINAL)
            write_competence(folder, {"object": {0: [1.0], 1000: [v]}})


MEDIANS = {"H0-MB": [0.9, 0.8, 0.85, 0.95], "H1": [0.1, 0.2, 0.15, 0.3],
           "H1-CL": [0.25, 0.35, 0.4, 0.5]}


def holm(p: list[float]) -> list[float]:
    """Holm's step-down, written out: the k-th smallest p times (m - k), never
    below the one before, at most 1."""
    order = sorted(range(len(p)), key=lambda i: p[i])
    out, running = [0.0] * len(p), 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (len(p) - k) * p[i]))
        out[i] = running
    return out


def test_the_tests_are_scipy_s_with_holm_over_the_pairs_of_a_set(tmp_path):
    three_conditions(tmp_path / "s", MEDIANS)
    text = report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None).read_text()
    t = pd.read_csv(tmp_path / "r" / "competence_tests.csv")
    # The exploration tests' pairs: the draft's among these three.
    assert list(zip(t["a"], t["b"])) == [("H0-MB", "H1"), ("H0-MB", "H1-CL"), ("H1", "H1-CL")]
    assert set(t["iteration"]) == {1000} and set(t["set"]) == {"object"}
    assert list(t.columns[:7]) == ["setting", "set", "answer", "space", "iteration", "a", "b"]
    assert set(t["answer"]) == {"exploit"}
    ref = [sps.mannwhitneyu(MEDIANS[a], MEDIANS[b], alternative="two-sided")
           for a, b in zip(t["a"], t["b"])]
    assert list(t["U"]) == [r.statistic for r in ref]
    assert list(t["p"]) == pytest.approx([r.pvalue for r in ref], rel=1e-12)
    assert list(t["p_holm"]) == pytest.approx(holm([r.pvalue for r in ref]), rel=1e-12)
    assert list(t["rank_biserial"]) == pytest.approx(
        [2 * r.statistic / 16 - 1 for r in ref])
    assert list(t["median_a"]) == pytest.approx([np.median(MEDIANS[a]) for a in t["a"]])
    assert list(t["n_a"]) == [4, 4, 4]
    assert "Mann-Whitney U tests of the per-trial median errors" in text
    assert "Pairs: the pairs the draft discusses." in text
    # --pairs and --reference choose them as for the exploration tests.
    report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None,
                        pairs=[("H1-CL", "H1")])
    t = pd.read_csv(tmp_path / "r" / "competence_tests.csv")
    assert list(zip(t["a"], t["b"])) == [("H1-CL", "H1")]
    assert t["p_holm"].iloc[0] == pytest.approx(t["p"].iloc[0])  # a family of one
    report.write_report(tmp_path / "s", tmp_path / "r", tooluse=None, reference_condition="H1")
    t = pd.read_csv(tmp_path / "r" / "competence_tests.csv")
    assert list(zip(t["a"], t["b"])) == [("H1", "H0-MB"), ("H1", "H1-CL")]


def test_sets_of_one_name_that_differ_are_reported_apart_never_pooled(tmp_path, capsys):
    root = tmp_path / "s"
    three_conditions(root, MEDIANS)
    odd = root / "H1" / "trial-03"
    write_competence(odd, {"object": {0: [1.0], 1000: [0.7]}},
                     fingerprints={"object": "fnv1a64:0123456789abcdef"})
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    err = capsys.readouterr().err
    curves = pd.read_csv(tmp_path / "r" / "competence_curves.csv")
    main = curves[curves["set"] == f"object [{fingerprint_of('object')[len('fnv1a64:'):][:8]}]"]
    apart = curves[curves["set"] == "object [01234567]"]
    assert len(main) and len(apart)
    h1 = main[(main["condition"] == "H1") & (main["iteration"] == 1000)].iloc[0]
    assert h1["trials"] == 3 and h1["median"] == pytest.approx(np.median([0.1, 0.2, 0.15]))
    assert apart[["condition", "iteration", "trials", "median"]].values.tolist() == [
        ["H1", 0, 1, 1.0], ["H1", 1000, 1, 0.7]]
    # Named, on stderr and in report.md.
    line = [l for l in err.splitlines() if str(odd) in l]
    assert len(line) == 1, err
    assert line[0].startswith("tooluse report: competence (paper, analytic")
    assert ("its goal set 'object' (fnv1a64:0123456789abcdef) is not that of the other 11 "
            "trial(s)") in line[0]
    assert "reported apart, as `object [01234567]`" in line[0]
    assert f"- {odd} (H1, seed 3): its goal set 'object'" in text
    assert "- `object [01234567] (exploit)`: 1 goal in `object`" in text
    # The same set answered by another rule is another unit, not a set apart.
    write_competence(odd, {"object": {"dataset": {0: [1.0], 1000: [0.7]}}})
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    curves = pd.read_csv(tmp_path / "r" / "competence_curves.csv")
    assert set(zip(curves["set"], curves["answer"])) == {("object", "exploit"),
                                                         ("object", "dataset")}
    assert "apart" not in capsys.readouterr().err
    assert "Trials with data: H0-MB 4 of 4, H1 3 of 4, H1-CL 4 of 4." in text
    assert "Trials with data: H0-MB 0 of 4, H1 1 of 4, H1-CL 0 of 4." in text


def test_fingerprints_alike_in_their_first_digits_are_still_told_apart(tmp_path):
    root = tmp_path / "s"
    three_conditions(root, {"H1": [0.1, 0.2, 0.3]})
    write_competence(root / "H1" / "trial-02", {"object": {0: [1.0], 1000: [0.9]}},
                     fingerprints={"object": fingerprint_of("object")[:-1] + "f"})
    report.write_report(root, tmp_path / "r", tooluse=None)
    curves = pd.read_csv(tmp_path / "r" / "competence_curves.csv")
    last = curves[curves["iteration"] == 1000]
    assert sorted(last["trials"]) == [1, 2] and len(set(last["set"])) == 2
    assert last["median"].max() == pytest.approx(0.9)


def test_a_trial_evaluated_at_other_checkpoints_is_left_out_of_the_comparison(tmp_path,
                                                                             capsys):
    root = tmp_path / "s"
    three_conditions(root, MEDIANS)
    odd = root / "H1-CL" / "trial-01"
    write_competence(odd, {"object": {0: [1.0], 500: [0.6]}}, evaluate_at=[0, 500])
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    err = capsys.readouterr().err
    final = pd.read_csv(tmp_path / "r" / "competence_final.csv").set_index("condition")
    assert final.loc["H1-CL", "trials"] == 3 and final.loc["H1-CL", "iteration"] == 1000
    assert final.loc["H1-CL", "median"] == pytest.approx(np.median([0.25, 0.4, 0.5]))
    t = pd.read_csv(tmp_path / "r" / "competence_tests.csv")
    row = t[(t["a"] == "H1") & (t["b"] == "H1-CL")].iloc[0]
    assert row["n_b"] == 3
    assert row["U"] == sps.mannwhitneyu(MEDIANS["H1"], [0.25, 0.4, 0.5]).statistic
    # Its checkpoints are in the curves: at 0 with the others, alone at 500.
    curves = pd.read_csv(tmp_path / "r" / "competence_curves.csv")
    cl = curves[curves["condition"] == "H1-CL"].set_index("iteration")["trials"].to_dict()
    assert cl == {0: 4, 500: 1, 1000: 3}
    said = (f"{odd} (H1-CL, seed 1): `object (exploit)` evaluated at 0, 500, not at 1000: "
            "left out of its comparison")
    assert f"tooluse report: competence (paper, analytic, informative/progress, N=1000): " \
           f"{said}\n" in err
    assert f"- {said}" in text


def test_the_rest_of_the_report_is_unchanged_by_competence(sweep, tmp_path):
    """The sweep of test_unchanged.py, its runs given competence files: the
    report is the one without them, with the competence part added."""
    root = sweep[0]
    for folder in root.glob("*/trial-*"):
        write_competence(folder, {"object": {0: [0.5, 0.4], 1000: [0.2, 0.1]}})
    text = normalised(report.write_report(root, tmp_path / "r", tooluse=None).read_text(), root)
    start = text.index("### Competence on test goals")
    end = text.index("### ", start + 4)
    without = text[:start] + text[end:]
    before = expected("report.md").read_text()
    files = [l for l in without.splitlines() if l.startswith("Tables as CSV beside this file")]
    assert len(files) == 1
    assert "`competence_curves.csv`, `competence_final.csv`, `competence_per_trial.csv`, " \
           "`competence_tests.csv`" in files[0]
    assert (re.sub(r"`competence_\w+\.csv`, ", "", without) == before)


@pytest.fixture
def no_pngs(monkeypatch):
    """Figures drawn but not written: most of a refused report's time, and not
    what these tests look at."""
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", lambda self, *a, **k: None)


def refused(root: Path, match: str, capsys) -> None:
    """`tooluse report root` ends with exit 1 and one line naming the file;
    nothing is written."""
    assert report.main([str(root), "--out", str(root / "report")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("tooluse: error: ") and err.count("\n") == 1, err
    assert re.search(match, err), err
    assert not (root / "report").exists()


TABLE_DAMAGES = [
    # (what is done to competence.csv's text, what the message says)
    (lambda t: t.replace("iteration,set,space,goal,answer,error,module,tool",
                         "iteration,set,space,goal,answer,err,module,tool"),
     r"competence.csv: unexpected header \['iteration', 'set', 'space', 'goal', 'answer', "
     r"'err', 'module', 'tool'\] \(expected \['iteration', 'set', 'space', 'goal', 'answer', "
     r"'error', "),
    # The provisional format, without the answer column.
    (lambda t: t.replace(",exploit,", ",").replace(",answer,", ","),
     r"competence.csv: unexpected header \['iteration', 'set', 'space', 'goal', 'error', "),
    (lambda t: t.replace(",0.15,", ",abc,"),
     r"competence.csv:5: column 'error' holds a value that is not a finite number \('abc'\)"),
    (lambda t: t.replace(",0.15,", ",nan,"),
     r"competence.csv:5: column 'error' holds a value that is not a finite number \('nan'\)"),
    (lambda t: t.replace(",0.15,", ",,"),
     r"competence.csv:5: column 'error' holds a value that is not a finite number \(''\)"),
    (lambda t: t.replace(",0.15,", ",-0.15,"),
     r"competence.csv:5: column 'error' holds a negative value \('-0.15'\): an error is a "
     r"distance, >= 0"),
    (lambda t: t.replace("1000,object,object,0,", "1000,object,object,0.5,"),
     r"competence.csv:4: column 'goal' holds a value that is not an integer >= 0 \('0.5'\)"),
    (lambda t: t.replace("1000,object,object,0,", "x,object,object,0,"),
     r"competence.csv:4: column 'iteration' holds a value that is not an integer >= 0 "
     r"\('x'\)"),
    (lambda t: t.replace("1000,object,object,0,", "1000,objet,object,0,"),
     r"competence.csv:4: set 'objet' is not one of the sets of competence.json \(object\)"),
    (lambda t: t.replace("1000,object,object,0,", "1000,object,hand,0,"),
     r"competence.csv:4: set 'object' is in space 'hand', competence.json puts it in 'object'"),
    (lambda t: t.replace("1000,object,object,0,", "999,object,object,0,"),
     r"competence.csv:4: iteration 999 is not one of competence.json's evaluate_at"),
    (lambda t: t.replace("1000,object,object,1,exploit,", "1000,object,object,1,dataset,"),
     r"competence.csv:5: answer 'dataset' of set 'object' is not one of the set's answers in "
     r"competence.json \(exploit\)"),
    (lambda t: t.replace("1000,object,object,1,", "1000,object,object,2,"),
     r"competence.csv:5: goal 2 of set 'object': the set has 2 goals \(competence.json\), 0..1"),
    (lambda t: t.replace("1000,object,object,1,", "1000,object,object,0,"),
     r"competence.csv:5: goal 0 of set 'object' \(exploit\) at iteration 1000 appears "
     r"twice"),
    (lambda t: "\n".join(t.splitlines()[:-1]) + "\n",
     r"competence.csv: iteration 1000 holds 1 of the 2 goals of set 'object' answered by "
     r"'exploit' \(competence.json lists the checkpoint and the set's answer\)"),
    (lambda t: t + "\n1000,object,object,2,exploit,0.1,mod3,stick1\n",
     r"competence.csv:6: column 'iteration' holds a value that is not an integer >= 0 \(''\)"),
    (lambda t: t + "1000,object,object,2,exploit,0.1,mod3,stick1,extra\n",
     r"competence.csv: cannot read the table: Error tokenizing data"),
    (lambda t: "", r"competence.csv: cannot read the table: No columns to parse from file"),
    (lambda t: t.replace("0,object,object,0,exploit,0.9,none,\n",
                         "0,object,object,0,exploit,0.9,none,,\n"),
     r"competence.csv:2: more fields than the header's 8"),
]


@pytest.mark.parametrize("damage,match", TABLE_DAMAGES,
                         ids=["header", "provisional-header", "error-text", "error-nan",
                              "error-empty", "error-negative", "goal-real", "iteration-text",
                              "unknown-set", "other-space", "unlisted-iteration",
                              "unlisted-answer", "goal-beyond-count", "goal-twice",
                              "last-line-cut", "blank-line", "extra-field", "empty-file",
                              "extra-field-first"])
def test_a_damaged_competence_table_is_refused_by_name(tmp_path, no_pngs, capsys, damage, match):
    root = tmp_path / "s"
    three_conditions(root, {"H1": [0.1, 0.2], "H1-CL": [0.3, 0.4]})
    trial = root / "H1-CL" / "trial-01"
    write_competence(trial, {"object": {0: [0.9, 0.8], 1000: [0.1, 0.15]}})
    table = trial / "competence.csv"
    assert table.read_text().splitlines()[4] == "1000,object,object,1,exploit,0.15,mod3,stick1"
    table.write_text(damage(table.read_text()))
    refused(root, re.escape(str(trial)) + "/" + match, capsys)


EVALUATION_DAMAGES = [
    (lambda e: e.update(evaluate_at=[1000, 0]),
     r"competence.json: 'evaluate_at' is \[1000, 0\], expected a list of iterations >= 0 in "
     r"increasing order"),
    (lambda e: e.update(evaluate_at="0,1000"), r"competence.json: 'evaluate_at' is \"0,1000\""),
    (lambda e: e.update(sets={"object": 1}), r"competence.json: 'sets' is \{\"object\": 1\}, "
                                              r"expected a list of goal sets"),
    (lambda e: e["sets"][0].update(count=0),
     r"competence.json: 'sets\[0\].count' is 0, expected a number of goals >= 1"),
    (lambda e: e["sets"][0].pop("fingerprint"),
     r"competence.json: 'sets\[0\].fingerprint' is null, expected a fingerprint"),
    (lambda e: e["sets"].append(dict(e["sets"][0])),
     r"competence.json: 'sets\[1\].name' is \"object\", expected a name no other set has"),
    # The provisional format: one answer for the whole evaluation.
    (lambda e: e.update(answer=e.pop("answers")[0]),
     r"competence.json: 'answers' is null, expected a list of distinct answer rules"),
    (lambda e: e.update(answers=["exploit", "exploit"]),
     r"competence.json: 'answers' is \[\"exploit\", \"exploit\"\], expected a list of distinct"),
    (lambda e: e["sets"][0].pop("answers"),
     r"competence.json: 'sets\[0\].answers' is null, expected a list of distinct rules of "
     r"'answers' \(exploit\)"),
    (lambda e: e["sets"][0].update(answers=["dataset"]),
     r"competence.json: 'sets\[0\].answers' is \[\"dataset\"\], expected a list of distinct "
     r"rules of 'answers' \(exploit\)"),
    (lambda e: e.update(not_evaluated="object"),
     r"competence.json: 'not_evaluated' is \"object\", expected a list of sentences"),
]


@pytest.mark.parametrize("damage,match", EVALUATION_DAMAGES,
                         ids=["evaluate_at-order", "evaluate_at-text", "sets-object",
                              "count-0", "no-fingerprint", "a-name-twice", "no-answers",
                              "answers-twice", "no-set-answers", "set-answer-not-asked",
                              "not_evaluated-text"])
def test_a_damaged_evaluation_is_refused_by_name(tmp_path, no_pngs, capsys, damage, match):
    root = tmp_path / "s"
    three_conditions(root, {"H1": [0.1, 0.2]})
    path = root / "H1" / "trial-00" / "competence.json"
    evaluation = json.loads(path.read_text())
    damage(evaluation)
    path.write_text(json.dumps(evaluation))
    refused(root, re.escape(str(path)) + ": " + match[len("competence.json: "):], capsys)


def test_one_competence_file_without_the_other_is_refused_by_name(tmp_path, no_pngs, capsys):
    root = tmp_path / "s"
    three_conditions(root, {"H1": [0.1, 0.2]})
    trial = root / "H1" / "trial-01"
    (trial / "competence.json").unlink()
    refused(root, re.escape(str(trial / "competence.json")) + r": cannot read the competence "
                  r"evaluation: no such file", capsys)
    (trial / "competence.csv").unlink()
    write_competence(trial, {"object": {0: [1.0], 1000: [0.5]}})
    (trial / "competence.csv").unlink()
    refused(root, re.escape(str(trial / "competence.csv")) + r": cannot read the table: no "
                  r"such file", capsys)
    (trial / "competence.json").write_text("[]")
    (trial / "competence.csv").write_text("iteration,set,space,goal,answer,error,module,tool\n")
    refused(root, re.escape(str(trial / "competence.json")) + r": cannot read the competence "
                  r"evaluation: expected a JSON object, found list", capsys)


def test_an_evaluation_without_checkpoints_is_said_not_drawn(tmp_path):
    root = tmp_path / "s"
    three_conditions(root, {"H1": [0.1, 0.2]})
    for trial in ("trial-00", "trial-01"):
        folder = root / "H1" / trial
        write_competence(folder, {"object": {0: [1.0]}}, evaluate_at=[])
        (folder / "competence.csv").write_text(
            "iteration,set,space,goal,answer,error,module,tool\n")
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    assert "Trials with competence data: H1 2 of 2.\n\nNo goal set was evaluated at any " \
           "checkpoint." in text
    assert not list((tmp_path / "r").glob("competence_*.csv"))
    assert not list((tmp_path / "r" / "figures").glob("competence-*"))


def test_no_pairs_to_test_is_said(tmp_path):
    root = tmp_path / "s"
    three_conditions(root, {"H1": [0.1, 0.2], "H1-CL": [0.3, 0.4]})
    for k, v in enumerate([0.3, 0.4]):  # H1-CL on another set: no set of two conditions
        write_competence(root / "H1-CL" / f"trial-0{k}", {"object": {0: [1.0], 1000: [v]}},
                         fingerprints={"object": "fnv1a64:feedfacecafebeef"})
    for pairs in (None, [("H1", "H1-CL")]):
        text = report.write_report(root, tmp_path / "r", tooluse=None, pairs=pairs).read_text()
        assert ("Mann-Whitney U tests: none, no unit (goal set and rule) was evaluated in two "
                "conditions.") in text
        assert not (tmp_path / "r" / "competence_tests.csv").exists()
    # A pair given whose condition ran without competence files.
    three_conditions(tmp_path / "t", {"H1": [0.1, 0.2], "H1-CL": [0.3, 0.4]})
    write_run(tmp_path / "t" / "H0-MB" / "trial-00", "H0-MB", 0, FINAL)
    text = report.write_report(tmp_path / "t", tmp_path / "r", tooluse=None,
                               pairs=[("H1", "H0-MB")]).read_text()
    assert ("Mann-Whitney U tests: pairs the pairs given (--pairs), those whose two conditions "
            "have competence data at the checkpoint: none could be tested.") in text
    text = report.write_report(tmp_path / "t", tmp_path / "r", tooluse=None,
                               reference_condition="H0-MB").read_text()
    assert ("Mann-Whitney U tests: pairs every condition against H0-MB (--reference), whose "
            "trials have no competence data at the checkpoint: none could be tested.") in text


UNASKED = ("no module of the architecture 'hierarchy' (condition H1-CL) has the space 'object' "
           "in its output, so its learner cannot be asked the goals of the set 'object'; "
           "--answer dataset asks the trial's data instead")


def test_each_rule_is_a_unit_pooled_only_where_the_set_was_answered_by_it(tmp_path):
    """H1's set answered by both rules, H1-CL's by dataset alone (its exploit
    in not_evaluated): the exploit unit is H1's alone, the dataset unit pools
    and tests both."""
    root = tmp_path / "s"
    dataset = {"H1": [0.3, 0.4], "H1-CL": [0.6, 0.8]}
    for k in range(2):
        h1 = root / "H1" / f"trial-{k:02d}"
        write_run(h1, "H1", k, FINAL)
        write_competence(h1, {"object": {"exploit": {0: [1.0], 1000: [0.1 + k / 10]},
                                         "dataset": {0: [0.9], 1000: [dataset["H1"][k]]}}})
        cl = root / "H1-CL" / f"trial-{k:02d}"
        write_run(cl, "H1-CL", k, FINAL)
        write_competence(cl, {"object": {"dataset": {0: [0.9], 1000: [dataset["H1-CL"][k]]}}},
                         answers=["exploit", "dataset"], not_evaluated=[UNASKED])
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    final = pd.read_csv(tmp_path / "r" / "competence_final.csv")
    assert final[["answer", "condition", "trials"]].values.tolist() == [
        ["exploit", "H1", 2], ["dataset", "H1", 2], ["dataset", "H1-CL", 2]]
    assert final["median"].tolist() == pytest.approx([0.15, 0.35, 0.7])
    t = pd.read_csv(tmp_path / "r" / "competence_tests.csv")
    assert t[["set", "answer", "a", "b", "n_a", "n_b"]].values.tolist() == [
        ["object", "dataset", "H1", "H1-CL", 2, 2]]
    assert t["U"].iloc[0] == sps.mannwhitneyu(dataset["H1"], dataset["H1-CL"]).statistic
    assert ("- `object (exploit)`: 1 goal in `object` (`" + fingerprint_of("object") + "`); "
            "exploit: the learner's own models, without exploration noise. Trials with data: "
            "H1 2 of 2, H1-CL 0 of 2.") in text
    assert ("- `object (dataset)`: 1 goal in `object` (`" + fingerprint_of("object") + "`); "
            "dataset: the nearest of everything the trial did (a nearest-neighbour model over "
            "all its iterations), the authors' measure of their next study. Trials with data: "
            "H1 2 of 2, H1-CL 2 of 2.") in text
    assert f"Not asked (competence.json's `not_evaluated`):\n\n- H1-CL, 2 of 2 trials: " \
           f"{UNASKED}\n" in text
    assert "| object | dataset | object | 1000 | H1-CL | 2 | 0.7 [0.65, 0.75] |" in text
    # A set answered by both rules must hold both at every checkpoint.
    table = root / "H1" / "trial-01" / "competence.csv"
    table.write_text("".join(line for line in table.read_text().splitlines(keepends=True)
                             if not line.startswith("1000,object,object,0,dataset,")))
    with pytest.raises(report.ReportError, match=re.escape(
            f"{table}: iteration 1000 holds 0 of the 1 goals of set 'object' answered by "
            "'dataset'")):
        report.write_report(root, tmp_path / "r2", tooluse=None)


@pytest.fixture(scope="module")
def real_sweep(tmp_path_factory):
    """Run folders of the tooluse binary, evaluated by both rules: H1 and
    H0-MB x 2 trials (paper), and F-RGB x 2 (cogsci2016), which cannot be
    asked the object set by exploit."""
    binary = os.environ.get("TOOLUSE_BIN")
    if not binary:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it): this test runs real trials")
    root = tmp_path_factory.mktemp("competence") / "s"
    evaluate = ["--iterations", "3000", "--evaluate-at", "0,1500,3000",
                "--answer", "exploit,dataset"]
    for condition, profile in (("H1", "paper"), ("H0-MB", "paper"), ("F-RGB", "cogsci2016")):
        for seed in (1, 2):
            r = subprocess.run([binary, "run", "--profile", profile, "--condition", condition,
                                "--seed", str(seed), "--out",
                                str(root / profile / condition / f"trial-{seed}"), *evaluate],
                               capture_output=True, text=True)
            assert r.returncode == 0, r.stderr
    return root


def test_real_runs_are_reported_by_unit(real_sweep, tmp_path):
    text = report.write_report(real_sweep, tmp_path / "r", tooluse=None).read_text()
    per_trial = pd.read_csv(tmp_path / "r" / "competence_per_trial.csv",
                            keep_default_na=False)
    f_rgb = json.loads((real_sweep / "cogsci2016" / "F-RGB" / "trial-1" /
                        "competence.json").read_text())
    assert f_rgb["not_evaluated"] and "answer" not in f_rgb
    # Every trial's medians are those of its own competence.csv, per unit.
    for folder in real_sweep.glob("*/*/trial-*"):
        rows = pd.read_csv(folder / "competence.csv", keep_default_na=False)
        want = rows.groupby(["set", "answer", "iteration"])["error"].median()
        got = per_trial[per_trial["trial"] == str(folder)].set_index(
            ["set", "answer", "iteration"])["median"]
        assert got.sort_index().to_dict() == pytest.approx(want.sort_index().to_dict())
    units = {(c, s, a) for c, s, a in zip(per_trial["condition"], per_trial["set"],
                                          per_trial["answer"])}
    assert {(s, a) for c, s, a in units if c == "F-RGB"} == {
        ("hand", "exploit"), ("hand", "dataset"), ("object", "dataset")}
    assert {(s, a) for c, s, a in units if c == "H1"} == {
        ("hand", "exploit"), ("hand", "dataset"), ("object", "exploit"), ("object", "dataset")}
    assert f"- F-RGB, 2 of 2 trials: {f_rgb['not_evaluated'][0]}" in text
    # object (exploit) is not F-RGB's: its setting has no such unit.
    cogsci = text[text.index("## cogsci2016"):]
    assert "`object (exploit)`" not in cogsci[:cogsci.index("\n## ")]
    t = pd.read_csv(tmp_path / "r" / "competence_tests.csv")
    assert sorted(zip(t["set"], t["answer"])) == [("hand", "dataset"), ("hand", "exploit"),
                                                  ("object", "dataset"), ("object", "exploit")]
    assert set(zip(t["a"], t["b"])) == {("H0-MB", "H1")}
    assert len(list((tmp_path / "r" / "figures").glob("competence-*.png"))) == 2
