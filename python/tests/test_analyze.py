"""slasim.analyze gives the numbers of `slasim analyze --json`, for every shipped example."""
import json
import os

import numpy as np
import pytest

import slasim
from conftest import BASELINE, EXAMPLES, cli_json, compare_analysis


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_every_number_equals_the_command_line(example):
    want = cli_json("analyze", example)
    got = slasim.analyze(example)
    assert compare_analysis(got, want, tol=1e-12) == []


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_a_dict_a_path_and_a_loaded_design_agree(example):
    by_path = slasim.analyze(str(example))
    by_dict = slasim.analyze(json.loads(example.read_text()))
    by_design = slasim.analyze(slasim.load_design(example))
    want = cli_json("analyze", example)
    for got in (by_dict, by_design):
        assert compare_analysis(got, want, tol=0.0) == []
    assert compare_analysis(by_path, want, tol=0.0) == []


def test_the_baseline_curves_are_arrays_over_the_positions():
    r = slasim.analyze(BASELINE)
    sweep = r["sweep"]
    assert sweep["travel"].shape == (51,)
    assert sweep["travel"][0] == pytest.approx(-2.0) and sweep["travel"][-1] == pytest.approx(2.0)
    # The README's figures for the baseline.
    assert r["static"]["caster"] == pytest.approx(5.336, abs=5e-4)
    assert r["summary"]["camber_gain"] == pytest.approx(-1.221, abs=5e-4)
    assert r["static"]["kinematic_roll_center_height"] == pytest.approx(2.563, abs=5e-4)
    assert r["summary"]["roll_camber"] == pytest.approx(-0.467, abs=5e-4)
    # Camber at ride height is the static camber; null in the JSON is NaN in a column.
    mid = int(np.argmin(np.abs(sweep["travel"])))
    assert sweep["camber"][mid] == pytest.approx(r["static"]["camber"], abs=1e-12)
    assert np.isnan(sweep["anti_lift"]).all()
    assert r["steer"]["rack"].shape == (41,) and r["roll"]["roll_angle"].shape == (21,)
    assert len(r["sweep"]["points"]) == 51 and isinstance(r["sweep"]["points"][0], dict)
    assert len(r["sweep"]["fvic"][0]) == 3
    assert isinstance(r["cornering_roll_center"], list)


def test_the_curves_outlive_their_result_and_each_is_its_own():
    """A motion's arrays are views of its columns, which their base keeps alive: a curve kept after
    its result is gone reads the same numbers, and a write to one changes no other curve."""
    import gc
    want = slasim.analyze(BASELINE)
    r = slasim.analyze(BASELINE)
    camber, points, fvic = r["sweep"]["camber"], r["sweep"]["points"], r["sweep"]["fvic"]
    del r
    gc.collect()
    for _ in range(20):  # new results would take the columns' memory, were it freed
        slasim.analyze(BASELINE)
    assert np.array_equal(camber, want["sweep"]["camber"])
    assert np.array_equal(points.array, want["sweep"]["points"].array)
    assert fvic.tolist() == want["sweep"]["fvic"].tolist()
    assert camber.dtype == np.float64 and camber.flags.c_contiguous and camber.flags.writeable
    r = slasim.analyze(BASELINE)
    r["sweep"]["camber"][:] = 0.0
    assert np.array_equal(r["sweep"]["toe"], want["sweep"]["toe"])
    assert np.array_equal(r["sweep"]["travel"], want["sweep"]["travel"])
    assert not np.array_equal(want["sweep"]["camber"], r["sweep"]["camber"])
    with pytest.raises(ValueError):
        r["sweep"]["points"].array[0, 0, 0] = 1.0
    with pytest.raises(ValueError):
        r["sweep"]["fvic"].array[0, 0] = 1.0
    # A batch's results are built from columns its workers made (and copied from them).
    batch = slasim.analyze_many([BASELINE] * 3, threads=2)
    curves = [(b["steer"]["toe"], b["sweep"]["points"], b["sweep"]["svic"]) for b in batch]
    del batch
    gc.collect()
    slasim.analyze_many([BASELINE] * 3, threads=2)
    for toe, points, svic in curves:
        assert np.array_equal(toe, want["steer"]["toe"])
        assert np.array_equal(points.array, want["sweep"]["points"].array) and points.names == want["sweep"]["points"].names
        assert svic.tolist() == want["sweep"]["svic"].tolist()


def test_os_pathlike_and_str_paths(tmp_path):
    assert slasim.analyze(os.fspath(BASELINE))["static"] == slasim.analyze(BASELINE)["static"]


def test_a_design_that_binds_is_refused_as_the_command_line_refuses_it(tmp_path):
    from conftest import baseline_dict, cli_error, write_design
    d = baseline_dict()
    d["analysis"]["travel"] = 20000.0
    path = write_design(tmp_path / "binds.json", d)
    line = cli_error("analyze", path)
    with pytest.warns(slasim.PlausibilityWarning), pytest.raises(slasim.InputError) as e:
        slasim.analyze(path)  # warned first (a travel larger than the tyre), as the command line warns
    assert str(e.value) == line
    assert e.value.field == "analysis.travel"


def test_the_points_read_as_the_json_and_hold_one_array():
    import copy
    import pickle
    r = slasim.analyze(BASELINE)
    pts, fvic = r["sweep"]["points"], r["sweep"]["fvic"]
    assert isinstance(pts, slasim.PointsColumn) and isinstance(fvic, slasim.PointColumn)
    assert pts.names == tuple(pts[0]) and pts.array.shape == (51, len(pts.names), 3)
    i = pts.names.index("upper_outer")
    assert pts[7]["upper_outer"] == pts.array[7, i].tolist() and pts[-1] == pts[50] and pts[2:4] == pts.tolist()[2:4]
    assert fvic.array.shape == (51, 3) and fvic[0] == fvic.array[0].tolist()
    with pytest.raises(IndexError):
        pts[51]
    with pytest.raises(ValueError):
        pts.array[0, 0, 0] = 1.0  # read-only: it is what the positions read
    for copied in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        assert copied["sweep"]["points"] == pts and copied["sweep"]["fvic"] == fvic
        assert copied["sweep"]["points"].names == pts.names
