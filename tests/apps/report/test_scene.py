"""The report of sweeps of another scene than the study's (scene.py, and
report.py's part for them): real sweeps of the tooluse binary (TOOLUSE_BIN;
CTest sets it) of the iros2016 profile and of the seven-links example
scene, a few seconds each; what the report shows is checked against the
runs' own files."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from matplotlib import image
from scipy import stats as sps

from conftest import write_run
from test_output import tooluse_report
from tooluse_report import report, runs

SOURCE = Path(__file__).resolve().parents[3]
SEVEN_LINKS = SOURCE / "assets" / "examples" / "scenes" / "seven-links.toml"
IROS = ["RmB", "M-NN-RMB", "M-NN-LP-AMB"]
# The scene's element spaces, in its layout's order (docs/scenes.md §4).
IROS_SPACES = (["hand", "stick1", "stick2"] + [f"magnetic{k}" for k in (1, 2, 3)] +
               [f"scratch{k}" for k in (1, 2, 3)] + ["cat", "dog"] +
               [f"static{k}" for k in (1, 2, 3, 4)])


def binary() -> str:
    path = os.environ.get("TOOLUSE_BIN")
    if not path:
        pytest.skip("TOOLUSE_BIN is not set (CTest sets it): these tests run real trials")
    return os.path.abspath(path)


def sweep(out: Path, profile: str, conditions: list[str]) -> Path:
    r = subprocess.run([binary(), "sweep", "--profile", profile, "--conditions",
                        ",".join(conditions), "--trials", "2", "--iterations", "2000",
                        "--measure-every", "500", "--seed-base", "7", "--jobs", "1",
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def iros(tmp_path_factory) -> Path:
    """RmB, M-NN-RMB, M-NN-LP-AMB x 2 trials x 2000 iterations of iros2016."""
    return sweep(tmp_path_factory.mktemp("iros") / "sweep", "iros2016", IROS)


@pytest.fixture(scope="module")
def seven(tmp_path_factory) -> Path:
    """H0-MB, H0-GB x 2 trials x 2000 iterations of the seven-links example scene."""
    return sweep(tmp_path_factory.mktemp("seven") / "sweep", str(SEVEN_LINKS),
                 ["H0-MB", "H0-GB"])


@pytest.fixture(scope="module")
def iros_report(iros, tmp_path_factory) -> Path:
    """`tooluse report` of the iros2016 sweep, as a user runs it (it failed
    in the readers: 'expected hand, stick1, stick2, object, boxes once each')."""
    out = tmp_path_factory.mktemp("iros-report") / "r"
    r = tooluse_report(iros, "--out", out, cwd=iros.parent)
    assert r.returncode == 0, r.stderr
    return out


def finals(root: Path) -> pd.DataFrame:
    """Each trial's last exploration row per space, from its own file."""
    frames = []
    for e in sorted(root.glob("*/trial-*/exploration.csv")):
        t = pd.read_csv(e)
        t = t[t["iteration"] == t["iteration"].max()].assign(condition=e.parent.parent.name)
        frames.append(t)
    return pd.concat(frames, ignore_index=True)


def test_an_iros2016_sweep_is_reported_per_space(iros, iros_report):
    text = (iros_report / "report.md").read_text()
    # Its final table: each condition's median and IQR, from the runs' files.
    table = pd.read_csv(iros_report / "exploration_final.csv")
    assert list(dict.fromkeys(table["space"])) == IROS_SPACES
    assert list(dict.fromkeys(table["condition"])) == IROS
    mine = finals(iros)
    for row in table.itertuples():
        v = mine[(mine["condition"] == row.condition) & (mine["space"] == row.space)]
        v = v["fraction"].to_numpy() * 100
        assert row.trials == 2 == len(v)
        assert (row.q25, row.median, row.q75) == pytest.approx(
            tuple(np.percentile(v, [25, 50, 75])))
    hand = table[table["space"] == "hand"].set_index("condition")
    cell = f"{hand.loc['RmB', 'median']:.3g} [{hand.loc['RmB', 'q25']:.3g}, " \
           f"{hand.loc['RmB', 'q75']:.3g}]"
    assert re.search(r"\| hand \| 8748 \| " + re.escape(cell) + r" \|", text), cell
    # None of the classic scene's parts, and a word on why.
    assert "this scene has no sphere" in text
    for classic in ("## Fig. 1", "### Fig. 3", "### Fig. 4", "### Fig. 5",
                    "### Behaviour waves", "### The draft's claims",
                    "### Comparison with the authors' runs", "### Tool choices"):
        assert classic not in text, classic
    assert not (iros_report / "claims.csv").exists()
    assert not (iros_report / "long_stick_share.csv").exists()


def test_the_tests_are_scipy_s_per_space_with_holm_over_the_pairs(iros, iros_report):
    t = pd.read_csv(iros_report / "mann_whitney.csv")
    pairs = [("RmB", "M-NN-RMB"), ("RmB", "M-NN-LP-AMB"), ("M-NN-RMB", "M-NN-LP-AMB")]
    assert list(zip(t["space"], t["a"], t["b"])) == [(s, a, b) for s in IROS_SPACES
                                                     for a, b in pairs]
    mine = finals(iros)

    def values(cond, space):
        return mine[(mine["condition"] == cond) & (mine["space"] == space)]["fraction"]

    for space, rows in t.groupby("space"):
        ps = []
        for row in rows.itertuples():
            ref = sps.mannwhitneyu(values(row.a, space), values(row.b, space),
                                   alternative="two-sided")
            assert row.U == ref.statistic and row.p == pytest.approx(ref.pvalue, rel=1e-12)
            assert row.rank_biserial == pytest.approx(2 * row.U / (row.n_a * row.n_b) - 1)
            ps.append(ref.pvalue)
        order = np.argsort(ps, kind="stable")
        holm = np.maximum.accumulate([min(1, (len(ps) - k) * ps[i]) for k, i in
                                      enumerate(order)])
        assert rows["p_holm"].to_numpy()[order] == pytest.approx(holm)
    # RmB's hand exploration is not M-NN-RMB's: an effect of one sign.
    hand = t[(t["space"] == "hand") & (t["a"] == "RmB") & (t["b"] == "M-NN-RMB")].iloc[0]
    assert abs(hand["rank_biserial"]) == 1


def test_the_curves_are_the_median_and_iqr_over_trials(iros, iros_report):
    curves = pd.read_csv(iros_report / "exploration_curves.csv")
    assert sorted(set(curves["iteration"])) == [0, 500, 1000, 1500, 2000]
    rows = []
    for e in sorted(iros.glob("*/trial-*/exploration.csv")):
        rows.append(pd.read_csv(e).assign(condition=e.parent.parent.name))
    every = pd.concat(rows)
    for row in curves.sample(40, random_state=1).itertuples():
        v = every[(every["condition"] == row.condition) & (every["space"] == row.space) &
                  (every["iteration"] == row.iteration)]["fraction"].to_numpy() * 100
        assert (row.q25, row.median, row.q75) == pytest.approx(
            tuple(np.percentile(v, [25, 50, 75])))
    # The figure: a panel per element space (3 rows of 5), not blank.
    text = (iros_report / "report.md").read_text()
    link = re.search(r"!\[Exploration\]\((figures/exploration-[^)]*\.png)\)", text).group(1)
    pixels = image.imread(iros_report / link)
    assert pixels.shape[0] > 900 and pixels.shape[1] > 1800 and pixels.std() > 0.01


def test_the_scene_is_drawn_from_the_values_the_runs_recorded(iros, iros_report, tmp_path):
    text = (iros_report / "report.md").read_text()
    link = re.search(r"!\[the scene\]\((figures/scene-[^)]*\.png)\)", text).group(1)
    r = subprocess.run([binary(), "render", "--profile", "iros2016", "--step", "rest",
                        "--output", str(tmp_path / "rest.png")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (iros_report / link).read_bytes() == (tmp_path / "rest.png").read_bytes()


def test_the_competence_and_module_counts_are_reported_as_in_any_scene(iros, iros_report):
    text = (iros_report / "report.md").read_text()
    babbling = pd.read_csv(iros_report / "babbling_counts.csv")
    # Fifteen modules, in their numbers' order (mod2 before mod10).
    assert list(babbling.columns) == ["condition"] + [f"mod{k}" for k in range(1, 16)] + [
        "setting"]
    assert list(babbling["condition"]) == ["M-NN-RMB", "M-NN-LP-AMB"]
    assert babbling.drop(columns=["condition", "setting"]).sum(axis=1).tolist() == [2000] * 2
    assert "### How often each module babbled" in text
    assert "### Competence on test goals" not in text  # no trial evaluated any


def test_a_sweep_of_the_seven_links_scene_runs_renders_and_reports(seven, tmp_path):
    r = subprocess.run([binary(), "render", "--profile", str(SEVEN_LINKS), "--output",
                        str(tmp_path / "seven.png")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert image.imread(tmp_path / "seven.png").std() > 0.01
    md = report.write_report(seven, tmp_path / "r", tooluse=binary())
    text = md.read_text()
    spaces = ["hand", "hook", "magnet", "rod", "ball", "cube", "fly", "post", "boxes"]
    table = pd.read_csv(tmp_path / "r" / "exploration_final.csv")
    assert list(dict.fromkeys(table["space"])) == spaces + ["sensory"]  # H0-GB's goal space
    assert set(table[table["space"] == "sensory"]["condition"]) == {"H0-GB"}
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    assert list(t["space"]) == spaces and set(zip(t["a"], t["b"])) == {("H0-MB", "H0-GB")}
    # Its boxes are a space like any other (its own grid), not the study's ten.
    boxes = runs.find_runs(seven).runs[0]
    assert not boxes.classic and boxes.grid_of("boxes") != "study"
    # The picture is of the file's scene, named as its profile.
    link = re.search(r"!\[the scene\]\((figures/scene-[^)]*\.png)\)", text).group(1)
    assert (tmp_path / "r" / link).read_bytes() == (tmp_path / "seven.png").read_bytes()


def test_runs_whose_rows_disagree_are_refused_by_file_and_line(iros, tmp_path):
    root = tmp_path / "s"
    shutil.copytree(iros, root)
    e = root / "RmB" / "trial-01" / "exploration.csv"
    lines = e.read_text().splitlines(keepends=True)
    # Iteration 1000 (lines 32 to 46) without its dog (line 32 + 10).
    assert lines[41].startswith("1000,dog,")
    e.write_text("".join(lines[:41] + lines[42:]))
    with pytest.raises(report.ReportError, match=re.escape(f"{e}:42: iteration 1000 has the "
                                                           "spaces [") +
                       r".*'cat', 'static1'.*\], the first measured iteration \[.*'cat', 'dog'"):
        report.write_report(root, tmp_path / "r", tooluse=None)
    e.write_text("".join(lines[:3] + lines[2:]))
    with pytest.raises(report.ReportError, match=re.escape(
            f"{e}:4: iteration 0 has the spaces ['hand', 'stick1', 'stick1'") +
            r".*\(expected the spaces of the first measured iteration, once each\)"):
        report.write_report(root, tmp_path / "r", tooluse=None)
    # The classic rule holds where the profile has a sphere: the same rows
    # in a run of the study's scene are refused for the study's five.
    e.write_text("".join(lines))
    config = json.loads((e.parent / "config.json").read_text())
    config["profile_values"]["environment"]["sphere"] = {}
    (e.parent / "config.json").write_text(json.dumps(config))
    with pytest.raises(report.ReportError, match=re.escape(
            f"{e}:5: iteration 0 has the spaces ['hand', 'stick1', 'stick2', 'magnetic1'") +
            r".*\(expected hand, stick1, stick2, object, boxes once each"):
        report.write_report(root, tmp_path / "r", tooluse=None)


def test_a_folder_of_several_scenes_keeps_them_apart(iros, seven, tmp_path, capsys):
    root = tmp_path / "mixed"
    root.mkdir()
    (root / "iros").symlink_to(iros)
    (root / "seven").symlink_to(seven)
    # The classic scene's runs, written as tooluse writes them.
    final = {"hand": 0.3, "stick1": 0.01, "stick2": 0.02, "object": 0.001, "boxes": 0.1}
    for condition in ("H0-MB", "H0-GB"):
        for k in range(2):
            write_run(root / "paper" / condition / f"trial-{k:02d}", condition, k,
                      {s: v * (1 + k) for s, v in final.items()}, iterations=2000)
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    sections = {m.group(1): m.start() for m in re.finditer(r"^## (\S+), ", text, re.M)}
    assert sorted(sections) == ["iros2016", "paper", "seven-links"]
    # One setting per scene; H0-MB of the seven-links scene is not the paper's
    # (other columns) and neither is tagged, as they never share a table.
    t = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
    assert t.groupby("setting")["space"].apply(set).to_dict() == {
        next(s for s in set(t["setting"]) if s.startswith("paper")):
            {"hand", "stick1", "stick2", "object", "boxes"},
        next(s for s in set(t["setting"]) if s.startswith("seven-links")):
            {"hand", "hook", "magnet", "rod", "ball", "cube", "fly", "post", "boxes"},
        next(s for s in set(t["setting"]) if s.startswith("iros2016")): set(IROS_SPACES)}
    assert set(t[t["setting"].str.startswith("paper")]["a"]) == {"H0-MB"}
    assert set(t[t["setting"].str.startswith("seven")]["a"]) == {"H0-MB"}
    assert "[" not in "".join(pd.read_csv(tmp_path / "r" / "exploration_final.csv")["condition"])
    # Each trial counted in its own setting, under its own scene.
    final = pd.read_csv(tmp_path / "r" / "exploration_final.csv")
    assert final.groupby("setting")["trials"].max().tolist() == [2, 2, 2]
    assert list(final.columns)[-1] == "setting"
    # The classic parts for the classic scene only; no settings compared across scenes.
    assert text.count("### Behaviour waves") == 1 and text.count("this scene has no sphere") == 2
    assert "## Comparison of settings" not in text
    assert "## Settings of different scenes" in text
    assert not (tmp_path / "r" / "settings_tests.csv").exists()


def test_settings_of_one_scene_are_compared_on_its_spaces(iros, tmp_path):
    root = tmp_path / "two"
    root.mkdir()
    (root / "a").symlink_to(iros)
    r = subprocess.run([binary(), "sweep", "--profile", "iros2016", "--conditions", "RmB",
                        "--trials", "2", "--iterations", "1000", "--jobs", "1",
                        "--seed-base", "7", "--out", str(root / "b")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = report.write_report(root, tmp_path / "r", tooluse=None).read_text()
    assert "## Comparison of settings: scene `iros2016`" in text
    assert "## Settings of different scenes" not in text
    t = pd.read_csv(tmp_path / "r" / "settings_tests.csv")
    assert list(t["space"]) == IROS_SPACES and set(t["condition"]) == {"RmB"}
    assert len(list((tmp_path / "r" / "figures").glob("settings-comparison-iros2016.png"))) == 1


def test_a_run_that_says_another_scene_is_not_pooled_with_the_classic_ones(sweep, tmp_path):
    # One trial of a classic sweep whose config.json lost its sphere (damaged
    # or edited): of the same profile fingerprint, it is another scene's run.
    root = sweep[0]
    for provenance in root.glob("*/trial-*/provenance.json"):  # as tooluse writes it
        p = json.loads(provenance.read_text())
        provenance.write_text(json.dumps(p | {"profile_fingerprint": "fnv1a64:0123456789abcdef"}))
    config = root / "H1" / "trial-01" / "config.json"
    c = json.loads(config.read_text())
    c["profile_values"] = {"environment": {"arm": {"link_lengths": [0.5, 0.3, 0.2]}}}
    config.write_text(json.dumps(c))
    report.write_report(root, tmp_path / "r", tooluse=None)
    final = pd.read_csv(tmp_path / "r" / "exploration_final.csv")
    h1 = final[(final["condition"] == "H1") & (final["space"] == "hand")]
    assert sorted(h1["trials"]) == [1, 2] and h1["setting"].nunique() == 2
