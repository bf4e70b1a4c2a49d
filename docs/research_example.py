"""Research from Python: train an agent in your own loop, plug your own model
into a module, test what was learnt in a gymnasium-style goal loop, render a
frame.

A plain script whose `# %%` blocks are notebook cells: paste them into
Jupyter one by one (or open the file in an editor that runs such cells).
From a shell, headless:

    PYTHONPATH=build/python MPLBACKEND=Agg /usr/bin/python3 docs/research_example.py

Figures go to $TOOLUSE_EXAMPLE_OUT (default out/research-example) when there
is no display, beside the run folders. docs/python.md describes each call;
tests/python/test_research_example.py runs this file so that it keeps working.
"""

# %% Imports and settings
import os
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import tooluse
import tooluse.gym
from tooluse.learners import NearestNeighbourModel

OUT = Path(os.environ.get("TOOLUSE_EXAMPLE_OUT", "out/research-example"))
ITERATIONS = int(os.environ.get("TOOLUSE_EXAMPLE_ITERATIONS", "3000"))
SAVE = plt.get_backend().lower() == "agg"  # headless: save the figures
OUT.mkdir(parents=True, exist_ok=True)


def show(fig, name):
    if SAVE:
        fig.savefig(OUT / f"{name}.png", dpi=90)
        print("figure written to", OUT / f"{name}.png")
    else:
        plt.show()


# %% 1. Train an agent in your own loop (Explauto's produce / perceive)
# The agent of condition H1 writes its run folder as `tooluse run` would:
# driven with its own environment, the same files, byte for byte.
agent = tooluse.Agent("H1", seed=1, iterations=ITERATIONS, out=OUT / "h1-python",
                      measure_every=500, log_samples=True, resume=True)
env = agent.environment()
while not agent.finished:
    p = agent.produce()
    agent.perceive(p.motor, env.execute(p.motor))
run = agent.run
print(run.exploration_curves().iloc[-1])

# %% 2. Your own model for a module: a k-nearest-neighbour average
class KnnAverage:
    """mod2's inverse (hand -> stick 1): the mean hand position of the k
    stick-1 outcomes nearest the goal. It learns every pair mod2 learns."""

    def __init__(self, k=5):
        self.k, self.X, self.Y = k, [], []

    def update(self, x, y):
        self.X.append(x)
        self.Y.append(y)

    def infer(self, goal):
        d = np.linalg.norm(np.array(self.Y) - goal, axis=1)
        return np.mean(np.array(self.X)[np.argsort(d)[:self.k]], axis=0)


knn = tooluse.run("H1", ITERATIONS, seed=1, out=OUT / "h1-knn", measure_every=500,
                  models={"mod2": KnnAverage()}, resume=True)
print("plug-ins:", knn.config["plugins"])
curves = {"H1 (built-in models)": run, "H1, mod2 = KnnAverage": knn}
fig, ax = plt.subplots(figsize=(6, 3.5))
for label, r in curves.items():
    e = r.exploration
    stick = e[e.space == "stick1"]
    ax.plot(stick.iteration, stick.cells, label=label)
ax.set_xlabel("iteration")
ax.set_ylabel("stick 1 cells reached")
ax.legend()
fig.tight_layout()
show(fig, "stick1-exploration")

# %% 3. What was learnt, in a gymnasium-style goal loop
# Hand goals (the shipped test set): a nearest-neighbour model of the
# trained agent's own movements answers each desired goal.
samples = tooluse.load_samples(run)
motor = samples[[f"m{j}" for j in range(env.motor_dims)]].to_numpy()
goal_env = tooluse.gym.GoalMovementEnv("paper", goals="hand", distance_threshold=0.05)
columns = goal_env.goal_set.columns
achieved = samples[[env.sensory_names[c] for c in columns]].to_numpy()
policy = NearestNeighbourModel(np.tile([-1.0, 1.0], (env.motor_dims, 1)),
                               goal_env.goal_set.bounds)
for m, y in zip(motor, achieved):
    policy.update(m, y)
distances = []
obs, info = goal_env.reset(seed=0)
for episode in range(50):
    action = policy.inverse(obs["desired_goal"])
    obs, reward, terminated, truncated, info = goal_env.step(action)
    distances.append(info["distance"])
    obs, info = goal_env.reset()
print(f"hand goals: median distance {np.median(distances):.3f}, "
      f"{np.mean(np.array(distances) < 0.05):.0%} within 0.05")

# %% 4. Render a frame: the agent's movement that carried stick 1 farthest
frame_env = tooluse.gym.MovementEnv("paper", render_mode="rgb_array", render_size=(480, 480))
rest = frame_env.reset(seed=0)[0]  # the sensory vector at rest
end = [env.sensory_names.index(c) for c in ("stick1_x_37", "stick1_y_37")]
moved = np.linalg.norm(samples[["stick1_x_37", "stick1_y_37"]].to_numpy() - rest[end], axis=1)
best = int(np.argmax(moved))
print(f"sample row {best} (the bootstrap's included): stick 1's end moved {moved[best]:.2f}")
frame_env.reset(seed=0)
frame_env.step(motor[best])
image = frame_env.render()
fig, ax = plt.subplots(figsize=(5, 5))
ax.imshow(image)
ax.set_axis_off()
show(fig, "frame")
frame_env.close()
goal_env.close()
