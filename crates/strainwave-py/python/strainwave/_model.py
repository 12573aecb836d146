"""`Model`, and its results `Efficiency` and `Analysis`."""

from __future__ import annotations

import copy
from typing import Any, Dict, List, Optional, Tuple

from . import _native
from ._native import Drive
from ._progress import ProgressArg, make


class Efficiency:
    """η_H, η_mesh and η at one output torque, averaged over the generator angle.

    The attributes are the keys of `strainwave efficiency --json` (its `drive` block
    aside), units in their names; `to_dict()` gives them as that dict.
    """

    torque_nm: float
    eta_generator: float
    eta_mesh: float
    eta_total: float
    eta_generator_ripple: List[float]
    eta_mesh_ripple: List[float]
    loss_bearing_nm: float
    loss_mesh_nm: float
    driving_torque_nm: float
    driving_torque_virtual_work_nm: float
    driving_torque_error: float
    input_torque_nm: float
    ball_speed_ratio: float
    reduced_radius: str
    reduced_radius_mm: List[float]
    profile_angle_deg: float
    periods_deg: List[float]
    #: One dict per generator position: angle_deg, driving_torque_nm, loss_bearing_nm,
    #: loss_mesh_nm, eta_generator, eta_mesh.
    positions: List[Dict[str, float]]

    def __init__(self, data: Dict[str, Any]):
        self._data = data
        self.__dict__.update(copy.deepcopy(data))

    def to_dict(self) -> Dict[str, Any]:
        """The result as `strainwave efficiency --json` prints it (but its `drive`)."""
        return copy.deepcopy(self._data)

    def __repr__(self) -> str:
        return (
            f"Efficiency(torque_nm={self.torque_nm!r}, eta_generator={self.eta_generator:.6f}, "
            f"eta_mesh={self.eta_mesh:.6f}, eta_total={self.eta_total:.6f})"
        )


class Analysis:
    """The loaded drive at one generator angle: ball loads, the tooth load map, the
    bore pressure, windup and the driving torque.

    Scalars are attributes named as the keys of `strainwave analyze --json`; the
    lists there are here as numpy arrays (`ball_load_n`, `q_n_per_mm`, ...). The
    radial displacement w(φ, z) of the flexspline comes from `deflection_um`.
    """

    torque_nm: float
    angle_deg: float
    cage_angle_deg: float
    driving_torque_nm: float
    driving_torque_traction_nm: float
    driving_torque_virtual_work_nm: float
    driving_torque_error: Optional[float]
    windup_deg: float
    rim_windup_deg: float
    total_tooth_force_n: float
    tooth_torque_nm: float
    strain_energy_j: float
    potential_j: float
    solver: Dict[str, Any]

    _SCALARS = (
        "torque_nm",
        "angle_deg",
        "cage_angle_deg",
        "driving_torque_nm",
        "driving_torque_traction_nm",
        "driving_torque_virtual_work_nm",
        "driving_torque_error",
        "windup_deg",
        "rim_windup_deg",
        "total_tooth_force_n",
        "tooth_torque_nm",
        "strain_energy_j",
        "potential_j",
        "solver",
    )

    def __init__(self, native: "_native.Analysis", face_nodes_mm: List[float]):
        self._native = native
        self._data = native.to_dict()
        self._face_nodes_mm = face_nodes_mm
        for k in self._SCALARS:
            setattr(self, k, copy.deepcopy(self._data[k]))

    def to_dict(self) -> Dict[str, Any]:
        """The analysis as `strainwave analyze --json` prints it (but its `drive`,
        `branches` and `plots`)."""
        return copy.deepcopy(self._data)

    def _column(self, part: str, key: str):
        import numpy as np

        return np.array([x[key] for x in self._data[part]], dtype=float)

    # The balls, in cage order.
    @property
    def ball_angle_deg(self):
        """Ball angles from the major axis, degrees in [0, 360)."""
        return self._column("balls", "angle_deg")

    @property
    def ball_load_n(self):
        """Normal load of each ball, N."""
        return self._column("balls", "load_n")

    @property
    def ball_deflection_um(self):
        """Hertz approach of each ball, µm."""
        return self._column("balls", "deflection_um")

    # The loaded flanks, ordered by angle from the major axis.
    @property
    def tooth_index(self):
        """Tooth index k of each loaded flank (tooth 0 starts on the major axis)."""
        import numpy as np

        return np.array([t["index"] for t in self._data["teeth"]], dtype=np.int64)

    @property
    def tooth_flank(self) -> List[str]:
        """`working` or `opposite`, for each loaded flank."""
        return [t["flank"] for t in self._data["teeth"]]

    @property
    def tooth_angle_deg(self):
        """Angle of each loaded flank's tooth from the major axis, degrees."""
        return self._column("teeth", "angle_deg")

    @property
    def tooth_force_n(self):
        """Resultant of each loaded flank, N."""
        return self._column("teeth", "force_n")

    @property
    def z_mm(self):
        """The face nodes along the face width, from the front face, mm (the columns
        of `q_n_per_mm`)."""
        import numpy as np

        teeth = self._data["teeth"]
        if teeth:
            return np.array([s["z_mm"] for s in teeth[0]["samples"]], dtype=float)
        return np.array(self._face_nodes_mm, dtype=float)

    @property
    def q_n_per_mm(self):
        """The tooth load map q(flank, z): line load, N/mm, one row per loaded flank
        (as `tooth_index`), one column per face node (as `z_mm`)."""
        import numpy as np

        teeth = self._data["teeth"]
        n = max((len(t["samples"]) for t in teeth), default=len(self._face_nodes_mm))
        q = np.full((len(teeth), n), np.nan)
        for i, t in enumerate(teeth):
            for j, s in enumerate(t["samples"]):
                q[i, j] = s["load_n_per_mm"]
        return q

    @property
    def bore_angle_deg(self):
        """Angles of the bore hats, degrees."""
        return self._column("bore_contact", "angle_deg")

    @property
    def bore_pressure_n_per_mm(self):
        """Bore line pressure at each bore hat, N/mm."""
        return self._column("bore_contact", "pressure_n_per_mm")

    @property
    def contact_zone_deg(self) -> List[Tuple[float, float]]:
        """Mesh zones: (first, last) tooth angles of each run of loaded teeth, degrees."""
        return [tuple(z) for z in self._data["contact_zone_deg"]]  # type: ignore[misc]

    @property
    def flexspline_net_force_n(self):
        import numpy as np

        return np.array(self._data["flexspline_net_force_n"], dtype=float)

    @property
    def outer_ring_net_force_n(self):
        import numpy as np

        return np.array(self._data["outer_ring_net_force_n"], dtype=float)

    def deflection_um(self, phi_deg, z_mm):
        """w(φ, z): the radial displacement of the flexspline's mid-surface, µm, at
        angle `phi_deg` from the major axis and `z_mm` from the front face. The
        arguments broadcast as numpy arrays do (`deflection_um(phi[:, None], z[None, :])`
        is the map over φ × z)."""
        import numpy as np

        p, z = np.broadcast_arrays(np.asarray(phi_deg, dtype=float), np.asarray(z_mm, dtype=float))
        w = self._native.deflection_um(p.ravel().tolist(), z.ravel().tolist())
        out = np.array(w, dtype=float).reshape(p.shape)
        return out if out.ndim else float(out)

    def w_map(self, phi_deg=None, z_mm=None):
        """(phi_deg, z_mm, w_um) with w_um[i, j] = w(phi_deg[i], z_mm[j]); by default
        every degree of the circumference and the face nodes."""
        import numpy as np

        phi = np.arange(0.0, 360.0, 1.0) if phi_deg is None else np.asarray(phi_deg, dtype=float)
        z = self.z_mm if z_mm is None else np.asarray(z_mm, dtype=float)
        return phi, z, self.deflection_um(phi[:, None], z[None, :])

    def __repr__(self) -> str:
        return (
            f"Analysis(torque_nm={self.torque_nm!r}, angle_deg={self.angle_deg!r}, "
            f"driving_torque_nm={self.driving_torque_nm:.6g}, balls={len(self._data['balls'])}, "
            f"loaded_flanks={len(self._data['teeth'])})"
        )


class Model:
    """Everything of a drive that does not depend on the load or the generator angle
    (geometry, the sized cam, the elastic responses). Build it once and ask it for as
    many torques and angles as needed. Building and every solve release the GIL."""

    def __init__(self, drive: Drive):
        if not isinstance(drive, Drive):
            raise TypeError(f"Model takes a strainwave.Drive, not {type(drive).__name__}")
        self._native = _native.Model(drive)
        self.drive: Drive = drive

    def efficiency(
        self,
        torque_nm: float,
        *,
        progress: ProgressArg = None,
        generator_positions: Optional[int] = None,
        branch_steps: Optional[int] = None,
    ) -> Efficiency:
        """η_H, η_mesh and η under output torque `torque_nm` (N·m), averaged over the
        generator angle. `generator_positions` and `branch_steps` override the drive's
        `numerics.*` keys of that name for this call."""
        cb, close = make(progress, "states (two per generator position)")
        try:
            d = self._native.efficiency(
                float(torque_nm),
                progress=cb,
                generator_positions=generator_positions,
                branch_steps=branch_steps,
            )
        finally:
            close()
        return Efficiency(d)

    def analyze(self, torque_nm: float, angle_deg: float = 0.0) -> Analysis:
        """The loaded drive under output torque `torque_nm` (N·m) at generator angle
        `angle_deg` (degrees), solved from the generator alone."""
        a = self._native.analyze(float(torque_nm), float(angle_deg))
        return Analysis(a, self._native.face_nodes_mm)

    @property
    def face_nodes_mm(self) -> List[float]:
        """The face nodes along the face width, from the front face, mm."""
        return self._native.face_nodes_mm

    def __repr__(self) -> str:
        return f"Model({self.drive!r})"
