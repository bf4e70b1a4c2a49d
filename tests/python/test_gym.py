"""tooluse.gym (python/tooluse/gym.py, python/tooluse/_spaces.py): the
gymnasium-style environments, checked by a port of gymnasium's environment
checker (gym_checker.py) on every environment, scene and engine, and their
own contracts: seeding, bad input, goals and compute_reward, the step-by-step
arm against whole movements."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import tooluse
import tooluse.gym as tgym
from gym_checker import check_env

ASSETS = Path(__file__).resolve().parents[2] / "assets"
MAGNETIC = ASSETS / "test-goals/iros2016/magnetic1.toml"

SCENES = [
    ("paper", "analytic", None),
    ("paper", "box2d", None),
    ("iros2016", "analytic", None),
    ("iros2016", "box2d", None),
]


def make(cls, profile, engine, contact, **kw):
    if cls is tgym.GoalMovementEnv and profile == "iros2016":
        kw.setdefault("goals", MAGNETIC)
    return cls(profile, engine, contact, render_mode="rgb_array", render_size=(64, 48), **kw)


@pytest.mark.parametrize("profile,engine,contact", SCENES)
@pytest.mark.parametrize("cls", [tgym.MovementEnv, tgym.GoalMovementEnv, tgym.StepEnv],
                         ids=lambda c: c.__name__)
def test_the_environment_checker_passes(cls, profile, engine, contact):
    env = make(cls, profile, engine, contact)
    check_env(env, max_steps=env.environment.steps + 1)


def test_the_checker_passes_in_physical_contact():
    for cls in (tgym.MovementEnv, tgym.StepEnv):
        check_env(make(cls, "cogsci2016", "box2d", "physical"), max_steps=60)


def test_without_gymnasium_the_spaces_are_the_modules_own():
    if tgym.HAVE_GYMNASIUM:
        pytest.skip("gymnasium is installed: its spaces are used")
    env = tgym.MovementEnv()
    assert isinstance(env.action_space, tgym.Box) and tgym.Box.__module__ == "tooluse._spaces"
    assert env.action_space.dtype == np.float64 and env.action_space.shape == (12,)
    assert env.observation_space.shape == (25,)
    g = tgym.GoalMovementEnv()
    assert isinstance(g.observation_space, tgym.Dict)
    assert list(g.observation_space.spaces) == ["observation", "achieved_goal", "desired_goal"]


def test_gymnasium_is_used_when_it_can_be_imported(tmp_path):
    # A stand-in gymnasium package on the path (the real one is not
    # installed here): the environments must subclass its Env and build its
    # spaces, and still pass the checker.
    stub = tmp_path / "gymnasium"
    (stub / "spaces").mkdir(parents=True)
    (stub / "__init__.py").write_text(textwrap.dedent("""
        from . import error, spaces
        class Env:
            metadata = {"render_modes": []}
            render_mode = None
            _np_random = None
            def reset(self, *, seed=None, options=None):
                if seed is not None:
                    import numpy as np
                    self._np_random = np.random.Generator(
                        np.random.PCG64(np.random.SeedSequence(seed)))
            @property
            def np_random(self):
                if self._np_random is None:
                    self.reset(seed=12345)
                return self._np_random
            def close(self):
                pass
            @property
            def unwrapped(self):
                return self
    """))
    (stub / "error.py").write_text("class Error(Exception): pass\n"
                                   "class ResetNeeded(Error): pass\n")
    (stub / "spaces" / "__init__.py").write_text(
        "from tooluse._spaces import Box as _B, Dict as _D\n"
        "class Box(_B): pass\n"
        "class Dict(_D): pass\n")
    script = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(Path(__file__).parent)!r})
        import gymnasium, tooluse.gym as g
        from gym_checker import check_env
        assert g.HAVE_GYMNASIUM
        for cls in (g.MovementEnv, g.GoalMovementEnv, g.StepEnv):
            assert issubclass(cls, gymnasium.Env)
            env = cls(render_mode="rgb_array", render_size=(32, 32))
            assert type(env.action_space) is gymnasium.spaces.Box
            check_env(env, max_steps=60)
        assert issubclass(g.ResetNeeded, gymnasium.error.ResetNeeded)
        print("ok")
    """)
    env = dict(__import__("os").environ)
    env["PYTHONPATH"] = f"{tmp_path}:{env.get('PYTHONPATH', '')}"
    r = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


# -- MovementEnv ----------------------------------------------------------------


def test_a_movement_is_one_episode():
    env = tgym.MovementEnv("paper")
    obs, info = env.reset(seed=0)
    rest = env.environment.rest()
    np.testing.assert_array_equal(obs, rest.execution.sensory)
    assert info == {}
    m = np.random.default_rng(0).uniform(-1, 1, 12)
    obs, reward, terminated, truncated, info = env.step(m)
    execution = env.environment.execute(m)
    np.testing.assert_array_equal(obs, execution.sensory)
    assert (reward, terminated, truncated) == (0.0, True, False)
    assert info["final"] == dict(zip(env.environment.final_names, execution.final))
    np.testing.assert_array_equal(info["execution"].sensory, execution.sensory)
    with pytest.raises(tgym.ResetNeeded, match=r"MovementEnv\.step: call reset\(\) first"):
        env.step(m)


def test_a_reward_function():
    def sphere_height(obs, info):
        return info["final"]["final_sphere_y"]

    env = tgym.MovementEnv(reward=sphere_height)
    env.reset()
    _, reward, *_ = env.step(np.zeros(12))
    assert isinstance(reward, float)
    assert reward == env.environment.execute(np.zeros(12)).final[7]
    with pytest.raises(tooluse.InputError, match="reward=3: expected a callable"):
        tgym.MovementEnv(reward=3)


def test_the_same_seed_gives_the_same_episodes_in_a_scene_that_draws():
    env = tgym.MovementEnv("iros2016")
    a = np.zeros(12)

    def episodes(seed):
        out = []
        env.reset(seed=seed)
        for _ in range(3):
            out.append(env.step(a)[0])
            env.reset()
        return np.array(out)

    first, again, other = episodes(3), episodes(3), episodes(4)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first[0], first[1])  # the distractors walk on
    assert not np.array_equal(first, other)


def test_render_shows_the_movement_without_moving_the_stream():
    env = tgym.MovementEnv("iros2016", render_mode="rgb_array", render_size=(80, 60))
    env.reset(seed=1)
    rest = env.render()
    assert rest.shape == (60, 80, 3) and rest.dtype == np.uint8
    m = np.random.default_rng(2).uniform(-1, 1, 12)
    env.step(m)
    state = env.environment.random_state()
    frame = env.render()
    assert env.environment.random_state() == state
    assert not np.array_equal(frame, rest)
    # The frame of the movement the step ran, with its draws.
    e = tooluse.Environment("iros2016")
    e.seed(1)
    np.testing.assert_array_equal(frame, e.render(m, size=(80, 60)))
    assert tgym.MovementEnv().render() is None  # no render mode


# -- bad input ------------------------------------------------------------------


@pytest.mark.parametrize("cls", [tgym.MovementEnv, tgym.GoalMovementEnv, tgym.StepEnv],
                         ids=lambda c: c.__name__)
def test_bad_actions(cls):
    env = cls()
    env.reset(seed=0)
    n = env.action_space.shape[0]
    with pytest.raises(tooluse.InputError, match=rf"^action: expected a vector of {n} .* "
                                                 rf"\(shape \({n},\)\), got shape \(3,\)$"):
        env.step(np.zeros(3))
    with pytest.raises(tooluse.InputError, match=r"got shape \(1, " + str(n) + r"\)$"):
        env.step(np.zeros((1, n)))
    a = np.zeros(n)
    a[1] = np.nan
    with pytest.raises(tooluse.InputError, match=r"^action: value 2 'nan' is not finite"):
        env.step(a)
    a[1] = np.inf
    with pytest.raises(tooluse.InputError, match=r"^action: value 2 'inf' is not finite"):
        env.step(a)
    with pytest.raises(tooluse.InputError, match=r"^action: expected real numbers"):
        env.step(["a"] * n)
    with pytest.raises(tooluse.InputError, match=r"^action: expected"):
        env.step(None)
    env.step(np.zeros(n))  # the bad ones changed nothing: the episode still runs


def test_bad_settings():
    with pytest.raises(tooluse.InputError, match=r"^render_mode='human': expected None or "
                                                 r"'rgb_array'"):
        tgym.MovementEnv(render_mode="human")
    with pytest.raises(tooluse.InputError, match=r"render_size\[0\]=8: expected an integer in "
                                                 r"16\.\.4096"):
        tgym.StepEnv(render_size=(8, 8))
    with pytest.raises(tooluse.InputError, match=r"^max_step=0: expected a finite number > 0"):
        tgym.StepEnv(max_step=0)
    with pytest.raises(tooluse.InputError, match=r"^reward_type='dens': expected 'dense' or "
                                                 r"'sparse'"):
        tgym.GoalMovementEnv(reward_type="dens")
    with pytest.raises(tooluse.InputError, match=r"distance_threshold=-1"):
        tgym.GoalMovementEnv(distance_threshold=-1)
    with pytest.raises(tooluse.InputError, match="unknown engine|engine"):
        tgym.StepEnv(engine="mujoco")
    env = tgym.MovementEnv()
    with pytest.raises(tooluse.InputError, match=r"^seed=-1: expected an integer in 0\.\."):
        env.reset(seed=-1)
    with pytest.raises(tooluse.InputError, match=r"^seed=1\.5: expected an integer"):
        env.reset(seed=1.5)
    with pytest.raises(tooluse.InputError, match=r"^options: expected a dict or None"):
        env.reset(options=[1])


# -- GoalMovementEnv ------------------------------------------------------------


def test_goals_come_from_the_set_and_are_rewarded_by_distance():
    env = tgym.GoalMovementEnv("paper")
    assert env.goal_set.name == "object" and env.goal_set.columns == (21, 22)
    obs, info = env.reset(seed=5)
    index = info["goal_index"]
    np.testing.assert_array_equal(obs["desired_goal"], env.goal_set.points[index])
    np.testing.assert_array_equal(obs["achieved_goal"], [0.0, 1.2])  # the sphere at rest
    assert env.observation_space.contains(obs)
    again, info2 = env.reset(seed=5)
    assert info2["goal_index"] == index
    m = np.random.default_rng(1).uniform(-1, 1, 12)
    obs, reward, terminated, truncated, info = env.step(m)
    s = env.environment.execute(m).sensory
    np.testing.assert_array_equal(obs["observation"], s)
    np.testing.assert_array_equal(obs["achieved_goal"], s[[21, 22]])
    d = np.linalg.norm(s[[21, 22]] - env.goal_set.points[index])
    assert reward == pytest.approx(-d) and info["distance"] == pytest.approx(d)
    assert info["is_success"] == float(d <= 0.05) and terminated and not truncated


def test_a_given_goal_reached_is_a_success():
    env = tgym.GoalMovementEnv("paper", goals="hand", reward_type="sparse")
    assert env.goal_set.column_names == ("hand_x_37", "hand_y_37")
    m = np.random.default_rng(3).uniform(-1, 1, 12)
    reached = env.environment.execute(m).sensory[list(env.goal_set.columns)]
    obs, info = env.reset(options={"goal": reached})
    assert info["goal_index"] is None
    np.testing.assert_array_equal(env.goal, reached)
    _, reward, _, _, info = env.step(m)
    assert (reward, info["is_success"], info["distance"]) == (0.0, 1.0, 0.0)
    env.reset(options={"goal": reached + 1})
    _, reward, _, _, info = env.step(m)
    assert (reward, info["is_success"]) == (-1.0, 0.0)
    with pytest.raises(tooluse.InputError, match=r"options\['goal'\]: expected 2 finite numbers"):
        env.reset(options={"goal": [1.0]})


def test_compute_reward_is_vectorised():
    dense = tgym.GoalMovementEnv("paper")
    sparse = tgym.GoalMovementEnv("paper", reward_type="sparse", distance_threshold=0.2)
    rng = np.random.default_rng(0)
    A = rng.uniform(-1, 1, (100, 2))
    G = rng.uniform(-1, 1, (100, 2))
    for env in (dense, sparse):
        batch = env.compute_reward(A, G, [{}] * 100)
        assert isinstance(batch, np.ndarray) and batch.shape == (100,)
        assert batch.dtype == np.float64
        one = [env.compute_reward(a, g, {}) for a, g in zip(A, G)]
        assert all(isinstance(r, float) for r in one)
        np.testing.assert_array_equal(batch, one)
        # Any leading shape, and a goal broadcast against many achieved ones.
        grid = env.compute_reward(A.reshape(10, 10, 2), G.reshape(10, 10, 2), None)
        assert grid.shape == (10, 10)
        assert env.compute_reward(A, G[0], None).shape == (100,)
    d = np.linalg.norm(A - G, axis=1)
    np.testing.assert_allclose(dense.compute_reward(A, G, None), -d)
    np.testing.assert_array_equal(sparse.compute_reward(A, G, None), -(d > 0.2).astype(float))
    with pytest.raises(tooluse.InputError, match=r"^achieved_goal: expected goals of 2 numbers"):
        dense.compute_reward(np.zeros((5, 3)), np.zeros((5, 2)), None)
    with pytest.raises(tooluse.InputError, match="do not broadcast"):
        dense.compute_reward(np.zeros((5, 2)), np.zeros((4, 2)), None)


def test_goal_sets_of_another_scene():
    env = tgym.GoalMovementEnv("iros2016", goals=MAGNETIC)
    assert env.goal_set.space == "magnetic1_end"
    obs, _ = env.reset(seed=0)
    assert obs["achieved_goal"].shape == (2,)
    assert tgym.GoalMovementEnv("iros2016").goal_set.name == "hand"  # no 'object' space there
    with pytest.raises(tooluse.InputError, match="nosuch"):
        tgym.GoalMovementEnv(goals="nosuch")


# -- StepEnv --------------------------------------------------------------------


def test_step_observation_names():
    env = tgym.StepEnv("paper")
    names = env.observation_names
    assert names[:6] == ["joint1", "joint2", "joint3", "gripper", "hand_x", "hand_y"]
    assert names[6:11] == ["stick1_handle_x", "stick1_handle_y", "stick1_end_x", "stick1_end_y",
                           "stick1_held"]
    assert names[-2:] == ["sphere_x", "sphere_y"] and len(names) == env.observation_space.shape[0]
    obs, info = env.reset()
    assert info == {"step": 0}
    assert dict(zip(names, obs))["hand_y"] == pytest.approx(1.0)  # the arm straight up
    iros = tgym.StepEnv("iros2016")
    assert len(iros.observation_names) == 4 + 2 + 2 * 5 + 12 * 2


@pytest.mark.parametrize("profile,engine,contact", SCENES + [("paper", "box2d", "physical")])
def test_steps_are_the_movement_of_their_commands(profile, engine, contact):
    # An episode of increments is the movement of the commands it made: the
    # observations are its trajectory's rows, the last info its sensory
    # vector, as one run of the whole trajectory gives them.
    env = tgym.StepEnv(profile, engine, contact, max_step=0.3)
    e = env.environment
    obs, _ = env.reset(seed=2)
    env.action_space.seed(2)
    observed = [obs]
    for t in range(e.steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        observed.append(obs)
        assert info["step"] == t + 1 and not terminated and truncated == (t == e.steps - 1)
        assert reward == 0.0
    C = env.commands
    assert C.shape == (e.steps, e.dofs) and (np.abs(C) <= 1).all()
    assert (np.abs(np.diff(C, axis=0)) <= 0.3 + 1e-12).all()
    e.seed(2)
    whole = e.command_trajectory(C)
    np.testing.assert_array_equal(info["sensory"], whole.execution.sensory)
    assert info["final"] == dict(zip(e.final_names, whole.execution.final))
    observed = np.array(observed)
    names = env.observation_names
    np.testing.assert_array_equal(observed[1:, :e.dofs], C)
    np.testing.assert_array_equal(observed[:, names.index("hand_x")], whole.hand[:, 0])
    k = names.index(f"{whole.object_names[-1]}_y")
    np.testing.assert_array_equal(observed[:, k], whole.objects[:, -1, 1])
    with pytest.raises(tgym.ResetNeeded):
        env.step(np.zeros(e.dofs))


def test_a_step_episode_can_replay_a_movement(tool_movements):
    # Increments that follow a DMP movement's (clipped) commands give its
    # sensory vector, to rounding: the same physics, step by step.
    env = tgym.StepEnv("paper", max_step=2.0)
    e = env.environment
    for m in tool_movements[:5]:
        C = np.clip(e.commands(m), -1, 1)
        env.reset()
        previous = np.zeros(e.dofs)
        for row in C:
            *_, info = env.step((row - previous) / 2.0)
            previous = row
        np.testing.assert_allclose(info["sensory"], e.execute(m).sensory, atol=1e-9)
        assert info["final"]["held"] == e.execute(m).final[8] > 0


def test_a_step_episode_in_a_scene_that_draws_repeats_its_draws():
    env = tgym.StepEnv("iros2016")
    cat = env.observation_names.index("cat_x")

    def episode(seed):
        env.reset(seed=seed)
        return np.array([env.step(np.full(4, 0.5))[0][cat] for _ in range(env.environment.steps)])

    a, b, c = episode(1), episode(1), episode(2)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c) and len(set(a)) > 1  # the cat walks, seeded


def test_step_render_draws_the_current_step():
    env = tgym.StepEnv("iros2016", render_mode="rgb_array", render_size=(64, 64))
    env.reset(seed=0)
    rest = env.render()
    env.step(np.ones(4))
    state = env.environment.random_state()
    one = env.render()
    assert env.environment.random_state() == state  # drawing leaves the stream be
    assert not np.array_equal(one, rest)
    np.testing.assert_array_equal(env.render(), one)


def test_an_arm_of_seven_links_without_a_gripper(tmp_path):
    # A scene of one's own: the action is the arm's DOFs, whatever they are.
    text = (ASSETS / "examples/scenes/seven-links.toml").read_text()
    text = text.replace("grasp_tolerance = 0.1\n", "grasp_tolerance = 0.1\ngripper = false\n", 1)
    text = text.replace('sampled = ["hand", "gripper", "sticks", "objects"]',
                        'sampled = ["hand", "sticks", "objects"]')
    text = text.replace("gripper = [-1.0, 1.0]\n", "")
    profile = tmp_path / "no-gripper.toml"
    profile.write_text(text)
    env = tgym.StepEnv(str(profile), render_mode="rgb_array", render_size=(32, 32))
    assert env.environment.dofs == 7 and env.action_space.shape == (7,)
    assert env.observation_names[:8] == [f"joint{j}" for j in range(1, 8)] + ["hand_x"]
    check_env(env, max_steps=51)
    check_env(tgym.MovementEnv(str(profile)), max_steps=2)
