"""The GIL is released while slasim computes: a Python thread keeps running meanwhile."""
import threading
import time

import slasim
from conftest import BASELINE, SOURCE


class Counter(threading.Thread):
    def __init__(self):
        super().__init__(daemon=True)
        self.count = 0
        self.stop = False

    def run(self):
        while not self.stop:
            self.count += 1


def counted(call):
    c = Counter()
    c.start()
    time.sleep(0.05)  # the counter is running
    before = c.count
    t0 = time.perf_counter()
    result = call()
    seconds = time.perf_counter() - t0
    during = c.count - before
    c.stop = True
    c.join()
    return result, during, seconds


def test_a_thread_counts_during_a_long_optimize():
    # The seed's targets with a global budget of 30000 evaluations: about a second.
    targets = SOURCE / "targets" / "fsae_improved.json"
    _, during_idle, idle = counted(lambda: time.sleep(0.2))
    result, during, seconds = counted(lambda: slasim.optimize(BASELINE, targets, max_evals=30000))
    assert result["all_met"]
    # Held, the GIL would let the counter run at most once per switch interval (5 ms) at the
    # call's start; released, it counts at a fair fraction of its idle rate throughout.
    rate_idle, rate = during_idle / idle, during / seconds
    print(f"optimize {seconds:.2f} s: the thread counted {during} ({rate:.3g}/s; {rate_idle:.3g}/s idle)")
    assert seconds > 0.2 and rate > 0.05 * rate_idle


def test_a_thread_counts_during_analyze_many():
    designs = [BASELINE] * 2000
    _, during_idle, idle = counted(lambda: time.sleep(0.2))
    _, during, seconds = counted(lambda: slasim.analyze_many(designs, threads=1))
    print(f"analyze_many {seconds:.2f} s: the thread counted {during} ({during / seconds:.3g}/s; {during_idle / idle:.3g}/s idle)")
    assert during > 0


def test_ctrl_c_stops_a_long_optimize():
    import _thread

    import pytest

    targets = SOURCE / "targets" / "fsae_improved.json"
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        slasim.optimize(BASELINE, targets, max_evals=3_000_000)  # about a minute if not stopped
    timer.join()
    assert time.perf_counter() - t0 < 5.0
