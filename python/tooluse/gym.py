"""Gymnasium-style environments over :class:`tooluse.Environment`.

Three ways to pose the scene as a reinforcement-learning environment, with
gymnasium's API (``reset(seed=None, options=None) -> (obs, info)``,
``step(action) -> (obs, reward, terminated, truncated, info)``, ``render()``,
``close()``, ``observation_space``, ``action_space``, ``metadata``,
``np_random``):

:class:`MovementEnv`
    One step is one whole movement: the action is a motor vector, the
    observation the sensory vector it gives (the episode ends there).
:class:`GoalMovementEnv`
    The same, goal-conditioned as gymnasium-robotics' goal environments:
    the observation is a dict of ``observation``, ``achieved_goal`` and
    ``desired_goal``, the desired goals drawn from one of the project's test
    goal sets, ``compute_reward`` vectorised.
:class:`StepEnv`
    One step is one movement step: the action moves the arm's joints and
    gripper by increments, for the profile's ``steps`` steps.

They take the keywords of :class:`tooluse.Environment` (``profile``,
``engine``, ``contact``: any scene, engine and contact mode) and their own.
When the ``gymnasium`` package can be imported they subclass
``gymnasium.Env`` and their spaces are ``gymnasium.spaces.Box`` and
``Dict``; otherwise the same API stands on its own, with the minimal
``Box`` and ``Dict`` of this module (``tooluse.gym.Box``). See
docs/python.md, "Gymnasium-style environments".
"""

from __future__ import annotations

from typing import Any, Callable, Optional, Tuple

import numpy as np

from . import _checks, _tooluse
from .environment import Environment, Execution
from .trajectory import Trajectory

try:  # gymnasium is optional: the API below is its own either way
    import gymnasium as _gymnasium
except ImportError:
    _gymnasium = None

__all__ = ["Box", "Dict", "GoalMovementEnv", "MovementEnv", "ResetNeeded", "StepEnv",
           "HAVE_GYMNASIUM"]

HAVE_GYMNASIUM: bool = _gymnasium is not None

Reward = Callable[[Any, dict], float]


def _generator(seed: int) -> np.random.Generator:
    # gymnasium.utils.seeding.np_random's generator: PCG64 from a SeedSequence.
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))


if _gymnasium is not None:
    Box = _gymnasium.spaces.Box
    Dict = _gymnasium.spaces.Dict
    _Env: type = _gymnasium.Env
    _reset_needed_bases: tuple = (RuntimeError, _gymnasium.error.ResetNeeded)
else:
    from ._spaces import Box, Dict  # noqa: F401  (re-exported)

    class _Env:  # type: ignore[no-redef]
        """gymnasium.Env's own part, for when gymnasium is not installed: the
        generator ``np_random`` that ``reset(seed=...)`` seeds, ``close``,
        ``unwrapped``, a context manager."""

        metadata: dict[str, Any] = {"render_modes": []}
        render_mode: Optional[str] = None
        spec = None
        _np_random: Optional[np.random.Generator] = None
        _np_random_seed: Optional[int] = None

        def reset(self, *, seed: Optional[int] = None,
                  options: Optional[dict] = None) -> Any:
            if seed is not None:
                self._np_random = _generator(seed)
                self._np_random_seed = seed

        @property
        def np_random(self) -> np.random.Generator:
            """The environment's generator (goal choice); seeded by
            ``reset(seed=...)``, from fresh entropy if it never was."""
            if self._np_random is None:
                seed = int(np.random.SeedSequence().entropy) % (2**63)
                self._np_random = _generator(seed)
                self._np_random_seed = -1  # gymnasium's mark of an unseeded generator
            return self._np_random

        @np_random.setter
        def np_random(self, value: np.random.Generator) -> None:
            self._np_random = value
            self._np_random_seed = -1

        @property
        def np_random_seed(self) -> int:
            if self._np_random_seed is None:
                self.np_random  # noqa: B018 (creates it)
            assert self._np_random_seed is not None
            return self._np_random_seed

        def close(self) -> None:
            pass

        @property
        def unwrapped(self) -> "_Env":
            return self

        def __enter__(self) -> "_Env":
            return self

        def __exit__(self, *args: Any) -> bool:
            self.close()
            return False

        def __str__(self) -> str:
            return f"<{type(self).__name__} instance>"

    _reset_needed_bases = (RuntimeError,)


class ResetNeeded(*_reset_needed_bases):  # type: ignore[misc]
    """``step`` (or ``render`` of a step) before ``reset``, or after the
    episode ended (gymnasium's ``ResetNeeded`` too when it is installed)."""


RENDER_MODES = ["rgb_array"]


def _action(value: Any, size: int, what: str) -> np.ndarray:
    """The action as a float64 vector of ``size`` finite values, or
    :class:`tooluse.InputError` naming the argument."""
    a = _checks.motors("action", value)
    if a is None:
        raise _tooluse.InputError(f"action: expected {size} {what}, got None")
    if a.shape != (size,):
        shape = "(" + ", ".join(str(n) for n in a.shape) + ("," if a.ndim == 1 else "") + ")"
        raise _tooluse.InputError(
            f"action: expected a vector of {size} {what} (shape ({size},)), got shape {shape}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        i = int(bad[0])
        raise _tooluse.InputError(f"action: value {i + 1} '{float(a[i])!r}' is not finite "
                                  f"(NaN and infinity are not {what})")
    return np.array(a, dtype=np.float64)


def _size(name: str, size: Any) -> Tuple[int, int]:
    try:
        width, height = size
    except (TypeError, ValueError):
        raise _tooluse.InputError(
            f"{name}={size!r}: expected (width, height), each in 16..4096") from None
    return (_checks.integer(f"{name}[0]", width, 16, 4096),
            _checks.integer(f"{name}[1]", height, 16, 4096))


class _SceneEnv(_Env):
    """What the three environments share: the scene, seeding, rendering."""

    def __init__(self, profile: str = "paper", engine: str = "analytic",
                 contact: Optional[str] = None, *, render_mode: Optional[str] = None,
                 render_size: Tuple[int, int] = (400, 400)) -> None:
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise _tooluse.InputError(
                f"render_mode={render_mode!r}: expected None or 'rgb_array' (the scene is drawn "
                f"off screen, into an array)")
        self.render_size = _size("render_size", render_size)
        self.environment = Environment(profile, engine, contact)
        self.render_mode = render_mode
        # An instance's own metadata: the frame rate is the profile's.
        self.metadata = {"render_modes": list(RENDER_MODES),
                         "render_fps": 1.0 / self.environment.dt}
        self._rest = self.environment.rest()
        self._started = False  # reset() was called and the episode has not ended

    # -- gymnasium's API ----------------------------------------------------

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[dict] = None) -> Tuple[Any, dict]:
        """Start an episode. ``seed`` (an int >= 0) restarts ``np_random``, the
        scene's random stream (:meth:`Environment.seed`) and the spaces'
        generators, so that the same seed gives the same episodes; without
        it all go on from where they were."""
        if seed is not None:
            seed = _checks.integer("seed", seed, 0, _checks.UINT64_MAX)
        if options is not None and not isinstance(options, dict):
            raise _tooluse.InputError(
                f"options: expected a dict or None, got {type(options).__name__}")
        options = self._options(options or {})  # checked before anything changes
        super().reset(seed=seed)
        if seed is not None:
            self.environment.seed(seed)
            # The spaces' streams apart from the environment's own.
            spaces = np.random.SeedSequence(seed).spawn(2)
            self.action_space.seed(int(spaces[0].generate_state(1, np.uint64)[0] % 2**63))
            self.observation_space.seed(int(spaces[1].generate_state(1, np.uint64)[0] % 2**63))
        self._started = True
        return self._reset(options)

    def render(self) -> Optional[np.ndarray]:
        """With ``render_mode="rgb_array"``: the scene now, an ``(H, W, 3)``
        uint8 array of ``render_size`` (width, height); ``None`` without a
        render mode."""
        if self.render_mode is None:
            return None
        return self._render(self.render_size)

    def close(self) -> None:
        """Nothing to release (the scene is freed with the object); the
        environment can still be reset after it."""
        super().close()

    # -- for the subclasses -------------------------------------------------

    def _options(self, options: dict) -> dict:
        """``reset``'s options, checked (none are read here)."""
        return options

    def _reset(self, options: dict) -> Tuple[Any, dict]:  # pragma: no cover - overridden
        raise NotImplementedError

    def _render(self, size: Tuple[int, int]) -> np.ndarray:  # pragma: no cover - overridden
        raise NotImplementedError

    def _check_started(self) -> None:
        if not self._started:
            raise ResetNeeded(
                f"{type(self).__name__}.step: call reset() first (no episode is running: "
                f"none was started, or the last one ended)")

    def _final(self, execution: Execution) -> dict[str, float]:
        return dict(zip(self.environment.final_names, (float(v) for v in execution.final)))

    def __repr__(self) -> str:
        e = self.environment
        contact = f", contact={e.contact!r}" if e.contact else ""
        return f"{type(self).__name__}(profile={e.profile!r}, engine={e.engine!r}{contact})"


class MovementEnv(_SceneEnv):
    """One episode, one step, one movement.

    ``MovementEnv(profile="paper", engine="analytic", contact=None, *,
    reward=None, render_mode=None, render_size=(400, 400))``

    action
        A motor vector: ``motor_dims`` values in [-1, 1] (``Box(-1, 1,
        (12,))`` in the shipped scenes); values outside are clipped, as
        :meth:`Environment.execute` clips them; a wrong shape or a value
        that is not finite raises :class:`tooluse.InputError`.
    observation
        The sensory vector (float64, ``Box`` of the scene's
        ``sensory_bounds``): at ``reset``, what the sensors read of the
        scene at rest (:meth:`Environment.rest`); after ``step``, the
        movement's.
    reward
        0.0, or ``reward(observation, info)`` when a callable is given.
    terminated
        Always True after the step (``truncated`` False): call ``reset``.
    info
        At ``step``: ``final`` (the final state, a dict by
        ``final_names``) and ``execution`` (the :class:`Execution`).
    """

    def __init__(self, profile: str = "paper", engine: str = "analytic",
                 contact: Optional[str] = None, *, reward: Optional[Reward] = None,
                 render_mode: Optional[str] = None,
                 render_size: Tuple[int, int] = (400, 400)) -> None:
        super().__init__(profile, engine, contact, render_mode=render_mode,
                         render_size=render_size)
        if reward is not None and not callable(reward):
            raise _tooluse.InputError(
                f"reward={reward!r}: expected a callable (observation, info) -> float, or None")
        self.reward = reward
        e = self.environment
        self.action_space = Box(-1.0, 1.0, shape=(e.motor_dims,), dtype=np.float64)
        bounds = e.sensory_bounds
        self.observation_space = Box(bounds[:, 0], bounds[:, 1], dtype=np.float64)
        self._last: Optional[np.ndarray] = None  # the last movement, for render()
        self._last_state = ""  # the scene's stream before it

    def _reset(self, options: dict) -> Tuple[np.ndarray, dict]:
        self._last = None
        return self._rest.execution.sensory.copy(), {}

    def _execute(self, action: Any) -> Execution:
        self._check_started()
        m = _action(action, self.environment.motor_dims, "motor values")
        if self.render_mode is not None:  # the text costs ~15 us in a scene that draws
            self._last_state = self.environment.random_state()
        execution = self.environment.execute(m)
        self._last = m
        self._started = False  # one movement per episode
        return execution

    def step(self, action: Any) -> Tuple[np.ndarray, float, bool, bool, dict]:
        """Execute the motor vector ``action`` from rest; the episode ends."""
        execution = self._execute(action)
        obs = execution.sensory.copy()
        info = {"final": self._final(execution), "execution": execution}
        reward = 0.0 if self.reward is None else float(self.reward(obs, info))
        return obs, reward, True, False, info

    def _render(self, size: Tuple[int, int]) -> np.ndarray:
        # The last movement's last frame, or the scene at rest. Executing
        # again would draw from the scene's stream: restore it after.
        e = self.environment
        if self._last is None:
            return e.render(size=size)
        state = e.random_state()
        try:
            e.set_random_state(self._last_state)
            return e.render(self._last, size=size)
        finally:
            e.set_random_state(state)


class GoalMovementEnv(MovementEnv):
    """A movement aimed at a goal of a test goal set, in the manner of
    gymnasium-robotics' goal environments.

    ``GoalMovementEnv(profile="paper", engine="analytic", contact=None, *,
    goals=None, reward_type="dense", distance_threshold=0.05,
    render_mode=None, render_size=(400, 400))``

    goals
        A test goal set (docs/competence.md) by name (``"object"``,
        ``"hand"``) or path (``.../test-goals/iros2016/magnetic1.toml``),
        read with the project's loader (:meth:`Environment.test_goal_set`).
        Default: ``"object"`` where the scene has a space of that name (the
        classic sphere), else ``"hand"``.
    observation
        A dict: ``observation`` (the sensory vector), ``achieved_goal`` (its
        goal-space columns, ``goal_set.columns``) and ``desired_goal``
        (the episode's goal). At ``reset``, the achieved goal is the rest's.
    reset
        Draws the desired goal uniformly from the set's points with
        ``np_random``; ``options={"goal": g}`` sets it instead. ``info``:
        ``goal_index`` (``None`` for a given goal).
    reward
        ``compute_reward(achieved_goal, desired_goal, info)``: ``-distance``
        (``reward_type="dense"``), or ``-1.0`` beyond ``distance_threshold``
        and ``0.0`` within it (``"sparse"``).
    info
        At ``step``, besides MovementEnv's: ``distance`` and
        ``is_success`` (1.0 within ``distance_threshold``, else 0.0).
    """

    def __init__(self, profile: str = "paper", engine: str = "analytic",
                 contact: Optional[str] = None, *, goals: Optional[str] = None,
                 reward_type: str = "dense", distance_threshold: float = 0.05,
                 render_mode: Optional[str] = None,
                 render_size: Tuple[int, int] = (400, 400)) -> None:
        super().__init__(profile, engine, contact, render_mode=render_mode,
                         render_size=render_size)
        if reward_type not in ("dense", "sparse"):
            raise _tooluse.InputError(
                f"reward_type={reward_type!r}: expected 'dense' or 'sparse'")
        threshold = _checks.optional_real("distance_threshold", distance_threshold)
        if threshold is None or not np.isfinite(threshold) or threshold < 0:
            raise _tooluse.InputError(
                f"distance_threshold={distance_threshold!r}: expected a finite number >= 0")
        self.reward_type = reward_type
        self.distance_threshold = threshold
        e = self.environment
        if goals is None:
            goals = "object" if "object" in e.spaces else "hand"
        self.goal_set = e.test_goal_set(goals)
        self._columns = list(self.goal_set.columns)
        # The goal space's bounds, widened to hold every goal of the set
        # (a user's set may ask for what the sensors cannot reach).
        points = self.goal_set.points
        low = np.minimum(self.goal_set.bounds[:, 0], points.min(axis=0, initial=np.inf))
        high = np.maximum(self.goal_set.bounds[:, 1], points.max(axis=0, initial=-np.inf))
        goal_box = lambda: Box(low, high, dtype=np.float64)  # noqa: E731
        self.observation_space = Dict({
            "observation": self.observation_space,
            "achieved_goal": goal_box(),
            "desired_goal": goal_box(),
        })
        self._goal = points[0].copy() if len(points) else np.zeros(len(self._columns))

    @property
    def goal(self) -> np.ndarray:
        """The episode's desired goal (a copy)."""
        return self._goal.copy()

    def _observation(self, sensory: np.ndarray) -> dict[str, np.ndarray]:
        return {"observation": sensory.copy(),
                "achieved_goal": sensory[self._columns].copy(),
                "desired_goal": self._goal.copy()}

    def _options(self, options: dict) -> dict:
        if "goal" not in options:
            return options
        g = _checks.motors("options['goal']", options["goal"])
        d = len(self._columns)
        if g is None or g.shape != (d,) or not np.isfinite(g).all():
            raise _tooluse.InputError(
                f"options['goal']: expected {d} finite numbers (the space "
                f"'{self.goal_set.space}'), got {options['goal']!r}")
        return {**options, "goal": np.array(g, dtype=np.float64)}

    def _reset(self, options: dict) -> Tuple[dict, dict]:
        self._last = None
        if "goal" in options:
            self._goal = options["goal"].copy()
            index = None
        else:
            points = self.goal_set.points
            index = int(self.np_random.integers(len(points)))
            self._goal = points[index].copy()
        return self._observation(self._rest.execution.sensory), {"goal_index": index}

    def step(self, action: Any) -> Tuple[dict, float, bool, bool, dict]:
        """Execute the motor vector ``action``; reward by the goal's distance."""
        execution = self._execute(action)
        obs = self._observation(execution.sensory)
        distance = float(np.linalg.norm(obs["achieved_goal"] - obs["desired_goal"]))
        info = {"final": self._final(execution), "execution": execution, "distance": distance,
                "is_success": float(distance <= self.distance_threshold)}
        reward = float(self.compute_reward(obs["achieved_goal"], obs["desired_goal"], info))
        return obs, reward, True, False, info

    def compute_reward(self, achieved_goal: Any, desired_goal: Any, info: Any) -> Any:
        """The reward of reaching ``achieved_goal`` when ``desired_goal`` was
        asked: one goal (shape ``(d,)``) gives a float, a batch (``(N, d)``,
        or any leading shape, e.g. for hindsight relabelling) an array of
        rewards (``(N,)``). ``info`` is not used. Dense: ``-||a - g||``;
        sparse: ``-1.0`` where the distance exceeds ``distance_threshold``,
        else ``0.0``."""
        a = _goal_array("achieved_goal", achieved_goal, len(self._columns))
        g = _goal_array("desired_goal", desired_goal, len(self._columns))
        try:
            distance = np.linalg.norm(a - g, axis=-1)
        except ValueError:
            raise _tooluse.InputError(
                f"achieved_goal and desired_goal: shapes {a.shape} and {g.shape} do not "
                f"broadcast") from None
        if self.reward_type == "sparse":
            reward = -(distance > self.distance_threshold).astype(np.float64)
        else:
            reward = -distance
        return float(reward) if np.ndim(reward) == 0 else reward


def _goal_array(name: str, value: Any, d: int) -> np.ndarray:
    a = _checks.motors(name, value)
    if a is None or a.ndim == 0 or a.shape[-1] != d:
        shape = None if a is None else a.shape
        raise _tooluse.InputError(
            f"{name}: expected goals of {d} numbers (shape ({d},) or (N, {d})), got shape {shape}")
    return a.astype(np.float64, copy=False)


class StepEnv(_SceneEnv):
    """The arm driven step by step: each action moves the commanded joint
    positions and the gripper by increments, the engine runs one movement
    step.

    ``StepEnv(profile="paper", engine="analytic", contact=None, *,
    max_step=0.1, reward=None, render_mode=None, render_size=(400, 400))``

    action
        ``dofs`` values in [-1, 1] (clipped): the increments of each joint's
        commanded position (units of pi) and of the gripper's command, times
        ``max_step``. The commands start at 0 (the rest) and stay in
        [-1, 1]; the gripper is open where its command is >= 0.
    observation
        float64, named by ``observation_names``: the commanded joint
        positions (``joint1`` ...) and gripper command (``gripper``), the
        hand (``hand_x``, ``hand_y``), each stick's handle, far end and held
        flag (``stick1_handle_x`` ... ``stick1_held``), each object
        (``sphere_x``, ``sphere_y``). Positions are those after the step
        (row ``t + 1`` of the movement's :class:`Trajectory`); at reset, the
        rest's. Commands and flags are in [-1, 1] and {0, 1}, positions
        unbounded in the space (an engine may push an object anywhere).
    episode
        ``steps`` steps (50), then ``truncated`` is True; ``terminated``
        never is (there is no goal). ``info``: ``step`` (steps done); at the
        last step also ``sensory`` (the movement's sensory vector),
        ``final`` and ``execution``, as if the commands had been one
        movement.
    reward
        0.0, or ``reward(observation, info)`` when a callable is given.

    The engines run whole movements from rest, so each step runs the
    commands so far, the last held to the end of the movement (an engine is
    causal: the step's state does not depend on what comes later), after
    putting the scene's random stream back where the episode began, so that
    a scene with draws repeats them. A step costs one movement
    (docs/benchmarks.md, "Python gym environments").
    """

    def __init__(self, profile: str = "paper", engine: str = "analytic",
                 contact: Optional[str] = None, *, max_step: float = 0.1,
                 reward: Optional[Reward] = None, render_mode: Optional[str] = None,
                 render_size: Tuple[int, int] = (400, 400)) -> None:
        super().__init__(profile, engine, contact, render_mode=render_mode,
                         render_size=render_size)
        step = _checks.optional_real("max_step", max_step)
        if step is None or not np.isfinite(step) or step <= 0:
            raise _tooluse.InputError(f"max_step={max_step!r}: expected a finite number > 0")
        if reward is not None and not callable(reward):
            raise _tooluse.InputError(
                f"reward={reward!r}: expected a callable (observation, info) -> float, or None")
        self.max_step = step
        self.reward = reward
        e = self.environment
        rest = self._rest
        links = rest.joints.shape[1]
        self._gripper = e.dofs == links + 1
        names = [f"joint{j + 1}" for j in range(links)]
        names += ["gripper"] if self._gripper else []
        names += ["hand_x", "hand_y"]
        for s in rest.stick_names:
            names += [f"{s}_handle_x", f"{s}_handle_y", f"{s}_end_x", f"{s}_end_y", f"{s}_held"]
        for o in rest.object_names:
            names += [f"{o}_x", f"{o}_y"]
        self.observation_names: list[str] = names
        low = np.full(len(names), -np.inf)
        high = np.full(len(names), np.inf)
        low[:e.dofs], high[:e.dofs] = -1.0, 1.0
        held = [i for i, n in enumerate(names) if n.endswith("_held")]
        low[held], high[held] = 0.0, 1.0
        self.action_space = Box(-1.0, 1.0, shape=(e.dofs,), dtype=np.float64)
        self.observation_space = Box(low, high, dtype=np.float64)
        self._commands = np.zeros((e.steps, e.dofs))
        self._t = 0
        self._episode_state = ""  # the scene's stream when the episode began
        self._trajectory: Optional[Trajectory] = None

    @property
    def steps_done(self) -> int:
        """Steps taken in this episode (0 after reset)."""
        return self._t

    @property
    def commands(self) -> np.ndarray:
        """The command rows of the steps taken so far, ``(steps_done, dofs)``."""
        return self._commands[: self._t].copy()

    def _observation(self, trajectory: Trajectory, row: int, command: np.ndarray) -> np.ndarray:
        parts = [command, trajectory.hand[row]]
        s = trajectory.sticks
        for i in range(len(trajectory.stick_names)):
            parts += [s.handle[row, i], s.end[row, i], [float(s.held[row, i])]]
        parts += [trajectory.objects[row].ravel()]
        return np.concatenate([np.asarray(p, dtype=np.float64).ravel() for p in parts])

    def _reset(self, options: dict) -> Tuple[np.ndarray, dict]:
        self._commands[:] = 0.0
        self._t = 0
        self._trajectory = None
        self._episode_state = self.environment.random_state()
        return self._observation(self._rest, 0, self._commands[0]), {"step": 0}

    def step(self, action: Any) -> Tuple[np.ndarray, float, bool, bool, dict]:
        """Move the commands by ``max_step * action`` and run one step."""
        self._check_started()
        a = np.clip(_action(action, self.environment.dofs, "increments"), -1.0, 1.0)
        t = self._t
        previous = self._commands[t - 1] if t > 0 else np.zeros(self.environment.dofs)
        command = np.clip(previous + self.max_step * a, -1.0, 1.0)
        self._commands[t:] = command  # the last row held to the end of the movement
        e = self.environment
        e.set_random_state(self._episode_state)
        trajectory = e.command_trajectory(self._commands)
        self._trajectory = trajectory
        self._t = t + 1
        obs = self._observation(trajectory, t + 1, command)
        info: dict[str, Any] = {"step": self._t}
        truncated = self._t == e.steps
        if truncated:
            info.update(sensory=trajectory.execution.sensory.copy(),
                        final=self._final(trajectory.execution),
                        execution=trajectory.execution)
            self._started = False
        reward = 0.0 if self.reward is None else float(self.reward(obs, info))
        return obs, reward, False, truncated, info

    def _render(self, size: Tuple[int, int]) -> np.ndarray:
        e = self.environment
        if self._t == 0:
            return e.render(size=size)
        # Drawing runs the commands again: from the episode's stream, which
        # is put back where the last step left it.
        state = e.random_state()
        try:
            e.set_random_state(self._episode_state)
            return e.render_commands(self._commands, step=self._t - 1, size=size)
        finally:
            e.set_random_state(state)
