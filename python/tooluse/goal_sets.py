"""A test goal set (docs/competence.md) resolved against a scene's layout."""

from __future__ import annotations

from typing import NamedTuple, Tuple

import numpy as np


class TestGoalSet(NamedTuple):
    """The goals of one set, as :meth:`Environment.test_goal_set` reads them
    with the project's loader (the same files, checks and messages as
    ``tooluse run --goals``).

    ``name``, ``file``, ``description``
        The set's name (its file's stem), the file read, its description.
    ``space``
        The goal space's name (``"object"``, ``"hand_end"``, ...).
    ``columns``
        The space's columns in the sensory vector (0-based), so that the
        goal a movement reached is ``sensory[list(columns)]``.
    ``column_names``
        Their names (``("hand_x_37", "hand_y_37")``).
    ``points``
        float64 ``(N, d)``: the goals, ``d = len(columns)``.
    ``bounds``
        float64 ``(d, 2)``: the sensory bounds of those columns.
    """

    __test__ = False  # a class named Test... is not a pytest test class

    name: str
    file: str
    description: str
    space: str
    columns: Tuple[int, ...]
    column_names: Tuple[str, ...]
    points: np.ndarray
    bounds: np.ndarray
