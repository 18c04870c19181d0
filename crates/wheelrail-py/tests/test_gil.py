"""Long calls release the GIL: a Python thread makes progress while they run."""

from __future__ import annotations

import threading
import time

import numpy as np

import wheelrail


def _progress_during(call) -> tuple[float, float]:
    """(increments per second of a spinning thread during `call`, while idle)."""
    count = [0]
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            count[0] += 1

    th = threading.Thread(target=spin, daemon=True)
    th.start()
    try:
        c0, t0 = count[0], time.perf_counter()
        time.sleep(0.2)  # sleep releases the GIL: the thread's free rate
        c1, t1 = count[0], time.perf_counter()
        call()
        c2, t2 = count[0], time.perf_counter()
    finally:
        stop.set()
        th.join()
    return (c2 - c1) / (t2 - t1), (c1 - c0) / (t1 - t0)


def test_response_releases_the_gil():
    f = np.geomspace(20, 2500, 6000)
    t = time.perf_counter()
    during, idle = _progress_during(lambda: wheelrail.response("high-spin", freq_hz=f))
    elapsed = time.perf_counter() - t
    # With the GIL held the thread would run at most one switch interval (5 ms) of a
    # call of about half a second: ~1 % of its free rate.
    assert elapsed > 0.05
    assert during > 0.2 * idle, (during, idle)


def test_sweep_releases_the_gil():
    cases = wheelrail.sweep_cases({"contact.conformity": "20:100:40"}, freq_hz="20:2500:1000")
    during, idle = _progress_during(lambda: wheelrail.solve_cases(cases, threads=1))
    assert during > 0.2 * idle, (during, idle)
