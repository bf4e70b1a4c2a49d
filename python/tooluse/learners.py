"""The learners' parts alone: sensorimotor models and interest models.

These are the classes the agents are made of (docs/model.md), each over a
box of bounds (an ``n x 2`` array of ``(min, max)`` per dimension) and with a
random generator of its own, seeded explicitly::

    from tooluse.learners import NearestNeighbourModel, ProgressInterest
    env = tooluse.Environment()
    hand = env.spaces["hand"]                       # (offset, size)
    bounds = env.sensory_bounds[hand[0]:hand[0] + hand[1]]
    model = NearestNeighbourModel(np.tile([-1.0, 1.0], (12, 1)), bounds, noise=True, seed=1)
    interest = ProgressInterest(bounds, seed=1)
    goal = interest.sample_goal()
    m = model.inverse(goal) if len(model) else np.zeros(12)
    s = env.execute(m).sensory
    model.update(m, s[hand[0]:hand[0] + hand[1]])
    interest.update(goal, s[hand[0]:hand[0] + hand[1]])

Bad input (bounds not ``n x 2`` with min < max, a point of the wrong length
or not finite, an unknown rule) raises :class:`tooluse.InputError`.
"""

from __future__ import annotations

from typing import Any

from . import _checks, _tooluse

_SEED = (0, _checks.UINT64_MAX)
_INT = (-_checks.INT32_MAX - 1, _checks.INT32_MAX)


def _real(name: str, value: Any) -> float:
    v = _checks.optional_real(name, value)
    if v is None:
        raise _tooluse.InputError(f"{name}=None: expected a number")
    return v


class _Model:
    """A sensorimotor model: ``update(x, y)`` stores a pair, ``inverse(goal)``
    answers an input for a goal, ``forward(x)`` predicts an output,
    ``len()`` counts the pairs."""

    _m: Any

    def update(self, x: Any, y: Any) -> None:
        self._m.update(_checks.motors("x", x), _checks.motors("y", y))

    def forward(self, x: Any):
        return self._m.forward(_checks.motors("x", x))

    def inverse(self, goal: Any):
        return self._m.inverse(_checks.motors("goal", goal))

    def __len__(self) -> int:
        return len(self._m)


class NearestNeighbourModel(_Model):
    """The study's sensorimotor model: pairs (x, y) stored as they come.

    ``inverse(goal)`` takes the x of the stored y nearest the goal (``ties``:
    the oldest of equal outputs, or ``"rebuild"``, the authors' rule), plus,
    with ``noise``, Gaussian noise of ``noise_fraction`` of each input
    dimension's range, clipped to the input bounds; before any pair, a
    uniform draw in the input bounds. ``forward(x)``: the y of the nearest
    stored x. ``nearest_output_distance(p)``: the distance from p to the
    nearest stored y (None when empty).
    """

    def __init__(self, input_bounds: Any, output_bounds: Any, *, noise: bool = False,
                 noise_fraction: float = 0.01, ties: str = "oldest", seed: int = 0) -> None:
        self._m = _tooluse.NearestNeighbourModel(
            _checks.motors("input_bounds", input_bounds),
            _checks.motors("output_bounds", output_bounds), bool(noise),
            _real("noise_fraction", noise_fraction), str(ties),
            _checks.integer("seed", seed, *_SEED))

    def nearest_output_distance(self, point: Any):
        return self._m.nearest_output_distance(_checks.motors("point", point))


class LwlrModel(_Model):
    """explauto's locally weighted linear regression (the IROS 2016 study's
    model): ``forward(x)`` from the ``k`` nearest pairs, Gaussian kernel of
    width ``sigma``; ``inverse(goal)`` by L-BFGS-B from the input of the
    nearest stored output (uniform draws while it holds fewer than ``k``
    pairs), plus the exploration noise with ``noise``."""

    def __init__(self, input_bounds: Any, output_bounds: Any, *, noise: bool = False,
                 k: int = 10, sigma: float = 0.1, seed: int = 0) -> None:
        self._m = _tooluse.LwlrModel(
            _checks.motors("input_bounds", input_bounds),
            _checks.motors("output_bounds", output_bounds), bool(noise),
            _checks.integer("k", k, *_INT), _real("sigma", sigma),
            _checks.integer("seed", seed, *_SEED))



class _Interest:
    """An interest model: ``sample_goal()`` draws a goal in its space,
    ``update(goal, reached)`` learns from an attempt, ``interest`` is what a
    module choice reads, ``local_interest(point)`` the interest around a
    point (the tool choice's)."""

    _m: Any

    def sample_goal(self):
        return self._m.sample_goal()

    def update(self, goal: Any, reached: Any) -> None:
        self._m.update(_checks.motors("goal", goal), _checks.motors("reached", reached))

    @property
    def interest(self) -> float:
        return self._m.interest

    def local_interest(self, point: Any) -> float:
        return self._m.local_interest(_checks.motors("point", point))


class ProgressInterest(_Interest):
    """A module's interest in the study: goals uniform in its space; the
    interest is the competence progress over the last ``window`` goals
    (``measure="progress"``), or the deviation measure (``"deviation"``, with
    its competence ``floor`` and ``deviation_neighbours``)."""

    def __init__(self, bounds: Any, *, measure: str = "progress", window: int = 1000,
                 floor: float = 0.1, deviation_neighbours: int = 20, local_neighbours: int = 10,
                 seed: int = 0) -> None:
        self._m = _tooluse.progress_interest(
            _checks.motors("bounds", bounds), str(measure),
            _checks.integer("window", window, *_INT), _real("floor", floor),
            _checks.integer("deviation_neighbours", deviation_neighbours, *_INT),
            _checks.integer("local_neighbours", local_neighbours, *_INT),
            _checks.integer("seed", seed, *_SEED))


class RandomInterest(_Interest):
    """Goals uniform in the space; no interest (random goal babbling)."""

    def __init__(self, bounds: Any, *, seed: int = 0) -> None:
        self._m = _tooluse.random_interest(_checks.motors("bounds", bounds),
                                           _checks.integer("seed", seed, *_SEED))


class SaggRiac(_Interest):
    """SAGG-RIAC's goals: a tree of regions split as goals arrive, a region
    drawn by its competence progress, the goal uniform in it. ``leaves``:
    each leaf's (lower corner, upper corner, goals, progress)."""

    def __init__(self, bounds: Any, *, split_size: int = 100, max_depth: int = 20,
                 progress_window: int = 50, split_candidates: int = 100,
                 temperature: float = 0.2, seed: int = 0) -> None:
        self._m = _tooluse.sagg_riac(
            _checks.motors("bounds", bounds), _checks.integer("split_size", split_size, *_INT),
            _checks.integer("max_depth", max_depth, *_INT),
            _checks.integer("progress_window", progress_window, *_INT),
            _checks.integer("split_candidates", split_candidates, *_INT),
            _real("temperature", temperature), _checks.integer("seed", seed, *_SEED))

    @property
    def leaves(self) -> list:
        return self._m.leaves


__all__ = ["LwlrModel", "NearestNeighbourModel", "ProgressInterest", "RandomInterest",
           "SaggRiac"]
