"""slasim.sensitivity and slasim.tolerance give the numbers of the commands' --json."""
import numpy as np
import pytest

import slasim
from conftest import BASELINE, SOURCE, cli_error, cli_json, compare

OPTIMIZED = SOURCE / "examples" / "fsae_optimized.json"


def plain(doc):
    doc = dict(doc)
    for k in ("jacobian", "values"):
        if k in doc:
            doc[k] = [[None if np.isnan(v) else v for v in row] for row in doc[k].tolist()] if k == "jacobian" else \
                [None if np.isnan(v) else v for v in doc[k].tolist()]
    return doc


@pytest.mark.parametrize("example", ["fsae_baseline", "fsae_pushrod", "rear_inboard_drive"])
def test_sensitivity_equals_the_command_line(example):
    path = SOURCE / "examples" / f"{example}.json"
    want = cli_json("sensitivity", path)
    got = slasim.sensitivity(path)
    assert got["jacobian"].shape == (len(want["statistics"]), len(want["coordinates"]))
    assert compare(plain(got), want, tol=1e-12) == []


def test_sensitivity_of_chosen_statistics():
    metrics = ["camber.gain", "roll.camber_ground_left.gain"]
    want = cli_json("sensitivity", BASELINE, "--metrics", ",".join(metrics))
    for given in (metrics, ",".join(metrics)):
        assert compare(plain(slasim.sensitivity(BASELINE, metrics=given)), want, tol=1e-12) == []
    with pytest.raises(slasim.InputError) as e:
        slasim.sensitivity(BASELINE, metrics=["camber.gian"])
    assert e.value.file == "metrics"


@pytest.mark.parametrize("distribution", ["uniform", "normal"])
def test_tolerance_equals_the_command_line(distribution):
    args = ["--tolerance", "0.01", "--samples", "2000", "--seed", "5", "--distribution", distribution]
    want = cli_json("tolerance", OPTIMIZED, *args)
    # The same seed gives the same samples whatever the thread count.
    for threads in (1, 2):
        got = slasim.tolerance(OPTIMIZED, 0.01, samples=2000, seed=5, distribution=distribution, threads=threads)
        assert compare(got, want, tol=1e-12) == []


def test_tolerance_per_point_file(tmp_path):
    per_point = tmp_path / "per_point.json"
    per_point.write_text('{"upper_outer": 0.005, "tie_rod_inner": [0.001, 0.001, 0.003]}')
    want = cli_json("tolerance", BASELINE, "--tolerance", "0.01", "--samples", "500", "--per-point", per_point)
    assert compare(slasim.tolerance(BASELINE, 0.01, samples=500, per_point=per_point), want, tol=1e-12) == []


def test_bad_tolerances_are_named(tmp_path):
    with pytest.raises(slasim.InputError) as e:
        slasim.tolerance(BASELINE, 100.0)
    assert e.value.file == "tolerance" and "larger than the wheel" in e.value.problem
    with pytest.raises(slasim.InputError):
        slasim.tolerance(BASELINE, -1.0)
    with pytest.raises(slasim.InputError):
        slasim.tolerance(BASELINE, 0.01, distribution="cauchy")
    per_point = tmp_path / "per_point.json"
    per_point.write_text('{"upper_outr": 0.005}')
    line = cli_error("tolerance", BASELINE, "--tolerance", "0.01", "--per-point", per_point)
    with pytest.raises(slasim.InputError) as e:
        slasim.tolerance(BASELINE, 0.01, per_point=per_point)
    assert str(e.value) == line and e.value.field == "upper_outr"
