"""tooluse.run and tooluse.load_run (python/tooluse/runs.py, python/run_binding.cc):
the CLI's run folder, byte for byte, read into pandas."""

from __future__ import annotations

import filecmp
import io
import json
import re

import numpy as np
import pandas as pd
import pytest

import tooluse
from test_gil import longest_pause_of_a_python_thread_during

DETERMINED = ["config.json"] + [f"{t}.csv" for t in tooluse.TABLES]


def cli_run(cli, out, *args):
    r = cli("run", "--out", out, *args)
    assert r.returncode == 0, r.stderr


def test_run_writes_the_clis_files(cli, tmp_path):
    run = tooluse.run("H1", 600, seed=3, out=tmp_path / "py", measure_every=200)
    cli_run(cli, tmp_path / "cli", "--condition", "H1", "--iterations", "600", "--seed", "3",
            "--measure-every", "200")
    for name in DETERMINED:
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert run.condition == "H1" and run.seed == 3
    assert run.config["iterations"] == 600 and run.config["engine"] == "analytic"
    assert run.provenance["iterations_stepped"] == 700


def test_other_options_reach_the_trial(cli, tmp_path):
    kwargs = dict(profile="cogsci2016", interest="deviation", learning_rule="chain",
                  measure_every=100, checkpoint_every=0, log_samples=True)
    run = tooluse.run("H1-CL", 300, 5, tmp_path / "py", **kwargs)
    cli_run(cli, tmp_path / "cli", "--condition", "H1-CL", "--iterations", "300", "--seed", "5",
            "--profile", "cogsci2016", "--interest", "deviation", "--learning-rule", "chain",
            "--measure-every", "100", "--checkpoint-every", "0", "--log-samples")
    for name in DETERMINED + ["samples.npy"]:
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert run.samples.shape == (400, 68) and run.samples.dtype == np.float64


def sample_columns(env: tooluse.Environment, goal_dims: int = 25) -> list[str]:
    return (["phase", "iteration", "module", "tool"] + [f"m{j}" for j in range(env.motor_dims)] +
            env.sensory_names + [f"g{j}" for j in range(goal_dims)] + ["tool_goal_x", "tool_goal_y"])


def test_load_samples_names_the_columns(cli, tmp_path):
    run = tooluse.run("H1", 300, 5, tmp_path / "py", profile="cogsci2016", log_samples=True)
    env = tooluse.Environment("cogsci2016")
    expected = sample_columns(env)
    assert env.motor_names == [f"m{j}" for j in range(12)]
    # The folder says what the columns are, one name a line.
    assert (run.path / "samples.columns.txt").read_text() == "".join(n + "\n" for n in expected)
    for source in (run, run.path, str(run.path)):
        samples = tooluse.load_samples(source)
        assert isinstance(samples, pd.DataFrame)
        assert list(samples.columns) == expected
        assert samples.shape == (400, 68)
        np.testing.assert_array_equal(samples.to_numpy(float), np.load(run.path / "samples.npy"))
    assert samples["phase"].dtype.kind == "i" and samples["iteration"].dtype.kind == "i"
    assert (samples["phase"] == 0).sum() == 100
    assert samples["module"].isna().sum() == 100, "motor babbling in the bootstrap"
    # The sensory columns are execute's: the logged motor commands, written as a
    # CSV with their header, executed again give them back.
    motors = tmp_path / "motors.csv"
    samples[env.motor_names].to_csv(motors, index=False)
    assert motors.read_text().startswith(",".join(env.motor_names) + "\n")
    r = cli("execute", "--profile", "cogsci2016", "--header", "--input", motors)
    assert r.returncode == 0, r.stderr
    again = pd.read_csv(io.StringIO(r.stdout), float_precision="round_trip")
    assert list(again.columns) == env.sensory_names
    np.testing.assert_array_equal(again.to_numpy(), samples[env.sensory_names].to_numpy())


def test_load_samples_refuses_what_it_cannot_name(tmp_path):
    run = tooluse.run("H0-MB", 50, 1, tmp_path / "r")
    with pytest.raises(tooluse.InputError,
                       match=r"holds no samples.npy \(the run was made without log_samples=True"):
        tooluse.load_samples(run)
    run = tooluse.run("H0-MB", 50, 1, tmp_path / "s", log_samples=True)
    columns = run.path / "samples.columns.txt"
    columns.write_text("phase\niteration\n")
    with pytest.raises(tooluse.InputError,
                       match=r"samples.columns.txt' names 2 columns, samples.npy has 68"):
        tooluse.load_samples(run.path)
    columns.unlink()
    with pytest.raises(tooluse.InputError, match=r"samples.columns.txt' is missing"):
        tooluse.load_samples(run.path)
    with pytest.raises(tooluse.InputError, match=r"is not a folder"):
        tooluse.load_samples(tmp_path / "nothing")


def test_the_rule_options_reach_the_trial(cli, tmp_path):
    kwargs = dict(profile="cogsci2016", neighbour_ties="rebuild", choice_ties="first",
                  competence_floor=0, learning_rule="all", motor_clip="execution")
    run = tooluse.run("H-RGB-P-AMB-PGITC", 400, 2, tmp_path / "py", **kwargs)
    cli_run(cli, tmp_path / "cli", "--condition", "H-RGB-P-AMB-PGITC", "--iterations", "400",
            "--seed", "2", "--profile", "cogsci2016", "--neighbour-ties", "rebuild",
            "--choice-ties", "first", "--competence-floor", "0", "--learning-rule", "all",
            "--motor-clip", "execution")
    for name in DETERMINED:
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert run.config["neighbour_ties"] == "rebuild" and run.config["competence_floor"] == 0
    with pytest.raises(tooluse.InputError, match="competence_floor='x': expected a number"):
        tooluse.run("H1", 10, 1, tmp_path / "bad", competence_floor="x")
    with pytest.raises(tooluse.InputError, match="competence_floor=-1.0: must be a finite number"):
        tooluse.run("H1", 10, 1, tmp_path / "bad", profile="cogsci2016", competence_floor=-1.0)
    with pytest.raises(tooluse.InputError, match="applies to the deviation interest measure"):
        tooluse.run("H1", 10, 1, tmp_path / "bad", competence_floor=0.2)  # paper: progress
    with pytest.raises(tooluse.InputError, match="neighbour_ties='': expected a rule's name"):
        tooluse.run("H1", 10, 1, tmp_path / "bad", neighbour_ties="")
    with pytest.raises(tooluse.InputError, match="unknown neighbour tie rule 'newest'"):
        tooluse.run("H1", 10, 1, tmp_path / "bad", neighbour_ties="newest")
    assert not (tmp_path / "bad").exists()


def test_box2d_run(cli, tmp_path):
    run = tooluse.run("H0-MB", 100, 2, tmp_path / "py", engine="box2d", contact="physical")
    cli_run(cli, tmp_path / "cli", "--condition", "H0-MB", "--iterations", "100", "--seed", "2",
            "--engine", "box2d", "--contact", "physical")
    for name in DETERMINED:
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert run.config["contact"] == "physical"


def test_tables_are_dataframes(tmp_path):
    run = tooluse.run("H1", 1000, 1, tmp_path / "r", measure_every=250)
    assert list(run.exploration.columns) == ["iteration", "space", "cells", "total", "fraction"]
    assert list(run.behaviours.columns) == ["phase", "iteration", "hand", "stick", "object"]
    assert list(run.interests.columns) == ["iteration", "module", "interest"]
    assert list(run.babbling.columns) == ["iteration", "module"]
    assert list(run.tool_choices.columns) == ["iteration", "tool", "goal_x", "goal_y"]
    assert list(run.sphere_positions.columns) == ["phase", "iteration", "x", "y", "box"]
    assert len(run.babbling) == 1000
    assert set(run.tables()) == set(tooluse.TABLES)
    assert all(isinstance(t, pd.DataFrame) for t in run.tables().values())
    curves = run.exploration_curves()
    assert list(curves.columns) == ["hand", "stick1", "stick2", "object", "boxes"]
    assert list(curves.index) == [0, 250, 500, 750, 1000]
    assert curves["hand"].is_monotonic_increasing
    assert run.samples is None
    again = tooluse.load_run(tmp_path / "r")
    pd.testing.assert_frame_equal(again.exploration, run.exploration)


def test_flat_conditions_have_empty_module_tables(tmp_path):
    run = tooluse.run("H0-GB", 200, 1, tmp_path / "r")
    assert run.interests.empty and run.babbling.empty
    assert list(run.interests.columns) == ["iteration", "module", "interest"]


def test_load_run_errors(tmp_path):
    with pytest.raises(tooluse.InputError, match="is not a folder"):
        tooluse.load_run(tmp_path / "missing")
    with pytest.raises(tooluse.InputError, match="holds no config.json"):
        tooluse.load_run(tmp_path)
    tooluse.run("H0-MB", 100, 1, tmp_path / "r")
    (tmp_path / "r" / "babbling.csv").unlink()
    with pytest.raises(tooluse.InputError, match="babbling.csv' is missing"):
        tooluse.load_run(tmp_path / "r")


def test_a_stopped_run_resumes_to_the_same_files(tmp_path):
    options = dict(checkpoint_every=100)
    tooluse.run("H1", 3000, 4, tmp_path / "whole", **options)
    calls = []

    def stop(done, total, seconds):
        # The first report comes after 256 iterations, past the first snapshot (200).
        calls.append((done, total))
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tooluse.run("H1", 3000, 4, tmp_path / "part", progress=stop, **options)
    assert calls == [(256, 3100)]
    with pytest.raises(tooluse.InputError, match="unfinished run"):
        tooluse.load_run(tmp_path / "part")
    with pytest.raises(tooluse.InputError, match=r"pass resume=True"):
        tooluse.run("H1", 3000, 4, tmp_path / "part", **options)
    tooluse.run("H1", 3000, 4, tmp_path / "part", resume=True, **options)
    for name in DETERMINED:
        assert filecmp.cmp(tmp_path / "whole" / name, tmp_path / "part" / name,
                           shallow=False), name
    # On a finished run, resume does nothing and reads it.
    assert tooluse.run("H1", 3000, 4, tmp_path / "part", resume=True,
                       **options).config["seed"] == 4


def test_progress_reaches_the_end(tmp_path):
    seen = []
    tooluse.run("H0-MB", 2000, 1, tmp_path / "r",
                progress=lambda done, total, seconds: seen.append(done))
    assert seen[-1] == 2100


def test_run_releases_the_gil(tmp_path):
    duration, gap, ticks = longest_pause_of_a_python_thread_during(
        lambda: tooluse.run("H1", 20000, 1, tmp_path / "r", checkpoint_every=0))
    assert gap < 0.5 * duration, (duration, gap, ticks)


def test_ctrl_c_stops_a_run(tmp_path):
    import _thread
    import threading
    import time

    timer = threading.Timer(0.3, _thread.interrupt_main)  # as SIGINT does
    timer.start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        tooluse.run("H1", 1_000_000, 1, tmp_path / "r", checkpoint_every=0)
    timer.join()
    assert time.perf_counter() - t0 < 10
    assert (tmp_path / "r" / ".checkpoint").exists()


def test_run_takes_a_condition_file(cli, tmp_path):
    """A user's condition file, as a path: the CLI's files, and config.json
    records the resolved modules."""
    arch = tmp_path / "two.toml"
    arch.write_text('description = "hand and stick 1"\n'
                    '[[module]]\nname = "m1"\ninput = "motor"\noutput = "hand"\n'
                    '[[module]]\nname = "m2"\ninput = "hand"\noutput = "stick1"\n')
    cond = tmp_path / "Two.toml"
    cond.write_text('description = "two modules"\narchitecture = "two.toml"\n'
                    'module_choice = "random"\n')
    run = tooluse.run(cond, 500, 2, tmp_path / "py", measure_every=100)
    cli_run(cli, tmp_path / "cli", "--condition", str(cond), "--iterations", "500", "--seed", "2",
            "--measure-every", "100")
    for name in DETERMINED:
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert run.condition == "Two"
    modules = run.config["architecture"]["modules"]
    assert [(m["name"], m["input"], m["output"], m["output_columns"]) for m in modules] == [
        ("m1", "motor", "hand", "1-9"), ("m2", "hand", "stick1", "10-15")]
    assert set(run.babbling["module"]) == {"m1", "m2"}
    with pytest.raises(tooluse.InputError, match=r"Two\.toml:3: module_choice: unknown"):
        cond.write_text('description = "two"\narchitecture = "two.toml"\nmodule_choice = "x"\n')
        tooluse.run(cond, 500, 2, tmp_path / "bad")


def _tree(root):
    """{relative path: bytes, or None for a folder} of everything under root."""
    return {p.relative_to(root).as_posix(): (None if p.is_dir() else p.read_bytes())
            for p in sorted(root.rglob("*"))}


def test_run_refuses_a_folder_it_may_not_write_and_leaves_it_as_it_was(tmp_path):
    """out= follows `tooluse run --out`'s rules (docs/reliability.md): not
    inside a run folder (its .checkpoint is removed whole when it finishes),
    not a folder of the user's files, not a folder holding only a user's .lock."""
    tooluse.run("H1", 200, seed=1, out=tmp_path / "h1", measure_every=100)
    (tmp_path / "h1" / ".checkpoint").mkdir()
    (tmp_path / "victim").mkdir()
    (tmp_path / "victim" / "notes.txt").write_text("my notes\n")
    (tmp_path / "locked").mkdir()
    (tmp_path / "locked" / ".lock").write_text("the user's\n")
    before = _tree(tmp_path)
    cases = [("h1/.checkpoint/py", False, "lies inside the run folder"),
             ("victim", True, "holds no config.json"),
             ("locked", False, "is not empty")]
    for out, resume, why in cases:
        with pytest.raises(tooluse.InputError, match=why):
            tooluse.run("H1", 200, seed=1, out=tmp_path / out, measure_every=100, resume=resume)
        assert _tree(tmp_path) == before, out


def test_a_condition_s_other_goal_space_is_read_with_the_five(tmp_path):
    run = tooluse.run("F-RGB", 300, seed=1, out=tmp_path / "r", profile="cogsci2016")
    assert list(run.exploration_curves().columns) == ["hand", "stick1", "stick2", "object",
                                                      "boxes", "hand+stick1"]
    assert run.config["exploration_grids"][0]["total"] == 32768


def test_compare_gives_the_report_s_tests(tmp_path):
    """tooluse.compare: the numbers of the report's mann_whitney.csv."""
    import subprocess, os
    for cond in ("H1", "H0-GB"):
        for seed in (0, 1, 2):
            tooluse.run(cond, 300, seed=seed, out=tmp_path / "s" / cond / f"t{seed}")
    table = tooluse.compare(tmp_path / "s")
    assert list(table.columns[:4]) == ["setting", "space", "a", "b"]
    assert set(zip(table["a"], table["b"])) == {("H1", "H0-GB")}  # the draft's pair
    binary = os.environ.get("TOOLUSE_BIN")
    if binary:
        r = subprocess.run([binary, "report", str(tmp_path / "s"), "--out", str(tmp_path / "r")],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        csv = pd.read_csv(tmp_path / "r" / "mann_whitney.csv")
        assert list(csv["p"]) == pytest.approx(list(table["p"]))
        assert list(csv["rank_biserial"]) == pytest.approx(list(table["rank_biserial"]))
    # A reference, pairs, and a list of Run objects.
    h1 = tooluse.load_run(tmp_path / "s" / "H1" / "t0")
    assert len(tooluse.compare([tmp_path / "s", h1], reference="H0-GB")) == len(table)
    with pytest.raises(tooluse.InputError, match="'H2' is not a condition of these runs"):
        tooluse.compare(tmp_path / "s", reference="H2")
    with pytest.raises(tooluse.InputError, match="give one of them"):
        tooluse.compare(tmp_path / "s", reference="H1", pairs=[("H1", "H0-GB")])


COMPETENCE_COLUMNS = ["iteration", "set", "space", "goal", "answer", "error", "module", "tool"]
COMPETENCE_DTYPES = {"iteration": "int64", "set": "object", "space": "object", "goal": "int64",
                     "answer": "object", "error": "float64", "module": "object",
                     "tool": "object"}


def with_competence(folder, rows: str, evaluation: dict | None = None):
    """competence.csv (its header, then `rows`) and competence.json into a run folder."""
    (folder / "competence.csv").write_text(",".join(COMPETENCE_COLUMNS) + "\n" + rows)
    evaluation = evaluation or {"answers": ["exploit", "dataset"], "evaluate_at": [0, 50],
                                "not_evaluated": [], "sets": [
        {"answers": ["exploit", "dataset"], "name": "object", "space": "object",
         "columns": ["sphere_x", "sphere_y"], "count": 2, "description": "two goals",
         "drawn": "uniform", "fingerprint": "fnv1a64:25eb47add9dd50dc"}]}
    (folder / "competence.json").write_text(json.dumps(evaluation))
    return evaluation


def test_competence_is_read_with_its_dtypes(tmp_path):
    run = tooluse.run("H0-MB", 50, 1, tmp_path / "r")
    # Errors written as integers are still float64; an empty tool is "", and a
    # set or module whose name pandas would take for a number or NA stays text.
    evaluation = with_competence(run.path, "0,object,object,0,exploit,1,none,\n"
                                           "0,object,object,1,dataset,0.25,none,\n"
                                           "50,NA,object,0,exploit,0.5,mod3,stick1\n"
                                           "50,1,object,1,dataset,0,dataset,\n")
    run = tooluse.load_run(run.path)
    c = run.competence
    assert list(c.columns) == COMPETENCE_COLUMNS
    assert dict(c.dtypes.astype(str)) == COMPETENCE_DTYPES
    assert c["iteration"].tolist() == [0, 0, 50, 50] and c["goal"].tolist() == [0, 1, 0, 1]
    assert c["error"].tolist() == [1.0, 0.25, 0.5, 0.0]
    assert c["set"].tolist() == ["object", "object", "NA", "1"]
    assert c["answer"].tolist() == ["exploit", "dataset", "exploit", "dataset"]
    assert c["module"].tolist() == ["none", "none", "mod3", "dataset"]
    assert c["tool"].tolist() == ["", "", "stick1", ""]
    assert all(isinstance(v, str) for column in ("set", "space", "answer", "module", "tool")
               for v in c[column])
    assert run.competence_config == evaluation
    # Every error a whole number (an exact hit): float64 all the same.
    with_competence(run.path, "0,object,object,0,exploit,0,none,\n"
                              "0,object,object,1,exploit,2,none,\n")
    assert tooluse.load_run(run.path).competence["error"].dtype == np.float64


def test_a_run_without_competence_has_an_empty_table_and_no_evaluation(tmp_path):
    run = tooluse.run("H0-MB", 50, 1, tmp_path / "r")
    assert run.competence_config is None
    c = run.competence
    assert c.empty and list(c.columns) == COMPETENCE_COLUMNS
    assert dict(c.dtypes.astype(str)) == COMPETENCE_DTYPES
    # A header alone (a run evaluated at no checkpoint) reads the same.
    with_competence(run.path, "")
    c = tooluse.load_run(run.path).competence
    assert c.empty and dict(c.dtypes.astype(str))["error"] == "float64"
    assert "competence" not in tooluse.TABLES, "an optional table: the required ones are TABLES"


@pytest.mark.parametrize("rows,match", [
    ("0,object,object,0,exploit,0.5,none,,\n", r"competence.csv': line 2: more fields than "
                                                r"the header's 8"),
    ("0,object,object,0,exploit,0.5,none,\n0,object,object,1,exploit,0.5,none,,\n",
     r"competence.csv': cannot read the table: Error tokenizing data. C error: Expected 8 "
     r"fields in line 3, saw 9"),
    ("0,object,object,0,exploit,abc,none,\n", r"competence.csv': column 'error' holds a value "
                                              r"that is not a finite number \('abc'\)"),
    ("0,object,object,0,exploit,inf,none,\n", r"competence.csv': column 'error' holds a value "
                                              r"that is not a finite number \(inf\)"),
    ("0,object,object,0.5,exploit,0.5,none,\n", r"competence.csv': column 'goal' holds a value "
                                                r"that is not an integer \(0.5\)"),
    ("0,object,object,0,exploit,0.5,none,\n0,object,object,1,exploit,-0.25,none,\n",
     r"competence.csv': line 3: column 'error' holds a negative value \(-0.25\): an error is "
     r"a distance, >= 0"),
], ids=["extra-field-first", "extra-field", "error-text", "error-inf", "goal-real",
        "error-negative"])
def test_a_damaged_competence_table_is_refused_by_name(tmp_path, rows, match):
    run = tooluse.run("H0-MB", 50, 1, tmp_path / "r")
    with_competence(run.path, rows)
    with pytest.raises(tooluse.InputError, match=match):
        tooluse.load_run(run.path)
    (run.path / "competence.csv").write_text("iteration,set,space,goal,answer,err,module,tool\n")
    with pytest.raises(tooluse.InputError, match=r"competence.csv': unexpected header \["):
        tooluse.load_run(run.path)
    # The provisional format, without the answer column.
    (run.path / "competence.csv").write_text("iteration,set,space,goal,error,module,tool\n")
    with pytest.raises(tooluse.InputError, match=r"competence.csv': unexpected header \["):
        tooluse.load_run(run.path)
    (run.path / "competence.csv").write_text(",".join(COMPETENCE_COLUMNS) + "\n")
    (run.path / "competence.json").write_text("[1]")
    with pytest.raises(tooluse.InputError, match=r"competence.json': expected a JSON object"):
        tooluse.load_run(run.path)


def test_run_evaluates_competence_as_the_cli(cli, tmp_path):
    run = tooluse.run("H1", 1500, 4, tmp_path / "py", evaluate_at=[0, 700, 1500],
                      goals=["object"], answer=["exploit", "dataset"])
    cli_run(cli, tmp_path / "cli", "--condition", "H1", "--iterations", "1500", "--seed", "4",
            "--evaluate-at", "0,700,1500", "--goals", "object", "--answer", "exploit,dataset")
    for name in ("competence.csv", "competence.json", "exploration.csv"):
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    assert len(run.competence) == 3 * 2 * 1000
    assert list(run.competence.answer.unique()) == ["exploit", "dataset"]
    assert run.competence_config["evaluate_at"] == [0, 700, 1500]


def test_run_refuses_a_bad_evaluation(tmp_path):
    with pytest.raises(tooluse.InputError, match=r"evaluate_at: 5000 is beyond the run's 1000"):
        tooluse.run("H1", 1000, 1, tmp_path / "a", evaluate_at=[0, 5000])
    with pytest.raises(tooluse.InputError, match="goals: needs evaluate_at"):
        tooluse.run("H1", 1000, 1, tmp_path / "b", goals=["object"])
    with pytest.raises(tooluse.InputError, match="not a number of iterations"):
        tooluse.run("H1", 1000, 1, tmp_path / "c", evaluate_at=[0.5])
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_load_run_reads_a_run_of_another_scene(cli, tmp_path):
    # Was: refused, "expected hand, stick1, stick2, object, boxes once each".
    run = tooluse.run("M-NN-LP-AMB", 1000, 2, tmp_path / "py", profile="iros2016",
                      measure_every=250)
    cli_run(cli, tmp_path / "cli", "--condition", "M-NN-LP-AMB", "--iterations", "1000",
            "--seed", "2", "--profile", "iros2016", "--measure-every", "250")
    for name in DETERMINED:
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    again = tooluse.load_run(tmp_path / "cli")
    assert not run.classic and not again.classic
    # Each element's space, in the scene's layout order: the module's spaces.
    elements = list(tooluse.Environment("iros2016").spaces)
    assert len(elements) == 15 and elements[3] == "magnetic1"
    curves = again.exploration_curves()
    assert list(curves.columns) == elements
    assert list(curves.index) == [0, 250, 500, 750, 1000]
    e = pd.read_csv(tmp_path / "cli" / "exploration.csv")
    for space in ("hand", "cat", "static4"):
        np.testing.assert_array_equal(curves[space], e[e["space"] == space]["fraction"])
    # The classic scene's measures: their header only.
    assert again.behaviours.empty and again.sphere_positions.empty
    assert list(again.behaviours.columns) == ["phase", "iteration", "hand", "stick", "object"]
    assert len(again.babbling) == 1000 and set(again.interests["module"]) == {
        f"mod{k}" for k in range(1, 16)}
    assert tooluse.load_run(tooluse.run("H0-MB", 50, 1, tmp_path / "paper").path).classic


def test_a_run_of_another_scene_whose_rows_disagree_is_refused_by_line(tmp_path):
    run = tooluse.run("RmB", 400, 1, tmp_path / "r", profile="iros2016", measure_every=200)
    e = run.path / "exploration.csv"
    lines = e.read_text().splitlines(keepends=True)
    # Iteration 200's cat row (line 2 + 15 + 9) is gone: its dog row is where the cat was.
    assert lines[1 + 15 + 9].startswith("200,cat,")
    e.write_text("".join(lines[:1 + 15 + 9] + lines[1 + 15 + 10:]))
    with pytest.raises(tooluse.InputError, match=re.escape(
            f"'{e}': line 26: iteration 200 has the spaces ") + r"\[.*'scratch3', 'dog'.*\], "
            r"the first measured iteration \[.*'scratch3', 'cat', 'dog'.*\]"):
        tooluse.load_run(run.path)
    # A space twice in one iteration, the first included.
    e.write_text("".join(lines[:3] + lines[2:]))
    with pytest.raises(tooluse.InputError, match=re.escape(
            f"'{e}': line 4: iteration 0 has the spaces ['hand', 'stick1', 'stick1', ") +
            r".*\(expected the spaces of the first measured iteration, once each\)"):
        tooluse.load_run(run.path)
