"""tooluse.Environment (python/tooluse/environment.py, python/environment_binding.cc):
shapes, dtypes, names, and the very numbers of `tooluse execute`."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

import tooluse
from conftest import SOURCE_DIR, motor_text

SETTINGS = [
    ("paper", "analytic", None),
    ("cogsci2016", "analytic", None),
    ("paper", "box2d", None),
    ("paper", "box2d", "physical"),
]


def cli_execute(cli, M: np.ndarray, profile: str, engine: str, contact: str | None):
    args = ["execute", "--profile", profile, "--engine", engine, "--final-state", "--header"]
    if contact:
        args += ["--contact", contact]
    r = cli(*args, input=motor_text(M))
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    table = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    return lines[0].split(","), table


def test_layout_names_shapes():
    env = tooluse.Environment()
    assert (env.profile, env.engine, env.contact) == ("paper", "analytic", None)
    assert env.motor_dims == 12 and env.sensory_dims == 25 and env.steps == 50
    assert env.sensory_names[0] == "hand_x_12" and env.sensory_names[-1] == "box_distance"
    assert env.final_names == ["final_hand_x", "final_hand_y", "final_stick1_x",
                               "final_stick1_y", "final_stick2_x", "final_stick2_y",
                               "final_sphere_x", "final_sphere_y", "held", "box"]
    assert env.spaces == {"hand": (0, 9), "stick1": (9, 6), "stick2": (15, 6),
                          "object": (21, 2), "boxes": (23, 2)}
    bounds = env.sensory_bounds
    assert bounds.shape == (25, 2) and bounds.dtype == np.float64
    assert list(bounds[-2]) == [0, 10]
    box2d = tooluse.Environment("cogsci2016", "box2d")
    assert (box2d.engine, box2d.contact) == ("box2d", "kinematic")
    assert repr(box2d) == "Environment(profile='cogsci2016', engine='box2d', contact='kinematic')"


def test_execute_shapes_and_dtypes(tool_movements):
    env = tooluse.Environment()
    out = env.execute(tool_movements[0])
    sensory, final = out
    assert isinstance(out, tooluse.Execution)
    assert sensory.shape == (25,) and sensory.dtype == np.float64
    assert final.shape == (10,) and final.dtype == np.float64
    assert final[8] in (1, 2, 3)  # these movements grasp a stick
    S, F = env.execute_batch(tool_movements[:7])
    assert S.shape == (7, 25) and F.shape == (7, 10)
    assert S.dtype == F.dtype == np.float64
    assert S.flags.c_contiguous and F.flags.c_contiguous
    S0, F0 = env.execute_batch(np.empty((0, 12)))
    assert S0.shape == (0, 25) and F0.shape == (0, 10)


@pytest.mark.parametrize("profile,engine,contact", SETTINGS)
def test_values_equal_the_cli(cli, tool_movements, random_movements, profile, engine, contact):
    M = np.vstack([tool_movements, random_movements])
    if engine == "box2d":
        M = M[::3]  # ~0.3 ms a movement: a third is plenty
    header, table = cli_execute(cli, M, profile, engine, contact)
    env = tooluse.Environment(profile, engine, contact)
    assert header == env.sensory_names + env.final_names
    S, F = env.execute_batch(M)
    # Exactly: the CLI prints 17 significant digits, which read back to the same double.
    np.testing.assert_array_equal(S, table[:, :25])
    np.testing.assert_array_equal(F, table[:, 25:])
    for i in range(0, len(M), 17):
        s, f = env.execute(M[i])
        np.testing.assert_array_equal(s, S[i])
        np.testing.assert_array_equal(f, F[i])


def test_inputs_are_converted_and_clipped():
    env = tooluse.Environment()
    m = [0.5] * 12
    a = env.execute(m).sensory
    np.testing.assert_array_equal(env.execute(tuple(m)).sensory, a)
    np.testing.assert_array_equal(env.execute(np.array(m, dtype=np.float32)).sensory, a)
    np.testing.assert_array_equal(env.execute_batch([m, m]).sensory, [a, a])
    # A strided (non-contiguous) batch is converted, not misread.
    M = np.tile(np.array(m), (4, 2))[:, ::2]
    np.testing.assert_array_equal(env.execute_batch(M).sensory, [a] * 4)
    # Values outside [-1, 1] are clipped: that is the model.
    np.testing.assert_array_equal(env.execute([3.0] * 12).sensory, env.execute([1.0] * 12).sensory)


def test_batch_is_independent_of_history(tool_movements):
    # Box2D rebuilds its world per movement: order does not matter.
    env = tooluse.Environment("paper", "box2d")
    M = tool_movements[:20]
    S, _ = env.execute_batch(M)
    R, _ = env.execute_batch(M[::-1])
    np.testing.assert_array_equal(S, R[::-1])


# -- pickling ---------------------------------------------------------------

PICKLED = [
    ("paper", "analytic", None),
    ("cogsci2016", "box2d", "physical"),
    ("iros2016", "analytic", None),
    ("iros2016", "box2d", "kinematic"),
]


@pytest.mark.parametrize("profile,engine,contact", PICKLED)
def test_an_environment_pickles_with_its_stream(profile, engine, contact):
    import pickle

    env = tooluse.Environment(profile, engine, contact)
    env.seed(9)
    env.execute(np.zeros(env.motor_dims))  # the stream moves on from its seed
    copy = pickle.loads(pickle.dumps(env))
    assert isinstance(copy, tooluse.Environment)
    assert (copy.profile, copy.profile_source, copy.engine, copy.contact) == (
        env.profile, env.profile_source, env.engine, env.contact)
    assert copy.random_state() == env.random_state()
    M = np.random.default_rng(2).uniform(-1, 1, size=(5, env.motor_dims))
    np.testing.assert_array_equal(copy.execute_batch(M).sensory, env.execute_batch(M).sensory)
    assert copy.random_state() == env.random_state()


def test_a_profile_file_pickles_by_its_absolute_path(tmp_path, monkeypatch):
    import pickle
    import shutil

    shutil.copy(SOURCE_DIR / "assets/profiles/paper.toml", tmp_path / "mine.toml")
    monkeypatch.chdir(tmp_path)
    env = tooluse.Environment("mine.toml")
    data = pickle.dumps(env)
    monkeypatch.chdir(SOURCE_DIR)
    copy = pickle.loads(data)
    assert copy.profile == "mine" and Path(copy.profile_source).resolve() == (
        tmp_path / "mine.toml").resolve()


def test_a_pool_executes_as_the_process_does():
    # The environment travels to the pool's processes with its stream: each
    # task executes on a copy at the state the environment had when mapped.
    import multiprocessing
    import pickle

    for profile in ("paper", "iros2016"):
        env = tooluse.Environment(profile)
        env.seed(4)
        M = list(np.random.default_rng(6).uniform(-1, 1, size=(6, env.motor_dims)))
        expected = [pickle.loads(pickle.dumps(env)).execute(m) for m in M]
        with multiprocessing.get_context("spawn").Pool(2) as pool:
            results = pool.map(env.execute, M)
        for got, want in zip(results, expected):
            assert isinstance(got, tooluse.Execution)
            np.testing.assert_array_equal(got.sensory, want.sensory)
            np.testing.assert_array_equal(got.final, want.final)


def test_random_state_round_trips_and_refuses_bad_text():
    env = tooluse.Environment("iros2016")
    state = env.random_state()
    a = env.execute(np.zeros(12))
    env.set_random_state(state)
    np.testing.assert_array_equal(env.execute(np.zeros(12)).sensory, a.sensory)
    assert tooluse.Environment().random_state() == ""  # the classic scene draws nothing
    with pytest.raises(tooluse.InputError):
        env.set_random_state("not a state")
    with pytest.raises(tooluse.InputError, match="state: expected the text"):
        env.set_random_state(5)
