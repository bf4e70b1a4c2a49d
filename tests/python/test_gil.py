"""execute_batch releases the GIL: another Python thread keeps running while
a long batch executes (python/environment_binding.cc)."""

from __future__ import annotations

import threading
import time

import numpy as np

import tooluse


def longest_pause_of_a_python_thread_during(work) -> tuple[float, float, int]:
    """Runs work() in a thread while this thread ticks; returns (duration of
    work, longest gap between two ticks while it ran, ticks)."""
    started = threading.Event()
    span = {}

    def worker():
        started.set()
        span["t0"] = time.perf_counter()
        work()
        span["t1"] = time.perf_counter()

    thread = threading.Thread(target=worker)
    thread.start()
    started.wait()
    ticks = []
    while thread.is_alive():
        ticks.append(time.perf_counter())
    thread.join()
    inside = [t for t in ticks if span["t0"] <= t <= span["t1"]]
    edges = [span["t0"]] + inside + [span["t1"]]
    gap = max(b - a for a, b in zip(edges, edges[1:]))
    return span["t1"] - span["t0"], gap, len(inside)


def test_other_threads_run_during_a_batch():
    env = tooluse.Environment()
    M = np.random.default_rng(1).uniform(-1, 1, size=(1000, 12))
    t0 = time.perf_counter()
    env.execute_batch(M)
    per_movement = (time.perf_counter() - t0) / len(M)
    # About a second of work (at least 20 000 movements), whatever the machine's speed.
    n = max(20000, int(1.0 / per_movement))
    M = np.random.default_rng(2).uniform(-1, 1, size=(n, 12))
    duration, gap, ticks = longest_pause_of_a_python_thread_during(lambda: env.execute_batch(M))
    # Holding the GIL would stop this thread for the whole batch (the gap
    # would be the duration); released, it only waits for the OS scheduler.
    assert ticks > 1000, (duration, gap, ticks)
    assert gap < 0.5 * duration, (duration, gap, ticks)


def test_one_environment_shared_by_threads_stays_consistent():
    env = tooluse.Environment()
    M = np.random.default_rng(3).uniform(-1, 1, size=(5000, 12))
    expected, _ = env.execute_batch(M)
    results = [None] * 4

    def work(k):
        results[k] = env.execute_batch(M).sensory

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, expected)
