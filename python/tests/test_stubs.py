"""The type stubs name every public call with the module's own parameters."""
import ast
import pathlib
import re

import slasim

STUBS = pathlib.Path(slasim.__file__).with_name("__init__.pyi")


def stub_functions():
    tree = ast.parse(STUBS.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = node
        if isinstance(node, ast.ClassDef):
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    out[f"{node.name}.{item.name}"] = item
    return out


def parameters(fn):
    a = fn.args
    return [p.arg for p in a.posonlyargs + a.args if p.arg != "self"] + [p.arg for p in a.kwonlyargs]


def module_parameters(obj):
    """The parameter names pybind11 writes into the first line of a docstring."""
    first = obj.__doc__.splitlines()[0]
    inside = first[first.index("(") + 1 : first.rindex(")")]
    names = [re.split(r"[:=]", p.strip())[0].strip() for p in inside.split(",")]
    return [n for n in names if n and n not in ("*", "self")]


def test_every_public_call_has_its_stub_with_the_same_parameters():
    stubs = stub_functions()
    for name in ["load_design", "analyze", "analyze_many", "loads", "optimize", "sensitivity", "tolerance"]:
        assert name in slasim.__all__ and name in stubs, name
        assert parameters(stubs[name]) == module_parameters(getattr(slasim, name)), name
    for name in ["point", "with_point", "to_dict"]:
        assert parameters(stubs[f"Design.{name}"]) == module_parameters(getattr(slasim.Design, name)), name
    for name in ["name", "units", "frame", "side", "label", "warnings", "points"]:
        assert f"Design.{name}" in stubs and isinstance(getattr(slasim.Design, name), property), name
    for cls in ("PointColumn", "PointsColumn"):
        for name in ["tolist"]:
            assert parameters(stubs[f"{cls}.{name}"]) == module_parameters(getattr(getattr(slasim, cls), name)), (cls, name)
        for name in ["array"] + (["names"] if cls == "PointsColumn" else []):
            assert f"{cls}.{name}" in stubs and isinstance(getattr(getattr(slasim, cls), name), property), (cls, name)
    assert set(slasim.__all__) <= set(dir(slasim))
    assert STUBS.with_name("py.typed").exists()
