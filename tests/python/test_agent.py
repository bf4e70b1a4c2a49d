"""tooluse.Agent: produce() / perceive() from a Python loop, the files of
`tooluse run`, the state as bytes, pickling, a multiprocessing pool."""

from __future__ import annotations

import multiprocessing
import pickle
from pathlib import Path

import numpy as np
import pytest

import tooluse


def files(folder: Path) -> dict[str, bytes]:
    """Every file of a run folder but provenance.json (times, host)."""
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())
            if p.name != "provenance.json"}


def drive(agent: tooluse.Agent, env: tooluse.Environment, n: int | None = None) -> list:
    motors = []
    while not agent.finished and (n is None or len(motors) < n):
        p = agent.produce()
        agent.perceive(p.motor, env.execute(p.motor))
        motors.append(p.motor)
    return motors


@pytest.mark.parametrize("condition,profile,engine", [
    ("H1", "paper", "analytic"),
    ("H0-GB", "paper", "analytic"),
    ("H-RGB-P-AMB", "cogsci2016", "analytic"),
    ("M-NN-LP-AMB", "iros2016", "analytic"),  # a scene that draws
    ("H1", "paper", "box2d"),
])
def test_a_python_loop_gives_the_files_of_tooluse_run(tmp_path, cli, condition, profile,
                                                        engine):
    n = 300 if engine == "box2d" else 1200
    agent = tooluse.Agent(condition, seed=11, profile=profile, engine=engine, iterations=n,
                          out=tmp_path / "py", measure_every=200, checkpoint_every=500,
                          log_samples=True)
    drive(agent, agent.environment())
    assert agent.finished and agent.completed == agent.total == n + agent.bootstrap
    r = cli("run", "--condition", condition, "--profile", profile, "--engine", engine,
            "--iterations", n, "--seed", 11, "--out", tmp_path / "cli", "--measure-every", 200,
            "--checkpoint-every", 500, "--log-samples")
    assert r.returncode == 0, r.stderr
    ours, theirs = files(tmp_path / "py"), files(tmp_path / "cli")
    assert ours.keys() == theirs.keys()
    assert "samples.npy" in ours
    for name in ours:
        assert ours[name] == theirs[name], name
    assert agent.run.config["seed"] == 11
    # Opened again, the finished folder is read, not run.
    done = tooluse.Agent(condition, seed=11, profile=profile, engine=engine, iterations=n,
                         out=tmp_path / "py", measure_every=200, checkpoint_every=500,
                         log_samples=True, resume=True)
    assert done.finished and done.completed == done.total
    with pytest.raises(tooluse.InputError, match="iterations are done"):
        done.produce()


def test_the_environment_of_the_classic_scene_needs_no_seed(tmp_path):
    # The classic scene draws nothing: any Environment of the same profile
    # and engine drives the agent to tooluse.run's files.
    agent = tooluse.Agent("H1", seed=2, iterations=500, out=tmp_path / "py")
    drive(agent, tooluse.Environment("paper"))
    tooluse.run("H1", 500, seed=2, out=tmp_path / "run")
    assert files(tmp_path / "py") == files(tmp_path / "run")


def test_the_bare_sensory_vector_drives_a_run_folder_too(tmp_path, cli):
    # The loop as Explauto writes it: perceive(m, s) with s the sensory
    # vector alone; the agent executes m again for the final state.
    agent = tooluse.Agent("H1", seed=4, iterations=600, out=tmp_path / "py")
    env = tooluse.Environment()
    while not agent.finished:
        m = agent.produce().motor
        s = env.execute(m).sensory
        agent.perceive(m, s)
    r = cli("run", "--condition", "H1", "--iterations", 600, "--seed", 4, "--out",
            tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    assert files(tmp_path / "py") == files(tmp_path / "cli")


def test_productions_say_where_the_command_came_from():
    agent = tooluse.Agent("H1", seed=1)
    env = tooluse.Environment()
    first = agent.produce()
    assert first.bootstrap and first.iteration == 1 and first.module is None
    assert first.goal is None and first.motor.dtype == np.float64 and first.motor.shape == (12,)
    agent.perceive(first.motor, env.execute(first.motor).sensory)  # a bare sensory vector
    drive(agent, env, 99)
    p = agent.produce()
    assert not p.bootstrap and p.iteration == 1
    assert p.module in agent.module_names and p.goal is not None
    assert set(agent.interests) == set(agent.module_names)
    # Tool choices, in H1: mod4's goals go through mod3 (stick1) or mod6 (stick2).
    agent.perceive(p.motor, env.execute(p.motor))
    tools = set()
    for _ in range(3000):
        q = agent.produce()
        agent.perceive(q.motor, env.execute(q.motor))
        if q.tool is not None:
            tools.add(q.tool)
            assert q.module in ("mod3", "mod4", "mod6") or q.tool_point is not None
    assert tools <= {"stick1", "stick2"}
    flat = tooluse.Agent("H0-GB", seed=1, iterations=10)
    drive(flat, env, 100)
    assert flat.produce().module == "flat" and flat.module_names == []


def test_the_loop_is_checked():
    agent = tooluse.Agent("H1", seed=1)
    env = tooluse.Environment()
    with pytest.raises(tooluse.InputError, match=r"perceive\(\): no command was produced"):
        agent.perceive(np.zeros(12), env.execute(np.zeros(12)))
    p = agent.produce()
    with pytest.raises(tooluse.InputError, match=r"produce\(\): the last command produced was "
                                                 r"not perceived yet"):
        agent.produce()
    with pytest.raises(tooluse.InputError, match=r"^m: expected a vector of 12 values, got 3"):
        agent.perceive([0, 0, 0], env.execute(p.motor))
    with pytest.raises(tooluse.InputError, match=r"^s: expected a vector of 25 values, got 2"):
        agent.perceive(p.motor, [0.0, 1.0])
    bad = p.motor.copy()
    bad[4] = np.nan
    with pytest.raises(tooluse.InputError, match=r"^m: value 5 'nan' is not finite"):
        agent.perceive(bad, env.execute(p.motor))
    s = env.execute(p.motor).sensory.copy()
    s[3] = np.inf
    with pytest.raises(tooluse.InputError, match=r"^s: value 4 'inf' is not finite"):
        agent.perceive(p.motor, s)
    agent.perceive(p.motor, env.execute(p.motor))  # still usable after the refusals
    assert agent.completed == 1


def test_a_run_into_a_folder_is_checked(tmp_path):
    with pytest.raises(tooluse.InputError, match="iterations: a run into a folder"):
        tooluse.Agent("H1", out=tmp_path / "x")
    with pytest.raises(tooluse.InputError, match=r"^iterations=0: must be positive"):
        tooluse.Agent("H1", iterations=0, out=tmp_path / "x")
    agent = tooluse.Agent("H1", seed=1, iterations=10, out=tmp_path / "run")
    p = agent.produce()
    other = tooluse.Environment("paper", "box2d").execute(p.motor).sensory
    with pytest.raises(tooluse.InputError, match=r"s is not what this agent's environment "
                                                 r"\(profile 'paper', analytic\) gives for m "
                                                 r"\(value \d+: .*a run folder's measures need "
                                                 r"the final state"):
        agent.perceive(p.motor, other)
    with pytest.raises(tooluse.InputError, match="does not pickle"):
        pickle.dumps(agent)
    with pytest.raises(tooluse.InputError, match="is not finished"):
        agent.run
    # A second agent on the same folder is refused: without resume, as not
    # empty; with it, by the folder's lock, which the first holds.
    with pytest.raises(tooluse.InputError, match="is not empty; pass resume=True"):
        tooluse.Agent("H1", seed=1, iterations=10, out=tmp_path / "run")
    with pytest.raises(tooluse.InputError, match="in use by another tooluse process"):
        tooluse.Agent("H1", seed=1, iterations=10, out=tmp_path / "run", resume=True)
    p = agent.produce() if False else p
    bad = tooluse.Environment().execute(p.motor).final.copy()
    for j, value, message in ((0, np.nan, r"^final: value 1 'nan' is not finite"),
                              (8, 7.0, r"^final: held is 7, not 0"),
                              (9, 1e20, r"^final: box is 1e\+20, not a box's id")):
        f = tooluse.Environment().execute(p.motor).final.copy()
        f[j] = value
        with pytest.raises(tooluse.InputError, match=message):
            agent.perceive(p.motor, tooluse.Environment().execute(p.motor).sensory, final=f)
    agent.perceive(p.motor, tooluse.Environment().execute(p.motor), final=bad)
    with pytest.raises(tooluse.InputError, match="no condition 'H7'|unknown condition 'H7'"):
        tooluse.Agent("H7")


def test_a_closed_agent_leaves_a_folder_that_resumes_to_the_same_files(tmp_path):
    env = tooluse.Environment()
    agent = tooluse.Agent("H1", seed=5, iterations=1000, out=tmp_path / "a",
                          checkpoint_every=300)
    drive(agent, env, 800)
    agent.close()
    with pytest.raises(tooluse.InputError, match="closed"):
        agent.produce()
    again = tooluse.Agent("H1", seed=5, iterations=1000, out=tmp_path / "a",
                          checkpoint_every=300, resume=True)
    assert again.completed == 100 + 600  # the last snapshot
    drive(again, env)
    tooluse.run("H1", 1000, seed=5, out=tmp_path / "b", checkpoint_every=300)
    assert files(tmp_path / "a") == files(tmp_path / "b")


def test_state_to_bytes_and_back_continues_the_same_learner():
    env = tooluse.Environment()
    a = tooluse.Agent("H1", seed=9)
    drive(a, env, 700)
    state = a.to_bytes()
    b = tooluse.Agent.from_bytes(state)
    c = pickle.loads(pickle.dumps(a))
    assert b.completed == c.completed == a.completed == 700
    for _ in range(400):
        pa, pb, pc = a.produce(), b.produce(), c.produce()
        assert np.array_equal(pa.motor, pb.motor) and np.array_equal(pa.motor, pc.motor)
        e = env.execute(pa.motor)
        for x in (a, b, c):
            x.perceive(pa.motor, e)
    assert a.interests == b.interests == c.interests
    assert a.to_bytes() == b.to_bytes()
    p = a.produce()
    with pytest.raises(tooluse.InputError, match="produce\\(\\) was called and perceive"):
        a.to_bytes()
    a.perceive(p.motor, env.execute(p.motor))
    with pytest.raises(tooluse.InputError, match="not an Agent's state"):
        tooluse.Agent.from_bytes(b"hello")
    for cut in (40, len(state) // 2, len(state) - 1):
        with pytest.raises(tooluse.InputError, match="truncated"):
            tooluse.Agent.from_bytes(state[:cut])
    rng = np.random.default_rng(0)
    for _ in range(50):  # any byte changed: refused by the checksum, before it is read
        damaged = bytearray(state)
        at = int(rng.integers(len(b"tooluse-agent-1\n"), len(state)))
        damaged[at] ^= 1 << int(rng.integers(8))
        with pytest.raises(tooluse.InputError, match="state: damaged or truncated"):
            tooluse.Agent.from_bytes(bytes(damaged))
    closed = tooluse.Agent("H1")
    closed.close()
    with pytest.raises(tooluse.InputError, match="the agent was closed"):
        closed.to_bytes()
    with pytest.raises(tooluse.InputError, match="the agent was closed"):
        pickle.dumps(closed)


def test_a_scene_that_draws_resumes_and_restores_along_the_agents_environment(tmp_path):
    # iros2016's distractors walk: the snapshots and the state hold the
    # stream of agent.environment(), which executes the movements.
    args = dict(seed=3, profile="iros2016", iterations=1200, checkpoint_every=500)
    agent = tooluse.Agent("M-NN-LP-AMB", out=tmp_path / "a", **args)
    env = agent.environment()
    drive(agent, env, 900)
    agent.close()
    again = tooluse.Agent("M-NN-LP-AMB", out=tmp_path / "a", resume=True, **args)
    drive(again, again.environment())
    tooluse.run("M-NN-LP-AMB", 1200, seed=3, profile="iros2016", checkpoint_every=500,
                out=tmp_path / "b")
    assert files(tmp_path / "a") == files(tmp_path / "b")
    # Without a folder: to_bytes() holds the environment's stream too.
    free = tooluse.Agent("M-NN-LP-AMB", seed=3, profile="iros2016")
    fenv = free.environment()
    drive(free, fenv, 300)
    copy = tooluse.Agent.from_bytes(free.to_bytes())
    cenv = copy.environment()
    for _ in range(200):
        pa, pc = free.produce(), copy.produce()
        assert np.array_equal(pa.motor, pc.motor)
        ea, ec = fenv.execute(pa.motor), cenv.execute(pc.motor)
        assert np.array_equal(ea.sensory, ec.sensory)
        free.perceive(pa.motor, ea)
        copy.perceive(pc.motor, ec)


def _continue(args):
    """In a worker: 50 more iterations of a pickled agent, in its own environment."""
    agent, seed = args
    env = tooluse.Environment()
    return [m.tolist() for m in drive(agent, env, 50)], seed


def test_agents_and_environments_go_to_a_multiprocessing_pool():
    env = tooluse.Environment()
    agents = []
    for seed in range(3):
        a = tooluse.Agent("H1", seed=seed)
        drive(a, env, 150)
        agents.append(a)
    local = [[m.tolist() for m in drive(pickle.loads(pickle.dumps(a)), env, 50)]
             for a in agents]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        remote = pool.map(_continue, [(a, s) for s, a in enumerate(agents)])
    assert [r[0] for r in remote] == local
    assert [r[1] for r in remote] == [0, 1, 2]
