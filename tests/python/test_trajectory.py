"""tooluse.Trajectory (python/tooluse/trajectory.py, python/trajectory.cc): every
element's position at every step, the same data for every scene, agreeing with
execute(); the rest; command trajectories, and the engines' causality that
the step-by-step gym environment relies on."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import tooluse
from conftest import SOURCE_DIR

ASSETS = Path(__file__).resolve().parents[2] / "assets"

# Every engine and contact mode of the classic scene, and the iros2016 scene
# (a random stream: distractors on a walk) with both of its engines.
SETTINGS = [
    ("paper", "analytic", None),
    ("paper", "box2d", "kinematic"),
    ("paper", "box2d", "physical"),
    ("iros2016", "analytic", None),
    ("iros2016", "box2d", "kinematic"),
]


def final_of(env, execution):
    return dict(zip(env.final_names, execution.final))


def movements(env, n=6, seed=1):
    """Random movements, after some that grasp a stick and carry an object."""
    M = np.random.default_rng(seed).uniform(-1, 1, size=(n, env.motor_dims))
    if env.profile == "paper":
        tools = np.loadtxt(SOURCE_DIR / "tests/data/tool_movements_paper.csv", delimiter=",",
                           comments="#", ndmin=2)
        M = np.vstack([tools[[9, 14, 17]], M])  # these move the sphere with stick 2
    if env.profile == "iros2016":
        magnetic = np.loadtxt(ASSETS / "examples/scenes/iros2016-magnetic.csv", delimiter=",",
                              comments="#", skiprows=3)
        M = np.vstack([magnetic, M])
    return M


@pytest.mark.parametrize("profile,engine,contact", SETTINGS)
def test_shapes_names_and_dtypes(profile, engine, contact):
    env = tooluse.Environment(profile, engine, contact)
    traj = env.trajectory(np.zeros(env.motor_dims))
    T = env.steps + 1
    links = traj.joints.shape[1]
    n, m = len(traj.stick_names), len(traj.object_names)
    assert traj.arm.shape == (T, links + 1, 2) and traj.hand.shape == (T, 2)
    assert traj.joints.shape == (T, links) and traj.gripper.shape == (T,)
    for a in (traj.sticks.handle, traj.sticks.end, traj.sticks.bend):
        assert a.shape == (T, n, 2) and a.dtype == np.float64
    assert traj.sticks.angle.shape == (T, n) and traj.sticks.held.dtype == np.bool_
    assert traj.objects.shape == (T, m, 2)
    if profile == "paper":
        assert (links, traj.stick_names, traj.object_names) == (3, ("stick1", "stick2"),
                                                                ("sphere",))
    else:
        assert traj.stick_names == ("stick1", "stick2") and m == 12
        assert "magnetic1" in traj.object_names and "cat" in traj.object_names
    # Row 0 is the rest: the arm straight up from its base, the gripper at 0.
    rest = env.rest()
    np.testing.assert_allclose(traj.arm[0], rest.arm[0], atol=1e-6)
    assert traj.gripper[0] == 0 and set(traj.gripper[1:]) <= {-1.0, 1.0}
    assert isinstance(traj.execution, tooluse.Execution)


@pytest.mark.parametrize("profile,engine,contact", SETTINGS)
def test_the_last_step_is_the_final_state(profile, engine, contact):
    env = tooluse.Environment(profile, engine, contact)
    exact = engine == "analytic"
    for m in movements(env):
        state = env.random_state()
        traj = env.trajectory(m)
        env.set_random_state(state)
        execution = env.execute(m)
        # The same execution: the same numbers as execute(m).
        np.testing.assert_array_equal(traj.execution.sensory, execution.sensory)
        np.testing.assert_array_equal(traj.execution.final, execution.final)
        final = final_of(env, execution)
        last = {"final_hand_x": traj.hand[-1, 0], "final_hand_y": traj.hand[-1, 1]}
        for i, name in enumerate(traj.stick_names):
            last[f"final_{name}_x"], last[f"final_{name}_y"] = traj.sticks.end[-1, i]
        for i, name in enumerate(traj.object_names):
            key = "final_sphere" if profile == "paper" else f"final_{name}"
            last[f"{key}_x"], last[f"{key}_y"] = traj.objects[-1, i]
        held = sum(1 << i for i in range(len(traj.stick_names)) if traj.sticks.held[-1, i])
        assert held == final["held"]
        for key, value in last.items():
            if exact:
                assert value == final[key], key
            else:
                # Box2D's final hand is its bodies' float position; the
                # classic trajectory's is the kinematics of its joint angles.
                assert value == pytest.approx(final[key], abs=2e-5), key
        # The held sticks' handles are at the hand.
        for i in np.flatnonzero(traj.sticks.held[-1]):
            np.testing.assert_allclose(traj.sticks.handle[-1, i], traj.hand[-1], atol=2e-5)


def test_sampled_steps_agree_with_the_sensory_vector():
    env = tooluse.Environment("cogsci2016")
    names = env.sensory_names
    for m in movements(env, 20, seed=4):
        traj = env.trajectory(m)
        s = traj.execution.sensory
        for t in (15, 32, 49):  # cogsci2016's sample steps
            assert s[names.index(f"hand_x_{t}")] == pytest.approx(traj.hand[t + 1, 0], abs=1e-12)
            assert s[names.index(f"hand_y_{t}")] == pytest.approx(traj.hand[t + 1, 1], abs=1e-12)
            assert s[names.index(f"gripper_{t}")] == traj.gripper[t + 1]


def test_a_scene_of_seven_links():
    env = tooluse.Environment(profile=str(ASSETS / "examples/scenes/seven-links.toml"))
    traj = env.trajectory(np.full(env.motor_dims, 0.3))
    assert env.dofs == 8  # seven joints and the gripper
    assert traj.arm.shape == (env.steps + 1, 8, 2)  # the base and the end of each link
    assert traj.joints.shape == (env.steps + 1, 7)
    # The joints read from the points rebuild the points.
    angle = np.pi * (0.5 + np.cumsum(traj.joints, axis=1))
    links = np.diff(traj.arm, axis=1)
    np.testing.assert_allclose(np.arctan2(links[..., 1], links[..., 0]),
                               np.angle(np.exp(1j * angle)), atol=1e-9)


@pytest.mark.parametrize("profile", ["paper", "cogsci2016", "iros2016"])
def test_the_rest_draws_nothing_and_is_not_the_zero_movement(profile):
    env = tooluse.Environment(profile)
    state = env.random_state()
    rest = env.rest()
    assert env.random_state() == state  # no draw
    assert rest.arm.shape[0] == 1 and rest.gripper[0] == 0
    sensory, final = rest.execution
    assert sensory.shape == (env.sensory_dims,) and final.shape == (len(env.final_names),)
    bounds = env.sensory_bounds
    assert ((sensory >= bounds[:, 0]) & (sensory <= bounds[:, 1])).all()
    names = env.sensory_names
    hand_x = [i for i, n in enumerate(names) if n.startswith("hand_x_")]
    np.testing.assert_array_equal(sensory[hand_x], rest.hand[0, 0])
    f = final_of(env, rest.execution)
    assert f["held"] == 0
    assert (f["final_hand_x"], f["final_hand_y"]) == tuple(rest.hand[0])
    np.testing.assert_array_equal(final[2:4], rest.sticks.end[0, 0])
    # A zero motor vector is a movement: not the rest.
    assert not np.array_equal(env.execute(np.zeros(env.motor_dims)).sensory, sensory)
    if profile == "paper":
        assert tuple(rest.hand[0]) == pytest.approx((0.0, 1.0))
        assert f["box"] == sensory[names.index("box_id")]
        np.testing.assert_array_equal(rest.objects[0, 0], [0.0, 1.2])  # the sphere's rest


def test_commands_are_what_execute_runs():
    for profile in ("paper", "iros2016"):
        env = tooluse.Environment(profile)
        m = movements(env, 1)[0]
        C = env.commands(m)
        assert C.shape == (env.steps, env.dofs) and C.dtype == np.float64
        env.seed(3)
        a = env.command_trajectory(C)
        env.seed(3)
        b = env.trajectory(m)
        np.testing.assert_array_equal(a.execution.sensory, b.execution.sensory)
        np.testing.assert_array_equal(a.arm, b.arm)
        np.testing.assert_array_equal(a.objects, b.objects)


def padded(C, t):
    """The commands of steps 0..t, row t held to the end of the movement."""
    P = C.copy()
    P[t + 1:] = C[t]
    return P


@pytest.mark.parametrize("profile,engine,contact", SETTINGS)
def test_the_engines_are_causal(profile, engine, contact):
    # The state after step t of the commands 0..t padded by holding row t is
    # the state after step t of the whole trajectory: what StepEnv relies on.
    # A scene with a random stream gets it back before each run, so the
    # draws repeat.
    env = tooluse.Environment(profile, engine, contact)
    env.seed(11)
    for m in movements(env, 3, seed=5):
        C = env.commands(m)
        state = env.random_state()
        full = env.command_trajectory(C)
        for t in range(env.steps):
            env.set_random_state(state)
            part = env.command_trajectory(padded(C, t))
            k = t + 2  # rows 0..t+1: the rest and steps 0..t
            np.testing.assert_array_equal(part.arm[:k], full.arm[:k], err_msg=f"t={t}")
            np.testing.assert_array_equal(part.gripper[:k], full.gripper[:k])
            np.testing.assert_array_equal(part.sticks.end[:k], full.sticks.end[:k])
            np.testing.assert_array_equal(part.sticks.held[:k], full.sticks.held[:k])
            np.testing.assert_array_equal(part.objects[:k], full.objects[:k], err_msg=f"t={t}")
        env.set_random_state(state)
        np.testing.assert_array_equal(env.command_trajectory(padded(C, env.steps - 1)).arm,
                                      full.arm)


def test_without_restoring_the_stream_a_walk_differs():
    # Why StepEnv puts the stream back: the distractors walk on otherwise.
    env = tooluse.Environment("iros2016")
    C = env.commands(np.zeros(12))
    a = env.command_trajectory(C)
    b = env.command_trajectory(C)
    cat = a.object_names.index("cat")
    assert not np.array_equal(a.objects[1:, cat], b.objects[1:, cat])


def test_bad_commands_and_names():
    env = tooluse.Environment()
    with pytest.raises(tooluse.InputError,
                       match=r"^commands: expected a 50 x 4 array .*got shape \(49, 4\)$"):
        env.command_trajectory(np.zeros((49, 4)))
    C = np.zeros((50, 4))
    C[3, 1] = np.nan
    with pytest.raises(tooluse.InputError, match=r"^commands\[3, 1\]: 'nan' is not finite$"):
        env.command_trajectory(C)
    with pytest.raises(tooluse.InputError, match="commands: expected real numbers"):
        env.command_trajectory(np.full((50, 4), "x"))
    with pytest.raises(tooluse.InputError, match="m: value 2 'nan' is not finite"):
        env.trajectory([0, np.nan] + [0] * 10)
    traj = env.trajectory(np.zeros(12))
    assert traj.object("sphere").shape == (51, 2) and traj.stick("stick2") == 1
    with pytest.raises(tooluse.InputError, match=r"object='cat': no such object \(the scene's: "
                                                 r"sphere\)"):
        traj.object("cat")


def test_render_commands_draws_the_commands():
    env = tooluse.Environment()
    m = movements(env, 1)[0]
    a = env.render_commands(env.commands(m), step=20, size=(64, 48), caption=False)
    b = env.render(m, step=20, size=(64, 48), caption=False)
    assert a.shape == (48, 64, 3) and a.dtype == np.uint8
    np.testing.assert_array_equal(a, b)
