"""strainwave: efficiency of a harmonic drive (strain wave gear) with a cam wave
generator, from a spatial force analysis of every ball of the flexible bearing and
every tooth along its face width.

    import strainwave as sw

    drive = sw.Drive.preset("paper-1").with_(**{"gears.shift_circular": 4.306})
    m = sw.Model(drive)
    e = m.efficiency(800)           # sw.Efficiency: e.eta_generator, e.eta_mesh, ...
    a = m.analyze(800, angle_deg=0)  # sw.Analysis: numpy arrays of balls and teeth
    df = sw.sweep(drive, vary={"load.output_torque_nm": [200, 400, 800]})

Every number is the command line's (`strainwave efficiency --json`, `analyze --json`,
`sweep`, `fit`); docs/python.md is the reference.
"""

from ._native import (
    Drive,
    DriveError,
    InternalError,
    SolveError,
    StrainwaveError,
    __version__,
)
from ._model import Analysis, Efficiency, Model
from ._sweep import OUTPUT_COLUMNS, sweep
from ._fit import FitResult, fit

__all__ = [
    "Analysis",
    "Drive",
    "DriveError",
    "Efficiency",
    "FitResult",
    "InternalError",
    "Model",
    "OUTPUT_COLUMNS",
    "SolveError",
    "StrainwaveError",
    "__version__",
    "fit",
    "sweep",
]
