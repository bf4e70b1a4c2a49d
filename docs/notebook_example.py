"""A short H1 trial from Python: exploration curves and a rendered snapshot.

A plain script whose `# %%` blocks are notebook cells: paste them into
Jupyter one by one (or open the file in an editor that runs such cells).
From a shell, headless:

    PYTHONPATH=build/python MPLBACKEND=Agg /usr/bin/python3 docs/notebook_example.py

When there is no display the figures are saved as PNG files into
$TOOLUSE_EXAMPLE_OUT (default out/notebook-example), beside the run folder.
docs/python.md describes the API; tests/python/test_notebook_example.py
runs this file so that it keeps working.
"""

# %% Imports and settings
import os
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import tooluse

OUT = Path(os.environ.get("TOOLUSE_EXAMPLE_OUT", "out/notebook-example"))
ITERATIONS = int(os.environ.get("TOOLUSE_EXAMPLE_ITERATIONS", "5000"))
# Interactive (a notebook or a display): show the figures; headless (Agg): save them.
SAVE = plt.get_backend().lower() == "agg"

# %% The environment: one movement in, a sensory vector out
env = tooluse.Environment(profile="paper", engine="analytic")
m = np.random.default_rng(0).uniform(-1, 1, env.motor_dims)
sensory, final = env.execute(m)
print(env)
print(dict(zip(env.final_names, final.round(3))))

# %% A short H1 trial (100 bootstrap iterations of motor babbling, then ITERATIONS)
# resume=True: running the cell again reads the finished run instead of failing.
run = tooluse.run("H1", ITERATIONS, seed=1, out=OUT / "h1-seed1", measure_every=250,
                  log_samples=True, resume=True)
print(f"{run.provenance['iterations_per_second']:.0f} iterations per second")
curves = run.exploration_curves()  # iteration x space: fraction of cells reached
print(curves.tail(3))

# %% Exploration curves (the draft's Fig. 3, for one trial)
fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
for space in curves.columns:
    ax.plot(curves.index, 100 * curves[space], label=space)
ax.set(xlabel="iterations (after the bootstrap)", ylabel="exploration (% of cells)",
       title="H1, seed 1: exploration of each sensory space")
ax.legend()
interests = run.interests.pivot(index="iteration", columns="module", values="interest")
interests.plot(ax=bx)
bx.set(xlabel="iterations", ylabel="interest", title="module interests (learning progress)")
fig.tight_layout()
if SAVE:
    OUT.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT / "exploration.png", dpi=100)

# %% A movement the learner found: the last one that put the sphere into a box
# sphere_positions lists every iteration that moved the sphere; samples.npy
# (log_samples=True) holds each iteration's motor and sensory vectors, which
# tooluse.load_samples names: phase, iteration, module, tool, m0..m11, the
# sensory columns (hand_x_12, ..., box_id, box_distance), ... (docs/run-outputs.md).
moves = run.sphere_positions
in_box = moves[moves["box"] > 0]
samples = tooluse.load_samples(run)
if len(moves):
    pick = (in_box if len(in_box) else moves).iloc[-1]
    row = samples[(samples["phase"] == (pick["phase"] == "main")) &
                  (samples["iteration"] == pick["iteration"])].iloc[0]
else:  # a very short trial may never have moved the sphere: show the last movement
    row = samples.iloc[-1]
chosen = row[env.motor_names].to_numpy()
logged = row[env.sensory_names].to_numpy()
# The simulator is deterministic: executing the movement again gives the logged outcome.
assert np.array_equal(env.execute(chosen).sensory, logged)
print(f"{len(moves)} movements moved the sphere, {len(in_box)} into a box; showing "
      f"iteration {int(row['iteration'])}: sphere at ({row['sphere_x']:.3f}, "
      f"{row['sphere_y']:.3f}), box {int(row['box_id'])}")

# %% A rendered snapshot of that movement (H x W x 3 uint8, as gymnasium's rgb_array)
image = env.render(chosen, snapshots=8, size=(640, 640))
fig2, cx = plt.subplots(figsize=(6.4, 6.4))
cx.imshow(image)
cx.set_axis_off()
fig2.tight_layout()
if SAVE:
    fig2.savefig(OUT / "snapshot.png", dpi=100)
    print("figures written to", OUT)
else:
    plt.show()
