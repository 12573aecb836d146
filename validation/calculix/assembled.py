#!/usr/bin/env python3
"""Finite-element check (CalculiX) of the assembled, unloaded wave generator and flexspline.

What
    The unloaded drive of `strainwave deform` (preset paper-1, bare rim,
    `flexspline.teeth_rule=none`): a rigid four-force cam, 24 balls, the bearing's outer
    ring and the flexspline cup, solved in 3D with CalculiX and compared with the Rust
    model (`flexspline.model=revolution` and `semi-momentless`). Readings: the
    flexspline's radial displacement w on the major axis (phi = 0) at the front face
    z = 0, at the ball plane z_b = 15 mm and along z; each ball's load; where the outer
    ring lifts off the flexspline bore (rows across the ring's width); statics.

How
    * Flexspline: the cup of `shell_response.py` (imported from it: mesh, helpers),
      R = 79.08 mm, bare rim h0 = 3.16 mm over z in [0, 30], wall 1.6 mm to L = 58 mm,
      round-section end (u_r = u_phi = 0 at z = L), C3D20R, quarter model
      0 <= phi <= 90 deg with symmetry planes, every node in a cylindrical *TRANSFORM.
    * Outer ring: a solid ring r in [74.5, 77.5] mm (the groove is not modelled),
      z in [3, 27] mm, C3D20R, same quarter; its nodes coincide with the bore's.
    * Balls: at 15 deg; the quarter holds 0, 15, ..., 90 deg (the two on the symmetry
      planes carry half the law on half a patch). P = K delta^1.5 for delta > 0,
      K = 1.115e10 N/m^1.5, delta = A f(theta_j) - (the ring's mean u_r over a patch
      z_b +- 2 mm, theta_j +- 2.5 deg, consistent weights of a uniform pressure, an
      *EQUATION to an auxiliary node). A and f from the Rust JSON (`cam_amplitude_mm`,
      `cam_profile`).
    * Every ccx run is LINEAR. Each ball is a linear spring (SPRING1 on its auxiliary
      node, which has no *TRANSFORM) of secant stiffness k_j; the cam's displacement
      enters as the force k_j A f on that node (exactly a spring to a ground moved by
      the cam). The ball force is k_j delta_j. Why not SPRING2 with a moved ground node
      and a nonlinear table: see `spring_checks.py` (ccx 2.20 does not carry a
      prescribed displacement through SPRING2, ignores *TRANSFORM for it, and its
      nonlinear table is off by 18 %).
    * Ring <-> bore: frictionless, unilateral, zero initial gap, a penalty at the 3 x 3
      Gauss points of each pair of coincident faces (an *EQUATION puts
      sqrt(penalty area) gap on an auxiliary node with a unit SPRING1), active where
      the gap closed on the last pass.
    * The fixed point, in Python: after each pass k_j <- share K^(2/3) P_j^(1/3),
      0 where delta_j <= 0, and the active set from the gaps; until the set is settled
      and |k delta - K delta^1.5| <= 0.1 % of the largest load. A finer mesh starts from
      the previous mesh's solution.
    * Checks: the statics of the ring and of the flexspline with every force (balls,
      contact, symmetry-plane and end reactions); ccx's own surface-to-surface contact
      with the converged springs (coarse mesh); a run with the semi-momentless model's
      cam; the cage at 7.5 deg (no ball on a symmetry plane); the ball-patch size.
    * Meshes: coarse, main (every size halved), fine (dz and the angle halved again).

Usage
    python3 validation/calculix/assembled.py [--workdir DIR] [--mesh coarse,main,fine]
        [--no-doc] [--no-reuse] [--quick] [--strainwave PATH] [--budget S] ...
    (--help lists all options)

    --workdir DIR      keep the decks and ccx output in DIR and reuse finished solves
                       whose deck is unchanged (default: a temporary directory,
                       removed afterwards; validation/calculix/out/ is git-ignored)
    --mesh LIST        the meshes, coarse to fine
    --quick            the coarse mesh only, no side studies

    Needs Python 3 (standard library only), CalculiX `ccx` (Debian: apt-get install
    calculix-ccx) and the strainwave binary (cargo build --release -p strainwave-cli).
    ccx runs with OMP_NUM_THREADS=1 under `nice -n 10`. The ccx seconds per mesh are on
    the docs page.
    Exit status: 0 all checks passed and the acceptance (front-face w and the ball
    loads of the shell of revolution within 5 % of FE) holds; 1 a check or the
    acceptance failed (printed as warnings); 2 ccx or the strainwave binary missing.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import shell_response as sr  # noqa: E402  (the flexspline mesh and the ccx helpers)

PI = math.pi
TOL = 1e-6

# The flexspline (as shell_response.py) and the bearing of paper-1 (mm, N, MPa)
R, H0, H1, B = sr.R, sr.H0, sr.H1, sr.B
L = 58.0
E_FS, NU_FS = 2.1e5, 0.3  # flexspline.young_modulus_mpa, poisson_ratio
E_BR, NU_BR = 2.08e5, 0.3  # bearing.young_modulus_mpa, poisson_ratio
R_BORE = R - H0 / 2  # 77.5: the flexspline bore = the ring's outer surface
T_RING = 3.0  # outer ring thickness under the groove
R_IN = R_BORE - T_RING  # 74.5: the ring's inner surface (the raceway, no groove)
ZB = 15.0  # ball plane
BW = 24.0  # bearing width
Z0_RING, Z1_RING = ZB - BW / 2, ZB + BW / 2  # 3, 27
N_BALLS = 24
K_SI = 1.115e10  # N/m^1.5, two Hertz contacts in series
K_BALL = K_SI * 1e-3 ** 1.5  # N/mm^1.5
PATCH_DZ = 2.0  # the ball patch: z_b +- 2 mm
PATCH_DPHI = 2.5  # and theta_j +- 2.5 deg
PENALTY = 1.0e6  # contact: N/mm^3
SIGMA_INF = 1.0e-3  # contact: tension at large clearance, MPa
ROWS = [3.0, 7.0, 15.0, 23.0, 27.0]  # z of the gap readings (edges, the model's rows)
MODEL_ROWS = [7.0, 15.0, 23.0]
ACCEPT = 0.05
MODELS = ["revolution", "semi-momentless"]


@dataclass
class Mesh:
    name: str
    dz: float
    nphi: int  # elements over the quarter
    nh1: int  # flexspline: through h1 (rim nh1 + 2)
    nring: int  # through the ring

    @property
    def label(self) -> str:
        return (f"dz {self.dz:g} mm, {90.0 / self.nphi:g}°, {self.nh1}/{self.nh1 + 2} "
                f"layers through h1/h0, {self.nring} through the ring")


MESHES = {
    "coarse": Mesh("coarse", 4.0, 18, 1, 1),
    "main": Mesh("main", 2.0, 36, 2, 2),
    "fine-around": Mesh("fine-around", 2.0, 72, 2, 2),
    "fine": Mesh("fine", 1.0, 72, 2, 2),
    # through the thickness only: the main mesh with 3/5 layers and 4 through the ring
    "main-thick": Mesh("main-thick", 2.0, 36, 3, 4),
}


# --------------------------------------------------------------------------------------
# The Rust model
# --------------------------------------------------------------------------------------
@dataclass
class Rust:
    model: str
    seconds: float
    data: dict
    args: list[str]
    cage: float = 0.0

    @property
    def amplitude(self) -> float:
        return float(self.data["cam_amplitude_mm"])

    def cam(self, theta_deg: float) -> float:
        """The cam's radial deviation (mm) at theta, interpolated in the profile."""
        pts = sorted((float(p["angle_deg"]) % 360.0, float(p["radial_deviation_mm"]))
                     for p in self.data["cam_profile"])
        pts = pts + [(pts[0][0] + 360.0, pts[0][1])]
        t = theta_deg % 360.0
        for (a0, v0), (a1, v1) in zip(pts, pts[1:]):
            if a0 - 1e-9 <= t <= a1 + 1e-9:
                return v0 + (v1 - v0) * (t - a0) / (a1 - a0) if a1 > a0 else v0
        return pts[0][1]

    def w(self, z: float, theta: float = 0.0) -> float:
        secs = sorted(self.data["sections"], key=lambda s: s["z_mm"])

        def at(sec):
            return next(float(x["w_mm"]) for x in sec["samples"]
                        if abs(float(x["angle_deg"]) - theta) < 1e-6)
        for s0, s1 in zip(secs, secs[1:]):
            if s0["z_mm"] - 1e-9 <= z <= s1["z_mm"] + 1e-9:
                t = (z - s0["z_mm"]) / (s1["z_mm"] - s0["z_mm"])
                return at(s0) + t * (at(s1) - at(s0))
        return float("nan")

    def ball_deflection(self, theta: float) -> float:
        """The model's ball approach, mm."""
        return next(1e-3 * float(b["deflection_um"]) for b in self.data["balls"]
                    if abs((float(b["angle_deg"]) - theta + 180) % 360 - 180) < 1e-6)

    def ball_load(self, theta: float) -> float:
        return next(float(b["load_n"]) for b in self.data["balls"]
                    if abs((float(b["angle_deg"]) - theta + 180) % 360 - 180) < 1e-6)

    def lift_off(self, z: float) -> list[tuple[float, float]]:
        for r in self.data["bore_rows"]:
            if abs(float(r["z_mm"]) - z) < 1e-6:
                return [tuple(x) for x in r["lift_off_deg"]]
        return []


def run_rust(exe: str, model: str, cage: float = 0.0, extra: tuple[str, ...] = ()) -> Rust:
    # The FE cup's length and ball plane, whatever the model's defaults (the default
    # length is a calibration that may move).
    args = [exe, "deform", "--preset", "paper-1", "--set", "flexspline.teeth_rule=none",
            "--set", f"flexspline.model={model}",
            "--set", f"flexspline.length_mm={L}", "--set", f"flexspline.bearing_position_mm={ZB}",
            "--step-deg", "1", "--json"]
    for e in extra:
        args += ["--set", e]
    if cage:
        args += ["--cage-angle-deg", f"{cage:g}"]
    t0 = time.perf_counter()
    proc = subprocess.run(args, capture_output=True, text=True, timeout=600)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"strainwave failed: {' '.join(args)}\n{proc.stderr[-2000:]}")
    return Rust(model, dt, json.loads(proc.stdout), args[1:], cage)


# --------------------------------------------------------------------------------------
# The mesh: the cup of shell_response.py plus the ring, the balls
# --------------------------------------------------------------------------------------
class Cup(sr.Model):
    """The flexspline of shell_response.py with extra axial break points at the ring's
    edges and the ball patch, so that the ring's and the bore's nodes coincide."""

    def _zbreaks(self, end: float) -> list[float]:
        return sr.divisions([0.0, Z0_RING, ZB - PATCH_DZ, ZB, ZB + PATCH_DZ, Z1_RING, B, end],
                            self.spec.dz)


class Assembly:
    def __init__(self, mesh: Mesh, rust: Rust, patch: tuple[float, float] = (PATCH_DZ, PATCH_DPHI)):
        self.mesh, self.rust = mesh, rust
        self.patch_dz, self.patch_dphi = patch
        case = sr.Case("assembled", length=L, zb=ZB, arc_deg=10.0, over="face", ball="free")
        spec = sr.MeshSpec(dz=mesh.dz, nphi=mesh.nphi, nh1=mesh.nh1)
        m = Cup(case, spec, sr.DEFAULT_HUB, sr.DEFAULT_TPLATE, 1.0)
        self.m = m
        self.flex_nodes = set(m.cyl)
        self.phis = m.phis  # quadratic node angles
        # ring
        rr = [R_IN + T_RING * q / mesh.nring for q in range(mesh.nring + 1)]
        zz = sr.divisions([Z0_RING, ZB - PATCH_DZ, ZB, ZB + PATCH_DZ, Z1_RING], mesh.dz)
        rq, zq = sr.quad_lines(rr), sr.quad_lines(zz)
        self.ring_elems: list[list[int]] = []
        # faces parametrised (phi, z) in shape8 order: (element index, nodes, phi0, phi1, z0, z1)
        self.ring_outer: list[tuple[int, list[int], float, float, float, float]] = []
        self.ring_inner: list[tuple[int, list[int], float, float, float, float]] = []
        for cz in range(len(zz) - 1):
            for ca in range(len(rr) - 1):
                for cb in range(m.nq):
                    i0, j0, k0 = 2 * ca, 2 * cb, 2 * cz
                    n, conn = sr.brick20(lambda ijk, r, p, z: m.node(("ring", *ijk), r, p, z),
                                         (i0, j0, k0), rq, self.phis, zq)
                    idx = len(self.ring_elems)
                    self.ring_elems.append(conn)

                    def face(i):
                        return [n[(i, 0, 0)], n[(i, 2, 0)], n[(i, 2, 2)], n[(i, 0, 2)],
                                n[(i, 1, 0)], n[(i, 2, 1)], n[(i, 1, 2)], n[(i, 0, 1)]]
                    ext = (self.phis[j0], self.phis[j0 + 2], zz[cz], zz[cz + 1])
                    if ca == len(rr) - 2:
                        self.ring_outer.append((idx, face(2), *ext))
                    if ca == 0:
                        self.ring_inner.append((idx, face(0), *ext))
        self.ring_nodes = set(m.cyl) - self.flex_nodes
        # the bore nodes that coincide with the ring's outer-face nodes
        at: dict[tuple, int] = {}
        for nid in self.flex_nodes:
            r, p, z = m.cyl[nid]
            if abs(r - R_BORE) < TOL:
                at[(round(p, 9), round(z, 6))] = nid
        # contact points: 3 x 3 Gauss points on every ring-outer / bore face pair
        self.cpoints = []  # (ring nodes, bore nodes, shape values, area, phi, z, face index)
        for fi, (_, fr, u0, u1, v0, v1) in enumerate(self.ring_outer):
            fb = [at[(round(m.cyl[q][1], 9), round(m.cyl[q][2], 6))] for q in fr]
            for gx, wx in GAUSS3:
                for gy, wy in GAUSS3:
                    area = wx * wy * 0.25 * (u1 - u0) * (v1 - v0) * R_BORE
                    ph, z = 0.5 * (u0 + u1) + 0.5 * (u1 - u0) * gx, 0.5 * (v0 + v1) + 0.5 * (v1 - v0) * gy
                    self.cpoints.append((fr, fb, sr.shape8(gx, gy), area, ph, z, fi))
        # balls: an auxiliary node each (no *TRANSFORM), tied to the patch's mean u_r
        self.balls = []  # (theta_deg, share, aux node, weights)
        # the balls in the quarter (cage angle: ball 0's angle from the major axis, as
        # `--cage-angle-deg`); one on a symmetry plane carries half the law
        cage = rust.cage % 15.0
        for j in range(N_BALLS // 4 + 1):
            th = cage + 15.0 * j
            if th > 90.0 + 1e-9:
                break
            share = 0.5 if (abs(th) < 1e-9 or abs(th - 90.0) < 1e-9) else 1.0
            aux = m.node(("ball", j), R_IN, math.radians(th), ZB)
            self.balls.append((th, share, aux, self.patch_weights(th)))
        self.caux = [m.node(("cp", i), R_BORE, c[4], c[5]) for i, c in enumerate(self.cpoints)]
        self.aux_nodes = {b[2] for b in self.balls} | set(self.caux)

    def patch_weights(self, th: float) -> dict[int, float]:
        """Consistent nodal weights (summing to 1) of a uniform radial pressure over
        |z - z_b| <= patch_dz, |phi - theta| <= patch_dphi (clipped to the quarter)."""
        p0 = max(0.0, math.radians(th - self.patch_dphi))
        p1 = min(PI / 2, math.radians(th + self.patch_dphi))
        z0, z1 = ZB - self.patch_dz, ZB + self.patch_dz
        w: dict[int, float] = {}
        for _, face, u0, u1, v0, v1 in self.ring_inner:
            a0, a1 = max(u0, p0), min(u1, p1)
            b0, b1 = max(v0, z0), min(v1, z1)
            if a1 - a0 < 1e-12 or b1 - b0 < 1e-12:
                continue
            jac = 0.25 * (a1 - a0) * (b1 - b0)
            for gx, wx in sr.GAUSS4:
                u = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * gx
                x = (2 * u - u0 - u1) / (u1 - u0)
                for gy, wy in sr.GAUSS4:
                    v = 0.5 * (b0 + b1) + 0.5 * (b1 - b0) * gy
                    y = (2 * v - v0 - v1) / (v1 - v0)
                    for nid, nn in zip(face, sr.shape8(x, y)):
                        w[nid] = w.get(nid, 0.0) + nn * wx * wy * jac
        tot = sum(w.values())
        return {n: v / tot for n, v in w.items() if abs(v / tot) > 1e-12}


GAUSS3 = [(-math.sqrt(0.6), 5.0 / 9.0), (0.0, 8.0 / 9.0), (math.sqrt(0.6), 5.0 / 9.0)]


def _equation(terms: list[tuple[int, int, float]]) -> list[str]:
    out = [str(len(terms))]
    for s in range(0, len(terms), 4):
        out.append(", ".join(f"{n}, {d}, {c:.12g}" for n, d, c in terms[s:s + 4]))
    return out


# the supports and the local DOFs (1 r, 2 phi, 3 z) they fix
SUPPORTS = {"FSYM0": (2,), "FSYM90": (2,), "RSYM0": (2,), "RSYM90": (2,), "ROUND": (1, 2),
            "ZFIX": (3,), "RZFIX": (3,)}


def write_deck(a: Assembly, path: Path, k_balls: list[float], active: set[int],
               contact: str = "penalty") -> dict[str, list[int]]:
    """One linear solve: ball j is a linear spring of stiffness k_balls[j] (N/mm, the
    quarter's share) from the patch's mean u_r to a ground moved by the cam, written as
    a SPRING1 on an auxiliary node plus the force k g on it; the ring <-> bore contact is
    a penalty at the active Gauss points (contact="penalty"), or ccx's own
    surface-to-surface contact (contact="ccx", then the step is nonlinear)."""
    m = a.m
    out = [f"** strainwave assembled wave generator + flexspline, {a.mesh.label}, "
           f"cam of `{a.rust.model}`, contact {contact}"]
    out.append("*NODE, NSET=NALL")
    for nid in sorted(m.cyl):
        r, p, z = m.cyl[nid]
        out.append(f"{nid}, {r * math.cos(p):.12g}, {r * math.sin(p):.12g}, {z:.12g}")
    eid = 0
    first: dict[str, int] = {}

    def elems(name: str, conns: list[list[int]]) -> None:
        nonlocal eid
        out.append(f"*ELEMENT, TYPE=C3D20R, ELSET={name}")
        first[name] = eid + 1
        for conn in conns:
            eid += 1
            out.append(f"{eid}, " + ", ".join(map(str, conn[:10])) + ",")
            out.append(", ".join(map(str, conn[10:])))

    for name in m.elsets:
        elems(name, m.elsets[name])
    elems("RING", [e[:] for e in a.ring_elems])
    springs: list[tuple[str, int, float]] = []  # (elset, node, k)
    for j, (th, share, aux, _) in enumerate(a.balls):
        if k_balls[j] > 0:
            springs.append((f"BALL{j}", aux, k_balls[j]))
    cp_used = sorted(active) if contact == "penalty" else []
    for name, node, k in springs:
        eid += 1
        out.append(f"*ELEMENT, TYPE=SPRING1, ELSET={name}")
        out.append(f"{eid}, {node}")
    if cp_used:
        out.append("*ELEMENT, TYPE=SPRING1, ELSET=CPEN")
        for i in cp_used:
            eid += 1
            out.append(f"{eid}, {a.caux[i]}")

    cyl = m.cyl
    flex, ring = a.flex_nodes, a.ring_nodes
    patch = sorted({n for b in a.balls for n in b[3]})
    face_nodes = sorted({n for c in a.cpoints for n in c[0] + c[1]})
    sets: dict[str, list[int]] = {
        "GEN0": sorted(n for n in flex if abs(cyl[n][1]) < TOL and abs(cyl[n][0] - R) < TOL),
        "FSYM0": sorted(n for n in flex if abs(cyl[n][1]) < TOL),
        "FSYM90": sorted(n for n in flex if abs(cyl[n][1] - PI / 2) < TOL),
        "RSYM0": sorted(n for n in ring if abs(cyl[n][1]) < TOL),
        "RSYM90": sorted(n for n in ring if abs(cyl[n][1] - PI / 2) < TOL),
        "ROUND": sorted(n for n in flex if abs(cyl[n][2] - L) < TOL),
        "ZFIX": sorted(n for n in flex if abs(cyl[n][2] - L) < TOL and abs(cyl[n][1]) < TOL
                       and abs(cyl[n][0] - R) < TOL),
        "RZFIX": sorted(n for n in ring if abs(cyl[n][2] - ZB) < TOL and abs(cyl[n][1]) < TOL
                        and abs(cyl[n][0] - R_BORE) < TOL),
        "PATCH": patch,
        "FACES": face_nodes,
        "AUX": sorted(a.aux_nodes),
    }
    a.sets = sets
    for k, v in sets.items():
        out.append(f"*NSET, NSET={k}")
        out.append(sr._lines(v))
    # (r, phi, z) at every node of the solids; the auxiliary nodes stay global
    out.append("*NSET, NSET=NCYL")
    out.append(sr._lines(sorted(set(cyl) - a.aux_nodes)))
    out.append("*TRANSFORM, NSET=NCYL, TYPE=C")
    out.append("0., 0., 0., 0., 0., 1.")
    out.append("*MATERIAL, NAME=FS")
    out.append("*ELASTIC")
    out.append(f"{E_FS:.6g}, {NU_FS:.6g}")
    out.append("*MATERIAL, NAME=BR")
    out.append("*ELASTIC")
    out.append(f"{E_BR:.6g}, {NU_BR:.6g}")
    for name in m.elsets:
        out.append(f"*SOLID SECTION, ELSET={name}, MATERIAL=FS")
    out.append("*SOLID SECTION, ELSET=RING, MATERIAL=BR")
    for name, node, k in springs:
        out.append(f"*SPRING, ELSET={name}")
        out.append("1")
        out.append(f"{k:.12g}")
    if cp_used:
        out.append("*SPRING, ELSET=CPEN")
        out.append("1")
        out.append("1.")
    if contact == "ccx":
        out.append("*SURFACE, NAME=SRING, TYPE=ELEMENT")
        out += [f"{first['RING'] + f[0]}, S4" for f in a.ring_outer]
        bore = [i for i, conn in enumerate(m.elsets["RIM"])
                if abs(m.cyl[conn[0]][0] - R_BORE) < TOL]
        out.append("*SURFACE, NAME=SBORE, TYPE=ELEMENT")
        out += [f"{first['RIM'] + i}, S6" for i in bore]
        out.append("*SURFACE INTERACTION, NAME=SI")
        out.append("*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR")
        out.append(f"{PENALTY:.6g}, {SIGMA_INF:.6g}")
        out.append("*CONTACT PAIR, INTERACTION=SI, TYPE=SURFACE TO SURFACE")
        out.append("SRING, SBORE")
    out.append("*EQUATION")
    # balls: u_x(aux) = sum w_i u_r(i) over the patch
    for j, (th, share, aux, w) in enumerate(a.balls):
        if k_balls[j] > 0:
            out += _equation([(aux, 1, 1.0)] + [(n, 1, -v) for n, v in sorted(w.items())])
    # contact points: u_x(aux) = s (gap), gap = sum N_i (u_r(bore_i) - u_r(ring_i)),
    # s = sqrt(penalty * area), so the unit spring stores penalty * area * gap^2 / 2
    for i in cp_used:
        fr, fb, nn, area, _, _, _ = a.cpoints[i]
        sc = math.sqrt(PENALTY * area)
        terms = [(a.caux[i], 1, 1.0)]
        terms += [(q, 1, -sc * v) for q, v in zip(fb, nn) if abs(v) > 1e-14]
        terms += [(q, 1, sc * v) for q, v in zip(fr, nn) if abs(v) > 1e-14]
        out += _equation(terms)
    out.append("*BOUNDARY")
    out += ["FSYM0, 2, 2", "FSYM90, 2, 2", "RSYM0, 2, 2", "RSYM90, 2, 2",
            "ROUND, 1, 2", "ZFIX, 3, 3", "RZFIX, 3, 3", "AUX, 2, 3"]
    used = {node for _, node, _ in springs} | {a.caux[i] for i in cp_used}
    idle = sorted(a.aux_nodes - used)
    if idle:
        out.append("*NSET, NSET=IDLE")
        out.append(sr._lines(idle))
        out.append("*BOUNDARY")
        out.append("IDLE, 1, 1")
    if contact == "ccx":
        out.append("*STEP, INC=1000")
        out.append("*STATIC")
        out.append("0.25, 1., 1e-5, 0.5")
    else:
        out.append("*STEP")
        out.append("*STATIC")
    if springs:
        out.append("*CLOAD")
        for j, (th, share, aux, _) in enumerate(a.balls):
            if k_balls[j] > 0:
                out.append(f"{aux}, 1, {k_balls[j] * a.rust.cam(th):.12g}")
    for k in ("GEN0", "PATCH", "FACES", "AUX"):
        out.append(f"*NODE PRINT, NSET={k}, GLOBAL=YES")
        out.append("U")
    out.append("*NSET, NSET=SUPP")
    out.append(sr._lines(sorted(set().union(*(sets[k] for k in SUPPORTS)))))
    out.append("*NODE PRINT, NSET=SUPP, GLOBAL=YES")
    out.append("RF")
    if contact == "ccx":
        out.append("*CONTACT PRINT")
        out.append("CSTR")
    out.append("*END STEP")
    path.write_text("\n".join(out) + "\n")
    return sets


# --------------------------------------------------------------------------------------
# Solving and reading
# --------------------------------------------------------------------------------------
def read_last(path: Path) -> dict[tuple[str, str], list[list[float]]]:
    """The blocks of the last increment of a .dat: (kind, set) -> rows of numbers.
    kind: displacements | forces | total force | contact stress."""
    blocks: dict[tuple[str, str], list[list[float]]] = {}
    cur = None
    for line in path.read_text().splitlines():
        st = line.strip()
        if not st:
            continue
        mo = re.match(r"(displacements|forces|total force|contact stress) \(.*?\) for "
                      r"(?:set (\S+)|all contact elements)", st)
        if mo:
            key = (mo.group(1), mo.group(2) or "contact")
            blocks[key] = []
            cur = key
            continue
        if st[0].isalpha():
            cur = None
            continue
        if cur:
            blocks[cur].append([float(x) for x in re.findall(sr.FLOAT, st)])
    return blocks


@dataclass
class Result:
    mesh: Mesh
    model: str  # the Rust model whose cam was used
    seconds: float  # ccx seconds, all passes
    reused: bool
    n_nodes: int
    n_elem: int
    passes: int
    history: list[dict]  # per pass: changed contact points, largest ball-law mismatch
    w: list[tuple[float, float]]  # (z, w) on phi = 0, mid-surface
    balls: list[dict]  # theta, share, k, delta (mm), P = k delta / share (full ball), law
    press: dict[float, list[tuple[float, float]]]  # row z -> (phi deg, mean face pressure)
    statics: dict[str, tuple[float, float, float]]
    max_pen: float  # largest penetration (mm)
    converged: bool
    patch: tuple[float, float]
    cp_state: list = field(default_factory=list)  # (phi, z, active) per contact point
    ccx_check: "dict | None" = None  # ccx's own contact with the converged springs

    def w_at(self, z: float) -> float:
        return sr.Result.w_at(self, z)  # type: ignore[arg-type]

    @property
    def w0(self) -> float:
        return self.w[0][1]

    def ball(self, th: float) -> dict:
        return next(b for b in self.balls if abs(b["theta"] - th) < 1e-9)


MAX_PASSES = 40
FLIP_TOL = 1e-4  # contact points still flipping carry at most this share of the contact force
BALL_TOL = 1e-3  # the ball loads: |k delta - K delta^1.5| / largest load, and their change


def initial_stiffness(a: Assembly) -> list[float]:
    """A starting guess from the Rust model's loads: k = share K^(2/3) P^(1/3), the
    secant stiffness at the model's approach; unloaded balls start without a spring."""
    ks = []
    for th, share, _, _ in a.balls:
        p = a.rust.ball_load(th)
        ks.append(share * K_BALL ** (2 / 3) * p ** (1 / 3) if p > 0 else 0.0)
    return ks


def solve(mesh: Mesh, rust: Rust, workdir: Path, reuse: bool,
          patch: tuple[float, float] = (PATCH_DZ, PATCH_DPHI), tag: str = "",
          ccx_contact_check: bool = False, start: "Result | None" = None,
          budget: float = float("inf")) -> Result:
    """The fixed point: each pass is a linear ccx solve with the balls' secant springs
    and the contact points of the last pass active; then k_j = share K^(2/3) P_j^(1/3)
    (the secant of the law at the approach that P_j needs, which is the stiff-spring
    limit of the fixed point and converges in a few passes), a point is active where
    the gap closed. Stops when the active set is unchanged (or the points that still
    flip, typically one point at a contact edge whose gap is ~0, would carry or drop at
    most FLIP_TOL of the contact force) and k delta matches the law to BALL_TOL of the
    largest load. `start`: a converged result (another mesh or cam)
    whose springs and contact state (nearest point) start the iteration; otherwise the
    Rust model's loads and a fully closed contact."""
    a = Assembly(mesh, rust, patch)
    cyl = a.m.cyl
    job0 = f"asm_{mesh.name}_{rust.model}{tag}"
    if start is None:
        ks = initial_stiffness(a)
        active = set(range(len(a.cpoints)))
    else:
        same = [b["theta"] for b in start.balls] == [b[0] for b in a.balls]
        ks = [b["k"] for b in start.balls] if same else initial_stiffness(a)
        active = set()
        for i, c in enumerate(a.cpoints):
            near = min(start.cp_state,
                       key=lambda q: (R_BORE * (q[0] - c[4])) ** 2 + (q[1] - c[5]) ** 2)
            if near[2]:
                active.add(i)
    history = []
    total, all_reused = 0.0, True
    converged = False
    for it in range(1, MAX_PASSES + 1):
        job = f"{job0}_p{it:02d}"
        dt, reused = _run(a, workdir, job, ks, active, reuse)
        total += dt
        all_reused &= reused
        blk = read_last(workdir / f"{job}.dat")
        ev = evaluate(a, blk, ks, active)
        pmax = max(max(b["p"] for b in ev["balls"]), 1e-9)
        mism = max(abs(b["p"] - b["law"]) for b in ev["balls"]) / pmax
        new_active = {i for i, g in enumerate(ev["gaps"]) if g < 0.0}
        flips = new_active ^ active
        changed = len(flips)
        # the force the flipping points would carry or drop, against the whole contact
        f_flip = sum(PENALTY * abs(ev["gaps"][i]) * a.cpoints[i][3] for i in flips)
        f_all = sum(PENALTY * max(-ev["gaps"][i], 0.0) * a.cpoints[i][3] for i in active)
        history.append({"pass": it, "changed": changed, "mismatch": mism, "seconds": dt,
                        "flip": f_flip / max(f_all, 1e-9),
                        "loads": [b["p"] for b in ev["balls"]]})
        print(f"    pass {it}: {dt:.0f} s{' (reused)' if reused else ''}, contact points "
              f"changed {changed} ({100 * f_flip / max(f_all, 1e-9):.4f} % of the contact "
              f"force), ball-law mismatch {100 * mism:.3f} %", file=sys.stderr, flush=True)
        if (changed == 0 or f_flip <= FLIP_TOL * f_all) and mism <= BALL_TOL:
            converged = True
            break
        new_ks = []
        for (th, share, _, _), b, k in zip(a.balls, ev["balls"], ks):
            if b["delta"] <= 0:
                new_ks.append(0.0)
            elif k <= 0 or b["p"] <= 0:
                new_ks.append(share * K_BALL * b["delta"] ** 0.5)
            else:
                new_ks.append(share * K_BALL ** (2 / 3) * b["p"] ** (1 / 3))
        ks, active = new_ks, new_active
        if total > budget:
            print(f"    stopped: {total:.0f} ccx seconds > the budget {budget:.0f}",
                  file=sys.stderr, flush=True)
            break
    if ccx_contact_check:
        # ccx's own contact with the converged ball springs: checks the penalty contact
        job = f"{job0}_ccxcontact"
        dt, reused = _run(a, workdir, job, ks, active, reuse, contact="ccx")
        blk = read_last(workdir / f"{job}.dat")
        evc = evaluate(a, blk, ks, set())
        evc["seconds"], evc["reused"] = dt, reused
        evc["contact_x"] = _ccx_contact_resultant(a, blk)
        evc["pts"] = _ccx_contact_points(blk)
        # the contact resultant on the ring that its statics imply: -(balls + supports)
        evc["contact_x_statics"] = -(evc["statics"]["balls on ring"][0]
                                     + evc["statics"]["ring supports"][0])
        history.append({"ccx_contact": evc})
    res = Result(mesh, rust.model, total, all_reused, len(cyl) - len(a.aux_nodes),
                 sum(len(v) for v in a.m.elsets.values()) + len(a.ring_elems),
                 len([h for h in history if "pass" in h]), history, ev["w"], ev["balls"],
                 ev["press"], ev["statics"], ev["max_pen"], converged, patch)
    res.cp_state = [(c[4], c[5], i in active) for i, c in enumerate(a.cpoints)]
    res.ccx_check = next((h["ccx_contact"] for h in history if "ccx_contact" in h), None)
    return res


def _run(a: Assembly, workdir: Path, job: str, ks, active, reuse: bool,
         contact: str = "penalty") -> tuple[float, bool]:
    inp, new = workdir / f"{job}.inp", workdir / f"{job}.new"
    write_deck(a, new, ks, active, contact)
    log, secs = workdir / f"{job}.log", workdir / f"{job}.seconds"
    if (reuse and inp.exists() and inp.read_text() == new.read_text() and log.exists()
            and "Job finished" in log.read_text() and secs.exists()):
        new.unlink()
        return float(secs.read_text()), True
    new.replace(inp)
    dt = sr.run_ccx(job, workdir)
    secs.write_text(f"{dt:.1f}\n")
    return dt, False


def _ccx_contact_points(blk) -> tuple[int, int, float]:
    """Fewest and most printed contact points per slave face, the largest pressure."""
    per: dict[int, int] = {}
    pmax = 0.0
    for row in blk.get(("contact stress", "contact"), []):
        if len(row) >= 3:
            per[int(row[0])] = per.get(int(row[0]), 0) + 1
            pmax = max(pmax, row[2])
    return (min(per.values()), max(per.values()), pmax) if per else (0, 0, 0.0)


def _ccx_contact_resultant(a: Assembly, blk) -> float:
    """x resultant (N) of ccx's contact pressure on the ring's outer faces, from the
    element pressures of *CONTACT PRINT (mean over the slave face's points)."""
    first_ring = sum(len(v) for v in a.m.elsets.values()) + 1
    face_p: dict[int, list[float]] = {}
    for row in blk.get(("contact stress", "contact"), []):
        if len(row) >= 3:
            face_p.setdefault(int(row[0]), []).append(row[2])
    cx = 0.0
    for idx, _, p0, p1, z0, z1 in a.ring_outer:
        pv = face_p.get(first_ring + idx)
        pm = sum(pv) / len(pv) if pv else 0.0
        cx -= pm * R_BORE * (math.sin(p1) - math.sin(p0)) * (z1 - z0)
    return cx


def evaluate(a: Assembly, blk, ks: list[float], active: set[int]) -> dict:
    cyl = a.m.cyl

    def disp(setname: str) -> dict[int, tuple]:
        return {int(r[0]): tuple(r[1:4]) for r in blk[("displacements", setname)]}

    def ur(nid: int, u: tuple) -> float:
        p = cyl[nid][1]
        return u[0] * math.cos(p) + u[1] * math.sin(p)

    w = sorted((cyl[n][2], ur(n, u)) for n, u in disp("GEN0").items())
    up = {n: ur(n, u) for n, u in disp("PATCH").items()}
    uaux = {n: u[0] for n, u in disp("AUX").items()}
    balls = []
    fb = [0.0, 0.0]
    for (th, share, aux, wts), k in zip(a.balls, ks):
        # the patch's mean u_r: the auxiliary node's x where the equation is active (7
        # digits of itself), from the patch nodes otherwise
        u_ref = uaux[aux] if k > 0 else sum(v * up[n] for n, v in wts.items())
        delta = a.rust.cam(th) - u_ref
        pq = k * delta  # the force the quarter's ring receives from this ball
        balls.append({"theta": th, "share": share, "k": k, "delta": delta,
                      "p": pq / share + 0.0, "law": K_BALL * max(delta, 0.0) ** 1.5})
        for n, v in wts.items():  # on the ring: radial at each patch node
            fb[0] += pq * v * math.cos(cyl[n][1])
            fb[1] += pq * v * math.sin(cyl[n][1])
    uf = {n: ur(n, u) for n, u in disp("FACES").items()}
    gaps, fc = [], [0.0, 0.0]
    pts_p: dict[int, list[float]] = {}
    max_pen = 0.0
    for i, (fr, fbn, nn, area, ph, z, fi) in enumerate(a.cpoints):
        if i in active:  # the auxiliary node holds sqrt(penalty area) gap, 7 digits of it
            g = uaux[a.caux[i]] / math.sqrt(PENALTY * area)
        else:
            g = sum(v * (uf[q] - uf[r]) for q, r, v in zip(fbn, fr, nn))
        gaps.append(g)
        p = PENALTY * (-g) if i in active else 0.0  # compressive pressure, MPa
        if i in active:
            max_pen = max(max_pen, -g)
        pts_p.setdefault(fi, []).append(p)
        fc[0] -= p * area * math.cos(ph)  # on the ring: inward
        fc[1] -= p * area * math.sin(ph)
    press: dict[float, list] = {z: [] for z in ROWS}
    for fi, (_, _, p0, p1, z0, z1) in enumerate(a.ring_outer):
        pm = sum(pts_p[fi]) / len(pts_p[fi])
        for z in ROWS:
            if z0 - TOL <= z <= z1 + TOL:
                press[z].append((math.degrees(0.5 * (p0 + p1)), pm))
    for z in ROWS:  # faces on both sides of a row boundary: average them
        merged: dict[float, list[float]] = {}
        for p, v in press[z]:
            merged.setdefault(round(p, 6), []).append(v)
        press[z] = sorted((p, sum(v) / len(v)) for p, v in merged.items())

    # support reactions: each node's RF (global) resolved on (r, phi, z), only the DOFs
    # its supports fix (the others carry the equations' forces), summed per part
    fixed: dict[int, set[int]] = {}
    for k, dofs in SUPPORTS.items():
        for n in a.sets[k]:
            fixed.setdefault(n, set()).update(dofs)
    sup = {"ring": [0.0, 0.0, 0.0], "flexspline": [0.0, 0.0, 0.0]}
    for row in blk[("forces", "SUPP")]:
        n = int(row[0])
        c, s_ = math.cos(cyl[n][1]), math.sin(cyl[n][1])
        loc = (row[1] * c + row[2] * s_, -row[1] * s_ + row[2] * c, row[3])
        keep = [loc[d - 1] if d in fixed[n] else 0.0 for d in (1, 2, 3)]
        part = sup["ring" if n in a.ring_nodes else "flexspline"]
        part[0] += keep[0] * c - keep[1] * s_
        part[1] += keep[0] * s_ + keep[1] * c
        part[2] += keep[2]
    statics = {"balls on ring": (fb[0], fb[1], 0.0), "contact on ring": (fc[0], fc[1], 0.0),
               "ring supports": tuple(sup["ring"]),
               "contact on flexspline": (-fc[0], -fc[1], 0.0),
               "flexspline supports": tuple(sup["flexspline"])}
    return {"w": w, "balls": balls, "gaps": gaps, "press": press, "statics": statics,
            "max_pen": max_pen}


# --------------------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------------------
def fmt_intervals(iv: list[tuple[float, float]]) -> str:
    return ", ".join(f"{a:.1f}–{b:.1f}" for a, b in iv) if iv else "none"


def quarter(iv: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The model's lift-off intervals (deg, full circle) clipped to [0, 90]."""
    out = []
    for a, b in iv:
        segs = [(a, b)] if b >= a else [(a, 360.0), (0.0, b)]
        for s0, s1 in segs:
            lo, hi = max(s0, 0.0), min(s1, 90.0)
            if hi > lo:
                out.append((lo, hi))
    return sorted(out)


def face_lift(res: Result, z: float) -> list[tuple[float, float]]:
    """phi intervals (deg) of the faces on row z with zero contact pressure."""
    out, start, prev = [], None, None
    step = 90.0 / res.mesh.nphi
    for p, v in res.press[z]:
        if v <= 0.0:
            if start is None:
                start = p - step / 2
            prev = p + step / 2
        elif start is not None:
            out.append((start, prev))
            start = None
    if start is not None:
        out.append((start, prev))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Meshes: " + "; ".join(f"{m.name}: {m.label}" for m in MESHES.values()))
    ap.add_argument("--workdir", help="keep decks and ccx output here (default: a "
                    "temporary directory, removed afterwards); finished solves whose deck "
                    "is unchanged are reused")
    ap.add_argument("--no-reuse", action="store_true", help="solve again even if a "
                    "finished solve of the identical deck is in --workdir")
    ap.add_argument("--no-doc", action="store_true",
                    help="do not rewrite docs/validation-assembled.md")
    ap.add_argument("--strainwave", help="the strainwave binary (default "
                    "target/release/strainwave)")
    ap.add_argument("--mesh", "--meshes", dest="meshes", default="coarse,main,fine",
                    help="comma-separated meshes, coarse to fine (default coarse,main,fine)")
    ap.add_argument("--quick", action="store_true", help="the coarse mesh only, no "
                    "side studies")
    ap.add_argument("--sm-mesh", default="main", help="mesh of the FE run with the "
                    "semi-momentless model's cam ('none' to skip; default main)")
    ap.add_argument("--patch-mesh", default="main", help="mesh of the ball-patch size "
                    "study ('none' to skip; default main)")
    ap.add_argument("--ccx-contact-mesh", default="coarse", help="mesh of the cross-check "
                    "with ccx's own contact ('none' to skip; default coarse)")
    ap.add_argument("--cage-meshes", default="coarse,main", help="meshes of the check "
                    "with the cage at 7.5° (no ball on a symmetry plane; 'none' to skip; "
                    "default coarse,main)")
    ap.add_argument("--penalty-mesh", default="coarse", help="mesh of the contact-penalty "
                    "study ('none' to skip; default coarse)")
    ap.add_argument("--no-thick", dest="thick", action="store_false", help="skip the "
                    "main mesh with more layers through the thickness")
    ap.add_argument("--budget", type=float, default=2400.0, help="stop a mesh's fixed "
                    "point after this many ccx seconds (reported as not converged; "
                    "default 2400)")
    opts = ap.parse_args()
    if shutil.which("ccx") is None:
        print("error: CalculiX `ccx` not found (apt-get install calculix-ccx)", file=sys.stderr)
        return 2
    repo = Path(__file__).resolve().parents[2]
    exe = opts.strainwave or str(repo / "target" / "release" / "strainwave")
    if not Path(exe).exists():
        print(f"error: {exe} not found (cargo build --release -p strainwave-cli)",
              file=sys.stderr)
        return 2
    if opts.quick:
        opts.meshes, opts.sm_mesh, opts.patch_mesh = "coarse", "none", "none"
        opts.cage_meshes, opts.thick, opts.ccx_contact_mesh = "none", False, "none"
        opts.penalty_mesh = "none"
    names = [x for x in opts.meshes.split(",") if x]
    for n in names:
        if n not in MESHES:
            ap.error(f"unknown mesh {n} (choose from {', '.join(MESHES)})")
    if opts.workdir:
        workdir = Path(opts.workdir).resolve()
        workdir.mkdir(parents=True, exist_ok=True)
        cleanup = False
    else:
        workdir = Path(tempfile.mkdtemp(prefix="strainwave-assembled-ccx-"))
        cleanup = True
    reuse = not opts.no_reuse
    t0 = time.perf_counter()
    rust = {m: run_rust(exe, m) for m in MODELS}
    # a diagnostic, not the model checked: the revolution model with more bore rows
    # across the bearing width than its default 3 (the 0° ball's load moves with them)
    rust["rows"] = run_rust(exe, "revolution", extra=(f"numerics.bore_width_hats={ROWS_DIAG}",))
    results: dict[str, Result] = {}
    side: dict[str, Result] = {}
    missing: list[str] = []
    try:
        prev = None
        for name in names:
            print(f"  solving {name} (cam of revolution) ...", file=sys.stderr, flush=True)
            try:
                results[name] = solve(MESHES[name], rust["revolution"], workdir, reuse,
                                      ccx_contact_check=(name == opts.ccx_contact_mesh),
                                      start=prev, budget=opts.budget)
                prev = results[name]
            except (RuntimeError, KeyError, OSError) as exc:
                missing.append(f"mesh {name}: {str(exc).splitlines()[0]}")
                continue
            if name == opts.sm_mesh:
                print(f"  solving {name} (cam of semi-momentless) ...", file=sys.stderr,
                      flush=True)
                side["sm"] = solve(MESHES[name], rust["semi-momentless"], workdir, reuse,
                                   start=results[name], budget=opts.budget)
            if name == opts.patch_mesh:
                for key, patch in PATCH_STUDY.items():
                    print(f"  solving {name} with the patch {key} ...", file=sys.stderr,
                          flush=True)
                    side[key] = solve(MESHES[name], rust["revolution"], workdir, reuse,
                                      patch=patch, tag=f"_patch{key}", start=results[name],
                                      budget=opts.budget)
        if opts.thick and "main" in results:
            print("  solving main-thick (layers only) ...", file=sys.stderr, flush=True)
            side["thick"] = solve(MESHES["main-thick"], rust["revolution"], workdir, reuse,
                                  start=results["main"], budget=opts.budget)
        if opts.penalty_mesh in results:
            global PENALTY
            keep = PENALTY
            try:
                for pen in PENALTY_STUDY:
                    print(f"  solving {opts.penalty_mesh} with the penalty {pen:g} ...",
                          file=sys.stderr, flush=True)
                    PENALTY = pen
                    side[f"pen{pen:g}"] = solve(MESHES[opts.penalty_mesh], rust["revolution"],
                                                workdir, reuse, tag=f"_pen{pen:g}",
                                                budget=opts.budget)
            finally:
                PENALTY = keep
        cage_names = [n for n in opts.cage_meshes.split(",") if n in results]
        if cage_names:
            rust["cage"] = run_rust(exe, "revolution", CAGE)
            rust["cage-sm"] = run_rust(exe, "semi-momentless", CAGE)
            prev = None
            for name in cage_names:
                print(f"  solving {name} with the cage at {CAGE:g}° ...", file=sys.stderr,
                      flush=True)
                prev = side[f"cage-{name}"] = solve(
                    MESHES[name], rust["cage"], workdir, reuse, tag=f"_cage{CAGE:g}",
                    start=prev or results[name], budget=opts.budget)
    finally:
        if cleanup:
            shutil.rmtree(workdir, ignore_errors=True)
    t_total = time.perf_counter() - t0
    if not results:
        print("no FE result", file=sys.stderr)
        return 1
    best = results[list(results)[-1]]
    warnings: list[str] = []
    text = render(results, best, side, rust, t_total, missing, warnings)
    print(text)
    if not opts.no_doc:
        (repo / "docs" / "validation-assembled.md").write_text(text)
        print("wrote docs/validation-assembled.md", file=sys.stderr)
    for w in warnings:
        print("WARNING:", w, file=sys.stderr)
    return 1 if warnings else 0


ROWS_DIAG = 7  # bore rows across the width of the diagnostic model run
PENALTY_STUDY = (1.0e5, 1.0e7)  # contact penalties of the side study, N/mm^3
CAGE = 7.5  # the cage angle of the check without balls on the symmetry planes
# the ball-patch study: (half-width in z mm, half-angle deg)
PATCH_STUDY = {"small": (1.0, 1.25), "large": (4.0, 5.0)}


def vec(v) -> str:
    return "(" + ", ".join(f"{x:.2f}" for x in v[:2]) + ")"


def render(results, best: Result, side, rust, t_total, missing, warnings) -> str:
    rev, sm = rust["revolution"], rust["semi-momentless"]
    fe_sm = side.get("sm")
    scale = sm.amplitude / rev.amplitude
    loaded = [b for b in best.balls if b["p"] > 0.05 * max(x["p"] for x in best.balls)]

    def rel(x, ref):
        return sr.pct(x, ref, 1) if abs(ref) > 1e-9 else ("0 = 0" if abs(x) < 1e-9 else "-")
    # readings table
    rows = []

    rw = rust["rows"]

    def line(label, fe, r_rev, fe2, r_sm, r_rw, fmt="{:.4f}"):
        rows.append([label, fmt.format(fe), fmt.format(r_rev), rel(r_rev, fe),
                     fmt.format(r_rw), rel(r_rw, fe),
                     fmt.format(fe2), fmt.format(r_sm), rel(r_sm, fe2)])
    sm_fe = fe_sm if fe_sm is not None else None
    for lab, z in (("w(z = 0), φ = 0, mm", 0.0), (f"w(z_b = {ZB:g}), φ = 0, mm", ZB),
                   ("w(z = 30), φ = 0, mm", 30.0)):
        line(lab, best.w_at(z), rev.w(z), sm_fe.w_at(z) if sm_fe else best.w_at(z) * scale,
             sm.w(z), rw.w(z))
    for b in best.balls:
        th = b["theta"]
        line(f"ball at {th:g}°, N", b["p"], rev.ball_load(th),
             sm_fe.ball(th)["p"] if sm_fe else b["p"] * scale, sm.ball_load(th),
             rw.ball_load(th), "{:.1f}")
    sm_head = (f"FE, s-m cam ({fe_sm.mesh.name})" if fe_sm else "FE × A ratio (scaled, no run)")
    t_main = sr.fmt_table(["reading", f"FE, revolution cam ({best.mesh.name})", "revolution",
                           "rev vs FE", f"revolution, {ROWS_DIAG} bore rows (diagnostic)",
                           "vs FE", sm_head, "semi-momentless", "s-m vs FE"], rows)
    # acceptance (revolution model against FE on the finest mesh)
    dw = rev.w(0.0) / best.w0 - 1
    devs = {b["theta"]: rev.ball_load(b["theta"]) / b["p"] - 1 for b in loaded}
    dp_th = max(devs, key=lambda t: abs(devs[t]))
    dp = devs[dp_th]
    zero_ok = all(rev.ball_load(b["theta"]) == 0.0 for b in best.balls if b["p"] <= 0.0)
    ok_w, ok_p = abs(dw) <= ACCEPT, abs(dp) <= ACCEPT and zero_ok
    ok = ok_w and ok_p
    if not ok:
        warnings.append(f"acceptance (5 %): revolution w(front) {100 * dw:+.2f} %, largest "
                        f"ball-load deviation {100 * dp:+.1f} % (ball at {dp_th:g}°)")
    if not all(r.converged for r in list(results.values()) + list(side.values())):
        warnings.append("a fixed point did not converge (see the convergence table)")
    # balls detail
    brow = []
    for b in best.balls:
        brow.append([f"{b['theta']:g}", f"{b['share']:g}", f"{1000 * rev.cam(b['theta']):.1f}",
                     f"{1000 * b['delta']:.3f}", f"{b['k']:.1f}", f"{b['p']:.1f}",
                     f"{b['law']:.1f}", f"{1000 * rev.ball_deflection(b['theta']):.3f}",
                     f"{rev.ball_load(b['theta']):.1f}"])
    t_balls = sr.fmt_table(["θ deg", "share in the quarter", "cam A f(θ) µm",
                            "FE δ = A f − ū_r(patch) µm", "k (quarter) N/mm",
                            "FE P = k δ / share N", "K δ^1.5 N", "revolution δ µm",
                            "revolution P N"], brow)
    # lift-off
    lrow = []
    for z in ROWS:
        fe = face_lift(best, z)
        mdl = quarter(rev.lift_off(z)) if z in MODEL_ROWS else None
        mds = quarter(sm.lift_off(z)) if z in MODEL_ROWS else None
        lrow.append([f"{z:g}", fmt_intervals(fe), fmt_intervals(mdl) if mdl is not None else "-",
                     fmt_intervals(mds) if mds is not None else "-"])
    t_lift = sr.fmt_table(["row z mm", "FE: faces with zero contact pressure, φ deg",
                           "revolution", "semi-momentless"], lrow)
    # convergence
    thetas = [b["theta"] for b in best.balls if b["p"] > 0 or rev.ball_load(b["theta"]) > 0]
    crow = []
    conv_items = list(results.items()) + ([("main-thick", side["thick"])] if "thick" in side
                                          else [])
    for name, r in conv_items:
        crow.append([name, r.mesh.label, str(r.n_nodes), f"{r.w0:.5f}", f"{r.w_at(ZB):.5f}",
                     f"{r.w_at(30.0):.5f}"] + [f"{r.ball(t)['p']:.1f}" for t in thetas]
                    + [f"{r.passes}" + ("" if r.converged else " (not converged)"),
                       f"{r.seconds:.0f}" + (" (reused)" if r.reused else "")])
    t_conv = sr.fmt_table(["mesh", "sizes", "nodes", "w(0) mm", f"w({ZB:g}) mm", "w(30) mm"]
                          + [f"P({t:g}°) N" for t in thetas]
                          + ["passes", "ccx s (all passes)"], crow)
    names = list(results)
    pairs = list(zip(names, names[1:]))
    if "thick" in side and "main" in results:
        pairs.append(("main", "main-thick"))
    allres = dict(results, **({"main-thick": side["thick"]} if "thick" in side else {}))
    notes = []
    for n0, n1 in pairs:
        a_, b_ = allres[n0], allres[n1]
        dmax = max(abs(b_.ball(t)["p"] / a_.ball(t)["p"] - 1) for t in thetas
                   if a_.ball(t)["p"] > 0.05 * max(x["p"] for x in a_.balls))
        notes.append(f"{n0} → {n1}: w(0) {100 * (b_.w0 / a_.w0 - 1):+.4f} %, w(30) "
                     f"{100 * (b_.w_at(30.0) / a_.w_at(30.0) - 1):+.4f} %, the loaded balls' "
                     f"loads by up to {100 * dmax:.2f} %")
    conv_note = ("Changes: " + "; ".join(notes) + ". (main-thick: the main mesh's sizes "
                 "with 3/5 layers through h1/h0 and 4 through the ring, so the layers "
                 "alone.) Each mesh after the first starts from the previous one's "
                 "solution, hence its few passes.") if notes else ""
    # statics
    st = best.statics
    ring_res = [sum(st[k][i] for k in ("balls on ring", "contact on ring", "ring supports"))
                for i in range(3)]
    fs_res = [sum(st[k][i] for k in ("contact on flexspline", "flexspline supports"))
              for i in range(3)]
    fb = st["balls on ring"]
    ring_rel = max(abs(x) for x in ring_res[:2]) / max(abs(fb[0]), abs(fb[1]))
    if ring_rel > 0.01:
        warnings.append(f"the ring's statics do not close: residual {vec(ring_res)} N")
    t_stat = sr.fmt_table(["force on the part (quarter), N", "x", "y"],
                          [[k, f"{v[0]:.2f}", f"{v[1]:.2f}"] for k, v in st.items()]
                          + [["ring: sum", f"{ring_res[0]:.3f}", f"{ring_res[1]:.3f}"],
                             ["flexspline: sum", f"{fs_res[0]:.3f}", f"{fs_res[1]:.3f}"]])
    # ccx contact cross-check
    cc = next((r.ccx_check for r in results.values() if r.ccx_check), None)
    if cc is not None:
        rc = next(r for r in results.values() if r.ccx_check)
        ccrow = [["w(0) mm", f"{rc.w0:.5f}", f"{cc['w'][0][1]:.5f}",
                  rel(cc["w"][0][1], rc.w0)]]
        for b, bc in zip(rc.balls, cc["balls"]):
            ccrow.append([f"ball at {b['theta']:g}° (k δ), N", f"{b['p']:.1f}", f"{bc['p']:.1f}",
                          rel(bc["p"], b["p"])])
        t_cc = (f"Mesh {rc.mesh.name}, the converged springs k_j held fixed, ccx's "
                f"surface-to-surface penalty contact ({PENALTY:g} N/mm³) instead of ours "
                f"(nonlinear ccx run, {cc['seconds']:.0f} s"
                f"{' reused' if cc['reused'] else ''}):\n\n"
                + sr.fmt_table(["reading", "our contact (active set)", "ccx contact",
                                "difference"], ccrow)
                + f"\n\nThe x resultant of ccx's contact on the ring: from the ring's statics "
                  f"(−(balls + symmetry-plane reactions)) {cc['contact_x_statics']:.1f} N, "
                  f"ours {rc.statics['contact on ring'][0]:.1f} N; integrated from ccx's "
                  f"printed contact stress as the first version did (mean of the printed "
                  f"points × face area) {cc['contact_x']:.1f} N. ccx prints per slave face "
                  f"a varying number of points ({cc['pts'][0]} to {cc['pts'][1]} here), only "
                  f"those with pressure (up to {cc['pts'][2]:.0f} MPa), and no weights, so "
                  f"their mean is not the face's mean pressure: that readout, not the "
                  f"model, was wrong by this factor.")
    else:
        t_cc = "(not run)"
    # patch study
    prow = []
    base_p = results.get(next((r.mesh.name for k, r in side.items() if k in PATCH_STUDY),
                              best.mesh.name))
    for key, r in [("as above", base_p)] + [(k, side[k]) for k in PATCH_STUDY if k in side]:
        if r is None:
            continue
        prow.append([f"{key}: ±{r.patch[0]:g} mm × ±{r.patch[1]:g}°", f"{r.w0:.5f}"]
                    + [f"{r.ball(t)['p']:.1f}" for t in thetas])
    t_patch = (sr.fmt_table(["patch (mesh " + (base_p.mesh.name if base_p else "-") + ")",
                             "w(0) mm"] + [f"P({t:g}°) N" for t in thetas], prow)
               if len(prow) > 1 else "(not run)")
    cage_rows = []
    cage_res = [(k, r) for k, r in side.items() if k.startswith("cage-")]
    for k, r in cage_res:
        cr, cs = rust["cage"], rust["cage-sm"]
        for lab, z in (("w(z = 0)", 0.0), (f"w(z_b = {ZB:g})", ZB), ("w(z = 30)", 30.0)):
            cage_rows.append([r.mesh.name, f"{lab}, φ = 0, mm", f"{r.w_at(z):.4f}",
                              f"{cr.w(z):.4f}", rel(cr.w(z), r.w_at(z)), f"{cs.w(z):.4f}"])
        for b in r.balls:
            th = b["theta"]
            cage_rows.append([r.mesh.name, f"ball at {th:g}°, N", f"{b['p']:.1f}",
                              f"{cr.ball_load(th):.1f}", rel(cr.ball_load(th), b["p"]),
                              f"{cs.ball_load(th):.1f}"])
    if cage_res:
        rlast = cage_res[-1][1]
        cl = [b for b in rlast.balls if b["p"] > 0.05 * max(x["p"] for x in rlast.balls)]
        cdev = max((rust["cage"].ball_load(b["theta"]) / b["p"] - 1 for b in cl), key=abs)
        t_cage = (sr.fmt_table(["mesh", "reading", "FE (revolution cam)", "revolution",
                                "rev vs FE", "semi-momentless (model only)"], cage_rows)
                  + f"\n\nLargest ball-load deviation of the revolution model here "
                    f"({rlast.mesh.name}): {100 * cdev:+.1f} %; w(0) "
                    f"{100 * (rust['cage'].w(0.0) / rlast.w0 - 1):+.2f} %. Passes / ccx s: "
                  + ", ".join(f"{r.mesh.name} {r.passes} / {r.seconds:.0f}" for _, r in cage_res)
                  + ".")
    else:
        t_cage = "(not run)"
    stat_max = max(abs(x) for x in ring_res[:2] + fs_res[:2])
    conv_last = notes[-1].split("loads by up to ")[-1] if notes else "(one mesh only)"
    cc_max = (f"{100 * max(abs(bc['p'] / b['p'] - 1) for b, bc in zip(rc.balls, cc['balls']) if b['p'] > 0):.1f} %"
              if cc is not None else "(not run)")
    ccx_all = sum(r.seconds for r in list(results.values()) + list(side.values()))
    ccx_all += sum(r.ccx_check["seconds"] for r in results.values() if r.ccx_check)
    pen_rows = []
    pen_res = sorted([(float(k[3:]), r) for k, r in side.items() if k.startswith("pen")]
                     + [(PENALTY, results[r.mesh.name]) for k, r in side.items()
                        if k.startswith("pen")][:1])
    for pen, r in pen_res:
        pen_rows.append([f"{pen:g}", f"{1000 * r.max_pen:.4f}", f"{r.w0:.5f}"]
                        + [f"{r.ball(t)['p']:.1f}" for t in thetas] + [str(r.passes)])
    t_pen = (f"Mesh {pen_res[0][1].mesh.name}:\n\n" + sr.fmt_table(
        ["penalty N/mm³", "largest penetration µm", "w(0) mm"]
        + [f"P({t:g}°) N" for t in thetas] + ["passes"], pen_rows)) if pen_res else "(not run)"
    hist = "; ".join(f"{h['pass']}: {h['changed']} / {100 * h['mismatch']:.2f} %"
                     for h in best.history if "pass" in h)
    miss = "\n".join(f"* {m}" for m in missing)
    verdict = (f"**{'met' if ok else 'not met'}**: w(front) of the shell of revolution "
               f"{100 * dw:+.2f} % ({'within' if ok_w else 'outside'} 5 %), ball loads "
               f"{', '.join(f'{t:g}° {100 * v:+.1f} %' for t, v in devs.items())} "
               f"({'all within' if ok_p else 'not all within'} 5 %; balls FE finds unloaded are "
               f"{'unloaded' if zero_ok else 'not all unloaded'} in the model too)")
    sm_note = (f"The semi-momentless column is compared with an FE run on the {fe_sm.mesh.name} "
               f"mesh with that model's own cam (A = {sm.amplitude} mm, "
               f"{100 * (scale - 1):+.2f} % of the revolution model's)."
               if fe_sm else
               f"The semi-momentless column is compared with FE × {scale:.4f} (its cam's A "
               f"ratio), an approximation, not a run.")
    return f"""# CalculiX check of the assembled, unloaded wave generator and flexspline

Written by `validation/calculix/assembled.py` from its last run (ccx 2.20, Python
standard library). Wall time of that run: {t_total:.0f} s; ccx seconds of all the solves
behind this page (when first solved, 1 thread, nice 10, on a shared 2-core machine):
{ccx_all:.0f} s (per mesh below; a reused solve is a finished solve of the identical deck
in `--workdir`).

Acceptance (issue 12, 4b: front-face w and the ball loads within 5 % of FE, on the
finest mesh solved, {best.mesh.name}): {verdict}. The FE side: statics closed to
{stat_max:.3f} N (ring and flexspline, quarter), the ball loads' last mesh change
{conv_last}, ccx's own contact within {cc_max} of ours on the ball loads; its remaining
uncertainty is the ball patch (a few per cent, below).

## What was wrong with the first version, and how we know

The first version's ball forces disagreed with themselves (the law at the FE approach
70/293/868/267 N at 0/15/30/45° against ccx's spring reactions 187/366/733/273 N) and
its ring statics did not close (Σ ball forces along x 1274.7 N against −6818.7 N from
the contact). `validation/calculix/spring_checks.py` reproduces the causes with
two-node decks (ccx 2.20):

1. A prescribed displacement does not reach the free DOFs through a SPRING2: the node
   behind the spring stays at 0 and its free DOF prints the unbalanced spring force as
   a "reaction". The first version moved the balls' ground nodes by the cam through
   such springs; what the ring received was not what the springs printed.
2. SPRING2 `1, 1` acts along global x even on nodes in a rectangular `*TRANSFORM`
   (at 30° the force is k u_x along x; at 90° it carries nothing): the per-ball
   transforms did not orient the springs, and the "radial" readout was global x.
3. The nonlinear table P = K δ^1.5 gives +18 % at δ = 0.01 mm after a one-iteration
   "convergence" (zero tangent at δ = 0).

The statics check itself was also incomplete: the x balance of a quarter ring must
include the hoop force at the φ = 90° cut (the reaction of the symmetry plane; at
φ = 0 the cut carries y), which it left out; its contact resultant (p R (sin φ1 − sin φ0)
Δz per face, inward on the ring) had the right normal and area. Now both parts' statics
are closed with every force: balls, contact, symmetry-plane and end reactions (below).

## The model

* Rust: `strainwave deform --preset paper-1 --set flexspline.teeth_rule=none --set
  flexspline.model=revolution|semi-momentless --step-deg 1 --json`. Cam amplitude
  A = {rev.amplitude} mm (revolution), {sm.amplitude} mm (semi-momentless); the normalised
  shape f is the same for both (four-force cam). Seconds: {rev.seconds:.1f} and {sm.seconds:.1f}.
* FE flexspline: the cup of `shell_response.py` (imported), C3D20R quarter, symmetry
  planes φ = 0, 90°, round-section end, E = {E_FS:g} MPa, ν = {NU_FS}. Extra axial break
  points at z = 3, 13, 15, 17, 27 so that the ring's and the bore's nodes coincide.
* FE outer ring: solid r ∈ [{R_IN}, {R_BORE}] mm, z ∈ [{Z0_RING:g}, {Z1_RING:g}] mm, C3D20R,
  E = {E_BR:g} MPa; the groove is not modelled (nor is it in the Rust model, whose ring
  is a curved beam of the same {BW:g} × {T_RING:g} mm rectangle). Held only by the balls, the
  contact, the symmetry planes and one u_z node.
* Balls at 0°, 15°, …, 90° (those on the symmetry planes with half the law and half a
  patch): P = K δ^1.5 for δ > 0, 0 otherwise, K = {K_SI:g} N/m^1.5 = {K_BALL:.5g} N/mm^1.5,
  δ = A f(θ_j) − ū_r, ū_r the ring's mean radial displacement over the patch
  z_b ± {PATCH_DZ:g} mm, θ_j ± {PATCH_DPHI:g}° (consistent weights of a uniform pressure, an
  `*EQUATION` to an auxiliary node, so the ball force reaches the ring as a uniform
  pressure on the patch). Each pass the ball is a **linear** spring (SPRING1 on the
  auxiliary node) of secant stiffness k_j = share K δ_j^½, and the cam enters as the
  force k_j A f(θ_j) on that node (a spring to a ground moved by the cam, written
  exactly, which avoids finding 1). The ball force is then k_j δ_j, read from the
  auxiliary node's displacement. The revolution model's cam for all runs except the
  semi-momentless one.
* Contact ring ↔ bore: frictionless, unilateral, zero initial gap; a penalty of
  {PENALTY:g} N/mm³ at the 3 × 3 Gauss points of each pair of coincident faces (an
  `*EQUATION` puts √(penalty · area) × gap on an auxiliary node with a unit SPRING1), active
  where the gap closed on the last pass. Each pass is one linear ccx solve.
* The fixed point (Python): after each pass k_j ← share K^(2/3) P_j^(1/3) (the secant
  at the approach that the load P_j needs; the balls are stiff against the structure,
  δ ≈ 1–2 % of the cam's displacement, so P_j hardly depends on k_j and this
  converges fast), k_j = 0 where δ_j ≤ 0, and the active set is the points with a
  closed gap. Converged when the active set does not change (or the points that still
  flip would carry or drop ≤ {100 * FLIP_TOL:g} % of the contact force: a point at a contact
  edge with a gap ~0 can flip for ever) and |k δ − K δ^1.5| ≤ {100 * BALL_TOL:g} % of the
  largest load. Start: the Rust model's loads and a closed
  contact on the first mesh, the previous mesh's solution on the next ones.
  History on the {best.mesh.name} mesh (pass: contact points changed / law mismatch): {hist}.
* The first version's ccx surface-to-surface contact is kept as a cross-check (below).

## FE against the Rust model

{sm_note} The column "revolution, {ROWS_DIAG} bore rows" is a diagnostic, not the model
checked: the same model with `--set numerics.bore_width_hats={ROWS_DIAG}` (default 3; A =
{rw.amplitude} mm, FE not re-run for that {100 * (rw.amplitude / rev.amplitude - 1):+.2f} %
change of the cam, which moves the FE loads by about as much).

{t_main}

Balls (FE, {best.mesh.name} mesh):

{t_balls}

Lift-off (within the quarter; FE: faces whose mean pressure over the 3 × 3 points is
zero):

{t_lift}

Statics ({best.mesh.name} mesh; reactions resolved on each node's fixed DOFs only; the
largest penetration {1000 * best.max_pen:.4f} µm):

{t_stat}

## Mesh convergence

{t_conv}

{conv_note}

## Cross-check of the contact with ccx's own

{t_cc}

## Sensitivity to the contact penalty

{t_pen}

## The cage at {CAGE:g}°: no ball on a symmetry plane

With ball 0 at {CAGE:g}° from the major axis (`--cage-angle-deg {CAGE:g}`) the quarter holds six
whole balls and none with half the law, which checks the half-ball shares of the main
runs from the other side:

{t_cage}

## Sensitivity to the ball patch

The ball force is spread over a patch of the raceway; the ring's local compliance
under it adds to the Hertz approach (the model has the Hertz law only):

{t_patch}

## What is left

{miss}
* The groove is in neither model: the Rust model's outer ring is a curved beam of the
  rectangular section B × t = {BW:g} × {T_RING:g} mm (`generator.rs`), the FE ring the same
  rectangle as a solid, raceway at r = {R_IN} mm. Teeth absent (bare rim), no friction,
  NLGEOM off; the FE contact is a penalty (penetration ≤ {1000 * best.max_pen:.3f} µm).
* The lift-off rows use element faces (mean of their points), not the model's hat rows.
  They differ clearly: in FE the ring bears mostly on its edge rows (z = 3 and 27) and
  on the ball plane, with contact at different angles front and back, a pattern three
  hats across the width (the model's default) cannot take up.

## Likely causes of the remaining differences

* **The ball loads are a small difference of large displacements.** δ is 1–2 % of
  the cam's displacement (at 0°: FE {1000 * best.ball(0.0)['delta'] if any(b['theta'] == 0.0 for b in best.balls) else float('nan'):.2f} µm, the model
  {1000 * rev.ball_deflection(0.0):.2f} µm, of A f = {1000 * rev.cam(0.0):.1f} µm), and P ~ δ^1.5: a
  0.06 % difference of the ring's displacement there is a 10 % difference of the load,
  while w agrees to 0.2 %.
* **The model's bore rows across the width.** With its default {len(rev.data['bore_rows'])} rows the revolution
  model puts {rev.ball_load(0.0):.1f} N on the 0° ball; with {ROWS_DIAG} rows (the diagnostic
  column) {rw.ball_load(0.0):.1f} N ({100 * (rw.ball_load(0.0) / rev.ball_load(0.0) - 1):+.2f} %). docs/elasticity.md refines the rows
  (1 / 3 / 5 / 7 / 9 / 13 rows: 106.6 / 186.9 / 176.2 / 176.1 / 176.1 / 176.0 N at the
  0° ball, bare rim, L = 58 mm): three rows were 6 % off, five are within 0.2 % of 13.
* **The ball patch.** The ring's local compliance under the patch enters the FE δ
  (the model has the Hertz law only). The patch study moves the loads by several
  per cent, so the FE ball loads are only as sharp as the patch: a few per cent.
* Solid ring vs curved beam: the FE section deforms across the width (the bore rows
  see it), the model's section only translates and twists.
"""


if __name__ == "__main__":
    sys.exit(main())
