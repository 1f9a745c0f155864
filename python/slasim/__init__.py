"""slasim: exact kinematics of short-long-arm suspensions, from Python.

The same numbers as the command line's ``--json`` (docs/python.md): every call takes a design as
a path, a dict in the design-file format or a :class:`Design`, returns a dict with the keys,
nesting and units of the command's JSON (the motions' curves as numpy arrays), raises
:class:`InputError` for bad input and releases the GIL while it computes.
"""
from ._slasim import (
    Design,
    InputError,
    PlausibilityWarning,
    PointColumn,
    PointsColumn,
    analyze,
    analyze_many,
    analyze_vehicle,
    load_design,
    loads,
    optimize,
    sensitivity,
    tolerance,
)

__version__ = "0.1.0"
__all__ = [
    "Design",
    "InputError",
    "PlausibilityWarning",
    "PointColumn",
    "PointsColumn",
    "analyze",
    "analyze_many",
    "analyze_vehicle",
    "load_design",
    "loads",
    "optimize",
    "sensitivity",
    "tolerance",
]
