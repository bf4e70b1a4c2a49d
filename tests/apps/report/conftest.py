"""A tiny generated sweep: run folders written the way `tooluse run` writes
them (docs/run-outputs.md), with numbers chosen by the test so that what the
report shows can be checked against them."""

import json
import sys
import zlib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "apps" / "report"))

SPACES = ["hand", "stick1", "stick2", "object", "boxes"]


def write_run(folder: Path, condition: str, seed: int, final: dict, iterations=1000,
              profile="paper", engine="analytic", contact=None, interest="progress",
              rule="informative", tools=None, modules=True):
    folder.mkdir(parents=True)
    config = {"bootstrap_iterations": 100, "condition": condition, "contact": contact,
              "engine": engine, "interest": interest, "interest_window": 1000,
              "iterations": iterations, "learning_rule": rule, "log_samples": False,
              "measure_every": 500, "profile": profile, "seed": seed,
              "module_choice": None if condition.startswith(("H0", "F-")) else "epsilon-prop"}
    (folder / "config.json").write_text(json.dumps(config, indent=2, sort_keys=True))
    (folder / "provenance.json").write_text(json.dumps({"version": "test", "host": "h",
                                                        "seconds": 1.0}))
    rows = []
    for it in (0, iterations // 2, iterations):
        for space in SPACES:
            total = 10 if space == "boxes" else 10000
            frac = final[space] * it / iterations
            rows.append((it, space, round(frac * total), total, frac))
    pd.DataFrame(rows, columns=["iteration", "space", "cells", "total", "fraction"]).to_csv(
        folder / "exploration.csv", index=False)
    b = [("bootstrap", 100, 100, 0, 0)] + [("main", i, 90, 8, 2)
                                            for i in range(100, iterations + 1, 100)]
    pd.DataFrame(b, columns=["phase", "iteration", "hand", "stick", "object"]).to_csv(
        folder / "behaviours.csv", index=False)
    hier = condition.startswith("H1") and modules
    inter = [(i, f"mod{m}", 0.001 * m * i / iterations) for i in range(0, iterations + 1, 100)
             for m in range(1, 7)] if hier else []
    pd.DataFrame(inter, columns=["iteration", "module", "interest"]).to_csv(
        folder / "interests.csv", index=False)
    babble = [(i, f"mod{1 + i % 6}") for i in range(1, iterations + 1)] if hier else []
    pd.DataFrame(babble, columns=["iteration", "module"]).to_csv(folder / "babbling.csv",
                                                                index=False)
    pd.DataFrame(tools or [], columns=["iteration", "tool", "goal_x", "goal_y"]).to_csv(
        folder / "tool_choices.csv", index=False)
    pd.DataFrame([("main", 5, 0.3, 0.9, 0), ("main", 9, 0.6, 0.6, 9)],
                 columns=["phase", "iteration", "x", "y", "box"]).to_csv(
        folder / "sphere_positions.csv", index=False)


def fingerprint_of(name: str) -> str:
    """The goal set fingerprint write_competence gives a set by default."""
    return f"fnv1a64:{zlib.crc32(name.encode()):016x}"


def write_competence(folder: Path, errors: dict, evaluate_at=None, fingerprints=None,
                     spaces=None, answers=None, not_evaluated=()):
    """competence.csv and competence.json as a run writes them (docs/run-outputs.md):
    errors = {set name: {rule: {iteration: [the error of goal 0, goal 1, ...]}}},
    the sets in that order, each answered by the rules given it; a set's
    {iteration: [...]} alone is answered by exploit. answers: the rules asked
    for (the rows' order; default: those the sets have); evaluate_at (default:
    the iterations given), fingerprints and spaces by set name (default: one
    per name, the name)."""
    fingerprints = fingerprints or {}
    spaces = spaces or {}
    errors = {name: by if all(isinstance(k, str) for k in by) else {"exploit": by}
              for name, by in errors.items()}
    if answers is None:
        answers = [r for r in ("exploit", "dataset") if any(r in by for by in errors.values())]
        answers += sorted({r for by in errors.values() for r in by} - set(answers))
    iterations = sorted({it for by_rule in errors.values() for by_it in by_rule.values()
                         for it in by_it})
    sets = [{"name": name, "space": spaces.get(name, name), "columns": ["x", "y"],
             "count": len(next(iter(next(iter(by_rule.values())).values()))),
             "fingerprint": fingerprints.get(name, fingerprint_of(name)),
             "answers": [r for r in answers if r in by_rule],
             "description": f"the goals of {name}", "drawn": "uniform"}
            for name, by_rule in errors.items()]
    (folder / "competence.json").write_text(json.dumps(
        {"evaluate_at": iterations if evaluate_at is None else evaluate_at, "sets": sets,
         "answers": list(answers), "not_evaluated": list(not_evaluated)},
        indent=2, sort_keys=True))
    lines = ["iteration,set,space,goal,answer,error,module,tool"]
    for it in iterations:
        for s in sets:
            for rule in s["answers"]:
                for goal, error in enumerate(errors[s["name"]][rule].get(it, [])):
                    module, tool = (("none", "") if it == 0 else ("mod3", "stick1")
                                    if rule == "exploit" else ("dataset", ""))
                    lines.append(f"{it},{s['name']},{s['space']},{goal},{rule},{error!r},"
                                 f"{module},{tool}")
    (folder / "competence.csv").write_text("\n".join(lines) + "\n")


@pytest.fixture
def sweep(tmp_path):
    """H0-MB, H0-GB, H1, H1-CL x 3 trials, final exploration known per trial."""
    root = tmp_path / "sweep"
    finals = {
        "H0-MB": [0.50, 0.52, 0.51],
        "H0-GB": [0.30, 0.31, 0.29],
        "H1": [0.35, 0.36, 0.34],
        "H1-CL": [0.33, 0.32, 0.37],
    }
    objects = {"H0-MB": [0.001, 0.002, 0.001], "H0-GB": [0.004, 0.005, 0.006],
               "H1": [0.02, 0.03, 0.025], "H1-CL": [0.01, 0.012, 0.011]}
    for cond, hands in finals.items():
        for k, hand in enumerate(hands):
            final = {"hand": hand, "stick1": 0.01 * (k + 1), "stick2": 0.02,
                     "object": objects[cond][k], "boxes": 0.1 * k}
            # H1: long stick for 3 of 4 near goals; H1-CL: 1 of 4.
            long_near = 3 if cond == "H1" else 1
            tools = [(i, "stick1" if i < long_near else "stick2", 0.5, 0.5) for i in range(4)]
            tools.append((10, "stick1", 1.5, 0.5))  # far goal: not counted in the share
            write_run(root / cond / f"trial-{k:02d}", cond, k, final, tools=tools)
    return root, finals, objects
