"""slasim.loads gives the numbers of `slasim loads --json`, each case's positions as columns."""
import json

import numpy as np
import pytest

import slasim
from conftest import BASELINE, SOURCE, as_entries, cli_error, cli_json, compare, write_design

WITH_LOADS = [SOURCE / "examples" / "fsae_pushrod.json", SOURCE / "examples" / "macpherson_front.json"]


def as_json(result):
    """The result with each case's positions back as the JSON's list of entries, after checking
    that every per-position value is a float64 array over the positions."""
    got = dict(result)
    got["loads"] = []
    for case in result["loads"]:
        positions = case["positions"]
        n = len(positions["travel"])

        def leaves(c, path):
            for k, v in c.items():
                if isinstance(v, dict):
                    yield from leaves(v, f"{path}.{k}")
                else:
                    yield f"{path}.{k}", v

        for path, v in leaves(positions, "positions"):
            assert isinstance(v, np.ndarray) and v.dtype == np.float64, path
            assert v.shape in ((n,), (n, 3)), (path, v.shape)
        got["loads"].append({**case, "positions": as_entries(positions)})
    return got


@pytest.mark.parametrize("example", WITH_LOADS, ids=lambda p: p.stem)
def test_every_number_equals_the_command_line(example):
    want = cli_json("loads", example)
    got = slasim.loads(example)
    assert compare(as_json(got), want, tol=1e-12) == []


@pytest.mark.parametrize("example", WITH_LOADS, ids=lambda p: p.stem)
def test_a_dict_and_a_loaded_design_agree(example):
    want = cli_json("loads", example)
    for design in (json.loads(example.read_text()), slasim.load_design(example)):
        assert compare(as_json(slasim.loads(design)), want, tol=0.0) == []


def test_the_pushrods_columns():
    r = slasim.loads(WITH_LOADS[0])
    assert (r["force_unit"], r["stress_unit"]) == ("lbf", "psi")
    bump = r["loads"][0]
    assert bump["name"] == "bump 3 g"
    p = bump["positions"]
    assert p["joints"]["upper_outer"].shape == (len(p["travel"]), 3)
    assert p["members"]["rod"]["force"].shape == p["travel"].shape
    # spring_force is the spring's axial force with compression positive.
    assert np.array_equal(p["spring_force"], -p["members"]["spring"]["force"])


def test_a_loads_file_or_dict_replaces_the_designs_cases(tmp_path):
    example = WITH_LOADS[0]
    cases = {"loads": [{"name": "pothole", "force": [0, 900, -200]}],
             "tubes": {"default": {"od": 0.75, "wall": 0.049, "modulus": 29.0e6, "yield": 63.0e3}}}
    path = tmp_path / "cases.json"
    path.write_text(json.dumps(cases))
    want = cli_json("loads", example, "--loads", path)
    assert [c["name"] for c in want["loads"]] == ["pothole"]
    assert compare(as_json(slasim.loads(example, path)), want, tol=1e-12) == []
    assert compare(as_json(slasim.loads(example, str(path))), want, tol=1e-12) == []
    assert compare(as_json(slasim.loads(example, cases)), want, tol=1e-12) == []


def test_a_bad_load_case_is_the_command_lines_error(tmp_path):
    d = json.loads(WITH_LOADS[0].read_text())
    d["loads"][1]["force"] = [0, 450]
    path = write_design(tmp_path / "bad_case.json", d)
    line = cli_error("loads", path)
    with pytest.raises(slasim.InputError) as e:
        slasim.loads(path)
    assert str(e.value) == line
    assert e.value.field == "loads[1].force"
    with pytest.raises(slasim.InputError) as e:
        slasim.loads(d)
    assert e.value.file == "design" and e.value.field == "loads[1].force"


def test_a_bad_loads_file_names_it(tmp_path):
    bad = {"loads": [{"name": "twisted", "force": [0, 450, 0], "moment": [0, "lots", 0]}]}
    path = tmp_path / "bad_loads.json"
    path.write_text(json.dumps(bad))
    line = cli_error("loads", WITH_LOADS[0], "--loads", path)
    with pytest.raises(slasim.InputError) as e:
        slasim.loads(WITH_LOADS[0], path)
    assert str(e.value) == line
    assert e.value.field == "loads[0].moment[1]"
    with pytest.raises(slasim.InputError) as e:
        slasim.loads(WITH_LOADS[0], bad)
    assert e.value.file == "loads" and e.value.field == "loads[0].moment[1]"
    with pytest.raises(TypeError):
        slasim.loads(WITH_LOADS[0], 3)


def test_a_design_without_load_cases_is_refused_naming_loads():
    line = cli_error("loads", BASELINE)
    with pytest.raises(slasim.InputError) as e:
        slasim.loads(BASELINE)
    assert str(e.value) == line and e.value.field == "loads"
