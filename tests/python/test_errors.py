"""Bad input raises tooluse.InputError (a ValueError) with the CLI's message;
never a crash (python/errors_binding.cc and the checks of every binding)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import tooluse

GOOD = [0.1] * 12


def message(f) -> str:
    with pytest.raises(tooluse.InputError) as e:
        f()
    assert isinstance(e.value, ValueError)
    return str(e.value)


@pytest.mark.parametrize("kwargs,args", [
    (dict(profile="nope"), ["--profile", "nope"]),
    (dict(profile="/nonexistent/p.toml"), ["--profile", "/nonexistent/p.toml"]),
    (dict(engine="bullet"), ["--engine", "bullet"]),
    (dict(engine="box2d", contact="soft"), ["--engine", "box2d", "--contact", "soft"]),
])
def test_environment_errors_are_the_clis(cli_error, kwargs, args):
    assert message(lambda: tooluse.Environment(**kwargs)) == cli_error("execute", *args, input="")


def test_bad_profile_file_is_the_clis(cli_error, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[environment]\nunknown = 1\n")
    assert message(lambda: tooluse.Environment(str(bad))) == cli_error(
        "execute", "--profile", bad, input="")


@pytest.mark.parametrize("value,text", [(math.nan, "nan"), (math.inf, "inf"),
                                        (-math.inf, "-inf")])
def test_non_finite_motor_values_say_what_the_cli_says(cli_error, value, text):
    env = tooluse.Environment()
    m = list(GOOD)
    m[2] = value
    cli = cli_error("execute", input=",".join(map(str, m[:2])) + f",{text}," +
                    ",".join(map(str, m[3:])) + "\n")
    # The CLI names the line of its input, the module the argument.
    assert cli == f"<stdin>:1: value 3 '{text}' is not finite (NaN and infinity are not motor values)"
    assert message(lambda: env.execute(m)) == cli.replace("<stdin>:1", "m")
    M = np.array([GOOD, GOOD, m])
    assert message(lambda: env.execute_batch(M)) == cli.replace("<stdin>:1", "M[2]")
    assert message(lambda: env.render(m)) == cli.replace("<stdin>:1", "m")


def test_wrong_lengths_and_shapes():
    env = tooluse.Environment()
    assert message(lambda: env.execute(GOOD[:11])) == "m: expected 12 motor values, found 11"
    assert message(lambda: env.execute([])) == "m: expected 12 motor values, found 0"
    assert message(lambda: env.execute([GOOD])) == (
        "m: expected a vector of 12 motor values, got an array of shape (1, 12)")
    assert message(lambda: env.execute(0.5)) == (
        "m: expected a vector of 12 motor values, got an array of shape ()")
    assert message(lambda: env.execute_batch(np.zeros((3, 11)))) == (
        "M: expected an N x 12 array of motor vectors, got shape (3, 11)")
    assert message(lambda: env.execute_batch(GOOD)) == (
        "M: expected an N x 12 array of motor vectors, got shape (12,)")
    assert message(lambda: env.execute_batch(np.zeros((2, 3, 12)))) == (
        "M: expected an N x 12 array of motor vectors, got shape (2, 3, 12)")
    with pytest.raises((TypeError, ValueError)):
        env.execute(["a"] * 12)


def test_a_bad_row_stops_the_batch_before_anything_runs():
    env = tooluse.Environment()
    M = np.zeros((1000, 12))
    M[999, 0] = np.nan
    assert message(lambda: env.execute_batch(M)).startswith("M[999]: value 1 'nan'")


def test_render_errors():
    env = tooluse.Environment()
    assert message(lambda: env.render(GOOD, step=50)) == (
        "step=50: expected 'rest' or a step in 0..49")
    assert message(lambda: env.render(GOOD, step=-1)) == (
        "step=-1: expected 'rest' or a step in 0..49")
    assert message(lambda: env.render(GOOD, step=10**30)).startswith("step=1000000000000000000000000000000:")
    assert message(lambda: env.render(GOOD, step="last")) == (
        "step='last': expected 'rest' or a step in 0..49")
    assert message(lambda: env.render(GOOD, snapshots=51)) == (
        "snapshots=51: expected 1..50 ghosted poses")
    assert message(lambda: env.render(GOOD, step=3, snapshots=2)) == (
        "choose one of step and snapshots")
    assert message(lambda: env.render(step=3)).startswith("no movement given")
    assert message(lambda: env.render(snapshots=3)).startswith("no movement given")
    assert message(lambda: env.render(size=(8, 800))) == (
        "size=(8, 800): expected (width, height), each in 16..4096")
    assert message(lambda: env.render(size=800)) == (
        "size=800: expected (width, height), each in 16..4096")
    assert "inverted" in message(lambda: env.render(view=(1, -1, 0, 1)))
    assert "4 numbers" in message(lambda: env.render(view=(1, 2, 3)))
    assert "style" in message(lambda: env.render(style="/nonexistent.toml"))


def test_render_style_error_is_the_clis(cli_error, tmp_path):
    env = tooluse.Environment()
    assert message(lambda: env.render(style="/nonexistent.toml")) == cli_error(
        "render", "--style", "/nonexistent.toml", "--step", "rest", "--output", tmp_path / "x.png")


def test_run_errors_are_the_clis(cli_error, tmp_path):
    cases = [
        (dict(condition="H9"), ["--condition", "H9"]),
        (dict(interest="boredom"), ["--interest", "boredom"]),
        (dict(learning_rule="greedy"), ["--learning-rule", "greedy"]),
        (dict(engine="box2d", contact="soft"), ["--engine", "box2d", "--contact", "soft"]),
    ]
    for k, (kwargs, args) in enumerate(cases):
        py_out, cli_out = tmp_path / f"py{k}", tmp_path / f"cli{k}"
        options = {"--condition": "H1", "--iterations": "100", "--seed": "1", "--out": cli_out}
        options.update(zip(args[::2], args[1::2]))
        cli_args = ["run"] + [word for pair in options.items() for word in pair]
        expected = cli_error(*cli_args).replace(str(cli_out), str(py_out))
        call = {**dict(condition="H1", iterations=100, seed=1, out=py_out), **kwargs}
        assert message(lambda: tooluse.run(**call)) == expected, kwargs
    assert message(lambda: tooluse.run("H1", 10, -1, tmp_path / "neg")) == (
        "seed=-1: expected an integer in 0..18446744073709551615")


@pytest.mark.parametrize("kwargs,expected", [
    (dict(iterations=200.7), "iterations=200.7: expected an integer, got float"),
    (dict(seed=1.5), "seed=1.5: expected an integer, got float"),
    (dict(seed=True), "seed=True: expected an integer, got a bool"),
    (dict(seed=2**64), "seed=18446744073709551616: expected an integer in 0..18446744073709551615"),
    (dict(measure_every="5"), "measure_every='5': expected an integer, got str"),
])
def test_run_refuses_what_it_would_otherwise_round(tmp_path, kwargs, expected):
    call = {**dict(condition="H1", iterations=100, seed=1, out=tmp_path / "r"), **kwargs}
    assert message(lambda: tooluse.run(**call)) == expected
    assert not (tmp_path / "r").exists()


def test_run_takes_numpy_integers(tmp_path):
    r = tooluse.run("H0-MB", np.int64(50), np.uint64(3), tmp_path / "np")
    assert r.seed == 3 and int(r.config["iterations"]) == 50


# What the CLI says of its options, Python says of its parameters: the CLI's
# "--iterations must be positive (got 0)" is "iterations=0: must be positive".
@pytest.mark.parametrize("kwargs,expected", [
    (dict(iterations=0), "iterations=0: must be positive"),
    (dict(iterations=-5), "iterations=-5: must be positive"),
    (dict(measure_every=0), "measure_every=0: must be positive"),
    (dict(checkpoint_every=-1), "checkpoint_every=-1: must be >= 0 (0: no snapshots)"),
    (dict(profile="cogsci2016", competence_floor=-1.0),
     "competence_floor=-1.0: must be a finite number >= 0"),
    (dict(profile="cogsci2016", competence_floor=float("nan")),
     "competence_floor=nan: must be a finite number >= 0"),
    (dict(competence_floor=0.2),
     "competence_floor=0.2: applies to the deviation interest measure only (the interest "
     "measure in force is progress)"),
    (dict(contact="physical"),
     "the analytic engine has no contact mode (got 'physical'); use engine='box2d'"),
])
def test_run_errors_name_the_python_parameters(tmp_path, kwargs, expected):
    call = {**dict(condition="H1", iterations=100, seed=1, out=tmp_path / "r"), **kwargs}
    assert message(lambda: tooluse.run(**call)) == expected
    assert not (tmp_path / "r").exists()


def test_environment_errors_name_the_python_parameters():
    assert message(lambda: tooluse.Environment(contact="kinematic")) == (
        "the analytic engine has no contact mode (got 'kinematic'); use engine='box2d'")


def test_run_into_a_used_folder(tmp_path):
    out = tmp_path / "used"
    out.mkdir()
    (out / "note.txt").write_text("x")
    assert message(lambda: tooluse.run("H1", 10, 1, out)) == (
        f"output folder '{out}' is not empty; pass resume=True to continue the run in it, or "
        "choose a new folder")
    afile = tmp_path / "file"
    afile.write_text("x")
    assert message(lambda: tooluse.run("H1", 10, 1, afile)) == (
        f"out='{afile}': exists and is not a folder")


def test_no_message_of_the_python_api_names_a_cli_option(tmp_path):
    """Every error the run and Environment checks raise, across their
    parameters: none names a --option."""
    calls = [
        lambda: tooluse.run("H9", 10, 1, tmp_path / "a"),
        lambda: tooluse.run("H1", 0, 1, tmp_path / "a"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", measure_every=-1),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", checkpoint_every=-2),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", competence_floor=1.0),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", profile="cogsci2016",
                            competence_floor=-2),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", contact="physical"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", engine="box2d", contact="x"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", interest="x"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", learning_rule="x"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", neighbour_ties="x"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", choice_ties="x"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", motor_clip="x"),
        lambda: tooluse.run("H1", 10, 1, tmp_path / "a", profile="nope"),
        lambda: tooluse.Environment(contact="physical"),
        lambda: tooluse.Environment(engine="x"),
    ]
    for call in calls:
        text = message(call)
        assert re.search(r"(^|[\s('\"`])--?[a-z]", text) is None, text


@pytest.mark.parametrize("m,expected", [
    (np.full(12, 0.1 + 0j), "m: expected real numbers, got an array of dtype complex128"),
    (np.zeros(12, dtype=bool), "m: expected real numbers, got an array of dtype bool"),
    (["a"] * 12, "m: expected real numbers, got an array of dtype <U1"),
])
def test_motor_vectors_must_be_real_numbers(m, expected):
    env = tooluse.Environment()
    assert message(lambda: env.execute(m)) == expected
    assert message(lambda: env.execute_batch([m])) == expected.replace("m:", "M:", 1)
    assert message(lambda: env.render(m)) == expected


def test_a_ragged_batch_is_an_input_error():
    env = tooluse.Environment()
    assert message(lambda: env.execute_batch([[0.1] * 12, [0.1] * 11])).startswith(
        "M: expected real numbers in an array, got ")


def test_render_integers_are_checked_not_rounded():
    env = tooluse.Environment()
    assert env.render(GOOD, step=np.int64(5), size=(32, 32)).shape == (32, 32, 3)
    assert message(lambda: env.render(GOOD, size=(20.7, 20))) == (
        "size[0]=20.7: expected an integer, got float")
    assert message(lambda: env.render(GOOD, size=(2**40, 20))).startswith("size[0]=1099511627776")
    assert message(lambda: env.render(GOOD, snapshots=2**40)).startswith("snapshots=1099511627776")
    assert message(lambda: env.render(GOOD, step=2.0)) == "step=2.0: expected an integer, got float"
    assert message(lambda: env.render_frames(None)) == (
        "m: render_frames needs a movement (a motor vector)")


def test_load_run_refuses_damaged_files(tmp_path):
    good = tooluse.run("H0-MB", 50, 1, tmp_path / "good").path
    import shutil
    cases = {
        "config.json": (b"[1, 2]", "expected a JSON object, got list"),
        "exploration.csv": (b"\xff\xfe\x00garbage", "cannot read the table"),
        "samples.npy": (b"not numpy", "not a readable samples.npy"),
    }
    for name, (content, expected) in cases.items():
        bad = tmp_path / f"bad-{name}"
        shutil.copytree(good, bad)
        (bad / name).write_bytes(content)
        assert expected in message(lambda: tooluse.load_run(bad)), name
