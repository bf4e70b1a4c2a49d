"""tooluse.Environment on a scene of its own (docs/scenes.md): the scene's
random stream and pictures of any element kind."""
from pathlib import Path

import numpy as np
import pytest

import tooluse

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
