"""Gymnasium's ``Box`` and ``Dict`` spaces, minimal, for when gymnasium is not
installed (tooluse.gym uses gymnasium's own when it is): the members the
environments and their users need, with gymnasium's meaning.

A space samples from its own generator, ``np_random``, which :meth:`seed`
restarts (the environments seed their spaces from ``reset(seed=...)``), so
samples are reproducible; never from NumPy's global state.
"""

from __future__ import annotations

from typing import Any, Mapping, Optional, Sequence

import numpy as np


def _generator(seed: Optional[int]) -> np.random.Generator:
    # As gymnasium.utils.seeding.np_random: PCG64 from a SeedSequence.
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))


class Space:
    """What the two spaces share: a shape, a dtype and a seeded generator."""

    def __init__(self, shape: Optional[tuple], dtype: Any, seed: Optional[int] = None) -> None:
        self._shape = shape
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random: Optional[np.random.Generator] = None
        if seed is not None:
            self.seed(seed)

    @property
    def shape(self) -> Optional[tuple]:
        return self._shape

    @property
    def np_random(self) -> np.random.Generator:
        """The generator samples come from (seeded from entropy on first use
        when :meth:`seed` was not called)."""
        if self._np_random is None:
            self.seed()
        assert self._np_random is not None
        return self._np_random

    def seed(self, seed: Optional[int] = None) -> list[int]:
        """Restart the generator from ``seed`` (``None``: fresh entropy);
        returns the seeds used, as gymnasium does."""
        if seed is None:
            seed = int(np.random.SeedSequence().entropy) % (2**63)
        self._np_random = _generator(seed)
        return [seed]

    def __contains__(self, x: Any) -> bool:
        return self.contains(x)

    def contains(self, x: Any) -> bool:  # pragma: no cover - overridden
        raise NotImplementedError


class Box(Space):
    """The box ``[low, high]`` of real vectors (float64 here), bounds per
    dimension; a bound may be infinite.

    ``Box(low, high, shape=None, dtype=np.float64, seed=None)``: scalar bounds
    are broadcast to ``shape``."""

    def __init__(self, low: Any, high: Any, shape: Optional[Sequence[int]] = None,
                 dtype: Any = np.float64, seed: Optional[int] = None) -> None:
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        shape = tuple(int(n) for n in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
        if np.isnan(self.low).any() or np.isnan(self.high).any() or (self.low > self.high).any():
            raise ValueError(f"Box: low must be <= high, got low={self.low}, high={self.high}")
        super().__init__(shape, dtype, seed)

    def is_bounded(self, manner: str = "both") -> bool:
        below = bool(np.isfinite(self.low).all())
        above = bool(np.isfinite(self.high).all())
        if manner == "both":
            return below and above
        if manner == "below":
            return below
        if manner == "above":
            return above
        raise ValueError(f"manner: expected 'both', 'below' or 'above', got {manner!r}")

    def sample(self) -> np.ndarray:
        """A point of the box: uniform where both bounds are finite, as
        gymnasium draws it elsewhere (normal where unbounded, a shifted
        exponential where bounded on one side)."""
        rng = self.np_random
        low, high = self.low, self.high
        out = np.empty(self.shape, dtype=np.float64)
        lo_f, hi_f = np.isfinite(low), np.isfinite(high)
        both = lo_f & hi_f
        none = ~lo_f & ~hi_f
        only_low = lo_f & ~hi_f
        only_high = ~lo_f & hi_f
        out[both] = rng.uniform(low[both], high[both])
        out[none] = rng.normal(size=none[none].shape)
        out[only_low] = low[only_low] + rng.exponential(size=only_low[only_low].shape)
        out[only_high] = high[only_high] - rng.exponential(size=only_high[only_high].shape)
        return out.astype(self.dtype)

    def contains(self, x: Any) -> bool:
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (TypeError, ValueError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Box) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))

    __hash__ = None  # type: ignore[assignment]  # mutable bounds, as gymnasium's


class Dict(Space):
    """A dictionary of spaces (``observation``, ``achieved_goal``,
    ``desired_goal`` for a goal environment); samples and members are dicts
    with the same keys."""

    def __init__(self, spaces: Mapping[str, Space], seed: Optional[int] = None) -> None:
        self.spaces = dict(spaces)
        super().__init__(None, None, None)
        if seed is not None:
            self.seed(seed)

    def seed(self, seed: Optional[int] = None) -> list[int]:
        """Seeds every subspace from one seed (each its own stream)."""
        used = super().seed(seed)
        children = np.random.SeedSequence(used[0]).spawn(len(self.spaces))
        for child, space in zip(children, self.spaces.values()):
            space.seed(int(child.generate_state(1, dtype=np.uint64)[0]) % (2**63))
        return used

    def sample(self) -> dict[str, Any]:
        return {k: s.sample() for k, s in self.spaces.items()}  # type: ignore[attr-defined]

    def contains(self, x: Any) -> bool:
        return (isinstance(x, Mapping) and set(x) == set(self.spaces)
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    def __getitem__(self, key: str) -> Space:
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __iter__(self):
        return iter(self.spaces)

    def __len__(self) -> int:
        return len(self.spaces)

    def __repr__(self) -> str:
        return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Dict) and self.spaces == other.spaces

    __hash__ = None  # type: ignore[assignment]
