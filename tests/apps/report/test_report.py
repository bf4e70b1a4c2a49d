import json
import math
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from matplotlib import image
from scipy import stats as sps

from tooluse_report import report, runs, tables
from conftest import write_run


def test_report_writes_every_figure_and_table(sweep):
    root, finals, _ = sweep
    md = report.write_report(root, root / "report", tooluse=None)
    text = md.read_text()
    out = md.parent
    for fig in ["fig3-", "fig4-", "fig5-", "waves-"]:
        pngs = list((out / "figures").glob(fig + "*.png"))
        assert len(pngs) == 1, fig
        assert f"figures/{pngs[0].name}" in text
        pixels = image.imread(pngs[0])
        assert pixels.shape[0] > 200 and pixels.std() > 0.01  # not blank
    assert "not rendered: no tooluse binary given" in text
    for name in ["exploration_final", "mann_whitney", "babbling_counts", "tool_counts",
                 "long_stick_share"]:
        assert (out / f"{name}.csv").exists(), name


def test_final_exploration_table_holds_the_given_numbers(sweep):
    root, finals, _ = sweep
    report.write_report(root, root / "report", tooluse=None)
    t = pd.read_csv(root / "report" / "exploration_final.csv")
    for cond, values in finals.items():
        row = t[(t["condition"] == cond) & (t["space"] == "hand")].iloc[0]
        assert row["mean"] == pytest.approx(np.mean(values) * 100)
        assert row["std"] == pytest.approx(np.std(values) * 100)
        assert row["median"] == pytest.approx(np.median(values) * 100)
        assert row["trials"] == 3


def test_u_and_p_equal_scipy_on_the_same_numbers(sweep):
    root, finals, objects = sweep
    report.write_report(root, root / "report", tooluse=None)
    t = pd.read_csv(root / "report" / "mann_whitney.csv")
    pairs = {(r.space, r.a, r.b): r for r in t.itertuples()}
    for a, b in [("H0-MB", "H0-GB"), ("H0-MB", "H1"), ("H1", "H1-CL"), ("H1", "H0-GB")]:
        ref = sps.mannwhitneyu(finals[a], finals[b], alternative="two-sided")
        row = pairs[("hand", a, b)]
        assert row.U == ref.statistic
        assert row.p == pytest.approx(ref.pvalue, rel=1e-12)
        ref = sps.mannwhitneyu(objects[a], objects[b], alternative="two-sided")
        assert pairs[("object", a, b)].U == ref.statistic
    # Only the pairs whose two conditions ran: no H0-TR, no H1-GR.
    assert not any("H0-TR" in (r.a, r.b) or "H1-GR" in (r.a, r.b) for r in t.itertuples())
    # Holm within one space: the smallest p is multiplied by the family size.
    hand = t[t["space"] == "hand"]
    assert hand["p_holm"].min() == pytest.approx(min(1, hand["p"].min() * len(hand)))


def test_counts_and_the_fig5_statistic(sweep):
    root, _, _ = sweep
    report.write_report(root, root / "report", tooluse=None)
    share = pd.read_csv(root / "report" / "long_stick_share.csv")
    assert share[share["condition"] == "H1"]["long_stick_share"].tolist() == [0.75] * 3
    assert share[share["condition"] == "H1-CL"]["long_stick_share"].tolist() == [0.25] * 3
    tools = pd.read_csv(root / "report" / "tool_counts.csv").set_index("condition")
    assert tools.loc["H1", "stick1"] == 4 and tools.loc["H1", "stick2"] == 1
    babbling = pd.read_csv(root / "report" / "babbling_counts.csv").set_index("condition")
    assert babbling.loc["H1", "mod1"] == pytest.approx(1000 / 6, abs=1)


def test_fig4_trial_rule_is_the_median_of_object_exploration(sweep):
    root, _, objects = sweep
    found = runs.find_runs(root).runs
    h1 = [r for r in found if r.condition == "H1"]
    assert runs.median_trial(h1).seed == 2  # objects 0.02, 0.03, 0.025: median 0.025 is seed 2


def test_two_contact_modes_are_reported_apart_and_compared(sweep, tmp_path):
    root, _, _ = sweep
    for k in range(3):
        write_run(root / "physical" / "H1" / f"trial-{k:02d}", "H1", k,
                  {"hand": 0.2, "stick1": 0.01, "stick2": 0.02, "object": 0.001 * k,
                   "boxes": 0.0}, engine="box2d", contact="physical")
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    assert "in 2 setting(s)" in text
    assert "## paper, box2d-physical" in text
    assert "## Comparison of settings" in text
    assert (tmp_path / "r" / "figures" / "settings-comparison.png").exists()
    # The tests between the settings: Holm over the five spaces of one
    # condition and pair (the smallest p times 5, never below the raw p).
    t = pd.read_csv(tmp_path / "r" / "settings_tests.csv")
    h1 = t[t["condition"] == "H1"]
    assert sorted(h1["space"]) == sorted(runs.SPACES)
    assert h1["p_holm"].min() == pytest.approx(min(1, h1["p"].min() * 5))
    assert (h1["p_holm"] >= h1["p"]).all()


def test_unfinished_runs_are_left_out_with_a_warning(sweep):
    root, _, _ = sweep
    (root / "H1" / "trial-01" / ".checkpoint").mkdir()
    text = report.write_report(root, root / "report", tooluse=None).read_text()
    assert "trial-01: unfinished run, left out" in text


def test_empty_or_foreign_folders_are_refused(tmp_path, capsys):
    assert report.main([str(tmp_path)]) == 1
    assert "no finished tooluse runs found" in capsys.readouterr().err
    assert report.main([str(tmp_path / "missing")]) == 1
    assert "not a folder" in capsys.readouterr().err
    foreign = tmp_path / "foreign" / "x"
    foreign.mkdir(parents=True)
    (foreign / "config.json").write_text(json.dumps({"name": "something else"}))
    (foreign / "exploration.csv").write_text("a,b\n1,2\n")
    assert report.main([str(tmp_path / "foreign")]) == 1
    assert "missing key 'condition' (not a tooluse run?)" in capsys.readouterr().err
    assert not (tmp_path / "foreign" / "report").exists(), "nothing half-written"


def test_claims_are_checked_against_the_tests():
    from tooluse_report import claims
    # H0-MB explores hand more than H1 (significant), object less: claim 1 as expected there.
    tests = pd.DataFrame([
        {"space": "hand", "a": "H0-MB", "b": "H1", "p_holm": 0.001, "rank_biserial": 1.0},
        {"space": "object", "a": "H0-MB", "b": "H1", "p_holm": 0.001, "rank_biserial": -1.0},
        {"space": "hand", "a": "H0-GB", "b": "H0-TR", "p_holm": 0.5, "rank_biserial": 0.2},
        {"space": "hand", "a": "H1", "b": "H1-GR", "p_holm": 0.01, "rank_biserial": -0.8},
    ])
    v = claims.check(tests).set_index("claim")["verdict"].tolist()
    assert v[0] == "holds"              # both comparisons present are as expected
    assert v[1] == "holds"              # not significant: similar
    assert v[2] == "not tested (conditions missing)"
    assert v[3] == "does not hold"      # H1 explored less than H1-GR, expected more
    assert v[4] == "not tested (conditions missing)"


def test_user_conditions_are_reported_with_their_descriptions_and_modules(tmp_path):
    """A condition from a user's file: any name, its description, file and
    modules in the conditions table, a stable colour, and no claim of the
    draft checked without the draft's conditions."""
    from tooluse_report import figures
    root = tmp_path / "sweep"
    final = {"hand": 0.2, "stick1": 0.01, "stick2": 0.0, "object": 0.001, "boxes": 0.0}
    for k in range(2):
        write_run(root / "H1-one-tool" / f"trial-{k:02d}", "H1-one-tool", k, final)
        config_path = root / "H1-one-tool" / f"trial-{k:02d}" / "config.json"
        config = json.loads(config_path.read_text())
        config.update({"condition_description": "H1 with | one tool",
                       "condition_file": "my/H1-one-tool.toml",
                       "architecture": {"name": "one-tool", "modules": [
                           {"name": "mod1", "input": "motor", "output": "hand"},
                           {"name": "mod2", "input": "hand", "output": "stick1"}]}})
        config_path.write_text(json.dumps(config))
        write_run(root / "F-RGB-15" / f"trial-{k:02d}", "F-RGB-15", k, final)
    text = report.write_report(root, root / "report", tooluse=None).read_text()
    assert ("| H1-one-tool | H1 with \\| one tool (file `my/H1-one-tool.toml`) | "
            "mod1: motor -> hand, mod2: hand -> stick1 |  | 2 | 0, 1 |") in text
    assert "| F-RGB-15 |  | built-in |  | 2 | 0, 1 |" in text
    assert "The draft's claims" not in text  # none of the draft's conditions ran
    assert figures.colour_of("H1-one-tool") == figures.colour_of("H1-one-tool")
    assert figures.colour_of("H1-one-tool") in figures.PALETTE


def test_a_full_standard_output_is_one_error_line_not_a_traceback(sweep):
    """`tooluse report DIR > file` on a full disk: exit 1 and the reason, as
    tooluse's own commands say it (the report itself is written)."""
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    root, _, _ = sweep
    package = os.path.dirname(os.path.dirname(report.__file__))  # holds tooluse_report
    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "tooluse_report", str(root)], stdout=full,
                           stderr=subprocess.PIPE, text=True,
                           env=os.environ | {"MPLBACKEND": "Agg", "PYTHONPATH": package})
    assert r.returncode == 1
    assert r.stderr == "tooluse: error: cannot write to standard output: No space left on device\n"
    assert (root / "report" / "report.md").exists()


def test_fig5_dots_are_large_enough_to_read_and_the_waves_show_every_condition(sweep, tmp_path,
                                                                              monkeypatch):
    """Was: dots of size 2 at alpha 0.35; waves of the hierarchies only."""
    from tooluse_report import figures
    root, _, _ = sweep
    drawn = {}
    monkeypatch.setattr(figures.plt, "close", lambda fig: drawn.setdefault(len(drawn), fig))
    waves = []
    original = figures.behaviour_waves
    monkeypatch.setattr(figures, "behaviour_waves",
                        lambda runs, path, **k: (waves.append(sorted(runs)), original(runs, path)))
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    assert waves == [sorted(["H0-MB", "H0-GB", "H1", "H1-CL"])]
    assert "every condition of the setting" in text
    fig5 = next(f for f in drawn.values() if "tool chosen" in f.axes[0].get_title())
    for ax in fig5.axes:
        for dots in ax.collections:
            if len(dots.get_offsets()) and dots.get_sizes().size:
                assert dots.get_sizes()[0] >= 6 and dots.get_alpha() >= 0.5
