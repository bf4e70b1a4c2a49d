"""A movement's positions at every step (the rest, then one per movement step)
as NumPy arrays: the same shape of data for every scene."""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple, Tuple

import numpy as np

if TYPE_CHECKING:  # environment.py imports this module
    from .environment import Execution


class Sticks(NamedTuple):
    """The sticks at every step; ``T`` rows (the rest, then one per step), one
    column per stick, in the scene's order (:attr:`Trajectory.stick_names`).

    ``handle``, ``end``, ``bend``: float64 ``(T, n, 2)``, where the stick's
    handle, far end and bend are (the bend of a straight stick is its end);
    ``angle``: float64 ``(T, n)``, its direction in units of pi, in [-1, 1);
    ``held``: bool ``(T, n)``.
    """

    handle: np.ndarray
    end: np.ndarray
    bend: np.ndarray
    angle: np.ndarray
    held: np.ndarray


class Trajectory(NamedTuple):
    """Where every element of the scene is at every step of one movement.

    Row 0 is the rest (the scene before step 0), row ``t + 1`` the scene after
    movement step ``t``: ``T = steps + 1`` rows for a movement, 1 for
    :meth:`Environment.rest`. Positions are in the scene's units (the arm's
    base at the origin in the shipped scenes).

    ``arm``
        float64 ``(T, L + 1, 2)``: the base, each joint, the hand (``L``
        links: 3 in the classic scene). :attr:`hand` is ``arm[:, -1]``.
    ``joints``
        float64 ``(T, L)``: the relative joint angles, units of pi (0 at
        rest). The classic engines record them; in another scene they are
        read from the arm's points (so in [-1, 1)).
    ``gripper``
        float64 ``(T,)``: +1 open, -1 closed, 0 at rest (before step 0).
    ``sticks``
        :class:`Sticks`: each stick's handle, far end, bend, angle and held flag.
    ``objects``
        float64 ``(T, m, 2)``: each object's position (the classic scene's
        one object is the sphere), in :attr:`object_names`' order.
    ``stick_names``, ``object_names``
        The elements' names (``("stick1", "stick2")``, ``("sphere",)``).
    ``execution``
        The movement's :class:`Execution` (sensory vector and final state):
        what :meth:`Environment.execute` returns for it. For the rest, what
        the sensors read of the scene at rest.

    In the classic scene the arm's points are computed from the recorded
    joint angles with the classic kinematics, as the renderer draws them:
    with the analytic engine the last row's hand is the final state's hand
    exactly; Box2D's final hand is read from its bodies' float positions,
    within about 1e-5 of the kinematics of its joint angles (its far ends
    and sphere to rounding).
    """

    arm: np.ndarray
    joints: np.ndarray
    gripper: np.ndarray
    sticks: Sticks
    objects: np.ndarray
    stick_names: Tuple[str, ...]
    object_names: Tuple[str, ...]
    execution: "Execution"

    @property
    def hand(self) -> np.ndarray:
        """float64 ``(T, 2)``: the hand at every step."""
        return self.arm[:, -1]

    def stick(self, name: str) -> int:
        """The index of the stick ``name`` (its column in :attr:`sticks`)."""
        return _index("stick", name, self.stick_names)

    def object(self, name: str) -> np.ndarray:
        """float64 ``(T, 2)``: the object ``name`` at every step."""
        return self.objects[:, _index("object", name, self.object_names)]


def _index(kind: str, name: str, names: Tuple[str, ...]) -> int:
    from . import _tooluse

    try:
        return names.index(name)
    except ValueError:
        raise _tooluse.InputError(
            f"{kind}={name!r}: no such {kind} (the scene's: {', '.join(names)})") from None


def from_arrays(arrays: dict, execution: "Execution") -> Trajectory:
    """The binding's dict of arrays (python/trajectory.h) as a Trajectory."""
    return Trajectory(
        arm=arrays["arm"],
        joints=arrays["joints"],
        gripper=arrays["gripper"],
        sticks=Sticks(arrays["stick_handle"], arrays["stick_end"], arrays["stick_bend"],
                      arrays["stick_angle"], arrays["stick_held"]),
        objects=arrays["objects"],
        stick_names=tuple(arrays["stick_names"]),
        object_names=tuple(arrays["object_names"]),
        execution=execution,
    )
