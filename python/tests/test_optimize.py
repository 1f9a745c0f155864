"""slasim.optimize meets the seed's targets, with the numbers of `slasim optimize --json`."""
import json

import pytest

import slasim
from conftest import BASELINE, SOURCE, cli_error, cli_json, compare, compare_analysis, run_cli

TARGETS = SOURCE / "targets" / "fsae_improved.json"


def test_the_seeds_targets_are_met_as_the_command_line_meets_them(tmp_path):
    out = tmp_path / "new.json"
    want = json.loads(run_cli("optimize", BASELINE, TARGETS, "--out", out, "--json", "-").stdout)
    got = slasim.optimize(BASELINE, TARGETS)
    assert got["all_met"] and all(t["met"] for t in got["targets"])
    assert [t["result"] for t in got["targets"]] == pytest.approx([-1.5, -2.0, got["targets"][2]["result"], 5.0, 30.0], abs=0.03)
    # The same search (same seed): every number but the times.
    design = got.pop("design")
    for doc in (got, want):
        doc.pop("seconds")
        for s in doc["stages"]:
            s.pop("seconds")
    assert compare(got, want, tol=1e-9) == []
    # The new design is the file --out wrote.
    assert compare_analysis(slasim.analyze(design), cli_json("analyze", out), tol=1e-12) == []
    assert design.to_dict() == json.loads(out.read_text())


def test_targets_as_a_dict_and_options():
    targets = json.loads(TARGETS.read_text())
    got = slasim.optimize(slasim.load_design(BASELINE), targets, mode="least-squares", seed=2, max_evals=500)
    assert got["mode"] == "least-squares" and got["seed"] == 2
    assert len(got["targets"]) == len(targets["targets"])


def test_bad_targets_are_named(tmp_path):
    targets = json.loads(TARGETS.read_text())
    targets["targets"][0]["metric"] = "camberr"
    path = tmp_path / "bad_targets.json"
    path.write_text(json.dumps(targets))
    line = cli_error("optimize", BASELINE, path, "--out", tmp_path / "x.json")
    with pytest.raises(slasim.InputError) as e:
        slasim.optimize(BASELINE, path)
    assert str(e.value) == line and e.value.file == str(path) and e.value.field.startswith("targets[0]")
    with pytest.raises(slasim.InputError) as e:
        slasim.optimize(BASELINE, targets)
    assert e.value.file == "targets" and e.value.field.startswith("targets[0]")
    with pytest.raises(slasim.InputError) as e:
        slasim.optimize(BASELINE, TARGETS, mode="fastest")
    assert e.value.file == "mode"
    with pytest.raises(slasim.InputError):
        slasim.optimize(BASELINE, TARGETS, max_evals=0)
