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
      K = 1.115e10 N/m^1.5, delta = A f(theta_j) - u_ref. The force is a uniform
      pressure on a patch z_b +- 2 mm, theta_j +- 2.5 deg of the raceway (consistent
      weights, an *EQUATION to an auxiliary node). u_ref (`--ball-readout`): `section`
      (default) the mean u_r over the ring's whole cross-section on the plane
      phi = theta_j, the section's translation, as the model's curved beam has it;
      Hertz's delta is the approach of distant points, so the law already holds the
      ring's indentation under the ball; `patch` (the first versions) the mean u_r over
      the patch, which counts that indentation twice and averages the ring's
      displacement over the patch's angles. A and f from the Rust JSON
      (`cam_amplitude_mm`, `cam_profile`).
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
      the previous mesh's solution. With the section readout the spring stays on the
      patch (its force works on the displacement of the patch it loads) and its ground
      is moved by the patch's offset from the section of the last pass.
    * Checks: the statics of the ring and of the flexspline with every force (balls,
      contact, symmetry-plane and end reactions); ccx's own surface-to-surface contact
      with the converged springs (coarse mesh); a run with the semi-momentless model's
      cam; the cage at 7.5 deg (no ball on a symmetry plane); the ball-patch size
      with both readouts, and the force spread over the section (no patch at all).
    * Meshes: coarse, main (every size halved), fine (dz and the angle halved again).

Usage
    python3 validation/calculix/assembled.py [--workdir DIR] [--mesh coarse,main,fine]
        [--no-doc] [--no-reuse] [--quick] [--strainwave PATH] [--budget S] ...
    (--help lists all options)

    --workdir DIR      keep the decks and ccx output in DIR and reuse finished solves
                       whose deck is unchanged (default: a temporary directory,
                       removed afterwards; validation/calculix/out/ is git-ignored)
    --mesh LIST        the meshes, coarse to fine
    --quick            the coarse mesh only, no side studies, one readout
    --ball-readout R   section (default) or patch: the readout of the acceptance and the
                       side studies; the other is solved too (meshes, patches, cage)
                       unless --no-compare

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
# The bearing's groove ratios of the check, pinned in the Rust calls: K_SI below is
# the Hertz constant they give (the presets now hold the calibrated 0.51 / 0.51 of
# docs/calibration.md, a fit of the efficiency, not of the elasticity this checks).
GROOVES = (0.515, 0.525)  # inner, outer: r/D_w
K_SI = 1.115e10  # N/m^1.5, two Hertz contacts in series, at GROOVES
K_BALL = K_SI * 1e-3 ** 1.5  # N/mm^1.5
PATCH_DZ = 2.0  # the ball patch: z_b +- 2 mm
PATCH_DPHI = 2.5  # and theta_j +- 2.5 deg
PENALTY = 1.0e6  # contact: N/mm^3
SIGMA_INF = 1.0e-3  # contact: tension at large clearance, MPa
# z of the FE gap readings: the ring's edges and the model's default five bore rows (its
# rows are read from its JSON, `bore_rows`)
ROWS = [3.0, 5.0, 9.0, 15.0, 21.0, 25.0, 27.0]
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
    # The FE cup's length and ball plane and the bearing's grooves, whatever the
    # model's defaults (the default length and the presets' grooves are calibrations
    # that may move).
    args = [exe, "deform", "--preset", "paper-1", "--set", "flexspline.teeth_rule=none",
            "--set", f"flexspline.model={model}",
            "--set", f"flexspline.length_mm={L}", "--set", f"flexspline.bearing_position_mm={ZB}",
            "--set", f"bearing.groove_ratio_inner={GROOVES[0]}",
            "--set", f"bearing.groove_ratio_outer={GROOVES[1]}",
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


# How the ball's approach delta = A f(theta_j) - u_ref is read and where its force acts:
#   patch         u_ref the mean u_r over the loaded patch of the raceway, the force a
#                 uniform pressure on that patch (the aux node is tied to the patch mean);
#   section       u_ref the mean u_r over the ring's whole cross-section on the plane
#                 phi = theta_j (the section's radial translation, the curved beam's w),
#                 the force still the pressure on the patch: the aux node stays tied to
#                 the patch mean and its spring's ground is moved by the patch's offset
#                 u_patch - u_section of the last pass (a fixed point, see solve());
#   section-load  u_ref the section mean and the force spread over that section with the
#                 same weights (the aux node tied to the section mean): no patch at all.
READOUTS = ("patch", "section", "section-load")
READOUT_TAG = {"patch": "", "section": "_sec", "section-load": "_secload"}
# appended to the section readout's job names when it is solved without the patch readout
# (--no-compare, --quick): its starts differ, and a reused workdir must not mix the two
JOB_SUFFIX = ""


def shape20(offset: tuple[int, int, int], x: float, y: float, z: float) -> float:
    """The C3D20 serendipity shape function of the node at `offset` (0..2 per direction,
    as sr.brick20's n) at the natural coordinates (x, y, z) along (r, phi, z)."""
    a, b, c = (o - 1 for o in offset)
    if a and b and c:
        return 0.125 * (1 + a * x) * (1 + b * y) * (1 + c * z) * (a * x + b * y + c * z - 2)
    if a == 0:
        return 0.25 * (1 - x * x) * (1 + b * y) * (1 + c * z)
    if b == 0:
        return 0.25 * (1 + a * x) * (1 - y * y) * (1 + c * z)
    return 0.25 * (1 + a * x) * (1 + b * y) * (1 - z * z)


class Assembly:
    def __init__(self, mesh: Mesh, rust: Rust, patch: tuple[float, float] = (PATCH_DZ, PATCH_DPHI),
                 readout: str = "patch"):
        self.mesh, self.rust = mesh, rust
        self.patch_dz, self.patch_dphi = patch
        if readout not in READOUTS:
            raise ValueError(f"unknown ball readout {readout}")
        self.readout = readout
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
        # (nodes by offset, r0, r1, phi0, phi1, z0, z1) of every ring brick
        self.ring_bricks: list[tuple[dict, float, float, float, float, float, float]] = []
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
                    self.ring_bricks.append((n, rr[ca], rr[ca + 1], self.phis[j0],
                                             self.phis[j0 + 2], zz[cz], zz[cz + 1]))

                    def face(i):
                        return [n[(i, 0, 0)], n[(i, 2, 0)], n[(i, 2, 2)], n[(i, 0, 2)],
                                n[(i, 1, 0)], n[(i, 2, 1)], n[(i, 1, 2)], n[(i, 0, 1)]]
                    ext = (self.phis[j0], self.phis[j0 + 2], zz[cz], zz[cz + 1])
                    if ca == len(rr) - 2:
                        self.ring_outer.append((idx, face(2), *ext))
                    if ca == 0:
                        self.ring_inner.append((idx, face(0), *ext))
        self.ring_nodes = set(m.cyl) - self.flex_nodes
        # the ring's outer edges (r = R_BORE, z = Z0_RING and Z1_RING) at every node angle:
        # their mean is the section's translation (the twist cancels) far from the ball
        self.edges: dict[float, list[int]] = {}
        for nid in sorted(self.ring_nodes):
            r, p, z = m.cyl[nid]
            if abs(r - R_BORE) < TOL and (abs(z - Z0_RING) < TOL or abs(z - Z1_RING) < TOL):
                self.edges.setdefault(round(p, 9), []).append(nid)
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
        self.balls = []  # (theta_deg, share, aux node, weights of the load and the aux node)
        self.read_weights = []  # per ball: the weights of u_ref (the same dict for patch)
        # the balls in the quarter (cage angle: ball 0's angle from the major axis, as
        # `--cage-angle-deg`); one on a symmetry plane carries half the law
        cage = rust.cage % 15.0
        for j in range(N_BALLS // 4 + 1):
            th = cage + 15.0 * j
            if th > 90.0 + 1e-9:
                break
            share = 0.5 if (abs(th) < 1e-9 or abs(th - 90.0) < 1e-9) else 1.0
            aux = m.node(("ball", j), R_IN, math.radians(th), ZB)
            pw = self.patch_weights(th) if readout != "section-load" else None
            sw = self.section_weights(th) if readout != "patch" else None
            self.balls.append((th, share, aux, pw if pw is not None else sw))
            self.read_weights.append(sw if sw is not None else pw)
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

    def section_weights(self, th: float) -> dict[int, float]:
        """Consistent nodal weights (summing to 1) of the mean of u_r over the ring's
        cross-section r in [R_IN, R_BORE], z in [Z0_RING, Z1_RING] on the plane
        phi = theta (uniform in dr dz): the section's radial translation. The ball
        plane is the section's mid-width, so its twist adds nothing radial there. The
        plane may cut the bricks anywhere (the C3D20 shape functions at that phi)."""
        t = math.radians(th)
        cells: dict[tuple[float, float], tuple] = {}
        for br in self.ring_bricks:
            _, r0, r1, p0, p1, z0, z1 = br
            if p0 - 1e-12 <= t <= p1 + 1e-12:
                cells.setdefault((round(r0, 9), round(z0, 9)), br)  # one brick per cell
        w: dict[int, float] = {}
        for n, r0, r1, p0, p1, z0, z1 in cells.values():
            y = min(1.0, max(-1.0, (2 * t - p0 - p1) / (p1 - p0)))
            jac = 0.25 * (r1 - r0) * (z1 - z0)
            for x, wx in sr.GAUSS4:
                for z, wz in sr.GAUSS4:
                    for off, nid in n.items():
                        v = shape20(off, x, y, z) * wx * wz * jac
                        w[nid] = w.get(nid, 0.0) + v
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
               contact: str = "penalty", shifts: "list[float] | None" = None
               ) -> dict[str, list[int]]:
    """One linear solve: ball j is a linear spring of stiffness k_balls[j] (N/mm, the
    quarter's share) from the patch's mean u_r (the section's with the readout
    section-load) to a ground moved by the cam and by shifts[j] (the readout section:
    the patch's offset from the section), written as a SPRING1 on an auxiliary node plus
    the force k g on it; the ring <-> bore contact is a penalty at the active Gauss
    points (contact="penalty"), or ccx's own surface-to-surface contact (contact="ccx",
    then the step is nonlinear)."""
    shifts = shifts or [0.0] * len(a.balls)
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
    section = sorted({n for w in a.read_weights for n in w})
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
    if a.readout != "patch":  # (the patch readout's decks as before)
        sets["SECTION"] = section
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
                out.append(f"{aux}, 1, {k_balls[j] * (a.rust.cam(th) + shifts[j]):.12g}")
    for k in ("GEN0", "PATCH", "FACES", "AUX") + (("SECTION",) if "SECTION" in sets else ()):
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
    readout: str = "patch"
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
          budget: float = float("inf"), readout: str = "patch") -> Result:
    """The fixed point: each pass is a linear ccx solve with the balls' secant springs
    and the contact points of the last pass active; then k_j = share K^(2/3) P_j^(1/3)
    (the secant of the law at the approach that P_j needs, which is the stiff-spring
    limit of the fixed point and converges in a few passes), a point is active where
    the gap closed. Stops when the active set is unchanged (or the points that still
    flip, typically one point at a contact edge whose gap is ~0, would carry or drop at
    most FLIP_TOL of the contact force) and k delta matches the law to BALL_TOL of the
    largest load. `start`: a converged result (another mesh or cam)
    whose springs and contact state (nearest point) start the iteration; otherwise the
    Rust model's loads and a fully closed contact.

    The readout section (force on the patch, approach against the section): the spring
    stays on the patch mean, so each pass is a symmetric linear solve whose ball force
    does work on the displacement of the patch it loads, and its ground is moved by
    s_j, the patch's offset u_patch - u_section of the last pass, so that at the fixed
    point its force is k_j (A f_j - u_section). The offset is the ring's local response
    under the patch (about 1e-4 of the patch's displacement here), so s_j settles in a
    pass or two; the law check compares that force with K (A f_j - u_section)^1.5."""
    a = Assembly(mesh, rust, patch, readout)
    cyl = a.m.cyl
    job0 = (f"asm_{mesh.name}_{rust.model}{tag}{READOUT_TAG[readout]}"
            + (JOB_SUFFIX if readout != "patch" else ""))
    shifts = [0.0] * len(a.balls)
    if start is None:
        ks = initial_stiffness(a)
        active = set(range(len(a.cpoints)))
    else:
        same = [b["theta"] for b in start.balls] == [b[0] for b in a.balls]
        ks = [b["k"] for b in start.balls] if same else initial_stiffness(a)
        if same and start.readout == readout == "section":
            shifts = [b["shift"] for b in start.balls]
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
        dt, reused = _run(a, workdir, job, ks, active, reuse, shifts=shifts)
        total += dt
        all_reused &= reused
        blk = read_last(workdir / f"{job}.dat")
        ev = evaluate(a, blk, ks, active, shifts)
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
        if readout == "section":
            shifts = [b["offset"] for b in ev["balls"]]
        if total > budget:
            print(f"    stopped: {total:.0f} ccx seconds > the budget {budget:.0f}",
                  file=sys.stderr, flush=True)
            break
    if ccx_contact_check:
        # ccx's own contact with the converged ball springs: checks the penalty contact
        job = f"{job0}_ccxcontact"
        dt, reused = _run(a, workdir, job, ks, active, reuse, contact="ccx", shifts=shifts)
        blk = read_last(workdir / f"{job}.dat")
        evc = evaluate(a, blk, ks, set(), shifts)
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
                 ev["press"], ev["statics"], ev["max_pen"], converged, patch, readout)
    res.cp_state = [(c[4], c[5], i in active) for i, c in enumerate(a.cpoints)]
    res.ccx_check = next((h["ccx_contact"] for h in history if "ccx_contact" in h), None)
    return res


def _run(a: Assembly, workdir: Path, job: str, ks, active, reuse: bool,
         contact: str = "penalty", shifts: "list[float] | None" = None) -> tuple[float, bool]:
    inp, new = workdir / f"{job}.inp", workdir / f"{job}.new"
    write_deck(a, new, ks, active, contact, shifts)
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


def evaluate(a: Assembly, blk, ks: list[float], active: set[int],
             shifts: "list[float] | None" = None) -> dict:
    cyl = a.m.cyl
    shifts = shifts or [0.0] * len(a.balls)

    def disp(setname: str) -> dict[int, tuple]:
        return {int(r[0]): tuple(r[1:4]) for r in blk[("displacements", setname)]}

    def ur(nid: int, u: tuple) -> float:
        p = cyl[nid][1]
        return u[0] * math.cos(p) + u[1] * math.sin(p)

    w = sorted((cyl[n][2], ur(n, u)) for n, u in disp("GEN0").items())
    up = {n: ur(n, u) for n, u in disp("PATCH").items()}
    if ("displacements", "SECTION") in blk:
        up.update({n: ur(n, u) for n, u in disp("SECTION").items()})
    uaux = {n: u[0] for n, u in disp("AUX").items()}
    uf = {n: ur(n, u) for n, u in disp("FACES").items()}

    def edge(p: float) -> float:
        ids = a.edges[round(p, 9)]
        return sum(uf[n] for n in ids) / len(ids)
    balls = []
    fb = [0.0, 0.0]
    for (th, share, aux, wts), k, rw, sh in zip(a.balls, ks, a.read_weights, shifts):
        # the angular part of the patch's offset: the ring's edges' mean u_r averaged with
        # the load's weights over its angles, less its value at theta_j
        smear = sum(v * edge(cyl[n][1]) for n, v in wts.items()) - edge(math.radians(th))
        # the tied mean u_r (the patch's; the section's for section-load): the auxiliary
        # node's x where the equation is active (7 digits of itself), from the nodes
        # otherwise
        u_tied = uaux[aux] if k > 0 else sum(v * up[n] for n, v in wts.items())
        # u_ref: what the approach is read against (the tied mean, or the section's)
        u_ref = u_tied if rw is wts else sum(v * up[n] for n, v in rw.items())
        delta = a.rust.cam(th) - u_ref
        # the force the quarter's ring receives from this ball: the spring's, whose
        # ground is moved by the cam and the shift
        pq = k * (a.rust.cam(th) + sh - u_tied)
        balls.append({"theta": th, "share": share, "k": k, "delta": delta,
                      "p": pq / share + 0.0, "law": K_BALL * max(delta, 0.0) ** 1.5,
                      "shift": sh, "offset": u_tied - u_ref, "smear": smear})
        for n, v in wts.items():  # on the ring: radial at each loaded node
            fb[0] += pq * v * math.cos(cyl[n][1])
            fb[1] += pq * v * math.sin(cyl[n][1])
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
                    "side studies, one readout")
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
    ap.add_argument("--ball-readout", choices=("patch", "section"), default="section",
                    help="what a ball's approach is read against: 'patch' the mean u_r over "
                    "the loaded patch (the first versions), 'section' the mean u_r over the "
                    "ring's cross-section at the ball (the force still on the patch); the "
                    "acceptance and the side studies use it (default section)")
    ap.add_argument("--no-compare", dest="compare", action="store_false", help="do not "
                    "solve the other readout (on the meshes, the patch study and the cage)")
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
        opts.penalty_mesh, opts.compare = "none", False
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
    # across the bearing width than its default 5 (the 0° ball's load moves with them)
    rust["rows"] = run_rust(exe, "revolution", extra=(f"numerics.bore_width_hats={ROWS_DIAG}",))
    primary = opts.ball_readout
    global JOB_SUFFIX
    JOB_SUFFIX = "" if opts.compare else "_alone"
    # the patch readout first: the section readout starts from its solution on each mesh
    readouts = [r for r in ("patch", "section") if r == primary or opts.compare]
    res: dict[str, dict[str, Result]] = {ro: {} for ro in readouts}  # per readout, mesh
    sides: dict[str, dict[str, Result]] = {ro: {} for ro in readouts}
    missing: list[str] = []

    def say(text: str) -> None:
        print(f"  solving {text} ...", file=sys.stderr, flush=True)

    def start_of(ro: str, name: str, prev: "Result | None") -> "Result | None":
        """Every section-readout solve starts from the patch readout's solution on its
        mesh (when solved), the others from the previous mesh's."""
        return res["patch"].get(name, prev) if ro != "patch" and "patch" in res else prev
    try:
        for ro in readouts:
            results, side = res[ro], sides[ro]
            prev = None
            for name in names:
                say(f"{name} (cam of revolution, readout {ro})")
                try:
                    results[name] = solve(MESHES[name], rust["revolution"], workdir, reuse,
                                          ccx_contact_check=(ro == primary
                                                             and name == opts.ccx_contact_mesh),
                                          start=start_of(ro, name, prev), budget=opts.budget,
                                          readout=ro)
                    prev = results[name]
                except (RuntimeError, KeyError, OSError) as exc:
                    missing.append(f"mesh {name} (readout {ro}): {str(exc).splitlines()[0]}")
                    continue
                if ro == primary and name == opts.sm_mesh:
                    say(f"{name} (cam of semi-momentless, readout {ro})")
                    side["sm"] = solve(MESHES[name], rust["semi-momentless"], workdir, reuse,
                                       start=results[name], budget=opts.budget, readout=ro)
                if name == opts.patch_mesh:
                    st = start_of(ro, name, results[name])
                    for key, patch in PATCH_STUDY.items():
                        say(f"{name} with the patch {key} (readout {ro})")
                        side[key] = solve(MESHES[name], rust["revolution"], workdir, reuse,
                                          patch=patch, tag=f"_patch{key}", start=st,
                                          budget=opts.budget, readout=ro)
                    if ro == "section":  # the limit: no patch, the force over the section
                        say(f"{name} with the force over the section (readout section-load)")
                        side["section-load"] = solve(MESHES[name], rust["revolution"], workdir,
                                                     reuse, start=st, budget=opts.budget,
                                                     readout="section-load")
            if ro != primary:
                continue
            if opts.thick and "main" in results:
                say(f"main-thick (layers only, readout {ro})")
                side["thick"] = solve(MESHES["main-thick"], rust["revolution"], workdir, reuse,
                                      start=results["main"], budget=opts.budget, readout=ro)
            if opts.penalty_mesh in results:
                global PENALTY
                keep = PENALTY
                try:
                    for pen in PENALTY_STUDY:
                        say(f"{opts.penalty_mesh} with the penalty {pen:g} (readout {ro})")
                        PENALTY = pen
                        side[f"pen{pen:g}"] = solve(MESHES[opts.penalty_mesh],
                                                    rust["revolution"], workdir, reuse,
                                                    tag=f"_pen{pen:g}", budget=opts.budget,
                                                    readout=ro)
                finally:
                    PENALTY = keep
        cage_names = [n for n in opts.cage_meshes.split(",") if n in res[primary]]
        if cage_names:
            rust["cage"] = run_rust(exe, "revolution", CAGE)
            rust["cage-sm"] = run_rust(exe, "semi-momentless", CAGE)
            for ro in readouts:
                prev = None
                for name in cage_names:
                    if name not in res[ro]:
                        continue
                    say(f"{name} with the cage at {CAGE:g}° (readout {ro})")
                    start = prev or res[ro][name]
                    if ro != "patch" and f"cage-{name}" in sides.get("patch", {}):
                        start = sides["patch"][f"cage-{name}"]
                    prev = sides[ro][f"cage-{name}"] = solve(
                        MESHES[name], rust["cage"], workdir, reuse, tag=f"_cage{CAGE:g}",
                        start=start, budget=opts.budget, readout=ro)
    finally:
        if cleanup:
            shutil.rmtree(workdir, ignore_errors=True)
    results, side = res[primary], sides[primary]
    t_total = time.perf_counter() - t0
    if not results:
        print("no FE result", file=sys.stderr)
        return 1
    best = results[list(results)[-1]]
    warnings: list[str] = []
    text = render(results, best, side, rust, t_total, missing, warnings, res, sides, primary)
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
PATCH_STUDY = {"small": (1.0, 1.25), "large": (4.0, 5.0), "tiny": (0.5, 0.625)}


READOUT_NAME = {"patch": "patch-mean readout", "section": "section readout",
                "section-load": "force over the section"}
D_BALL, F_OUTER = 11.112, GROOVES[1]  # paper-1: ball diameter (mm), outer groove radius / D_w


def hertz_semi_axes(p: float) -> tuple[float, float]:
    """The outer-race contact ellipse (mm): semi-axis across the race (axial) and along
    it, at the load p (N), Hamrock & Brewe (1983): k = (R_y/R_x)^(2/pi),
    E(k) = 1 + (pi/2 - 1) R_x/R_y; the raceway radius R_IN (no groove in the FE ring,
    the bearing's groove ratio across it)."""
    rx = 1.0 / (2.0 / D_BALL - 1.0 / R_IN)
    ry = 1.0 / (2.0 / D_BALL - 1.0 / (F_OUTER * D_BALL))
    k = (ry / rx) ** (2.0 / PI)
    ell = 1.0 + (PI / 2.0 - 1.0) * rx / ry
    rr = 1.0 / (1.0 / rx + 1.0 / ry)
    e_red = E_BR / (1.0 - NU_BR ** 2)  # 2 / ((1 - nu^2)/E + (1 - nu^2)/E)
    a = (6.0 * k * k * ell * p * rr / (PI * e_red)) ** (1.0 / 3.0)
    b = (6.0 * ell * p * rr / (PI * k * e_red)) ** (1.0 / 3.0)
    return a, b


def acceptance(r: Result, rev: Rust):
    """w(front) and the loaded balls' loads of the revolution model against FE result r:
    (dw, {theta: deviation}, unloaded balls unloaded in the model too, ok_w, ok_p)."""
    loaded = [b for b in r.balls if b["p"] > 0.05 * max(x["p"] for x in r.balls)]
    dw = rev.w(0.0) / r.w0 - 1
    devs = {b["theta"]: rev.ball_load(b["theta"]) / b["p"] - 1 for b in loaded}
    zero_ok = all(rev.ball_load(b["theta"]) == 0.0 for b in r.balls if b["p"] <= 0.0)
    return (dw, devs, zero_ok, abs(dw) <= ACCEPT,
            max(abs(v) for v in devs.values()) <= ACCEPT and zero_ok)


def render_readout(res, sides, primary, rust, thetas, best) -> str:
    """The section "The ball readout": the patch study of each readout, the force over
    the section, the patch's offset from the section, the meshes, the argument."""
    rev = rust["revolution"]
    loaded = [t for t in thetas if rev.ball_load(t) > 0]
    study: dict[str, list[Result]] = {}
    for ro in ("patch", "section"):
        sd = sides.get(ro, {})
        keys = [k for k in PATCH_STUDY if k in sd]
        if not keys:
            continue
        base = res.get(ro, {}).get(sd[keys[0]].mesh.name)
        study[ro] = sorted([r for r in [base] + [sd[k] for k in keys] if r is not None],
                           key=lambda r: r.patch)
    sl = sides.get("section", {}).get("section-load")
    if not study:
        return "(not run)"
    mesh = next(iter(study.values()))[0].mesh.name

    def plab(r: Result) -> str:
        return f"±{r.patch[0]:g} mm × ±{r.patch[1]:g}°"

    def cells(r: Result) -> list[str]:
        out = []
        for t in loaded:
            fe = r.ball(t)["p"]
            out.append(f"{fe:.1f} ({sr.pct(rev.ball_load(t), fe, 1)})")
        worst = max(abs(rev.ball_load(t) / r.ball(t)["p"] - 1) for t in loaded)
        return out + [f"{100 * worst:.1f} %"]
    rows = []
    for ro, rs in study.items():
        for r in rs:
            rows.append([READOUT_NAME[ro], plab(r), f"{r.w0:.5f}"] + cells(r))
    if sl is not None:
        rows.append([READOUT_NAME["section-load"], "none: over the section", f"{sl.w0:.5f}"]
                    + cells(sl))
    rows.append(["revolution (the model)", "-", f"{rev.w(0.0):.5f}"]
                + [f"{rev.ball_load(t):.1f}" for t in loaded] + ["-"])
    t_a = sr.fmt_table(["readout", f"patch (mesh {mesh})", "w(0) mm"]
                       + [f"FE P({t:g}°) N (rev vs FE)" for t in loaded]
                       + ["largest rev vs FE"], rows)

    def spread(rs: list[Result]) -> tuple[float, float]:
        """Largest (max - min) / value at the default patch over the loaded balls, over
        all the patches and over the two smallest."""
        base = next((r for r in rs if r.patch == (PATCH_DZ, PATCH_DPHI)), rs[0])
        full = max((max(r.ball(t)["p"] for r in rs) - min(r.ball(t)["p"] for r in rs))
                   / base.ball(t)["p"] for t in loaded)
        two = max(abs(rs[1].ball(t)["p"] - rs[0].ball(t)["p"]) / base.ball(t)["p"]
                  for t in loaded) if len(rs) > 1 else 0.0
        return full, two
    spreads = {ro: spread(rs) for ro, rs in study.items()}
    lines = [f"{READOUT_NAME[ro]}: up to {100 * f:.1f} % over the {len(study[ro])} patches, "
             f"{100 * t:.1f} % between the two smallest" for ro, (f, t) in spreads.items()]
    t_spread = "How far the loaded balls' FE loads move with the patch: " + "; ".join(lines) + "."
    # the patch's offset from the section (section runs)
    t_off = "(not run)"
    if "section" in study:
        orows = []
        allth = [b["theta"] for b in study["section"][0].balls]
        for r in study["section"]:
            orows.append([plab(r)] + [f"{1000 * r.ball(t)['offset']:+.2f} "
                                      f"({1000 * r.ball(t)['smear']:+.2f})" for t in allth])
        t_off = sr.fmt_table([f"patch (mesh {mesh})"] + [f"{t:g}°" for t in allth], orows)
    # both readouts on every mesh
    mrows = []
    for ro in ("patch", "section"):
        for name, r in res.get(ro, {}).items():
            mrows.append([name, READOUT_NAME[ro], f"{r.w0:.5f}"] + cells(r)
                         + [str(r.passes), f"{r.seconds:.0f}" + (" (reused)" if r.reused else "")])
    t_mesh = sr.fmt_table(["mesh", "readout", "w(0) mm"]
                          + [f"FE P({t:g}°) N (rev vs FE)" for t in loaded]
                          + ["largest rev vs FE", "passes", "ccx s"], mrows)
    mesh_notes = []
    for ro in ("patch", "section"):
        rs = list(res.get(ro, {}).values())
        for r0, r1 in zip(rs, rs[1:]):
            d = max(abs(r1.ball(t)["p"] / r0.ball(t)["p"] - 1) for t in loaded)
            mesh_notes.append(f"{READOUT_NAME[ro]}, {r0.mesh.name} → {r1.mesh.name}: "
                              f"{100 * d:.2f} %")
    # the numbers of the argument
    sec = study.get("section", [])
    dflt = next((r for r in sec if r.patch == (PATCH_DZ, PATCH_DPHI)), None)
    p0 = best.ball(loaded[0])["p"]
    pmax = max(best.ball(t)["p"] for t in loaded)
    tmax = max(loaded, key=lambda t: best.ball(t)["p"])
    (a0, b0), (a1, b1) = hertz_semi_axes(p0), hertz_semi_axes(pmax)
    arg = []
    est, bow = "", ""
    if sec:
        u0 = rev.cam(loaded[0]) - sec[0].ball(loaded[0])["delta"]  # the section's u_r at 0°
        est = ("u″ ≈ −4 u at the major axis: " + ", ".join(
            f"{-4 * 1000 * u0 * math.radians(d) ** 2 / 6:+.2f} µm for ±{d:g}°"
            for d in sorted({r.patch[1] for r in sec}))
            + f", against δ ≈ {1000 * sec[0].ball(loaded[0])['delta']:.1f} µm there")
        un = [b for b in (dflt or sec[0]).balls if b["p"] <= 0]
        if un:
            bow = (f" (at the unloaded balls, {un[0]['theta']:g}–{un[-1]['theta']:g}°, the "
                   f"raceway under the patch lies up to "
                   f"{1000 * max(abs(b['offset'] - b['smear']) for b in un):.1f} µm from the "
                   f"section mean, the angular part removed)")
    if dflt is not None:
        b_0 = dflt.ball(loaded[0])
        arg.append(f"At the {loaded[0]:g}° ball, the ±{PATCH_DPHI:g}° patch's mean lies "
                   f"{1000 * b_0['offset']:+.2f} µm from the section's "
                   f"({1000 * b_0['smear']:+.2f} µm "
                   f"of it the angular mean of the ring's edges), against δ = "
                   f"{1000 * b_0['delta']:.2f} µm.")
    small = min((r for rs in study.values() for r in rs), key=lambda r: r.patch)
    arg.append(f"The smallest patch studied, ±{small.patch[0]:g} × "
               f"±{R_IN * math.radians(small.patch[1]):.2f} mm (across × along the race), "
               f"is still {R_IN * math.radians(small.patch[1]) / b0:.0f} times the contact's "
               f"length along the race.")
    if "section" in spreads and "patch" in spreads:
        fp, tp = spreads["patch"]
        fs, ts = spreads["section"]
        if fs < fp:
            arg.append(f"The section readout cuts the patch dependence of the loads from "
                       f"{100 * fp:.1f} % to {100 * fs:.1f} % over the patches studied, and "
                       f"from {100 * tp:.1f} % to {100 * ts:.1f} % between the two smallest. "
                       f"It does not remove it: what remains is where the force acts (a "
                       f"patch of ±{study['section'][-1].patch[1]:g}° spreads the ball over "
                       f"{2 * study['section'][-1].patch[1] / (360.0 / N_BALLS):.0%} of the "
                       f"ball spacing and bends the ring between the balls differently), "
                       f"and it shrinks with the patch instead of growing.")
        else:
            arg.append(f"The section readout does **not** reduce the patch dependence: "
                       f"{100 * fs:.1f} % over the patches studied against {100 * fp:.1f} % "
                       f"with the patch-mean readout ({100 * ts:.1f} % against "
                       f"{100 * tp:.1f} % between the two smallest).")
    if sl is not None and sec:
        d = max(abs(sl.ball(t)["p"] / sec[0].ball(t)["p"] - 1) for t in loaded)
        arg.append(f"With no patch at all (the force spread over the section, "
                   f"work-conjugate with the section readout in one potential) the loads are "
                   f"within {100 * d:.1f} % of the section readout on the smallest patch: "
                   f"the patch load with the section's δ, which is not one potential, makes "
                   f"no artefact of its own.")
    u_ring = 1000 * abs(best.ball(loaded[0])["delta"] - rev.cam(loaded[0]))
    return f"""**Why Hertz's δ is an approach of distant points.** Hertz solved two elastic
half-spaces pressed together by P: the pressure p(x, y) = p0 √(1 − x²/a² − y²/b²) on the
ellipse gives each surface point of the contact a displacement u(x, y) = (1 − ν²)/(π E) ∫
p/|r − r′| dA′, and the condition that the two deformed surfaces touch across the
ellipse, u1 + u2 = δ − (the gap of the undeformed profiles), fixes a, b and δ. So δ is
the approach of the two bodies as wholes: of two points, one in each body, far from
the contact compared with a and b (at infinity for the half-spaces; in a finite body,
at a distance small against the body but large against the contact), where the local
field, which decays like 1/r, has died out. The indentation of both bodies under the
ball — the whole local compliance — is inside K δ^1.5 (here K is two such contacts in series; on the outer race the ellipse
is about {a0:.2f} × {b0:.2f} mm at {p0:.0f} N and {a1:.2f} × {b1:.2f} mm at {pmax:.0f} N
({tmax:g}° ball), semi-axes across × along the race). What a structural model must add
is the displacement of the ring **without** that local field at the ball: for a curved
beam, the displacement of its section, which is what the Rust model's ring gives (its
section translates and twists, it does not deform; the ball sits at mid-width, where the
twist moves nothing radially).

The first versions read δ = A f(θ_j) − ū_r with ū_r the mean u_r over the loaded patch
(the **patch-mean readout**, `--ball-readout patch`). That differs from the section's
displacement in two ways, both set by the patch rather than the structure: (i) it holds
the FE's own indentation under the patch, a second copy of what the law holds, growing
like P/(E s) as the patch size s shrinks; (ii) it averages the ring's displacement over the
patch's angles instead of taking it at θ_j, which for the ring's nearly cos 2φ shape is
about u″ Δφ²/6 ({est}), vanishing as the patch shrinks. Besides, the FE ring's section
is not rigid: across the width its u_r is the twist (linear, it cancels in both means)
plus a bowing{bow}. So the patch-mean loads have no limit as the patch shrinks to the
real contact: (i) diverges while (ii) goes away (on a given mesh (i) stops growing at the
element size, and the loads then depend on the mesh instead).

The **section readout** (`--ball-readout section`): ū_r is the mean of u_r over the
ring's whole cross-section (r {R_IN}–{R_BORE} mm, z {Z0_RING:g}–{Z1_RING:g} mm) on the plane
φ = θ_j (consistent weights of the C3D20 shape functions on that plane), the FE section's
radial translation (the least-squares rigid motion of the section, at mid-width), like
the model's beam: that is the like-for-like quantity, while the FE section's bowing at
the ball is a property of the solid ring that the beam does not have ("Solid ring vs
curved beam" below). The force stays a uniform pressure on the patch,
where the ball presses. Work-conjugacy: the auxiliary node stays tied to the patch mean,
on which the force acts, so each pass is a symmetric linear solve in which the spring's
force does work on the displacement of the patch it loads; the spring's ground is moved
by s_j = ū_patch − ū_section of the last pass, so that at the fixed point the spring's force
is k_j (A f − ū_section) = K δ^1.5 with δ read against the section (s_j, a few µm
against the ring's {u_ring:.0f} µm at the {loaded[0]:g}° ball, settles in a few passes). That
is not the minimum of one potential (the force acts on the patch, the approach is read on the section), and it is not meant to
be: it is a Hertz contact on a structure, the force at the contact, the approach of distant
points. The work-conjugate alternative — the auxiliary node tied to the section mean and
the force spread over the section with the same weights — puts part of the ball's force
straight onto the ring's outer surface, into the bore contact; it is run once below as the
limit with no patch at all ("force over the section").

The loads (FE, with the revolution model's deviation from FE in brackets):

{t_a}

{t_spread} {' '.join(arg)}

The patch's offset from the section, ū_r(patch) − ū_r(section) in µm, from the section
runs (in brackets its angular part: the mean u_r of the ring's two edges, z = {Z0_RING:g} and
{Z1_RING:g} mm, where the twist cancels and the ball's local field has died out, averaged
with the patch's weights over its angles, less its value at θ_j; the rest is the
indentation under the patch and the bowing of the section — at the unloaded balls,
60–90°, the bowing alone):

{t_off}

Both readouts on every mesh (default patch; the section readout starts from the
patch-mean solution of the same mesh):

{t_mesh}

Mesh changes of the loaded balls' loads: {'; '.join(mesh_notes) or '(one mesh only)'}."""


def vec(v) -> str:
    return "(" + ", ".join(f"{x:.2f}" for x in v[:2]) + ")"


def render(results, best: Result, side, rust, t_total, missing, warnings, res=None, sides=None,
           primary: str = "patch") -> str:
    rev, sm = rust["revolution"], rust["semi-momentless"]
    fe_sm = side.get("sm")
    scale = sm.amplitude / rev.amplitude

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
    dw, devs, zero_ok, ok_w, ok_p = acceptance(best, rev)
    dp_th = max(devs, key=lambda t: abs(devs[t]))
    dp = devs[dp_th]
    ok = ok_w and ok_p
    if not ok:
        warnings.append(f"acceptance (5 %, readout {primary}): revolution w(front) "
                        f"{100 * dw:+.2f} %, largest ball-load deviation {100 * dp:+.1f} % "
                        f"(ball at {dp_th:g}°)")
    every = [r for d in (res or {}).values() for r in d.values()]
    every += [r for d in (sides or {}).values() for r in d.values()]
    if not all(r.converged for r in every + list(results.values()) + list(side.values())):
        warnings.append("a fixed point did not converge (see the convergence tables)")
    # balls detail
    brow = []
    offs = best.readout == "section"
    for b in best.balls:
        brow.append([f"{b['theta']:g}", f"{b['share']:g}", f"{1000 * rev.cam(b['theta']):.1f}",
                     f"{1000 * b['delta']:.3f}"]
                    + ([f"{1000 * b['offset']:.3f}"] if offs else [])
                    + [f"{b['k']:.1f}", f"{b['p']:.1f}",
                       f"{b['law']:.1f}", f"{1000 * rev.ball_deflection(b['theta']):.3f}",
                       f"{rev.ball_load(b['theta']):.1f}"])
    where = {"patch": "patch", "section": "section", "section-load": "section"}[best.readout]
    t_balls = sr.fmt_table(["θ deg", "share in the quarter", "cam A f(θ) µm",
                            f"FE δ = A f − ū_r({where}) µm"]
                           + (["ū_r(patch) − ū_r(section) µm"] if offs else [])
                           + ["k (quarter) N/mm",
                              "FE P = k δ / share N", "K δ^1.5 N", "revolution δ µm",
                              "revolution P N"], brow)
    # lift-off
    lrow = []
    model_rows = {float(r["z_mm"]) for r in rev.data["bore_rows"]}
    model_rows_txt = ", ".join(f"{z:g}" for z in sorted(model_rows))
    for z in ROWS:
        fe = face_lift(best, z)
        mdl = quarter(rev.lift_off(z)) if z in model_rows else None
        mds = quarter(sm.lift_off(z)) if z in model_rows else None
        lrow.append([f"{z:g}", fmt_intervals(fe), fmt_intervals(mdl) if mdl is not None else "-",
                     fmt_intervals(mds) if mds is not None else "-"])
    t_lift = sr.fmt_table(["row z mm", "FE: faces with zero contact pressure, φ deg",
                           "revolution", "semi-momentless"], lrow)
    from_patch = bool(res) and "patch" in res and primary != "patch"
    start_text = ("the patch-mean readout's solution of the same mesh (its own start: the "
                  "Rust model's loads and a closed contact on the first mesh, the previous "
                  "mesh's solution on the next ones)" if from_patch else
                  "the Rust model's loads and a closed contact on the first mesh, the "
                  "previous mesh's solution on the next ones")
    start_note = ("Each mesh starts from the patch-mean readout's solution of the same mesh"
                  if from_patch else "Each mesh after the first starts from the previous "
                  "one's solution")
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
                 f"alone.) {start_note}, hence the few passes.") if notes else ""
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
    t_readout = render_readout(res or {primary: results}, sides or {primary: side}, primary,
                               rust, thetas, best)
    cage_ros = [ro for ro in ("patch", "section") if ro in (sides or {primary: side})
                and any(k.startswith("cage-") for k in (sides or {primary: side})[ro])]
    cage_ros.sort(key=lambda ro: ro != primary)
    cage_by = {ro: {k[5:]: r for k, r in (sides or {primary: side})[ro].items()
                    if k.startswith("cage-")} for ro in cage_ros}
    cage_res = [(f"cage-{n}", r) for n, r in cage_by.get(primary, {}).items()]
    if cage_res:
        cr, cs = rust["cage"], rust["cage-sm"]
        cage_rows = []
        for name, r in cage_by[primary].items():
            others = [cage_by[ro].get(name) for ro in cage_ros]
            for lab, z in (("w(z = 0)", 0.0), (f"w(z_b = {ZB:g})", ZB), ("w(z = 30)", 30.0)):
                row = [name, f"{lab}, φ = 0, mm", f"{cr.w(z):.4f}", f"{cs.w(z):.4f}"]
                for o in others:
                    row += ([f"{o.w_at(z):.4f}", rel(cr.w(z), o.w_at(z))] if o else ["-", "-"])
                cage_rows.append(row)
            for b in r.balls:
                th = b["theta"]
                row = [name, f"ball at {th:g}°, N", f"{cr.ball_load(th):.1f}",
                       f"{cs.ball_load(th):.1f}"]
                for o in others:
                    row += ([f"{o.ball(th)['p']:.1f}", rel(cr.ball_load(th), o.ball(th)["p"])]
                            if o else ["-", "-"])
                cage_rows.append(row)
        head = ["mesh", "reading", "revolution", "semi-momentless (model only)"]
        for ro in cage_ros:
            head += [f"FE, {READOUT_NAME[ro]}", "rev vs FE"]

        def cdev(r):
            cl = [b for b in r.balls if b["p"] > 0.05 * max(x["p"] for x in r.balls)]
            return max((cr.ball_load(b["theta"]) / b["p"] - 1 for b in cl), key=abs)
        last = list(cage_by[primary])[-1]
        t_cage = (sr.fmt_table(head, cage_rows)
                  + f"\n\nLargest ball-load deviation of the revolution model here ("
                  + "; ".join(f"{last} mesh, {READOUT_NAME[ro]}: "
                              f"{100 * cdev(cage_by[ro][last]):+.1f} %, w(0) "
                              f"{100 * (cr.w(0.0) / cage_by[ro][last].w0 - 1):+.2f} %"
                              for ro in cage_ros if last in cage_by[ro])
                  + "). Passes / ccx s: "
                  + "; ".join(f"{READOUT_NAME[ro]}: " + ", ".join(
                      f"{n} {r.passes} / {r.seconds:.0f}" for n, r in cage_by[ro].items())
                      for ro in cage_ros) + ".")
    else:
        t_cage = "(not run)"
    stat_max = max(abs(x) for x in ring_res[:2] + fs_res[:2])
    conv_last = notes[-1].split("loads by up to ")[-1] if notes else "(one mesh only)"
    cc_max = (f"{100 * max(abs(bc['p'] / b['p'] - 1) for b, bc in zip(rc.balls, cc['balls']) if b['p'] > 0):.1f} %"
              if cc is not None else "(not run)")
    uniq = {id(r): r for r in every + list(results.values()) + list(side.values())}
    ccx_all = sum(r.seconds for r in uniq.values())
    ccx_all += sum(r.ccx_check["seconds"] for r in uniq.values() if r.ccx_check)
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
    readout_text = {
        "patch": (f"ū_r the ring's mean radial displacement over the loaded patch (the "
                  f"patch-mean readout, `--ball-readout patch`)"),
        "section": (f"ū_r the mean radial displacement of the ring's whole cross-section on "
                    f"the plane φ = θ_j (the section readout, `--ball-readout section`; "
                    f"the spring's ground is moved by s_j = ū_patch − ū_section of the last "
                    f"pass, so that its force is k_j δ with δ read on the section; why: "
                    f"\"The ball readout\" below)")}[primary]
    other_verdict = ""
    for ro, rr in (res or {}).items():
        if ro == primary or not rr:
            continue
        r_o = rr[list(rr)[-1]]
        dw_o, devs_o, zero_o, okw_o, okp_o = acceptance(r_o, rev)
        other_verdict += (
            f"\n\nWith the {READOUT_NAME[ro]} (`--ball-readout {ro}`) on the {r_o.mesh.name} "
            f"mesh it would be **{'met' if okw_o and okp_o else 'not met'}**: w(front) "
            f"{100 * dw_o:+.2f} %, ball loads "
            f"{', '.join(f'{t:g}° {100 * v:+.1f} %' for t, v in devs_o.items())}. "
            + ("The acceptance is read with the section readout: the patch mean counts the "
               "ring's local indentation a second time and averages its displacement over "
               "the patch's angles (argued below)." if primary == "section" else
               "The acceptance is read with the patch-mean readout (see below why the "
               "section readout is not used)."))
    patch_unc = "not studied"
    sdp = (sides or {}).get(primary, side)
    pst = [r for k, r in sdp.items() if k in PATCH_STUDY]
    base_pp = results.get(pst[0].mesh.name) if pst else None
    if pst and base_pp is not None:
        allp = [base_pp] + pst
        tl = [t for t in thetas if rev.ball_load(t) > 0]
        u = max((max(r.ball(t)["p"] for r in allp) - min(r.ball(t)["p"] for r in allp))
                / base_pp.ball(t)["p"] for t in tl)
        patch_unc = (f"the loads move by up to {100 * u:.1f} % over patches of "
                     f"±{min(r.patch[0] for r in allp):g} to "
                     f"±{max(r.patch[0] for r in allp):g} mm")
    patch_cause = ("With the section readout the FE δ no longer holds the ring's "
                   "indentation under the patch nor the patch's angular mean, but the "
                   "force is still spread over it: " + patch_unc + " (\"The ball "
                   "readout\"), shrinking with the patch." if primary == "section" else
                   "The ring's local compliance under the patch and the patch's angular "
                   "mean enter the FE δ (the model has the Hertz law only): " + patch_unc
                   + ", so the FE ball loads are only as sharp as the patch.")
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
finest mesh solved, {best.mesh.name}, {READOUT_NAME[primary]}): {verdict}. The FE side:
statics closed to
{stat_max:.3f} N (ring and flexspline, quarter), the ball loads' last mesh change
{conv_last}, ccx's own contact within {cc_max} of ours on the ball loads; its remaining
uncertainty is the ball patch ({patch_unc}, "The ball readout" below).{other_verdict}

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
  δ = A f(θ_j) − ū_r, {readout_text}. The ball force reaches the ring as a uniform
  pressure on the patch z_b ± {PATCH_DZ:g} mm, θ_j ± {PATCH_DPHI:g}° (consistent weights,
  an `*EQUATION` tying an auxiliary node to the patch's mean u_r). Each pass the ball is a
  **linear** spring (SPRING1 on the auxiliary node) of secant stiffness k_j = share K δ_j^½,
  and the cam enters as the force k_j (A f(θ_j) + s_j) on that node (a spring to a ground
  moved by the cam, written exactly, which avoids finding 1; s_j = 0 with the patch-mean
  readout). The ball force is then k_j (A f + s_j − ū_patch), read from the auxiliary
  node's displacement. The revolution model's cam for all runs except the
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
  largest load. Start: {start_text}.
  History on the {best.mesh.name} mesh (pass: contact points changed / law mismatch): {hist}.
* The first version's ccx surface-to-surface contact is kept as a cross-check (below).

## FE against the Rust model

{sm_note} The column "revolution, {ROWS_DIAG} bore rows" is a diagnostic, not the model
checked: the same model with `--set numerics.bore_width_hats={ROWS_DIAG}` (default 5; A =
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

## The ball readout: the patch mean or the section

{t_readout}

## What is left

{miss}
* The groove is in neither model: the Rust model's outer ring is a curved beam of the
  rectangular section B × t = {BW:g} × {T_RING:g} mm (`generator.rs`), the FE ring the same
  rectangle as a solid, raceway at r = {R_IN} mm. Teeth absent (bare rim), no friction,
  NLGEOM off; the FE contact is a penalty (penetration ≤ {1000 * best.max_pen:.3f} µm).
* The lift-off rows use element faces (mean of their points), not the model's hat rows.
  They differ clearly: in FE the ring bears mostly on its edge rows (z = 3 and 27) and
  on the ball plane, with contact at different angles front and back; the model's
  {len(rev.data['bore_rows'])} rows (z = {model_rows_txt} mm in its JSON) follow that
  pattern only in part (table above).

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
* **The ball patch.** {patch_cause}
* Solid ring vs curved beam: the FE section deforms across the width (the bore rows
  see it), the model's section only translates and twists.
"""


if __name__ == "__main__":
    sys.exit(main())
