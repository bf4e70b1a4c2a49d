"""The comparison with the authors' runs (tooluse_report/authors.py): generated
cogsci2016 runs whose sphere positions are chosen by the test, against a
small reference of the authors' format, and the shipped reference itself."""

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from matplotlib import image
from scipy import stats as sps

from tooluse_report import authors, report, runs
from conftest import write_run

ASSETS = Path(__file__).resolve().parents[3] / "assets"
CHECKPOINTS = [1000, 5000, 10000]


def cell(v):
    return min(99, int((min(max(v, -2.0), 2.0) + 2.0) / 0.04))


def write_authors_run(folder: Path, condition: str, seed: int, moves, iterations=10000,
                      rules=True, bootstrap=()):
    """A cogsci2016 run whose sphere moved at the main iterations `moves` (and at
    the bootstrap iterations `bootstrap`, 1..100), each to its own cell;
    exploration.csv agrees at its rows (0, N/2, N)."""
    write_run(folder, condition, seed, {s: 0.0 for s in runs.SPACES}, iterations=iterations,
              profile="cogsci2016", rule="chain", interest="deviation")
    if rules:
        config = json.loads((folder / "config.json").read_text())
        config.update({"neighbour_ties": "rebuild", "choice_ties": "first",
                       "competence_floor": 0.0})
        (folder / "config.json").write_text(json.dumps(config, sort_keys=True))
    xs = [-1.9 + 0.04 * k for k in range(len(moves) + len(bootstrap))]  # distinct cells
    rows = [("bootstrap", it, x, 1.5, 0) for it, x in zip(bootstrap, xs)]
    rows += [("main", it, x, -1.5, 0) for it, x in zip(moves, xs[len(bootstrap):])]
    pd.DataFrame(rows, columns=["phase", "iteration", "x", "y", "box"]).to_csv(
        folder / "sphere_positions.csv", index=False)
    e = pd.read_csv(folder / "exploration.csv")
    for it in e["iteration"].unique():
        # The rest cell, the bootstrap's moves, then one per main move.
        cells = 1 + len(bootstrap) + sum(m <= it for m in moves)
        e.loc[(e["iteration"] == it) & (e["space"] == "object"), "cells"] = cells
    e.to_csv(folder / "exploration.csv", index=False)


@pytest.fixture
def assets(tmp_path):
    """An assets folder with a reference of 8 trials of H-RGB-RMB and F-RGB."""
    rows = []
    for cond in ("H-RGB-RMB", "F-RGB"):
        for trial in range(1, 9):
            for it in [1000, 5000, 10000, 20000, 50000, 75000, 100000]:
                cells = 1 + trial * it // 1000
                rows.append((cond, trial, it, cells, cells - 1 if trial > 2 or it > 1000 else 0))
    folder = tmp_path / "assets" / "reference" / "authors-2016"
    folder.mkdir(parents=True)
    pd.DataFrame(rows, columns=["condition", "trial", "iteration", "object_cells",
                                "object_moved"]).to_csv(folder / "object_cells.csv", index=False)
    return tmp_path / "assets"


@pytest.fixture
def sweep(tmp_path):
    root = tmp_path / "sweep"
    moves = {0: [500, 800, 4000, 9000], 1: [2000, 6000], 2: [], 3: [30, 40, 50, 60, 70, 9990]}
    for seed, m in moves.items():
        # Seed 1 also moved it twice in the bootstrap, at iterations 99 and 100:
        # counted from the start, and not as a move of the main iterations.
        write_authors_run(root / "H-RGB-RMB" / f"trial-{seed:02d}", "H-RGB-RMB", seed, m,
                          bootstrap=(99, 100) if seed == 1 else ())
    # One of ours, not in the reference: no comparison for it.
    write_authors_run(root / "H1-CL" / "trial-00", "H1-CL", 0, [100])
    return root, moves


def test_object_cells_at_any_checkpoint_from_the_sphere_positions(sweep):
    root, moves = sweep
    found = runs.find_runs(root).runs
    for run in found:
        if run.condition != "H-RGB-RMB":
            continue
        h = authors.object_history(run, CHECKPOINTS)
        m = moves[run.seed]
        extra = 2 if run.seed == 1 else 0
        assert h.cells == {c: 1 + extra + sum(x <= c for x in m) for c in CHECKPOINTS}
        assert h.first_move == (min(m) if m else math.inf)


def test_the_comparison_matches_scipy_on_the_same_numbers(sweep, assets, tmp_path):
    root, moves = sweep
    md = report.write_report(root, tmp_path / "r", tooluse=None, assets=assets)
    text = md.read_text()
    assert "### Comparison with the authors' runs (January 2016)" in text
    t = pd.read_csv(tmp_path / "r" / "authors_object_cells.csv")
    assert sorted(t["condition"].unique()) == ["H-RGB-RMB"]  # H1-CL is not theirs
    assert t["iteration"].tolist() == CHECKPOINTS  # theirs up to our N = 10000
    ref = pd.read_csv(assets / "reference" / "authors-2016" / "object_cells.csv")
    family = []
    for row in t.itertuples():
        ours = [1 + (2 if seed == 1 else 0) + sum(x <= row.iteration for x in m)
                for seed, m in moves.items()]
        theirs = ref[(ref["condition"] == "H-RGB-RMB") & (ref["iteration"] == row.iteration)]
        theirs = theirs["object_cells"].to_numpy()
        assert row.median == np.median(ours)
        assert row.median_authors == np.median(theirs)
        assert row.percentile == pytest.approx(sps.percentileofscore(theirs, np.median(ours),
                                                                     kind="mean"))
        u = sps.mannwhitneyu(ours, theirs, alternative="two-sided")
        assert row.U == u.statistic and row.p == pytest.approx(u.pvalue, rel=1e-12)
        q1, q3 = np.percentile(theirs, [25, 75])
        assert row.inside_iqr == (q1 <= np.median(ours) <= q3)
        family.append(u.pvalue)
    # Holm over the three checkpoints of the condition.
    smallest = int(np.argmin(family))
    assert t["p_holm"].iloc[smallest] == pytest.approx(min(1, 3 * family[smallest]))
    m = pd.read_csv(tmp_path / "r" / "authors_moved_by.csv")
    assert m["iteration"].tolist() == [1000, 5000, 10000]  # 20000 > N
    first = m[m["iteration"] == 1000].iloc[0]
    assert first["share"] == 2 / 4            # seeds 0 and 3 moved it by 1000
    assert first["share_authors"] == 6 / 8    # trials 1 and 2 had not
    assert first["p_fisher"] == pytest.approx(sps.fisher_exact([[2, 2], [6, 2]])[1])
    pngs = list((tmp_path / "r" / "figures").glob("authors-*.png"))
    assert len(pngs) == 1 and f"figures/{pngs[0].name}" in text
    assert image.imread(pngs[0]).std() > 0.01
    assert "ties rebuild/first, floor 0" in text  # the setting's label names the rules


def test_only_cogsci2016_runs_of_the_authors_conditions_are_compared(sweep, assets, tmp_path):
    root, _ = sweep
    other = tmp_path / "paper"
    write_run(other / "H-RGB-RMB" / "trial-00", "H-RGB-RMB", 0, {s: 0.1 for s in runs.SPACES})
    text = report.write_report(other, tmp_path / "r1", tooluse=None, assets=assets).read_text()
    assert "Comparison with the authors" not in text
    # A reference that cannot be read is a clear error, nothing half-written.
    with pytest.raises(runs.ReportError, match="cannot read the authors' reference data"):
        report.write_report(root, tmp_path / "r2", tooluse=None, assets=tmp_path / "nowhere")
    assert not (tmp_path / "r2").exists()


def test_runs_shorter_than_the_first_checkpoint_are_not_compared(assets, tmp_path):
    root = tmp_path / "short"
    write_authors_run(root / "H-RGB-RMB" / "trial-00", "H-RGB-RMB", 0, [30], iterations=500)
    text = report.write_report(root, tmp_path / "r", tooluse=None, assets=assets).read_text()
    assert "Not made: every run is shorter than the authors' first checkpoint (1000" in text
    assert not (tmp_path / "r" / "authors_object_cells.csv").exists()


def test_several_settings_get_a_distance_summary(sweep, assets, tmp_path):
    root, moves = sweep
    for seed, m in moves.items():
        write_authors_run(root / "oldest" / f"trial-{seed:02d}", "H-RGB-RMB", seed,
                          [x // 2 for x in m], rules=False)
    text = report.write_report(root, tmp_path / "r", tooluse=None, assets=assets).read_text()
    assert "## Distance from the authors' runs, per setting" in text
    assert text.count("### Comparison with the authors' runs") == 2


def test_a_damaged_run_whose_tables_disagree_is_refused(sweep, assets, tmp_path):
    root, _ = sweep
    e = root / "H-RGB-RMB" / "trial-00" / "exploration.csv"
    t = pd.read_csv(e)
    t.loc[(t["space"] == "object") & (t["iteration"] == 5000), "cells"] = 99
    t.to_csv(e, index=False)
    with pytest.raises(runs.ReportError, match="exploration.csv has 99 object cells at "
                                               "iteration 5000"):
        report.write_report(root, tmp_path / "r", tooluse=None, assets=assets)


def test_the_grid_constants_are_the_cogsci2016_profiles():
    import tomllib
    profile = tomllib.loads((ASSETS / "profiles" / "cogsci2016.toml").read_text())
    env = profile["environment"]
    assert tuple(env["sensory"]["sphere"]) == authors.SPHERE_BOUNDS
    assert tuple(env["sphere"]["rest"]) == authors.REST
    assert env["dmp"]["steps"] == 50 and authors.BOOTSTRAP == 100


def test_the_shipped_reference():
    ref = authors.load_reference(ASSETS)
    assert set(ref["condition"]) == {"F-RmB", "F-RGB", "H-RGB-RMB", "H-RGB-P-AMB",
                                     "H-RGB-GR-AMB", "H-RGB-P-AMB-PGITC"}
    assert set(ref["condition"]) <= set(authors.CONDITIONS)
    at = ref[(ref["condition"] == "H-RGB-P-AMB") & (ref["iteration"] == 100000)]["object_cells"]
    assert len(at) == 100 and np.median(at) == 2443.5  # their box plot: about 2440
    # Moved after the bootstrap: more than the rest cell (which the bootstrap
    # alone may have left too: F-RmB trial 35 by 1000).
    assert (ref[ref["object_moved"] > 0]["object_cells"] > 1).all()


def test_conditions_without_reference_data_are_named(sweep, assets, tmp_path):
    """F-AGB and H-RGB-P-AMB-RTC: the authors saved their configurations but
    published no runs of them. Was: left out of the comparison without a word."""
    root, moves = sweep
    for cond in ("F-AGB", "H-RGB-P-AMB-RTC"):
        for seed, m in moves.items():
            write_authors_run(root / cond / f"trial-{seed:02d}", cond, seed, m)
    text = report.write_report(root, tmp_path / "r", tooluse=None, assets=assets).read_text()
    assert ("Not compared: F-AGB, H-RGB-P-AMB-RTC: the authors' published data hold no runs "
            "of these conditions (their saved configurations name them, their results do "
            "not).") in text


def test_a_users_file_named_like_the_authors_condition_is_not_compared(sweep, assets, tmp_path):
    """A user's H-RGB-RMB.toml is another condition than the authors' one."""
    root, moves = sweep
    for seed, m in moves.items():
        folder = root / "H-RGB-RMB" / f"trial-{seed:02d}"
        config = json.loads((folder / "config.json").read_text())
        config["condition_file"] = "mine/H-RGB-RMB.toml"
        (folder / "config.json").write_text(json.dumps(config))
    text = report.write_report(root, tmp_path / "r", tooluse=None, assets=assets).read_text()
    assert "### Comparison with the authors' runs" not in text
