"""The GIL is released while Rust computes: another Python thread keeps
running during a long `Model.map` call."""

import threading
import time

import numpy as np

import beatlab


def test_a_python_thread_runs_during_a_map():
    m = beatlab.Model.preset("paper")
    xs = np.linspace(100.0, 8000.0, 4000)
    span = {}

    def work():
        span["start"] = time.perf_counter()
        m.map("c1", xs, "c2", xs)
        span["stop"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    duration = span["stop"] - span["start"]
    inside = [x for x in ticks if span["start"] <= x <= span["stop"]]
    # Held, the GIL would stop this loop for the whole call (one gap of
    # `duration`); released, the loop ticks all along.
    assert duration > 0.02, duration
    edges = [span["start"], *inside, span["stop"]]
    longest = max(b - a for a, b in zip(edges, edges[1:]))
    assert longest < 0.5 * duration, (longest, duration, len(inside))
