"""Python objects as a module's sensorimotor model or interest measure in a
trial the C++ loop runs (tooluse.run(models=, interests=), tooluse.Agent)."""

from __future__ import annotations

import numpy as np
import pytest

import tooluse


class NearestInput:
    """The built-in model's rule without noise: the input of the nearest stored
    output (the oldest of equals), distances summed in dimension order."""

    def __init__(self):
        self.X, self.Y, self.asked = [], [], 0

    def update(self, x, y):
        self.X.append(np.array(x))
        self.Y.append(np.array(y))

    def infer(self, goal):
        self.asked += 1
        Y = np.array(self.Y)
        d = np.zeros(len(Y))
        for j in range(Y.shape[1]):
            d = d + (Y[:, j] - goal[j]) ** 2
        return self.X[int(np.argmin(d))]


class Constant:
    def __init__(self, value):
        self.value, self.updates = value, []

    def update(self, goal, reached):
        self.updates.append((goal.copy(), reached.copy()))

    def interest(self):
        return self.value


def tables(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir()
            if p.suffix == ".csv"}


def test_the_built_in_rule_as_a_python_model_gives_the_built_in_tables(tmp_path):
    model = NearestInput()
    run = tooluse.run("H1", 3000, seed=2, out=tmp_path / "plugged", neighbour_ties="oldest",
                      models={"mod2": model})
    builtin = tooluse.run("H1", 3000, seed=2, out=tmp_path / "builtin", neighbour_ties="oldest")
    assert model.asked > 50  # the object answered mod2's inverses
    assert tables(tmp_path / "plugged") == tables(tmp_path / "builtin")
    assert run.config["plugins"] == {"models": {"mod2": f"{__name__}.NearestInput"},
                                     "interests": {}}
    assert "plugins" not in builtin.config
    assert run.config["condition_fingerprint"] != builtin.config["condition_fingerprint"]


def test_a_python_interest_is_what_the_module_choice_reads(tmp_path):
    interests = {m: Constant(1.0 if m == "mod1" else 0.0)
                 for m in ("mod1", "mod2", "mod3", "mod4", "mod5", "mod6")}
    run = tooluse.run("H1", 2000, seed=1, out=tmp_path / "run", interests=interests)
    share = (run.babbling.module == "mod1").mean()
    assert share == pytest.approx(0.9 + 0.1 / 6, abs=0.03)  # epsilon-prop, epsilon 0.1
    assert len(interests["mod1"].updates) == (run.babbling.module == "mod1").sum()
    goal, reached = interests["mod1"].updates[0]
    assert goal.shape == reached.shape == (9,)  # mod1's output: the hand's 9 values
    assert set(run.interests[run.interests.module == "mod1"].interest) == {1.0}


def test_an_error_in_a_plug_in_stops_an_agent_for_good(tmp_path):
    class Once(NearestInput):
        failed = False

        def update(self, x, y):
            if len(self.X) == 300 and not Once.failed:
                Once.failed = True
                raise RuntimeError("my model broke")
            super().update(x, y)

    env = tooluse.Environment()
    agent = tooluse.Agent("H1", seed=2, iterations=1000, out=tmp_path / "run",
                          checkpoint_every=200, models={"mod2": Once()})
    with pytest.raises(RuntimeError, match="my model broke"):
        while not agent.finished:
            p = agent.produce()
            agent.perceive(p.motor, env.execute(p.motor))
    for call in (agent.produce, lambda: agent.perceive(p.motor, env.execute(p.motor))):
        with pytest.raises(tooluse.InputError, match=r"the agent stopped at an error in its "
                                                     r"iteration 301 and cannot go on: close"):
            call()
    agent.close()
    again = tooluse.Agent("H1", seed=2, iterations=1000, out=tmp_path / "run",
                          checkpoint_every=200, resume=True, models={"mod2": Once()})
    assert again.completed == 300  # the last snapshot: 100 + 200, just before the error
    while not again.finished:
        p = again.produce()
        again.perceive(p.motor, env.execute(p.motor))
    whole = tooluse.run("H1", 1000, seed=2, out=tmp_path / "whole", checkpoint_every=200,
                        models={"mod2": Once()})
    assert tables(tmp_path / "run") == tables(tmp_path / "whole")
    assert whole.config == again.config


def test_an_agent_takes_plug_ins_too():
    model = NearestInput()
    agent = tooluse.Agent("H1", seed=3, models={"mod2": model},
                          interests={"mod2": Constant(1.0)})
    env = tooluse.Environment()
    for _ in range(600):
        p = agent.produce()
        agent.perceive(p.motor, env.execute(p.motor))
    assert model.asked > 0 and len(model.X) > 0
    # From bytes, the given plug-ins learn the record again; pickled, they
    # come as they were.
    fresh = NearestInput()
    again = tooluse.Agent.from_bytes(agent.to_bytes(), models={"mod2": fresh},
                                     interests={"mod2": Constant(1.0)})
    assert [x.tolist() for x in fresh.X] == [x.tolist() for x in model.X]
    import pickle
    copy = pickle.loads(pickle.dumps(agent))
    # The state names the plug-ins' classes: restored without them, or with
    # others, it is refused.
    state = agent.to_bytes()
    with pytest.raises(tooluse.InputError, match=r"state: the agent was saved with the plug-ins "
                                                 r".*mod2.*, not none: give from_bytes"):
        tooluse.Agent.from_bytes(state)
    with pytest.raises(tooluse.InputError, match="state: the agent was saved with the plug-ins"):
        tooluse.Agent.from_bytes(state, models={"mod2": NearestInput()},
                                 interests={"mod4": Constant(1.0)})
    for _ in range(100):
        pa, pb, pc = agent.produce(), again.produce(), copy.produce()
        assert np.array_equal(pa.motor, pb.motor) and np.array_equal(pa.motor, pc.motor)
        e = env.execute(pa.motor)
        for x in (agent, again, copy):
            x.perceive(pa.motor, e)


def test_bad_plug_ins_are_refused_naming_the_module(tmp_path):
    def error(**kw):
        with pytest.raises(tooluse.InputError) as e:
            tooluse.run("H1", 300, seed=1, out=tmp_path / f"r{len(list(tmp_path.iterdir()))}",
                        **kw)
        return str(e.value)

    assert error(models={"mod9": NearestInput()}) == (
        "models: condition 'H1' has no module 'mod9' (its modules: mod1, mod2, mod3, mod4, "
        "mod5, mod6)")
    assert error(models={"mod2": object()}).startswith(
        "models['mod2']: builtins.object has no method infer()")
    assert error(interests={"mod2": NearestInput()}).startswith(
        f"interests['mod2']: {__name__}.NearestInput has no method interest()")
    assert error(models=[NearestInput()]).startswith("models: expected a dict")

    class Short(NearestInput):
        def infer(self, goal):
            return [0.5, 0.5]

    assert error(models={"mod2": Short()}) == (
        "models['mod2'].infer() returned [0.5, 0.5]: expected 9 numbers (the module's input "
        "space)")

    class Nan(NearestInput):
        def infer(self, goal):
            x = super().infer(goal)
            return np.full_like(x, np.nan)

    assert error(models={"mod2": Nan()}).startswith(
        "models['mod2'].infer() returned value 1 'nan', which is not finite")
    assert error(interests={"mod1": Constant(-1.0)}).startswith(
        "interests['mod1'].interest() returned -1: expected a finite number >= 0")
    assert error(models={"mod2": NearestInput()}, evaluate_at=[0]) == (
        "module 'mod2' has a plug-in model, which the exploit answer to test goals cannot ask: "
        "use answer=['dataset']")
    for odd in ("0.5", True, 1j):
        assert error(interests={"mod1": Constant(odd)}).startswith(
            f"interests['mod1'].interest() returned {odd!r}: expected a number >= 0")
    run = tooluse.run("H1", 300, seed=1, out=tmp_path / "dataset", evaluate_at=[0, 300],
                      answer=["dataset"], models={"mod2": NearestInput()})
    assert set(run.competence.answer) == {"dataset"}


class Fails(NearestInput):
    def __init__(self, fail):
        super().__init__()
        self.fail = fail

    def infer(self, goal):
        if self.fail and self.asked > 5:
            raise RuntimeError("my model broke")
        return super().infer(goal)


def test_an_exception_in_a_plug_in_stops_the_run_resumably(tmp_path):
    args = dict(seed=2, neighbour_ties="oldest", checkpoint_every=500)
    with pytest.raises(RuntimeError, match="my model broke"):
        tooluse.run("H1", 3000, out=tmp_path / "run", models={"mod2": Fails(True)}, **args)
    assert (tmp_path / "run" / ".checkpoint").is_dir()
    # Resumed with a plug-in of the same class: its log replayed into it.
    tooluse.run("H1", 3000, out=tmp_path / "run", models={"mod2": Fails(False)}, resume=True,
                **args)
    tooluse.run("H1", 3000, out=tmp_path / "whole", models={"mod2": Fails(False)}, **args)
    assert tables(tmp_path / "run") == tables(tmp_path / "whole")
    # Another class is another condition: refused, naming it.
    with pytest.raises(tooluse.InputError, match="plugins.models.mod2: was"):
        tooluse.run("H1", 3000, out=tmp_path / "whole", models={"mod2": NearestInput()},
                    resume=True, **args)
