"""`sweep`: efficiency over a grid of drive keys and torques, here or on a dask cluster."""

from __future__ import annotations

from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

from . import _native
from ._native import Drive, DriveError
from ._progress import ProgressArg, make

#: The output columns after the varied keys, as the command line's `sweep.csv` has them.
OUTPUT_COLUMNS: Tuple[str, ...] = tuple(_native.Study.output_columns())

#: A grid axis: a list of values, or a `--vary` text such as "200:800:200" or
#: "cos2,four-force".
Values = Union[str, Sequence[Any]]


def _study(drive: Drive, vary: Mapping[Union[str, Tuple[str, ...]], Values], hold_interference_mm):
    if not isinstance(drive, Drive):
        raise TypeError(f"sweep takes a strainwave.Drive, not {type(drive).__name__}")
    if not vary:
        err = DriveError("vary: give at least one key and its values")
        err.key, err.line, err.kind = None, None, "Invalid"
        raise err
    items: List[Any] = []
    for key, values in vary.items():
        if isinstance(key, tuple):
            items.append((list(key), [tuple(v) for v in values]))
        elif isinstance(values, str):
            items.append(f"{key}={values}")
        else:
            items.append(([key], list(values)))
    study = _native.Study(drive.to_toml(), [], items, hold_interference_mm)
    study.check()
    return study


def _value(text: str):
    """A grid value's TOML text as a Python value (as the CSV writes it: words bare)."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    if text in ("true", "false"):
        return text == "true"
    return text.strip('"')


def _table(study, rows, frame: Optional[bool]):
    import numpy as np

    keys = study.keys()
    points = study.points()
    columns: Dict[str, Any] = {}
    for i, k in enumerate(keys):
        vals = [_value(p[i]) for p in points]
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
            columns[k] = np.array(vals, dtype=float if any(isinstance(v, float) for v in vals) else np.int64)
        else:
            columns[k] = np.array(vals, dtype=object)
    numbers = np.array([r[1] for r in rows], dtype=float).reshape(len(rows), len(OUTPUT_COLUMNS) - 1)
    for j, name in enumerate(OUTPUT_COLUMNS[:-1]):
        columns[name] = numbers[:, j].copy()
    columns["status"] = np.array([r[2] for r in rows], dtype=object)
    if frame is False:
        return columns
    try:
        import pandas as pd
    except ImportError:
        if frame:
            raise
        return columns
    return pd.DataFrame(columns)


def _evaluate_curve(study, curve: int, threads: int = 0):
    """One load curve's rows (a dask task)."""
    return study.evaluate([curve], threads, None)


def sweep(
    drive: Drive,
    vary: Mapping[Union[str, Tuple[str, ...]], Values],
    *,
    hold_interference_mm: Optional[float] = None,
    threads: int = 0,
    progress: ProgressArg = None,
    client: Any = None,
    frame: Optional[bool] = None,
):
    """Efficiency at every point of a grid: the product of `vary`'s axes over `drive`,
    as `strainwave sweep` computes it.

    `vary` maps a dotted key to its values (a list, or a `--vary` text such as
    "200:800:200"); a tuple of keys maps to tuples of values varied together. The
    first axis varies slowest. With `hold_interference_mm`, `gears.shift_circular` is
    re-chosen at every point for that interference.

    Returns a pandas DataFrame (a dict of numpy arrays when pandas is absent, or with
    `frame=False`): a column per varied key, then `OUTPUT_COLUMNS`; one row per point
    in grid order. A point that failed has NaN numbers and says why in `status`.

    The grid's load curves (points that differ only in the torque) run in parallel on
    `threads` threads (0: one per core), the GIL released. With `client`, a
    `dask.distributed.Client`, each load curve is a task on its cluster instead (the
    study pickles as its TOML text); the rows are the same, bit for bit.
    """
    study = _study(drive, vary, hold_interference_mm)
    total = len(study.points())
    cb, close = make(progress, "sweep points")
    try:
        if client is None:
            rows = study.evaluate(None, threads, cb)
        else:
            rows = _on_cluster(client, study, threads, cb, total)
    finally:
        close()
    return _table(study, rows, frame)


def _on_cluster(client, study, threads: int, cb, total: int):
    from distributed import as_completed

    curves = study.curves()
    futures = client.map(
        _evaluate_curve,
        [study] * len(curves),
        range(len(curves)),
        threads=threads,
        pure=False,
    )
    rows: List[Any] = []
    for fut in as_completed(futures):
        got = fut.result()
        rows.extend(got)
        if cb is not None:
            cb(len(rows), total)
    rows.sort(key=lambda r: r[0])
    return rows
