# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs release the GIL: two chain runs in threads while the main thread
keeps ticking (a loop with 1 ms sleeps). If a run held the GIL, the main
thread could not execute a line for as long as a run lasts; the largest gap
between its ticks shows whether it could. The wall times are printed, not
asserted (the machine is shared)."""
import threading
import time

import looping_pendulum as lp

SETS = {"multibody.segments": 100, "run.t_end": 0.3}


def test_two_runs_overlap_with_python():
    t0 = time.perf_counter()
    single = lp.run("multibody", set=SETS)
    one_run = time.perf_counter() - t0
    assert one_run > 0.2, "runs too short to tell (%.3f s)" % one_run

    spans, results = [], []

    def work():
        s = time.perf_counter()
        results.append(lp.run("multibody", set=SETS))
        spans.append((s, time.perf_counter()))

    threads = [threading.Thread(target=work) for _ in range(2)]
    start = time.perf_counter()
    last, max_gap, passes = start, 0.0, 0
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        now = time.perf_counter()
        max_gap = max(max_gap, now - last)
        last = now
        passes += 1
        time.sleep(0.001)
    wall = time.perf_counter() - start
    max_gap = max(max_gap, time.perf_counter() - last)
    for t in threads:
        t.join()
    print("one run %.3f s; two in threads %.3f s wall (%.2fx one run); main thread %d ticks, "
          "largest gap %.3f s" % (one_run, wall, wall / one_run, passes, max_gap))
    assert len(results) == 2
    for r in results:  # threads do not disturb each other's numbers
        assert (r.data == single.data).all()
    (a0, a1), (b0, b1) = spans
    assert max(a0, b0) < min(a1, b1), "the two runs did not overlap"
    assert passes > 20, "the main thread ticked %d times in %.3f s" % (passes, wall)
    # Against the threaded runs' own spans, not the lone run's: on a loaded
    # machine both stretch alike, while a run holding the GIL would stall the
    # main thread for the whole of its span.
    shortest = min(a1 - a0, b1 - b0)
    assert max_gap < 0.5 * shortest, (
        "the main thread stalled %.3f s of a %.3f s run: a run held the GIL" % (max_gap, shortest))
