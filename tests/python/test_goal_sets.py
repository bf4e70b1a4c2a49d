"""Environment.test_goal_set (python/tooluse/goal_sets.py): the project's test
goal sets, read by its loader and resolved against a scene's layout."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import tooluse

ASSETS = Path(__file__).resolve().parents[2] / "assets"


def test_the_shipped_sets_in_the_classic_scene():
    env = tooluse.Environment("paper")
    obj = env.test_goal_set("object")
    assert isinstance(obj, tooluse.TestGoalSet)
    assert (obj.name, obj.space, obj.columns) == ("object", "object", (21, 22))
    assert obj.column_names == tuple(env.sensory_names[21:23])
    assert obj.points.shape == (1000, 2) and obj.points.dtype == np.float64
    assert (np.abs(obj.points) <= 1.5).all()
    np.testing.assert_array_equal(obj.bounds, env.sensory_bounds[21:23])
    hand = env.test_goal_set("hand")
    # "hand_x_last": the last sample step of this profile (paper: 37).
    assert hand.column_names == ("hand_x_37", "hand_y_37")
    assert (np.hypot(*hand.points.T) <= 1.0 + 1e-12).all()
    assert tooluse.Environment("cogsci2016").test_goal_set("hand").column_names == (
        "hand_x_49", "hand_y_49")
    # The same points every time: drawn once from the file's seed.
    np.testing.assert_array_equal(env.test_goal_set("object").points, obj.points)


def test_a_set_by_path_in_another_scene():
    env = tooluse.Environment("iros2016")
    s = env.test_goal_set(ASSETS / "test-goals/iros2016/magnetic1.toml")
    assert s.space == "magnetic1_end" and s.column_names == ("magnetic1_x_49", "magnetic1_y_49")


def test_errors_are_the_loaders():
    env = tooluse.Environment("iros2016")
    with pytest.raises(tooluse.InputError, match="object"):
        env.test_goal_set("object")  # iros2016 has no space 'object'
    with pytest.raises(tooluse.InputError, match="nosuchset"):
        env.test_goal_set("nosuchset")
