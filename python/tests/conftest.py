"""Shared helpers: the command line (SLASIM_EXE) run on the same input, and the comparison of
the module's dicts with the command's --json, number by number."""
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import slasim

SOURCE = pathlib.Path(os.environ.get("SLASIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXE = os.environ.get("SLASIM_EXE", str(SOURCE / "build" / "slasim"))
# The design files among the examples (a vehicle file joins two of them: slasim.analyze_vehicle).
EXAMPLES = sorted(p for p in (SOURCE / "examples").glob("*.json") if not {"front", "rear"} & set(json.loads(p.read_text())))
BASELINE = SOURCE / "examples" / "fsae_baseline.json"
MOTIONS = ("sweep", "steer", "roll")


@pytest.fixture
def work(tmp_path):
    return tmp_path


def run_cli(*args, check=True):
    """The command line's exit status, stdout and stderr."""
    p = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"slasim {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p


def cli_json(command, *args):
    """`slasim COMMAND ARGS --json -`, parsed."""
    return json.loads(run_cli(command, *args, "--json", "-").stdout)


def cli_error(command, *args):
    """The one line a refused command writes after `error: ` (warnings before it dropped)."""
    p = run_cli(command, *args, check=False)
    assert p.returncode == 2, (p.returncode, p.stderr)
    lines = [l for l in p.stderr.splitlines() if not l.startswith("warning: ")]
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
    return lines[0][len("error: "):]


def write_design(path, design):
    path.write_text(json.dumps(design, indent=2))
    return path


def baseline_dict():
    return json.loads(BASELINE.read_text())


def close(a, b, tol):
    """Numbers equal to tol relative (absolute below 1): None and NaN are the JSON's null."""
    if b is None:
        return a is None or (isinstance(a, float) and math.isnan(a))
    if isinstance(b, bool) or isinstance(b, str):
        return a == b
    if a is None or (isinstance(a, float) and math.isnan(a)):
        return False
    return abs(a - b) <= tol * max(1.0, abs(b))


def compare(got, want, tol=1e-12, path="", out=None):
    """Every difference between a module result (got) and the command's JSON (want), as paths.

    A motion given as a dict of columns (`sweep`, `steer`, `roll`) is compared with the JSON's
    list of entries position by position; numpy arrays as lists."""
    out = [] if out is None else out
    if isinstance(got, np.ndarray):
        got = got.tolist()
    if isinstance(want, dict):
        if not isinstance(got, dict):
            out.append(f"{path}: a dict in the JSON, {type(got).__name__} here")
            return out
        if list(got) != list(want):
            out.append(f"{path}: keys {list(got)} against {list(want)}")
        for k in want:
            if k in got:
                compare(got[k], want[k], tol, f"{path}.{k}" if path else k, out)
    elif isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            out.append(f"{path}: length or type differs")
            return out
        for i, (g, w) in enumerate(zip(got, want)):
            compare(g, w, tol, f"{path}[{i}]", out)
    elif not close(got, want, tol):
        out.append(f"{path}: {got!r} against {want!r}")
    return out


def json_value(v):
    """A value read from a column as the JSON's: NaN as None, numpy floats and arrays as Python's."""
    if isinstance(v, np.ndarray):
        return [json_value(x) for x in v]
    if isinstance(v, dict):
        return {k: json_value(x) for k, x in v.items()}
    if isinstance(v, (float, np.floating)):
        return None if math.isnan(v) else float(v)
    return v


def as_entries(columns):
    """A dict of columns (nested dicts whose leaves are sequences over the positions) back as the
    JSON's list of entries, one per position."""
    def length(c):
        return length(next(iter(c.values()))) if isinstance(c, dict) else len(c)

    def at(c, i):
        return {k: at(v, i) for k, v in c.items()} if isinstance(c, dict) else json_value(c[i])

    n = length(columns) if columns else 0
    return [at(columns, i) for i in range(n)]


def check_point_columns(m, k, v):
    """A motion's points, fvic or svic: a sequence reading as the JSON's list, whose array holds
    the same numbers."""
    kind = slasim.PointsColumn if k == "points" else slasim.PointColumn
    assert isinstance(v, kind), f"{m}.{k} is a {kind.__name__}"
    whole = v.tolist()
    assert len(whole) == len(v) and list(v) == whole and v[-1] == whole[-1]
    a = v.array
    assert a.dtype == np.float64 and not a.flags.writeable and a.shape[0] == len(v)
    for i, entry in enumerate(whole):
        if k == "points":
            assert list(entry) == list(v.names)
            rows = [entry[name] for name in v.names]
            assert a.shape[1:] == (len(v.names), 3)
            assert json_value(a[i]) == rows
        elif entry is None:
            assert np.isnan(a[i]).all()
        else:
            assert json_value(a[i]) == entry


def compare_analysis(result, want, tol=1e-12):
    got = dict(result)
    for m in MOTIONS:
        if m in got:
            for k, v in got[m].items():
                if k in ("points", "fvic", "svic"):
                    check_point_columns(m, k, v)
                else:
                    assert isinstance(v, np.ndarray) and v.dtype == np.float64 and v.ndim == 1, f"{m}.{k} is a float64 array"
            got[m] = as_entries(got[m])
    return compare(got, want, tol)
