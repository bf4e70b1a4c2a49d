"""The learners as objects: an agent produces motor commands and perceives what
they did (Explauto's ``produce()`` / ``perceive()``), any loop driving it.

::

    env = tooluse.Environment("paper")
    agent = tooluse.Agent("H1", seed=1, iterations=2000, out="runs/h1-py")
    while not agent.finished:
        p = agent.produce()                 # p.motor: the command, float64
        agent.perceive(p.motor, env.execute(p.motor))

The same condition, seed and environment give the files of ``tooluse run``,
byte for byte (but provenance.json's times). Without ``out`` the agent keeps
no folder: it learns in memory, and its state goes to bytes and back
(:meth:`Agent.to_bytes`, :meth:`Agent.from_bytes`, pickle).
"""

from __future__ import annotations

import json
import os
from typing import Any, Mapping, NamedTuple, Optional, Union

import numpy as np

from . import _checks, _tooluse
from .conditions import condition_source, in_dict_terms
from .environment import Environment, Execution
from .runs import PathLike, Run, _plugins, load_run

#: A trial without an end: a folder-less agent produces as long as it is asked.
UNBOUNDED = 2**62


class Production(NamedTuple):
    """What :meth:`Agent.produce` decided.

    ``motor``: the command (float64, ``motor_dims`` values in [-1, 1]);
    ``module``: the babbling module's name (``None`` for motor babbling: the
    bootstrap, or a condition without goals); ``goal``: its goal in that
    module's output space (``None`` without one); ``tool``: where several
    modules produce a space on the chain (the study's object, by stick 1 or
    stick 2), the producer chosen, by its input space's name (``None``
    otherwise); ``tool_point``: the point it was chosen for; ``bootstrap``
    and ``iteration``: which iteration this is (1.. within the bootstrap,
    1.. after it).
    """

    motor: np.ndarray
    module: Optional[str]
    goal: Optional[np.ndarray]
    tool: Optional[str]
    tool_point: Optional[np.ndarray]
    bootstrap: bool
    iteration: int


class Agent:
    """One learner of a condition, driven by the caller's loop.

    condition
        A built-in condition's name (``tooluse conditions`` lists them), the
        path of a condition file, or a dict of a condition file's keys
        (:func:`tooluse.condition_file`).
    profile, engine, contact, seed, interest, learning_rule, neighbour_ties,
    choice_ties, motor_clip, competence_floor, measure_every
        As :func:`tooluse.run`. The agent builds its own environment of
        ``profile``/``engine``/``contact`` for the rest values its learning
        rule compares with (what the zero command yields): drive it with an
        :class:`tooluse.Environment` of the same three for the trial of
        ``tooluse run``.
    iterations
        N, after the bootstrap (100 iterations of motor babbling, or the
        condition's ``bootstrap_iterations``): required with ``out``;
        without, the agent has no end.
    out, checkpoint_every, resume, log_samples
        With ``out``, the agent is a run into that folder, as
        :func:`tooluse.run` writes it: the dataset log and its snapshots
        while it runs, the tables after its last iteration (then
        :attr:`run` reads them). ``resume=True`` continues an unfinished
        folder from its last snapshot (a folder left by an agent that was
        closed or lost midway, or by ``tooluse run``).
    models, interests
        Plug-ins: ``{"mod2": obj}`` makes ``obj`` the sensorimotor model of
        module ``mod2`` (``infer(goal) -> x``, ``update(x, y)``) or its
        interest measure (``interest() -> float``, ``update(goal,
        reached)``): docs/python.md, "Your own model or interest". A flat
        condition's one module is ``"flat"``.

    Raises :class:`tooluse.InputError` with the messages of ``tooluse run``.
    """

    def __init__(self, condition: Union[str, PathLike, Mapping[str, Any]], *,
                 profile: str = "paper", seed: int = 0, engine: str = "analytic",
                 contact: Optional[str] = None, iterations: Optional[int] = None,
                 out: Optional[PathLike] = None, interest: Optional[str] = None,
                 learning_rule: Optional[str] = None, neighbour_ties: Optional[str] = None,
                 choice_ties: Optional[str] = None, motor_clip: Optional[str] = None,
                 competence_floor: Optional[float] = None, measure_every: int = 5000,
                 checkpoint_every: int = 10000, resume: bool = False,
                 log_samples: bool = False, models: Optional[Mapping[str, Any]] = None,
                 interests: Optional[Mapping[str, Any]] = None) -> None:
        if iterations is None and out is not None:
            raise _tooluse.InputError("iterations: a run into a folder (out=) needs its number "
                                      "of iterations")
        wide = (-_checks.INT64_MAX - 1, _checks.INT64_MAX)
        for name, value in (("interest", interest), ("learning_rule", learning_rule),
                            ("neighbour_ties", neighbour_ties), ("choice_ties", choice_ties),
                            ("motor_clip", motor_clip), ("contact", contact)):
            if value is not None and (not isinstance(value, str) or not value):
                raise _tooluse.InputError(f"{name}={value!r}: expected a name (or None)")
        arguments = {
            "condition": condition_source(condition),
            "profile": os.fspath(profile), "engine": str(engine), "contact": contact,
            "seed": _checks.integer("seed", seed, 0, _checks.UINT64_MAX),
            "iterations": UNBOUNDED if iterations is None
            else _checks.integer("iterations", iterations, *wide),
            "interest": interest, "learning_rule": learning_rule,
            "neighbour_ties": neighbour_ties, "choice_ties": choice_ties,
            "motor_clip": motor_clip,
            "competence_floor": _checks.optional_real("competence_floor", competence_floor),
            "measure_every": _checks.integer("measure_every", measure_every, *wide),
            "checkpoint_every": _checks.integer("checkpoint_every", checkpoint_every, *wide),
            "out": None if out is None else os.fspath(out),
            "resume": bool(resume), "log_samples": bool(log_samples),
        }
        self._models = _plugins(models)
        self._interests = _plugins(interests)
        try:
            self._agent = _tooluse.Agent(arguments, self._models, self._interests)
        except _tooluse.InputError as e:
            raise _tooluse.InputError(in_dict_terms(str(e))) from None
        self._names = list(self._agent.module_names)
        self._tools = None
        self._arguments = arguments
        self._env: Optional[Environment] = None

    @classmethod
    def _of(cls, core: Any, models: Optional[dict], interests: Optional[dict]) -> "Agent":
        agent = cls.__new__(cls)
        agent._agent = core
        agent._models = models
        agent._interests = interests
        agent._names = list(core.module_names)
        agent._tools = None
        agent._arguments = dict(core.arguments)
        agent._env = None
        return agent

    # -- the loop -----------------------------------------------------------

    def produce(self) -> Production:
        """The next motor command, and where it came from (:class:`Production`).

        Each produce() is followed by one :meth:`perceive` before the next.
        """
        motor, babbling, goal, choice, point, bootstrap, iteration = self._agent.produce()
        module = self._names[babbling] if babbling >= 0 and self._names else (
            "flat" if babbling == 0 else None)
        tool = None
        if choice >= 0:
            tool = self._tool_names()[choice]
        return Production(motor, module, goal, tool, point, bool(bootstrap), int(iteration))

    def perceive(self, m: Any, s: Any, final: Any = None) -> None:
        """Learn that the command ``m`` gave the sensory vector ``s``.

        ``s``: the :class:`tooluse.Execution` that ``Environment.execute(m)``
        returned (its sensory vector and final state), or the sensory vector
        alone (``Environment.execute(m).sensory``). A run into a folder of
        the classic scene measures the final state (behaviours, the sphere's
        moves): given a bare sensory vector there, the agent executes ``m``
        again in an environment like its trial's and takes its final state,
        if that gives this very ``s`` (else :class:`tooluse.InputError`);
        the Execution (or ``final=``) saves that second movement.

        ``m`` may differ from the command produced: the agent learns what
        was executed.
        """
        if isinstance(s, Execution):
            if final is None:
                final = s.final
            s = s.sensory
        # A scene that draws: the snapshot after this iteration holds the
        # stream of the environment that executed it (environment()'s).
        state = None
        if self._env is not None and self._agent.snapshot_next:
            state = self._env.random_state()
        self._agent.perceive(_checks.motors("m", m), _checks.motors("s", s),
                             _checks.motors("final", final), state)

    def environment(self) -> Environment:
        """A new :class:`tooluse.Environment` of the agent's profile, engine and
        contact mode, its scene's random stream where the trial's is: the
        environment ``tooluse run`` executes this trial in. Driven with it,
        a fresh agent gives ``tooluse run``'s files also in a scene that
        draws (iros2016's distractors, noise), whose stream is derived from
        the seed and has drawn for the rest values. In such a scene the
        agent follows the environment returned (the last one, if called
        again): its folder's snapshots and :meth:`to_bytes` hold that
        environment's stream, so a resume or a restored agent goes on with
        the draws the trial would have made."""
        c = self.config
        env = Environment(self._arguments["profile"], c["engine"], c["contact"])
        env.set_random_state(self._agent.scene_random_state)
        if env.random_state():  # a scene that draws: snapshots and to_bytes() follow it
            self._env = env
        return env

    # -- where it is --------------------------------------------------------

    @property
    def finished(self) -> bool:
        """Every iteration is done (never, for an agent without ``iterations``);
        with ``out``, the folder holds the finished run."""
        return bool(self._agent.complete)

    @property
    def completed(self) -> int:
        """Iterations perceived, the bootstrap's included."""
        return int(self._agent.completed)

    @property
    def total(self) -> int:
        """The bootstrap's iterations plus N."""
        return int(self._agent.total)

    @property
    def bootstrap(self) -> int:
        """The iterations of motor babbling before the condition (100, or the
        condition's ``bootstrap_iterations``)."""
        return int(self._agent.bootstrap)

    @property
    def module_names(self) -> list[str]:
        """The modules (empty for a flat condition)."""
        return list(self._names)

    @property
    def interests(self) -> dict[str, float]:
        """Each module's interest now (empty for a flat condition)."""
        return dict(zip(self._names, self._agent.interests))

    @property
    def config(self) -> dict:
        """The resolved configuration, as a run's config.json holds it."""
        return json.loads(self._agent.config_json)

    @property
    def out(self) -> Optional[str]:
        """The run folder, or None."""
        return self._agent.out

    @property
    def run(self) -> Run:
        """The finished run folder, read (:func:`tooluse.load_run`)."""
        if self.out is None:
            raise _tooluse.InputError("run: this agent keeps no folder (out=None)")
        if not self.finished:
            raise _tooluse.InputError(f"run: the run in '{self.out}' is not finished "
                                      f"({self.completed} of {self.total} iterations)")
        return load_run(self.out)

    def close(self) -> None:
        """Frees the agent (and its folder, left resumable if unfinished)."""
        self._agent.close()

    # -- state --------------------------------------------------------------

    def to_bytes(self) -> bytes:
        """The agent's state (a folder-less agent's): its arguments, the record
        of every iteration and the state that record does not rebuild. Plug-ins
        are not in it: :meth:`from_bytes` is given them again (the state
        names their classes, which must be the same)."""
        if self._env is not None:
            self._agent.set_scene_random_state(self._env.random_state())
        return self._agent.to_bytes()

    @classmethod
    def from_bytes(cls, state: bytes, *, models: Optional[Mapping[str, Any]] = None,
                   interests: Optional[Mapping[str, Any]] = None) -> "Agent":
        """The agent :meth:`to_bytes` saved, continuing where it was: the same
        commands and learning as the original from there on. Plug-ins given
        here learn the saved record again (give fresh ones)."""
        models, interests = _plugins(models), _plugins(interests)
        return cls._of(_tooluse.Agent.from_state(bytes(state), models, interests, False),
                       models, interests)

    def __getstate__(self) -> dict:
        if self.out is not None:
            raise _tooluse.InputError(
                f"an Agent recording into '{self.out}' does not pickle: the folder holds its "
                "state (Agent(..., out=the folder, resume=True) continues it)")
        # Plug-ins pickle as they are, with what they learnt: restored, they
        # are not taught the record again.
        return {"state": self.to_bytes(), "models": self._models, "interests": self._interests}

    def __setstate__(self, d: dict) -> None:
        core = _tooluse.Agent.from_state(d["state"], d["models"], d["interests"], True)
        self.__dict__.update(Agent._of(core, d["models"], d["interests"]).__dict__)

    def _tool_names(self) -> list[str]:
        if self._tools is None:
            arch = self.config.get("architecture") or {}
            self._tools = list(arch.get("choice_names") or [])
            if not self._tools:
                # The producers of the shared space, in file order: their inputs.
                space = arch.get("choice_space")
                self._tools = [m["input"] for m in arch.get("modules", [])
                               if space and m.get("output") == space]
        return self._tools

    def __repr__(self) -> str:
        where = f", out={self.out!r}" if self.out else ""
        return (f"Agent({self.config['condition']!r}, seed={self.config['seed']}"
                f"{where}, completed={self.completed})")


__all__ = ["Agent", "Production", "UNBOUNDED"]
