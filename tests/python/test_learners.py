"""tooluse.learners: the sensorimotor and interest models alone."""

from __future__ import annotations

import numpy as np
import pytest

import tooluse
from tooluse.learners import (LwlrModel, NearestNeighbourModel, ProgressInterest,
                              RandomInterest, SaggRiac)

UNIT2 = np.array([[-1.0, 1.0], [-1.0, 1.0]])


def test_the_nearest_neighbour_model_answers_with_its_stored_pairs():
    m = NearestNeighbourModel(np.tile([-1.0, 1.0], (3, 1)), UNIT2, seed=4)
    first = m.inverse([0.2, 0.3])  # empty: uniform in the input bounds
    assert first.shape == (3,) and np.all(np.abs(first) <= 1)
    rng = np.random.default_rng(0)
    X = rng.uniform(-1, 1, (50, 3))
    Y = X[:, :2] * 0.5
    for x, y in zip(X, Y):
        m.update(x, y)
    assert len(m) == 50
    assert np.array_equal(m.inverse(Y[17]), X[17])  # no noise: the stored input
    assert np.array_equal(m.forward(X[5]), Y[5])
    assert m.nearest_output_distance(Y[3]) == 0.0
    # With noise, the draws are the seed's.
    a = NearestNeighbourModel(np.tile([-1.0, 1.0], (3, 1)), UNIT2, noise=True, seed=9)
    b = NearestNeighbourModel(np.tile([-1.0, 1.0], (3, 1)), UNIT2, noise=True, seed=9)
    for x, y in zip(X, Y):
        a.update(x, y)
        b.update(x, y)
    na, nb = a.inverse(Y[17]), b.inverse(Y[17])
    assert np.array_equal(na, nb) and not np.array_equal(na, X[17])
    assert np.abs(na - X[17]).max() < 0.2


def test_lwlr_predicts_a_linear_map_and_inverts_it():
    m = LwlrModel(UNIT2, UNIT2, k=10, sigma=0.5, seed=1)
    rng = np.random.default_rng(1)
    for x in rng.uniform(-1, 1, (200, 2)):
        m.update(x, 0.5 * x[::-1])
    assert np.allclose(m.forward([0.2, -0.4]), [-0.2, 0.1], atol=1e-9)
    x = m.inverse([0.25, -0.1])
    assert np.allclose(0.5 * x[::-1], [0.25, -0.1], atol=1e-3)


def test_progress_interest_rises_with_progress_and_goals_follow_the_seed():
    bounds = np.array([[0.0, 1.0]])
    i = ProgressInterest(bounds, window=20, seed=3)
    assert i.interest == 0.0
    goals = [i.sample_goal() for _ in range(5)]
    again = ProgressInterest(bounds, window=20, seed=3)
    assert all(np.array_equal(g, again.sample_goal()) for g in goals)
    for t in range(60):  # errors that shrink: competence progress
        g = np.array([0.5])
        i.update(g, g + 0.5 / (1 + t))
    assert i.interest > 0


def test_random_interest_and_sagg_riac_draw_in_their_box():
    bounds = np.array([[0.0, 2.0], [-1.0, 0.0]])
    r = RandomInterest(bounds, seed=1)
    goals = np.array([r.sample_goal() for _ in range(200)])
    assert goals.min(axis=0).tolist() >= [0.0, -1.0] and goals.max(axis=0).tolist() <= [2, 0]
    assert r.interest == 0.0
    s = SaggRiac(bounds, split_size=20, seed=2)
    assert len(s.leaves) == 1
    for _ in range(100):
        g = s.sample_goal()
        assert 0 <= g[0] <= 2 and -1 <= g[1] <= 0
        s.update(g, g * 0.9)
    assert len(s.leaves) > 1
    lo, hi, n, progress = s.leaves[0]
    assert len(lo) == len(hi) == 2


def test_bad_input_is_refused_naming_it():
    with pytest.raises(tooluse.InputError, match=r"^output_bounds: expected an n x 2 array"):
        NearestNeighbourModel(UNIT2, [0, 1, 2])
    with pytest.raises(tooluse.InputError, match=r"^bounds\[0\]: expected finite min < max, "
                                                 r"got \(1, 0\)"):
        ProgressInterest([[1.0, 0.0]])
    m = NearestNeighbourModel(UNIT2, UNIT2)
    with pytest.raises(tooluse.InputError, match=r"^forward\(\): the model holds no pair yet"):
        m.forward([0, 0])
    with pytest.raises(tooluse.InputError, match=r"^x: expected 2 values, got 3"):
        m.update([0, 0, 0], [0, 0])
    with pytest.raises(tooluse.InputError, match=r"^goal: value 2 'nan' is not finite"):
        m.inverse([0, np.nan])
    with pytest.raises(tooluse.InputError, match="unknown"):
        NearestNeighbourModel(UNIT2, UNIT2, ties="newest")
    with pytest.raises(tooluse.InputError, match="unknown"):
        ProgressInterest(UNIT2, measure="surprise")
    with pytest.raises(tooluse.InputError, match=r"^k=0: expected an integer >= 1"):
        LwlrModel(UNIT2, UNIT2, k=0)
    with pytest.raises(tooluse.InputError, match=r"^split_size=0"):
        SaggRiac(UNIT2, split_size=0)


def test_the_parts_plugged_into_a_trial_give_the_built_in_trial(tmp_path):
    # The classes here are the trial's own: plugged in for mod2 and mod5
    # (model) or as their interests, they give H1's tables unchanged.
    env = tooluse.Environment()

    def bounds(space):
        offset, size = env.spaces[space]
        return env.sensory_bounds[offset:offset + size]

    class Model:
        def __init__(self, output):
            self.m = NearestNeighbourModel(bounds("hand"), bounds(output))

        def update(self, x, y):
            self.m.update(x, y)

        def infer(self, goal):
            return self.m.inverse(goal)

    class Interest:
        def __init__(self, output):
            self.i = ProgressInterest(bounds(output))

        def update(self, goal, reached):
            self.i.update(goal, reached)

        def interest(self):
            return self.i.interest

    def tables(folder):
        return {p.name: p.read_bytes() for p in folder.iterdir() if p.suffix == ".csv"}

    args = dict(seed=1, neighbour_ties="oldest")
    tooluse.run("H1", 3000, out=tmp_path / "builtin", **args)
    tooluse.run("H1", 3000, out=tmp_path / "models", **args,
                models={"mod2": Model("stick1"), "mod5": Model("stick2")})
    tooluse.run("H1", 3000, out=tmp_path / "interests", **args,
                interests={"mod2": Interest("stick1"), "mod5": Interest("stick2")})
    builtin = tables(tmp_path / "builtin")
    assert tables(tmp_path / "models") == builtin
    assert tables(tmp_path / "interests") == builtin
