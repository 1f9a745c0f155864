# Type stubs of the slasim package (docs/python.md has the reference and the mapping to --json).
import os
from typing import Any, Iterable, Iterator, Literal, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, "os.PathLike[str]"]
# A design: a design file's path, its content as a dict (docs/design-file.md), or a Design.
DesignLike = Union[PathLike, dict[str, Any], "Design"]
Point = Union[Sequence[float], npt.NDArray[np.float64]]

class InputError(ValueError):
    """Bad input: str(e) is the command line's line, FILE: FIELD: problem."""

    file: Optional[str]  # the path, "design" or "targets" for a dict, or the keyword at fault
    field: Optional[str]  # the field path, e.g. "vehicle.cg_height"; None when none is named
    problem: str

class PlausibilityWarning(UserWarning):
    """A value that is possible but looks like a mistake; never changes a number."""

class Design:
    """A design that passed every check of a design file."""

    @property
    def name(self) -> str: ...
    @property
    def units(self) -> Literal["in", "mm"]: ...
    @property
    def frame(self) -> Literal["slasim", "iso8855"]: ...
    @property
    def side(self) -> Literal["left", "right"]: ...
    @property
    def label(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def points(self) -> list[str]: ...
    def point(self, name: str) -> npt.NDArray[np.float64]: ...
    def with_point(self, name: str, xyz: Point, *, strict: bool = False) -> "Design": ...
    def to_dict(self) -> dict[str, Any]: ...

class PointColumn:
    """A motion's fvic or svic: one [x, y, z] list (None at infinity) per position, as the
    JSON's entries hold it, kept as one array."""

    def __len__(self) -> int: ...
    @overload
    def __getitem__(self, i: int) -> Optional[list[float]]: ...
    @overload
    def __getitem__(self, i: slice) -> list[Optional[list[float]]]: ...
    def __iter__(self) -> Iterator[Optional[list[float]]]: ...
    def tolist(self) -> list[Optional[list[float]]]: ...
    @property
    def array(self) -> npt.NDArray[np.float64]: ...  # (n, 3), NaN rows where the JSON has null; read-only

class PointsColumn:
    """A motion's points: one dict {name: [x, y, z]} per position, as the JSON's entries hold
    it, kept as one array."""

    def __len__(self) -> int: ...
    @overload
    def __getitem__(self, i: int) -> dict[str, list[float]]: ...
    @overload
    def __getitem__(self, i: slice) -> list[dict[str, list[float]]]: ...
    def __iter__(self) -> Iterator[dict[str, list[float]]]: ...
    def tolist(self) -> list[dict[str, list[float]]]: ...
    @property
    def names(self) -> tuple[str, ...]: ...
    @property
    def array(self) -> npt.NDArray[np.float64]: ...  # (n, k, 3): position, point (as names), x y z; read-only

# The result of analyze(): the keys of `slasim analyze --json` (name, units, frame, side, static,
# summary, sweep, steer, roll, cornering_roll_center); sweep, steer and roll as dicts of columns,
# each numeric column a float64 array over the positions (NaN where the JSON has null; writeable, a
# view of its motion's numbers, which its .base keeps alive), points a PointsColumn and fvic and
# svic PointColumns (each reading as the JSON's list, one value per position).
Analysis = dict[str, Any]

# The result of loads(): the keys of `slasim loads --json` (name, units, force_unit, moment_unit,
# stress_unit, frame, side, loads, summary); each case's positions a dict of the same nesting as
# one position, each per-position value a float64 array over the positions ((n,) for a number,
# (n, 3) for a vector; NaN where the JSON has null).
Loads = dict[str, Any]

def load_design(design: DesignLike, *, strict: bool = False) -> Design: ...
def analyze(design: DesignLike, *, strict: bool = False, points: bool = True) -> Analysis: ...
def analyze_many(
    designs: Iterable[DesignLike], *, threads: Optional[int] = None, strict: bool = False, points: bool = True
) -> list[Analysis]: ...
def analyze_vehicle(path: PathLike, *, strict: bool = False) -> dict[str, Any]: ...
def loads(
    design: DesignLike, loads: Union[None, PathLike, dict[str, Any]] = None, *, strict: bool = False
) -> Loads: ...
def optimize(
    design: DesignLike,
    targets: Union[PathLike, dict[str, Any]],
    *,
    mode: Literal["smallest-change", "least-squares"] = "smallest-change",
    seed: int = 1,
    max_evals: int = 3000,
    strict: bool = False,
) -> dict[str, Any]: ...
def sensitivity(design: DesignLike, *, metrics: Union[None, str, Sequence[str]] = None, strict: bool = False) -> dict[str, Any]: ...
def tolerance(
    design: DesignLike,
    tolerance: float,
    *,
    per_point: Optional[PathLike] = None,
    distribution: Literal["uniform", "normal"] = "uniform",
    samples: int = 10000,
    seed: int = 1,
    threads: int = 0,
    metrics: Union[None, str, Sequence[str]] = None,
    strict: bool = False,
) -> dict[str, Any]: ...
