"""What a step of the tooluse.gym environments costs, per step and per episode.

For each environment (MovementEnv, GoalMovementEnv: one movement a step and an
episode; StepEnv: one movement step a step, `steps` steps an episode), scene
and engine: seeded episodes of actions drawn by the action space, timed with
time.perf_counter (wall time: the machine may be shared, so the median of
the repetitions is reported) around reset and step, nothing drawn. Also the
costs the steps are made of: Environment.execute and command_trajectory.
Figures: docs/benchmarks.md, "Python gym environments".

    PYTHONPATH=build/python /usr/bin/python3 bench/python_gym_bench.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import tooluse
import tooluse.gym as tgym

SETTINGS = [  # profile, engine, contact
    ("paper", "analytic", None),
    ("paper", "box2d", "kinematic"),
    ("paper", "box2d", "physical"),
    ("iros2016", "analytic", None),
    ("iros2016", "box2d", "kinematic"),
]


def time_env(env, steps: int) -> tuple[float, float]:
    """(seconds per step, seconds per episode) over about `steps` steps."""
    env.reset(seed=0)
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(steps)]
    done_steps = episodes = 0
    start = time.perf_counter()
    env.reset(seed=0)
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        done_steps += 1
        if terminated or truncated:
            episodes += 1
            env.reset()
    elapsed = time.perf_counter() - start
    return elapsed / done_steps, elapsed / max(episodes, 1)


def time_calls(f, args, n: int) -> float:
    start = time.perf_counter()
    for k in range(n):
        f(args[k % len(args)])
    return (time.perf_counter() - start) / n


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print("| environment | scene | engine | per step | per episode |")
    print("|---|---|---|---|---|")
    for profile, engine, contact in SETTINGS:
        e = tooluse.Environment(profile, engine, contact)
        fast = engine == "analytic"
        M = list(np.random.default_rng(0).uniform(-1, 1, (200, e.motor_dims)))
        C = [e.commands(m) for m in M[:20]]
        n = 2000 if fast else 300
        execute = statistics.median(time_calls(e.execute, M, n) for _ in range(args.repeat))
        trajectory = statistics.median(time_calls(e.command_trajectory, C, n)
                                       for _ in range(args.repeat))
        label = f"{engine}" + (f", {contact}" if contact else "")
        print(f"| (Environment.execute) | {profile} | {label} | {execute * 1e6:.1f} us | |")
        print(f"| (Environment.command_trajectory) | {profile} | {label} | "
              f"{trajectory * 1e6:.1f} us | |")
        for cls in (tgym.MovementEnv, tgym.GoalMovementEnv, tgym.StepEnv):
            if cls is tgym.GoalMovementEnv and profile == "iros2016":
                env = cls(profile, engine, contact, goals=e.test_goal_set(
                    f"{tooluse.assets_dir()}/test-goals/iros2016/magnetic1.toml").file)
            else:
                env = cls(profile, engine, contact)
            steps = (n if cls is not tgym.StepEnv else 6 * e.steps if fast else 4 * e.steps)
            runs = [time_env(env, steps) for _ in range(args.repeat)]
            per_step = statistics.median(r[0] for r in runs)
            per_episode = statistics.median(r[1] for r in runs)
            print(f"| {cls.__name__} | {profile} | {label} | {per_step * 1e6:.1f} us | "
                  f"{per_episode * 1e3:.3f} ms |")


if __name__ == "__main__":
    main()
