"""tooluse.Environment on a scene of its own (docs/scenes.md): the scene's
random stream and pictures of any element kind."""
import io
from pathlib import Path

import numpy as np
import pytest

import tooluse
from conftest import motor_text

ASSETS = Path(__file__).resolve().parents[2] / "assets"


def magnetic_movement():
    return np.loadtxt(ASSETS / "examples/scenes/iros2016-magnetic.csv", delimiter=",",
                      comments="#", skiprows=3)


def test_the_same_seed_walks_the_distractors_the_same_way():
    env = tooluse.Environment(profile="iros2016")
    cat = env.sensory_names.index("cat_x_49")
    env.seed(5)
    first = [env.execute(np.zeros(12)).sensory[cat] for _ in range(3)]
    env.seed(5)
    again = [env.execute(np.zeros(12)).sensory[cat] for _ in range(3)]
    assert first == again
    assert len(set(first)) == 3  # the stream goes on from one movement to the next
    with pytest.raises(tooluse.InputError, match="seed: expected a non-negative integer"):
        env.seed(-1)


def test_the_movement_catches_magnetic1_and_renders():
    env = tooluse.Environment(profile="iros2016")
    out = env.execute(magnetic_movement())
    final = dict(zip(env.final_names, out.final))
    assert final["held"] == 1
    assert final["final_magnetic1_x"] == pytest.approx(0.3715051, abs=1e-6)
    picture = env.render(magnetic_movement(), snapshots=8)
    rest = env.render()
    assert picture.shape == rest.shape == (800, 800, 3)
    assert not np.array_equal(picture, rest)


def test_a_users_scene_file_runs_without_recompiling():
    env = tooluse.Environment(profile=str(ASSETS / "examples/scenes/seven-links.toml"))
    assert env.motor_dims == 24
    assert env.sensory_names[0] == "hand_x_24"
    assert env.execute_batch(np.zeros((4, 24))).sensory.shape == (4, len(env.sensory_names))


def test_another_scene_has_its_own_layout_and_executes_a_batch(cli):
    # The iros2016 scene (docs/scenes.md §4): 31 values a step at 3 steps, a
    # final state of the hand, 2 far ends, 12 objects and `held`.
    env = tooluse.Environment(profile="iros2016")
    assert env.motor_dims == 12 and env.sensory_dims == 93
    assert len(env.sensory_names) == 93 and len(env.final_names) == 31
    assert env.sensory_names[:3] == ["hand_x_15", "hand_x_32", "hand_x_49"]
    assert env.final_names[-1] == "held" and "box" not in env.final_names
    assert env.sensory_bounds.shape == (93, 2) and (env.sensory_bounds == [-1.5, 1.5]).all()
    assert list(env.spaces)[:4] == ["hand", "stick1", "stick2", "magnetic1"]
    assert sum(size for _, size in env.spaces.values()) == 93
    M = np.random.default_rng(3).uniform(-1, 1, size=(40, env.motor_dims))
    S, F = env.execute_batch(M)
    assert S.shape == (40, 93) and F.shape == (40, 31)
    # The CLI's numbers, the distractors' walks included (both streams start at seed 0).
    args = ["execute", "--profile", "iros2016", "--final-state", "--header"]
    r = cli(*args, input=motor_text(M))
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].split(",") == env.sensory_names + env.final_names
    table = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    np.testing.assert_array_equal(np.hstack([S, F]), table)
    # The cat walks: its final position is not its rest in every movement.
    cat = F[:, env.final_names.index("final_cat_x")]
    assert len(set(cat)) > 1


def test_box2d_runs_a_scene_in_kinematic_contact_and_refuses_what_physical_cannot():
    analytic = tooluse.Environment(profile="iros2016")
    box2d = tooluse.Environment(profile="iros2016", engine="box2d")
    a = dict(zip(analytic.final_names, analytic.execute(magnetic_movement()).final))
    b = dict(zip(box2d.final_names, box2d.execute(magnetic_movement()).final))
    assert b["held"] == a["held"] == 1
    assert b["final_magnetic1_x"] == pytest.approx(a["final_magnetic1_x"], abs=1e-4)
    with pytest.raises(tooluse.InputError, match=r"iros2016\.toml:\d+: environment\.objects\[0\]"
                                                 r"\.moved_by: object 'magnetic1' is moved only"):
        tooluse.Environment(profile="iros2016", engine="box2d", contact="physical")
