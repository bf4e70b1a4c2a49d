"""What driving a learner from Python costs: tooluse.Agent's produce/perceive
loop against the C++ loop of tooluse.run, and a call into a Python plug-in.

1. H1, N iterations, analytic: tooluse.run (the C++ loop), an Agent into a
   folder driven by a Python loop (the same files), and a folder-less Agent.
2. Plug-ins: mod2's and mod5's models, then their interests, as Python
   objects that wrap the library's own parts (tooluse.learners): the same
   dynamics and tables as the run without (checked here), so the time
   difference over the calls counted is the cost of a call.
Wall time (time.perf_counter), the best of --repeat runs (the machine may
be shared). Figures: docs/benchmarks.md, "Python agents and plug-ins".

    PYTHONPATH=build/python /usr/bin/python3 bench/python_agent_bench.py [--iterations 20000]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

import tooluse
from tooluse.learners import NearestNeighbourModel, ProgressInterest

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--iterations", type=int, default=20000)
parser.add_argument("--repeat", type=int, default=3)
args = parser.parse_args()
N = args.iterations
work = Path(tempfile.mkdtemp(prefix="tooluse-agent-bench-"))
env = tooluse.Environment()
calls = {"n": 0}


def bounds(space):
    offset, size = env.spaces[space]
    return env.sensory_bounds[offset:offset + size]


class Model:
    def __init__(self, output):
        self.m = NearestNeighbourModel(bounds("hand"), bounds(output))

    def update(self, x, y):
        calls["n"] += 1
        self.m.update(x, y)

    def infer(self, goal):
        calls["n"] += 1
        return self.m.inverse(goal)


class Interest:
    def __init__(self, output):
        self.i = ProgressInterest(bounds(output))

    def update(self, goal, reached):
        calls["n"] += 1
        self.i.update(goal, reached)

    def interest(self):
        calls["n"] += 1
        return self.i.interest


def timed(name, f):
    best, n = float("inf"), 0
    for k in range(args.repeat):
        out = work / f"{name}-{k}"
        calls["n"] = 0
        t = time.perf_counter()
        f(out)
        best = min(best, time.perf_counter() - t)
        n = calls["n"]
    return best, n


def cpp(out, **plugins):
    tooluse.run("H1", N, seed=1, out=out, checkpoint_every=0, neighbour_ties="oldest",
                **{k: v() for k, v in plugins.items()})


def python_loop(out):
    agent = tooluse.Agent("H1", seed=1, iterations=N, out=out, checkpoint_every=0,
                          neighbour_ties="oldest")
    e = agent.environment()
    while not agent.finished:
        p = agent.produce()
        agent.perceive(p.motor, e.execute(p.motor))


def python_loop_no_folder(out):
    agent = tooluse.Agent("H1", seed=1, neighbour_ties="oldest")
    e = tooluse.Environment()
    for _ in range(N + 100):
        p = agent.produce()
        agent.perceive(p.motor, e.execute(p.motor))


def tables(out):
    return {p.name: p.read_bytes() for p in out.iterdir() if p.suffix == ".csv"}


c, _ = timed("cpp", cpp)
py, _ = timed("py", python_loop)
assert tables(work / "py-0") == tables(work / "cpp-0")
free, _ = timed("free", python_loop_no_folder)
per = N + 100
print(f"H1, {N} iterations (+100 bootstrap), analytic, best of {args.repeat}:")
print(f"  C++ loop (tooluse.run)        {c:.3f} s  {c / per * 1e6:.1f} us/iteration")
print(f"  Python loop, into a folder    {py:.3f} s  {py / per * 1e6:.1f} us/iteration")
print(f"  Python loop, no folder        {free:.3f} s  {free / per * 1e6:.1f} us/iteration")
m, nm = timed("models", lambda out: cpp(out, models=lambda: {"mod2": Model("stick1"),
                                                             "mod5": Model("stick2")}))
i, ni = timed("interests", lambda out: cpp(out, interests=lambda: {
    "mod2": Interest("stick1"), "mod5": Interest("stick2")}))
assert tables(work / "models-0") == tables(work / "cpp-0") == tables(work / "interests-0")
print(f"  mod2, mod5 models as plug-ins {m:.3f} s  {nm} calls: {(m - c) / nm * 1e6:.2f} us a call")
print(f"  their interests as plug-ins   {i:.3f} s  {ni} calls: {(i - c) / ni * 1e6:.2f} us a call")
shutil.rmtree(work)
