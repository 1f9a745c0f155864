"""The Python module's figures for the README (Python, speed): the per-call cost of
slasim.analyze over the C++ analysis, and a 10,000-design batch.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench.py [DESIGNS] [REPEATS]

Prints medians of REPEATS rounds (default 5); the machine's load average with them, since the
figures depend on it.
"""
import os
import pathlib
import resource
import statistics
import sys
import time
import warnings

import numpy as np

import slasim
from slasim import _slasim

ROOT = pathlib.Path(__file__).resolve().parents[2]
BASELINE = ROOT / "examples" / "fsae_baseline.json"


def median_time(call, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        call()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def doe(n):
    """n designs: the baseline with three ball joints moved at random within ±0.2 in."""
    base = slasim.load_design(BASELINE)
    rng = np.random.default_rng(1)
    out = []
    for _ in range(n):
        d = base
        for p in ("upper_outer", "lower_outer", "tie_rod_outer"):
            d = d.with_point(p, base.point(p) + rng.uniform(-0.2, 0.2, 3))
        out.append(d)
    return out


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    print(f"load average {os.getloadavg()[0]:.1f}, {os.cpu_count()} cores")
    design = slasim.load_design(BASELINE)
    for _ in range(200):
        slasim.analyze(design)
    # Rounds of 1000 calls timed one by one in Python, each round followed by 1000 analyses timed
    # in C++ (api::analyze alone, then io's columns and the Python objects made from them).
    calls = 1000
    totals, parts = [], []
    for _ in range(repeats):
        ts = []
        for _ in range(calls):
            t0 = time.perf_counter()
            slasim.analyze(design)
            ts.append(time.perf_counter() - t0)
        totals.append(statistics.median(ts))
        parts.append(_slasim._profile_analyze(design, calls))
    per_call = statistics.median(totals)
    part = {k: statistics.median(p[k] for p in parts) for k in parts[0]}
    overheads = [t - p["analysis"] for t, p in zip(totals, parts)]
    print(f"slasim.analyze(baseline): median {per_call * 1e6:.1f} us per call ({calls} calls x {repeats} rounds)")
    print("  in C++ (medians): " + ", ".join(f"{k} {v * 1e6:.1f} us" for k, v in part.items() if k != "json_text"))
    print(f"  overhead over the C++ analysis: median {statistics.median(overheads) * 1e6:.1f} us"
          f" (rounds {min(overheads) * 1e6:.1f} to {max(overheads) * 1e6:.1f} us;"
          f" api::analysisJson, the text --json writes, takes {part['json_text'] * 1e6:.0f} us)")
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        designs = doe(n)
    made = time.perf_counter() - t0
    print(f"{n} designs made with with_point (3 points each): {made:.2f} s")
    for points in (True, False):
        for threads in (1, 2):
            c0 = cpu()
            t = median_time(lambda: slasim.analyze_many(designs, threads=threads, points=points), max(1, repeats // 2))
            c = (cpu() - c0) / max(1, repeats // 2)
            print(f"analyze_many({n} designs, threads={threads}, points={points}): {t:.2f} s"
                  f" ({t / n * 1e6:.0f} us per design; {c:.2f} s of CPU)")
    t = median_time(lambda: [slasim.analyze(d) for d in designs], 1)
    print(f"a loop of analyze() over the {n}: {t:.2f} s")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak memory {peak:.0f} MB (the {n} results of one batch are alive at once)")


if __name__ == "__main__":
    main()
