"""The GIL is released while Rust computes: another Python thread runs
during a long `Model.map` call. No clock is read, so the verdict cannot
depend on the machine's speed or load.

How it is decided: the switch interval is set to 10⁶ s, so that the
interpreter never takes the GIL from a thread that holds it; a second
thread waits for the call to start, counts to STEPS and then sends SIGINT
to this process. Holding the GIL, the call would keep that thread from
running until it returned: no step would be counted during it, and it would
finish instead of stopping with KeyboardInterrupt (it takes about a minute:
the SIGINT can only end it early if the thread ran). So KeyboardInterrupt
with all STEPS counted proves the thread ran Python code while the call
was computing — it had been waiting for the GIL since before the call.
"""

import os
import signal
import sys
import threading
import time

import numpy as np
import pytest

import beatlab

STEPS = 100


def steps_during(call):
    """(steps, interrupted): what a second thread counted while `call()`
    ran in this thread, and whether its SIGINT stopped the call."""
    count = 0
    calling = threading.Event()
    done = False

    def count_then_interrupt():
        nonlocal count
        calling.wait()
        for _ in range(STEPS):
            count += 1
            time.sleep(0)  # hands the GIL to the call's signal polls
        if not done:
            os.kill(os.getpid(), signal.SIGINT)

    worker = threading.Thread(target=count_then_interrupt)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e6)
    try:
        worker.start()
        interrupted = False
        calling.set()  # the worker wakes, and waits for the GIL
        try:
            call()
        except KeyboardInterrupt:
            interrupted = True
        finally:
            done = True  # still holding the GIL: no SIGINT after this
            seen = count
    finally:
        sys.setswitchinterval(interval)
        worker.join()
    return seen, interrupted


def test_a_python_thread_runs_during_a_map(models):
    damped = beatlab.Model.load(models / "paper-damped.toml")
    xs = np.linspace(1000.0, 3000.0, 2000)
    # 2000² damped cells: about a minute on two cores if not stopped.
    seen, interrupted = steps_during(
        lambda: damped.map("c1", xs, "c2", xs, quantity="zeta1"))
    assert interrupted, "the map finished: the other thread never ran during it"
    assert seen == STEPS
    # The interruption is withdrawn: the next call computes.
    z = damped.map("c1", [2000.0, 2500.0], "c2", [4000.0, 4500.0], quantity="zeta1")
    np.testing.assert_allclose(z[0, 0], 0.02, rtol=1e-6)
