"""`fit`: drive keys fitted within bounds to measured efficiencies, as `strainwave fit`."""

from __future__ import annotations

import copy
import os
from typing import Any, Dict, List, Mapping, Tuple, Union

from . import _native
from ._native import Drive

Data = Union[str, "os.PathLike[str]", Any]


def _points_text(data: Data) -> str:
    """The points file's text: from a path, CSV text, a pandas DataFrame or a dict of
    columns."""
    if isinstance(data, os.PathLike) or (isinstance(data, str) and "\n" not in data):
        with open(data, encoding="utf-8") as f:
            return f.read()
    if isinstance(data, str):
        return data
    if hasattr(data, "to_csv"):
        return data.to_csv(index=False)
    if isinstance(data, Mapping):
        cols = list(data.keys())
        n = len(data[cols[0]]) if cols else 0
        lines = [",".join(cols)]
        for i in range(n):
            lines.append(",".join(repr(float(data[c][i])) for c in cols))
        return "\n".join(lines) + "\n"
    raise TypeError(f"fit's data is a path, CSV text, a DataFrame or a dict of columns, not {type(data).__name__}")


class FitResult:
    """The result of `fit`: the keys of `strainwave fit --json` as attributes (its
    `seconds`, `data`, `out` and `drive` aside), and `drive`, the fitted drive."""

    fitted: Dict[str, float]
    keys: List[Dict[str, Any]]
    points: List[Dict[str, Any]]
    cost: float
    converged: bool
    termination: str
    iterations: int
    evaluations: int
    failed_evaluations: int
    force_solves: int
    forces_reused: bool
    drive: Drive

    def __init__(self, data: Dict[str, Any], drive: Drive):
        self._data = data
        self.__dict__.update(copy.deepcopy(data))
        self.drive = drive

    def to_dict(self) -> Dict[str, Any]:
        return copy.deepcopy(self._data)

    def __repr__(self) -> str:
        return f"FitResult(fitted={self.fitted!r}, cost={self.cost:.6e}, converged={self.converged!r})"


def fit(
    drive: Drive,
    data: Data,
    free: Mapping[str, Tuple[float, float]],
    *,
    max_evaluations: int = 200,
    progress: Any = None,
) -> FitResult:
    """Fits the `free` keys of `drive` — `{"mesh.friction_coefficient": (0.02, 0.2)}` —
    to measured points (`data`: a CSV path, CSV text, a DataFrame or a dict of columns
    with `output_torque_nm` and `eta_generator`, `eta_mesh` and/or `eta_total`,
    optional `weight`; docs/fit.md). Starts from the drive's values. `progress` is
    called as `progress(evaluations, iterations, best_cost)` after each model
    evaluation. The GIL is released meanwhile."""
    text = _points_text(data)
    spec = [(k, float(lo), float(hi)) for k, (lo, hi) in free.items()]
    report, fitted = _native.fit(drive, text, spec, max_evaluations, progress)
    return FitResult(report, fitted)
