"""The simulated scene: motor vectors in, sensory vectors and final states out, pictures,
and the positions of every element at every step."""

from __future__ import annotations

import os
from typing import Any, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _checks, _tooluse
from .goal_sets import TestGoalSet
from .trajectory import Trajectory, from_arrays

ArrayLike = npt.ArrayLike
Step = Union[int, str, None]


class Execution(NamedTuple):
    """What one movement (or a batch of them) produced.

    ``sensory``: the clipped sensory vector, float64, shape ``(S,)`` (``(N, S)``
    for a batch), columns named by :attr:`Environment.sensory_names`
    (S = 25: hand x, y and gripper at the 3 sample steps, the far ends of
    stick 1 and stick 2, the sphere's final x, y, the id of the box holding
    it, the distance to the nearest box centre).

    ``final``: the true final state, unclipped, float64, shape ``(10,)``
    (``(N, 10)``), columns named by :attr:`Environment.final_names`: hand
    x, y; stick 1 far end x, y; stick 2 far end x, y; sphere x, y; held
    (0 none, 1 stick 1, 2 stick 2, 3 both); box id (0 none).

    The columns are those of ``tooluse execute --final-state``.
    """

    sensory: np.ndarray
    final: np.ndarray


class Environment:
    """The arm, the two sticks, the sphere and the boxes, with one engine.

    Parameters are those of ``tooluse execute``:

    profile
        ``"paper"``, ``"cogsci2016"`` or the path of a profile ``.toml`` file.
    engine
        ``"analytic"`` (closed form, the reference) or ``"box2d"``.
    contact
        Box2D only: ``"kinematic"`` (the default for box2d) or ``"physical"``;
        ``None`` for the analytic engine (anything else is an error).

    Raises :class:`tooluse.InputError` with the CLI's message on an unknown
    or invalid profile, engine or contact mode.

    An Environment may be shared between threads: calls on it are
    serialised (it keeps scratch state); use one per thread to run in
    parallel. :meth:`execute_batch` releases the GIL while it runs.

    It pickles (so it can be sent to the processes of a
    ``multiprocessing`` pool): the copy reads the same profile (by name, or
    by the file's absolute path), with the same engine and contact mode, its
    scene's random stream where this one's was.
    """

    def __init__(self, profile: str = "paper", engine: str = "analytic",
                 contact: Optional[str] = None) -> None:
        self._env = _tooluse.Environment(str(profile), engine, contact)
        # What a copy made by pickle reads: a shipped profile by its name, a
        # file by its absolute path (the copy may run in another folder).
        name = str(profile)
        self._profile_arg = (name if "/" not in name and not name.endswith(".toml")
                             else os.path.abspath(name))

    # -- pickling -----------------------------------------------------------

    def __getstate__(self) -> dict[str, Any]:
        return {"profile": self._profile_arg, "engine": self.engine,
                "contact": self.contact, "random_state": self.random_state()}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(state["profile"], state["engine"], state["contact"])
        self.set_random_state(state["random_state"])

    # -- the layout ---------------------------------------------------------

    @property
    def profile(self) -> str:
        """The profile's name (its file stem)."""
        return self._env.profile

    @property
    def profile_source(self) -> str:
        """The profile file that was read."""
        return self._env.profile_source

    @property
    def engine(self) -> str:
        """``"analytic"`` or ``"box2d"``."""
        return self._env.engine

    @property
    def contact(self) -> Optional[str]:
        """``"kinematic"`` or ``"physical"`` for box2d, ``None`` for analytic."""
        return self._env.contact

    @property
    def motor_dims(self) -> int:
        """Length of a motor vector (12 for both shipped profiles)."""
        return self._env.motor_dims

    @property
    def dofs(self) -> int:
        """The arm's degrees of freedom: its joints, then its gripper if it has
        one (4 in the classic scene): the columns of a command row."""
        return self._env.dofs

    @property
    def dt(self) -> float:
        """Seconds per movement step (0.04 in the shipped profiles)."""
        return self._env.dt

    @property
    def sensory_dims(self) -> int:
        """Length of the sensory vector (25)."""
        return len(self._env.sensory_names)

    @property
    def steps(self) -> int:
        """Movement steps (50); a frame's ``step`` is in ``0..steps-1``."""
        return self._env.steps

    @property
    def motor_names(self) -> list[str]:
        """The motor columns' names (``"m0"``, ..., ``"m11"``), as ``samples.npy``'s
        columns are named (:func:`tooluse.load_samples`); joined by commas, the
        header line a motor CSV may begin with for ``tooluse execute``."""
        return self._env.motor_names

    @property
    def sensory_names(self) -> list[str]:
        """The sensory columns' names (``"hand_x_12"``, ..., ``"box_distance"``),
        as ``tooluse execute --header`` writes them."""
        return self._env.sensory_names

    @property
    def final_names(self) -> list[str]:
        """The final-state columns' names (``"final_hand_x"``, ..., ``"held"``, ``"box"``)."""
        return self._env.final_names

    @property
    def spaces(self) -> dict[str, Tuple[int, int]]:
        """The sensory spaces: name -> (offset, size) into the sensory vector
        (hand, stick1, stick2, object, boxes)."""
        return self._env.spaces

    @property
    def sensory_bounds(self) -> np.ndarray:
        """Bounds the sensory values are clipped to: float64, shape ``(S, 2)`` (min, max)."""
        return self._env.sensory_bounds

    # -- execution ----------------------------------------------------------

    def seed(self, seed: int) -> None:
        """Restart the scene's random stream from ``seed``.

        A scene that draws (iros2016's distractors, a noisy stick, sensory
        noise: docs/scenes.md) draws from this stream, and executions go on
        along it: the same seed gives the same outcomes, as ``tooluse execute
        --seed``. The classic scenes draw nothing: a no-op there.
        """
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise _tooluse.InputError(f"seed: expected a non-negative integer, got {seed!r}")
        self._env.seed(seed)

    def random_state(self) -> str:
        """The scene's random stream as text (``""`` in a scene that draws
        nothing): :meth:`set_random_state` puts it back, so the executions
        after it repeat the draws of those after this call."""
        return self._env.random_state()

    def set_random_state(self, state: str) -> None:
        """Restore the stream from :meth:`random_state`'s text (a no-op in a
        scene that draws nothing). A malformed text raises :class:`InputError`."""
        if not isinstance(state, str):
            raise _tooluse.InputError(
                f"state: expected the text of random_state(), got {type(state).__name__}")
        self._env.set_random_state(state)

    def execute(self, m: ArrayLike) -> Execution:
        """Execute one motor vector.

        ``m``: ``motor_dims`` finite numbers (a list, tuple or array); values
        outside [-1, 1] are clipped (that is the model). Returns
        ``Execution(sensory, final)``: float64 arrays of shapes ``(S,)`` and
        ``(F,)`` (``F = len(final_names)``: 10 in the classic scene), equal to
        ``tooluse execute --final-state`` for the same vector.

        Raises :class:`tooluse.InputError` on a wrong length or a NaN or
        infinite value (``"m: value 3 'nan' is not finite (NaN and infinity
        are not motor values)"``).
        """
        sensory, final = self._env.execute(_checks.motors("m", m))
        return Execution(sensory, final)

    def execute_batch(self, M: ArrayLike) -> Execution:
        """Execute N motor vectors, one per row of ``M`` (N x ``motor_dims``).

        Returns ``Execution(sensory, final)`` with shapes ``(N, S)`` and
        ``(N, 10)``, row i for row i of ``M``: the same numbers as
        :meth:`execute` row by row and as ``tooluse execute``. A C-contiguous
        float64 array is read in place; anything else is converted first.
        Every row is checked before any is executed (``"M[7]: value 3 'nan'
        is not finite ..."``); the loop then runs with the GIL released.
        """
        sensory, final = self._env.execute_batch(_checks.motors("M", M))
        return Execution(sensory, final)

    # -- trajectories -------------------------------------------------------

    def trajectory(self, m: ArrayLike) -> Trajectory:
        """Execute one motor vector and return where every element was at every
        step: a :class:`Trajectory` of ``steps + 1`` rows (the rest, then one
        per step), its ``execution`` the :class:`Execution` that
        :meth:`execute` returns for ``m`` (the same numbers; like it, this
        draws from the scene's random stream). Checks ``m`` as :meth:`execute`.
        """
        sensory, final, arrays = self._env.trajectory(_checks.motors("m", m))
        return from_arrays(arrays, Execution(sensory, final))

    def commands(self, m: ArrayLike) -> np.ndarray:
        """The command trajectory the DMPs roll a motor vector out to, which
        :meth:`execute` runs: float64 ``(steps, dofs)``, row ``t`` the commanded
        positions of step ``t`` (each joint's, units of pi, then the
        gripper's: open where >= 0), not clipped (the arm clips them)."""
        return self._env.commands(_checks.motors("m", m))

    def command_trajectory(self, commands: ArrayLike) -> Trajectory:
        """Run a command trajectory (``steps x dofs`` finite numbers, as
        :meth:`commands` gives) from rest and return its :class:`Trajectory`,
        with its :class:`Execution`. ``command_trajectory(commands(m))`` is
        ``trajectory(m)``. The engines are causal: the rows after step ``t``
        change nothing up to row ``t + 1`` of the trajectory.

        Raises :class:`InputError` on another shape
        (``"commands: expected a 50 x 4 array ..."``) or a value that is not
        finite (``"commands[3, 1]: 'nan' is not finite"``).
        """
        sensory, final, arrays = self._env.command_trajectory(
            _checks.motors("commands", commands))
        return from_arrays(arrays, Execution(sensory, final))

    def rest(self) -> Trajectory:
        """The scene at rest, without a movement and without a draw: a
        :class:`Trajectory` of one row (the classic rest state, or the scene's
        rest frame), its ``execution`` what the sensors read of the scene at
        rest (the sensory vector of a movement that would leave everything
        where it is, the gripper at 0 as before step 0, without sensory
        noise) and its final columns. Not the outcome of a zero motor
        vector, which is a movement."""
        sensory, final, arrays = self._env.rest()
        return from_arrays(arrays, Execution(sensory, final))

    def test_goal_set(self, name_or_path: str) -> TestGoalSet:
        """A test goal set (docs/competence.md) for this scene: ``"hand"`` or
        ``"object"`` (``assets/test-goals/<name>.toml``) or the path of a set
        file (``assets/test-goals/iros2016/magnetic1.toml``), read and
        resolved as ``tooluse run --goals`` does, its columns in this scene's
        sensory vector. A missing or malformed file, or a space the scene
        lacks, raises :class:`InputError` (``file:line: key: message``)."""
        d = self._env.test_goal_set(os.fspath(name_or_path))
        columns = tuple(d["columns"])
        return TestGoalSet(
            name=d["name"], file=d["file"], description=d["description"], space=d["space"],
            columns=columns, column_names=tuple(self.sensory_names[c] for c in columns),
            points=d["points"], bounds=self.sensory_bounds[list(columns)])

    # -- pictures -----------------------------------------------------------

    def render(self, m: Optional[ArrayLike] = None, *, step: Step = None,
               snapshots: Optional[int] = None, size: Tuple[int, int] = (800, 800),
               view: Optional[Sequence[float]] = None, caption: bool = True,
               style: Optional[str] = None) -> np.ndarray:
        """Draw the scene, or what the engine did with one movement, as ``tooluse render``.

        m
            The motor vector; ``None``: the scene at rest.
        step
            A frame after step ``0..steps-1``, or ``"rest"``; ``None`` (the
            default): the last step (the rest state without a movement).
        snapshots
            Instead of a frame, the whole movement in one picture with this
            many ghosted earlier poses (``1..steps``) and the paths of the
            hand, of the sticks that moved and of the sphere.
        size
            ``(width, height)`` in pixels, each in 16..4096.
        view
            ``(xmin, xmax, ymin, ymax)`` of the scene shown (default: the
            style's, every box visible); it grows to the image's aspect.
        caption
            ``False`` leaves out the caption (profile, engine, step, what is
            held, where the sphere is).
        style
            A style ``.toml`` file (default: assets/render/style.toml).

        Returns an ``(height, width, 3)`` ``uint8`` array, rows from the top
        (gymnasium's ``rgb_array``): ``matplotlib.pyplot.imshow`` shows it as
        is. Off screen (OSMesa): no display or GPU needed.
        """
        width, height = _size(size)
        if step is not None and not isinstance(step, str):
            step = _checks.integer("step", step, -_checks.INT32_MAX, _checks.INT32_MAX)
        if snapshots is not None:
            snapshots = _checks.integer("snapshots", snapshots, -_checks.INT32_MAX,
                                        _checks.INT32_MAX)
        return self._env.render(_checks.motors("m", m), step, snapshots, width, height,
                                None if view is None else [float(v) for v in view],
                                bool(caption), None if style is None else str(style))

    def render_frames(self, m: ArrayLike, *, size: Tuple[int, int] = (800, 800),
                      view: Optional[Sequence[float]] = None, caption: bool = True,
                      style: Optional[str] = None) -> np.ndarray:
        """Every step of one movement as frames, as ``tooluse render --frames``:
        a ``(steps, height, width, 3)`` ``uint8`` array (e.g. for an animation)."""
        width, height = _size(size)
        if m is None:
            raise _tooluse.InputError("m: render_frames needs a movement (a motor vector)")
        return self._env.render_frames(_checks.motors("m", m), width, height,
                                       None if view is None else [float(v) for v in view],
                                       bool(caption), None if style is None else str(style))

    def render_commands(self, commands: ArrayLike, *, step: Step = None,
                        size: Tuple[int, int] = (800, 800),
                        view: Optional[Sequence[float]] = None, caption: bool = True,
                        style: Optional[str] = None) -> np.ndarray:
        """A frame of a command trajectory (as :meth:`command_trajectory` runs
        it), as :meth:`render` draws a movement's: ``step`` ``0..steps-1``,
        ``"rest"`` or ``None`` (the last). Like a movement, it draws from the
        scene's random stream."""
        width, height = _size(size)
        if step is not None and not isinstance(step, str):
            step = _checks.integer("step", step, -_checks.INT32_MAX, _checks.INT32_MAX)
        return self._env.render_commands(_checks.motors("commands", commands), step, width,
                                         height,
                                         None if view is None else [float(v) for v in view],
                                         bool(caption), None if style is None else str(style))

    def __repr__(self) -> str:
        contact = f", contact={self.contact!r}" if self.contact else ""
        return f"Environment(profile={self.profile!r}, engine={self.engine!r}{contact})"


def _size(size: Tuple[int, int]) -> Tuple[int, int]:
    try:
        width, height = size
    except (TypeError, ValueError):
        raise _tooluse.InputError(
            f"size={size!r}: expected (width, height), each in 16..4096") from None
    return (_checks.integer("size[0]", width, 0, _checks.INT32_MAX),
            _checks.integer("size[1]", height, 0, _checks.INT32_MAX))
