"""Per-movement cost of tooluse.Environment.execute_batch against `tooluse execute`.

Both execute the same seeded uniform motor vectors in [-1, 1]^12 with the
same library code; the CLI also parses its CSV input and prints 25 numbers
with 17 digits a movement, the module reads and writes arrays. CPU time of
the process (the module, `time.process_time`) or of the child (the CLI,
`resource.getrusage(RUSAGE_CHILDREN)`), median of the repetitions, per
movement. Figures: docs/benchmarks.md, "Python module".

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch_bench.py build/bin/tooluse
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import tooluse

SETTINGS = [  # engine, contact, movements
    ("analytic", None, 100_000),
    ("box2d", "kinematic", 3_000),
    ("box2d", "physical", 3_000),
]


def cli_cpu(binary: str, csv: Path, engine: str, contact: str | None) -> float:
    args = [binary, "execute", "--profile", "paper", "--engine", engine, "--input", str(csv)]
    if contact:
        args += ["--contact", contact]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(args, stdout=subprocess.DEVNULL, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def module_cpu(env: tooluse.Environment, M: np.ndarray) -> tuple[float, float]:
    c0, w0 = time.process_time(), time.perf_counter()
    env.execute_batch(M)
    return time.process_time() - c0, time.perf_counter() - w0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tooluse", help="the tooluse binary of the same build")
    parser.add_argument("--repetitions", type=int, default=5)
    o = parser.parse_args()
    print("| engine | movements | module CPU us | module wall us | CLI CPU us | module / CLI |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for engine, contact, n in SETTINGS:
            M = np.random.default_rng(2).uniform(-1, 1, size=(n, 12))
            csv = Path(tmp) / f"{n}.csv"
            csv.write_text("".join(",".join(f"{v:.17g}" for v in r) + "\n" for r in M))
            env = tooluse.Environment("paper", engine, contact)
            env.execute_batch(M[:100])  # warm up
            module, wall, cli = [], [], []
            for _ in range(o.repetitions):
                c, w = module_cpu(env, M)
                module.append(c / n * 1e6)
                wall.append(w / n * 1e6)
                cli.append(cli_cpu(o.tooluse, csv, engine, contact) / n * 1e6)
            m, w, c = statistics.median(module), statistics.median(wall), statistics.median(cli)
            name = engine + (f" ({contact})" if contact else "")
            print(f"| {name} | {n} | {m:.2f} | {w:.2f} | {c:.2f} | {m / c:.2f} |")


if __name__ == "__main__":
    main()
