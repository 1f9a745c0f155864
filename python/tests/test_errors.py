"""Bad input is slasim.InputError (a ValueError) with the command line's one line and the field
path; nothing a design can hold crashes the interpreter."""
import copy
import json
import math
import random
import warnings

import pytest

import slasim
from conftest import BASELINE, baseline_dict, cli_error, write_design


def refused(design):
    with pytest.raises(slasim.InputError) as e:
        slasim.analyze(design)
    return e.value


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d["vehicle"].update(cg_height=-12.0), "vehicle.cg_height"),
        (lambda d: d["hardpoints"].update(upper_outer="high"), "hardpoints.upper_outer"),
        (lambda d: d["hardpoints"].update(upper_outr=[1, 2, 3]), "hardpoints.upper_outr"),
        (lambda d: d["analysis"].update(steps=0), "analysis.steps"),
        (lambda d: d["vehicle"].pop("wheelbase"), "vehicle.wheelbase"),
        (lambda d: d["hardpoints"]["upper_outer"].__setitem__(1, 2.0), "hardpoints.upper_outer"),
    ],
    ids=["negative_cg", "wrong_type", "unknown_point", "zero_steps", "missing_wheelbase", "upper_below_lower"],
)
def test_the_message_is_the_command_lines_line(tmp_path, change, field):
    d = baseline_dict()
    change(d)
    path = write_design(tmp_path / "bad.json", d)
    line = cli_error("analyze", path)
    e = refused(path)
    assert isinstance(e, ValueError)
    assert str(e) == line
    assert e.file == str(path)
    assert e.field is not None and e.field.startswith(field), (e.field, line)
    assert str(e) == f"{e.file}: {e.field}: {e.problem}"
    # The same design as a dict: the same line, naming "design" as the file.
    e2 = refused(d)
    assert str(e2) == line.replace(str(path), "design", 1)
    assert (e2.file, e2.field, e2.problem) == ("design", e.field, e.problem)


def test_a_missing_file_names_it(tmp_path):
    path = tmp_path / "nowhere.json"
    e = refused(path)
    assert str(e) == cli_error("analyze", path)
    assert e.file == str(path)


def test_malformed_json_names_the_line(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text(BASELINE.read_text().replace('"units": "in",', '"units": "in"'))
    e = refused(path)
    assert str(e) == cli_error("analyze", path)


@pytest.mark.parametrize("value, words", [(math.nan, "finite"), (math.inf, "finite"), (object(), "JSON value"), (10**30, "too large")])
def test_values_no_design_file_can_hold(value, words):
    d = baseline_dict()
    d["vehicle"]["cg_height"] = value
    e = refused(d)
    assert e.field == "vehicle.cg_height" and words in e.problem


def test_a_dict_that_contains_itself():
    d = baseline_dict()
    d["vehicle"]["self"] = d
    e = refused(d)
    assert "nested deeper" in e.problem


def test_text_that_is_not_unicode():
    d = baseline_dict()
    d["name"] = "front \ud800"
    assert refused(d).field == "name"
    d = baseline_dict()
    d["vehicle"]["\udcff"] = 1.0
    assert refused(d).field == "vehicle"


def test_a_key_that_is_not_a_string():
    d = baseline_dict()
    d["vehicle"][3] = 1.0
    assert refused(d).field == "vehicle"


def test_not_a_design_at_all():
    with pytest.raises(TypeError):
        slasim.analyze(42)
    with pytest.raises(TypeError):
        slasim.analyze([1, 2, 3])


def test_numpy_values_are_numbers():
    np = pytest.importorskip("numpy")
    d = baseline_dict()
    d["hardpoints"] = {k: np.array(v) for k, v in d["hardpoints"].items()}
    d["vehicle"]["cg_height"] = np.float64(12.0)
    assert slasim.analyze(d)["static"] == slasim.analyze(BASELINE)["static"]


def test_random_damage_never_crashes():
    """500 designs with a value replaced by one of another type or size: each analyses or raises
    InputError (never another exception, never a crash)."""
    rng = random.Random(7)
    base = baseline_dict()
    leaves = []

    def walk(x, path):
        if isinstance(x, dict):
            for k, v in x.items():
                walk(v, path + [k])
        elif isinstance(x, list):
            for i, v in enumerate(x):
                walk(v, path + [i])
        leaves.append(path)

    walk(base, [])
    replacements = [None, True, -1, 0, 1e300, -1e-300, "", "mm", "\ud800", [], [1.0], {}, {"x": 1}, 1e6, -25.0, 3, math.nan, 2**70]
    outcomes = {"analysed": 0, "refused": 0}
    for _ in range(500):
        d = copy.deepcopy(base)
        path = rng.choice(leaves[:-1])
        target = d
        for p in path[:-1]:
            target = target[p]
        target[path[-1]] = rng.choice(replacements)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", slasim.PlausibilityWarning)
                slasim.analyze(d)
            outcomes["analysed"] += 1
        except slasim.InputError as e:
            assert "\n" not in str(e)
            outcomes["refused"] += 1
    assert outcomes["refused"] > 100
