"""slasim.analyze_vehicle: the same numbers as `slasim analyze CAR.json --json`; bad input raises."""
import json
import subprocess
import warnings

import pytest

import slasim
from conftest import EXE, SOURCE

CAR = SOURCE / "examples" / "fsae_car.json"


def edited_car(tmp_path, name, edit):
    """The shipped car with `edit` applied to its JSON, written to tmp_path (its axles by absolute path)."""
    car = json.loads(CAR.read_text())
    car["front"], car["rear"] = str(SOURCE / "examples" / car["front"]), str(SOURCE / "examples" / car["rear"])
    edit(car)
    path = tmp_path / name
    path.write_text(json.dumps(car))
    return path


def test_the_car_equals_the_command_line(tmp_path):
    out = tmp_path / "car.json"
    subprocess.run([EXE, "analyze", str(CAR), "--json", str(out)], check=True, capture_output=True)
    assert slasim.analyze_vehicle(CAR) == json.loads(out.read_text())


def test_the_cars_values_are_there():
    v = slasim.analyze_vehicle(str(CAR))["vehicle"]
    assert 45.0 < v["roll_stiffness_distribution"] < 55.0
    assert len(v["roll"]) == 21 and set(v["roll"][0]) >= {"roll", "front_left", "rear_right"}


def test_bad_input_raises_input_error(tmp_path):
    path = edited_car(tmp_path, "bad_car.json", lambda c: c["vehicle"].__setitem__("weight_front", 120))
    with pytest.raises(slasim.InputError) as e:
        slasim.analyze_vehicle(path)
    assert "vehicle.weight_front" in str(e.value)


def test_a_unit_mistake_warns(tmp_path):
    path = edited_car(tmp_path, "light.json", lambda c: c["vehicle"].__setitem__("weight", 60.0))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        slasim.analyze_vehicle(path)
    assert any("ride frequency" in str(w.message) for w in caught)
    with pytest.raises(slasim.InputError):
        slasim.analyze_vehicle(path, strict=True)
