"""design.with_point moves one hard point in the file's own frame, unit and side; the result is
the design file with that point changed, as the command line analyses it."""
import json

import numpy as np
import pytest

import slasim
from conftest import BASELINE, SOURCE, baseline_dict, cli_error, cli_json, compare_analysis, write_design


def mirrored_right(d):
    """The baseline as the right-hand corner: x mirrored (slasim frame, X to the left)."""
    d = json.loads(json.dumps(d))
    d["side"] = "right"
    d["hardpoints"] = {k: [-v[0], v[1], v[2]] for k, v in d["hardpoints"].items()}
    return d


CASES = {
    "baseline": lambda: baseline_dict(),
    "iso_mm": lambda: json.loads((SOURCE / "examples" / "fsae_baseline_iso_mm.json").read_text()),
    "right": lambda: mirrored_right(baseline_dict()),
    "pushrod": lambda: json.loads((SOURCE / "examples" / "fsae_pushrod.json").read_text()),
    "macpherson": lambda: json.loads((SOURCE / "examples" / "macpherson_front.json").read_text()),
}


def point_field(d, name):
    """Where a point sits in the file: hardpoints.NAME, or its place under `actuation`."""
    if name in d["hardpoints"]:
        return d["hardpoints"], name
    node = d["actuation"]
    parts = name.replace("[", ".").replace("]", "").split(".")
    for p in parts[:-1]:
        node = node[int(p)] if p.isdigit() else node[p]
    last = parts[-1]
    return node, int(last) if last.isdigit() else last


@pytest.mark.parametrize("case, point", [("baseline", "upper_outer"), ("iso_mm", "upper_front_inner"), ("right", "tie_rod_outer"),
                                         ("pushrod", "rod.outer"), ("macpherson", "strut_top")])
def test_the_moved_design_is_the_edited_file(tmp_path, case, point):
    d = CASES[case]()
    design = slasim.load_design(d)
    at = design.point(point)
    node, key = point_field(d, point)
    np.testing.assert_array_equal(at, np.array(node[key], dtype=float))
    moved_to = at + np.array([0.0, 0.25, 0.1]) * (25.4 if design.units == "mm" else 1.0)
    moved = design.with_point(point, moved_to)
    np.testing.assert_allclose(moved.point(point), moved_to, rtol=0, atol=1e-12)
    node[key] = [float(c) for c in moved_to]
    want = cli_json("analyze", write_design(tmp_path / f"{case}.json", d))
    assert compare_analysis(slasim.analyze(moved), want, tol=1e-12) == []
    # The original is unchanged.
    np.testing.assert_array_equal(design.point(point), at)


def test_the_upper_pivots_height_sweep():
    """The worked example of docs/python.md: both upper inner pivots raised together."""
    base = slasim.load_design(BASELINE)
    heights, rc, gain = [], [], []
    for dy in np.linspace(-1.0, 1.0, 5):
        d = base
        for p in ("upper_front_inner", "upper_rear_inner"):
            d = d.with_point(p, base.point(p) + [0.0, dy, 0.0])
        r = slasim.analyze(d)
        heights.append(d.point("upper_front_inner")[1])
        rc.append(r["static"]["roll_center_height"])
        gain.append(r["summary"]["camber_gain"])
    assert heights[2] == pytest.approx(11.75)
    assert rc[2] == pytest.approx(2.366, abs=5e-4) and gain[2] == pytest.approx(-1.221, abs=5e-4)
    assert np.all(np.diff(rc) != 0.0)


def test_bad_points_are_named():
    design = slasim.load_design(BASELINE)
    with pytest.raises(slasim.InputError) as e:
        design.with_point("upper_outr", [1, 2, 3])
    assert "upper_outer" in e.value.problem  # the names it could have been
    with pytest.raises(slasim.InputError) as e:
        design.with_point("spindle", [1, 2, 3])
    assert e.value.field == "hardpoints.spindle"
    with pytest.raises(slasim.InputError) as e:
        design.with_point("upper_outer", [1, 2])
    assert e.value.field == "hardpoints.upper_outer"
    with pytest.raises(slasim.InputError) as e:
        design.with_point("upper_outer", [23.4, 2.0, -0.92])  # below the lower ball joint
    assert e.value.field.startswith("hardpoints.upper_outer")


def test_to_dict_round_trips():
    design = slasim.load_design(BASELINE)
    d = design.to_dict()
    assert d["hardpoints"]["upper_outer"] == [23.4, 14.85, -0.92]
    assert slasim.analyze(d)["summary"] == slasim.analyze(design)["summary"]
    assert design.name.startswith("2009-10 Formula Buckeyes") and design.units == "in" and design.side == "left"
    assert "upper_outer" in design.points


def test_a_design_pickles_to_the_same_numbers():
    import copy
    import pickle

    design = slasim.load_design(BASELINE).with_point("upper_outer", [23.4, 15.0, -0.9])
    back = pickle.loads(pickle.dumps(design))
    assert back.label == design.label and back.to_dict() == design.to_dict()
    assert compare_analysis(slasim.analyze(back), json.loads(json.dumps(as_json(slasim.analyze(design)))), tol=0.0) == []
    assert copy.deepcopy(design).to_dict() == design.to_dict()


def as_json(result):
    """A result with its columns back as the JSON's entries (for compare_analysis)."""
    from conftest import MOTIONS, as_entries

    out = dict(result)
    for m in MOTIONS:
        if m in out:
            out[m] = as_entries(out[m])
    return out
