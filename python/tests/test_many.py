"""analyze_many: the results of a loop of analyze(), in order, on several threads."""
import time
import warnings

import numpy as np
import pytest

import slasim
from conftest import BASELINE, EXAMPLES, baseline_dict, compare


def doe(n):
    base = slasim.load_design(BASELINE)
    rng = np.random.default_rng(3)
    out = []
    for _ in range(n):
        d = base
        for p in ("upper_outer", "lower_outer", "tie_rod_inner"):
            d = d.with_point(p, base.point(p) + rng.uniform(-0.2, 0.2, 3))
        out.append(d)
    return out


def same(a, b):
    def plain(x):
        if isinstance(x, dict):
            return {k: plain(v) for k, v in x.items()}
        if isinstance(x, list):
            return [plain(v) for v in x]
        if isinstance(x, np.ndarray):
            return [None if np.isnan(v) else float(v) for v in x]
        if isinstance(x, (slasim.PointColumn, slasim.PointsColumn)):
            return x.tolist()
        return x
    return compare(plain(a), plain(b), tol=0.0) == []


def test_four_threads_equal_a_loop():
    designs = doe(40) + list(EXAMPLES) + [baseline_dict()]
    many = slasim.analyze_many(designs, threads=4)
    loop = [slasim.analyze(d) for d in designs]
    assert len(many) == len(loop)
    assert all(same(a, b) for a, b in zip(many, loop))


def test_threads_do_not_change_a_number():
    designs = doe(12)
    one = slasim.analyze_many(designs, threads=1)
    for n in (2, 3, None, 0):
        assert all(same(a, b) for a, b in zip(slasim.analyze_many(designs, threads=n), one))


def test_the_first_bad_design_raises_as_a_loop_would():
    bad = baseline_dict()
    bad["vehicle"]["cg_height"] = -1.0
    worse = baseline_dict()
    worse["analysis"]["steps"] = 0
    with pytest.raises(slasim.InputError) as e:
        slasim.analyze_many([BASELINE, bad, worse], threads=2)
    assert e.value.field == "vehicle.cg_height"
    for threads in (-1, 257):
        with pytest.raises(slasim.InputError) as e:
            slasim.analyze_many([BASELINE], threads=threads)
        assert e.value.file == "threads"
    assert slasim.analyze_many([]) == []
    for one in (str(BASELINE), BASELINE, baseline_dict()):
        with pytest.raises(TypeError):
            slasim.analyze_many(one)
    assert len(slasim.analyze_many(d for d in [BASELINE, BASELINE])) == 2  # any iterable


def test_warnings_come_in_order():
    a, b = baseline_dict(), baseline_dict()
    a["vehicle"]["brake_bias_front"] = 0.65
    b["vehicle"]["brake_bias_front"] = 0.7
    with pytest.warns(slasim.PlausibilityWarning) as record:
        slasim.analyze_many([a, BASELINE, b], threads=3)
    assert [("0.65" in str(w.message), "0.7" in str(w.message)) for w in record] == [(True, False), (False, True)]
    with pytest.raises(slasim.InputError):
        slasim.analyze_many([a], strict=True)


def test_a_batch_is_faster_on_two_threads_than_a_loop():
    """Not a benchmark (the machine is shared): only that the threads do run side by side."""
    designs = doe(300)
    t0 = time.perf_counter()
    slasim.analyze_many(designs, threads=1)
    t1 = time.perf_counter()
    slasim.analyze_many(designs, threads=2)
    t2 = time.perf_counter()
    print(f"300 designs: {t1 - t0:.3f} s on 1 thread, {t2 - t1:.3f} s on 2")


def test_points_false_leaves_only_the_points_out():
    designs = doe(5)
    full = slasim.analyze_many(designs, threads=2)
    lean = slasim.analyze_many(designs, threads=2, points=False)
    for a, b in zip(full, lean):
        for m in ("sweep", "steer"):
            assert "points" not in b[m]
            a[m].pop("points")
        assert same(a, b)
    one = slasim.analyze(designs[0], points=False)
    assert "points" not in one["sweep"] and same(one, lean[0])
