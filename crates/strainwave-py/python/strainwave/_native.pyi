"""Type stubs of the extension module `strainwave._native` (the Rust layer)."""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

__version__: str

class StrainwaveError(Exception):
    """Base of strainwave's errors."""

    kind: str

class DriveError(StrainwaveError):
    """A drive, key, value or data file that strainwave refuses."""

    #: The dotted key the error is about (`gears.teeth_flexspline`), or None.
    key: Optional[str]
    #: The 1-based line of the drive text, drive file or points file, or None.
    line: Optional[int]

class SolveError(StrainwaveError):
    """A solve that did not converge or met a singular system."""

    #: The generator angle of the failed solve, degrees, or None.
    angle_deg: Optional[float]

class InternalError(StrainwaveError):
    """A bug of strainwave: a panic caught before it reached Python."""

class Drive:
    """A validated drive: a built-in preset, TOML text or a file, with keys overridden.
    Immutable; pickles as its TOML text."""

    @staticmethod
    def preset(name: str) -> Drive: ...
    @staticmethod
    def presets() -> List[Tuple[str, str]]: ...
    @staticmethod
    def from_toml(text: str) -> Drive: ...
    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> Drive: ...
    def with_(self, values: Optional[Dict[str, Union[float, int, bool, str]]] = None, /, **kwargs: Union[float, int, bool, str]) -> Drive: ...
    def to_toml(self) -> str: ...
    def commented_toml(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def overrides(self) -> List[str]: ...
    @property
    def defaults_used(self) -> List[str]: ...
    @property
    def calibrations(self) -> List[Tuple[str, str]]: ...
    @property
    def gear_ratio(self) -> float: ...
    def __eq__(self, other: object) -> bool: ...
    @staticmethod
    def _from_pickle(text: str, source: str) -> Drive: ...

class Analysis:
    def to_dict(self) -> Dict[str, Any]: ...
    def deflection_um(self, phi_deg: List[float], z_mm: List[float]) -> List[float]: ...
    @property
    def contact_zones_deg(self) -> List[Tuple[float, float]]: ...

class Model:
    def __init__(self, drive: Drive) -> None: ...
    @property
    def drive(self) -> Drive: ...
    def efficiency(
        self,
        torque_nm: float,
        *,
        progress: Optional[Callable[[int, int], Any]] = None,
        generator_positions: Optional[int] = None,
        branch_steps: Optional[int] = None,
    ) -> Dict[str, Any]: ...
    def analyze(self, torque_nm: float, angle_deg: float = 0.0) -> Analysis: ...
    @property
    def face_nodes_mm(self) -> List[float]: ...
    @property
    def mid_radius_mm(self) -> float: ...

class Study:
    def __init__(
        self,
        base: str,
        fixed: List[str],
        vary: List[Union[str, Tuple[List[str], List[Any]]]],
        hold_interference_mm: Optional[float] = None,
    ) -> None: ...
    def keys(self) -> List[str]: ...
    def points(self) -> List[List[str]]: ...
    def curves(self) -> List[List[int]]: ...
    @staticmethod
    def output_columns() -> List[str]: ...
    def check(self) -> None: ...
    def evaluate(
        self,
        curves: Optional[Sequence[int]] = None,
        threads: int = 0,
        progress: Optional[Callable[[int, int], Any]] = None,
    ) -> List[Tuple[int, List[float], str]]: ...

def fit(
    drive: Drive,
    points_csv: str,
    free: List[Tuple[str, float, float]],
    max_evaluations: int = 200,
    progress: Optional[Callable[[int, int, float], Any]] = None,
) -> Tuple[Dict[str, Any], Drive]: ...
def _time_rust(model: Model, torque_nm: float, repeat: int, angle_deg: Optional[float] = None) -> List[float]: ...
