"""Plausibility warnings go through Python's warnings module with the command line's line."""
import warnings

import pytest

import slasim
from conftest import baseline_dict, run_cli, write_design


def suspicious(tmp_path):
    d = baseline_dict()
    d["vehicle"]["brake_bias_front"] = 0.65
    return d, write_design(tmp_path / "fraction.json", d)


def cli_warnings(path):
    p = run_cli("analyze", path)
    return [l[len("warning: "):] for l in p.stderr.splitlines() if l.startswith("warning: ")]


def test_a_warning_is_the_command_lines_line(tmp_path):
    d, path = suspicious(tmp_path)
    want = cli_warnings(path)
    assert len(want) == 1 and "vehicle.brake_bias_front" in want[0]
    with pytest.warns(slasim.PlausibilityWarning) as record:
        r = slasim.analyze(path)
    assert [str(w.message) for w in record] == want
    assert record[0].filename == __file__  # attributed to the caller's line
    # Warnings never change a number.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert r["static"] == slasim.analyze(d)["static"]


def test_a_loaded_design_warns_once(tmp_path):
    _, path = suspicious(tmp_path)
    with pytest.warns(slasim.PlausibilityWarning):
        design = slasim.load_design(path)
    assert design.warnings == cli_warnings(path)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        slasim.analyze(design)  # no second warning


def test_strict_and_the_error_filter_refuse(tmp_path):
    _, path = suspicious(tmp_path)
    cli = run_cli("analyze", path, "--strict", check=False)
    assert cli.returncode == 2
    with pytest.raises(slasim.InputError) as e:
        slasim.analyze(path, strict=True)
    assert e.value.field == "vehicle.brake_bias_front"
    assert str(e.value) == cli.stderr.strip()[len("error: "):].replace("--strict", "strict=True")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        design = slasim.load_design(path)
    with pytest.raises(slasim.InputError):
        slasim.analyze(design, strict=True)  # a design loaded with warnings, analysed strictly
    with warnings.catch_warnings():
        warnings.simplefilter("error", slasim.PlausibilityWarning)
        with pytest.raises(slasim.PlausibilityWarning):
            slasim.analyze(path)


def test_a_plausible_design_warns_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        slasim.analyze(baseline_dict())
