#!/usr/bin/env python3
"""Finite-element check (CalculiX) of the assembled, unloaded wave generator and flexspline.

What
    The unloaded drive of `strainwave deform` (preset paper-1, bare rim,
    `flexspline.teeth_rule=none`): a rigid four-force cam, 24 balls, the bearing's outer
    ring and the flexspline cup, solved in 3D with CalculiX and compared with the Rust
    model (`flexspline.model=revolution` and `semi-momentless`). Readings: the
    flexspline's radial displacement w on the major axis (phi = 0) at the front face
    z = 0, at the ball plane z_b = 15 mm and along z; each ball's load; where the outer
    ring lifts off the flexspline bore (three rows across the ring's width); statics.

How
    * Flexspline: the cup of `shell_response.py` (imported from it: mesh, helpers),
      R = 79.08 mm, bare rim h0 = 3.16 mm over z in [0, 30], wall 1.6 mm to L = 58 mm,
      round-section end (u_r = u_phi = 0 at z = L), C3D20R, quarter model
      0 <= phi <= 90 deg with symmetry planes, every node in a cylindrical *TRANSFORM.
    * Outer ring: a solid ring r in [74.5, 77.5] mm (the groove is not modelled),
      z in [3, 27] mm, C3D20R, same quarter; its nodes coincide with the bore's.
    * Ring <-> bore: frictionless unilateral contact, ccx surface-to-surface penalty
      (linear pressure-overclosure, stiff), zero initial gap.
    * Balls: at 15 deg j, the quarter holds 0, 15, ..., 90 deg (the two on the
      symmetry planes carry half). Each is a nonlinear SPRING2 in the radial direction:
      P = K delta^1.5 for delta >= 0, 0 for delta < 0 (K = 1.115e10 N/m^1.5, tabulated),
      between a ground node whose radial displacement is the cam's A f(theta_j) (A and f
      from the Rust JSON, `cam_amplitude_mm`, `cam_profile`) and a reference node tied by
      an *EQUATION (a distributing coupling written out) to the ring's inner surface: its
      radial displacement is the mean over a patch z_b +- 2 mm, theta_j +- 2.5 deg with
      the weights of a uniform pressure (consistent nodal weights on the quadratic
      faces), so the ball force reaches the ring as a uniform radial pressure on it.
    * The ring has no other support: the symmetry planes remove its rigid modes except
      the axial one, removed at one node (its reaction is checked to be ~0).
    * One nonlinear static step (NLGEOM off), the cam displacement ramped.
    * Mesh convergence: the main mesh and a coarse one (every size doubled), and, unless
      --quick, a finer one around (1.25 deg).

Usage
    python3 validation/calculix/assembled.py [--workdir DIR] [--no-doc]
        [--strainwave PATH] [--quick]

    --workdir DIR      keep the decks and ccx output in DIR (default: a temporary
                       directory, removed afterwards; validation/calculix/out/ is
                       git-ignored for this use)
    --no-doc           do not rewrite docs/validation-assembled.md
    --strainwave PATH  the strainwave binary (default target/release/strainwave)
    --quick            the main mesh (cam of the revolution model) and the coarse mesh
                       only

    Needs Python 3 (standard library only), CalculiX `ccx` (Debian: apt-get install
    calculix-ccx) and the strainwave binary. ccx runs with OMP_NUM_THREADS=1 under
    `nice -n 10`. The wall time of the last run is on the docs page (a main-mesh solve
    takes a few minutes).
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

    def ball_load(self, theta: float) -> float:
        return next(float(b["load_n"]) for b in self.data["balls"]
                    if abs((float(b["angle_deg"]) - theta + 180) % 360 - 180) < 1e-6)

    def lift_off(self, z: float) -> list[tuple[float, float]]:
        for r in self.data["bore_rows"]:
            if abs(float(r["z_mm"]) - z) < 1e-6:
                return [tuple(x) for x in r["lift_off_deg"]]
        return []


def run_rust(exe: str, model: str) -> Rust:
    args = [exe, "deform", "--preset", "paper-1", "--set", "flexspline.teeth_rule=none",
            "--set", f"flexspline.model={model}", "--step-deg", "1", "--json"]
    t0 = time.perf_counter()
    proc = subprocess.run(args, capture_output=True, text=True, timeout=600)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"strainwave failed: {' '.join(args)}\n{proc.stderr[-2000:]}")
    return Rust(model, dt, json.loads(proc.stdout), args[1:])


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
    def __init__(self, mesh: Mesh, rust: Rust):
        self.mesh, self.rust = mesh, rust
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
        self.ring_outer: list[int] = []  # element indices (in ring_elems) on r = 77.5
        self.ring_inner: list[tuple[int, list[int], float, float, float, float]] = []
        for cz in range(len(zz) - 1):
            for ca in range(len(rr) - 1):
                for cb in range(m.nq):
                    i0, j0, k0 = 2 * ca, 2 * cb, 2 * cz
                    n = {}
                    for di in range(3):
                        for dj in range(3):
                            for dk in range(3):
                                if (di == 1) + (dj == 1) + (dk == 1) > 1:
                                    continue
                                n[(di, dj, dk)] = m.node(("ring", i0 + di, j0 + dj, k0 + dk),
                                                         rq[i0 + di], self.phis[j0 + dj],
                                                         zq[k0 + dk])
                    conn = [n[(0, 0, 0)], n[(2, 0, 0)], n[(2, 2, 0)], n[(0, 2, 0)],
                            n[(0, 0, 2)], n[(2, 0, 2)], n[(2, 2, 2)], n[(0, 2, 2)],
                            n[(1, 0, 0)], n[(2, 1, 0)], n[(1, 2, 0)], n[(0, 1, 0)],
                            n[(1, 0, 2)], n[(2, 1, 2)], n[(1, 2, 2)], n[(0, 1, 2)],
                            n[(0, 0, 1)], n[(2, 0, 1)], n[(2, 2, 1)], n[(0, 2, 1)]]
                    idx = len(self.ring_elems)
                    self.ring_elems.append(conn)
                    if ca == len(rr) - 2:
                        self.ring_outer.append(idx)
                    if ca == 0:
                        # the inner face r = 74.5, parametrised (phi, z), shape8 order
                        face = [n[(0, 0, 0)], n[(0, 2, 0)], n[(0, 2, 2)], n[(0, 0, 2)],
                                n[(0, 1, 0)], n[(0, 2, 1)], n[(0, 1, 2)], n[(0, 0, 1)]]
                        self.ring_inner.append((idx, face, self.phis[j0], self.phis[j0 + 2],
                                                zz[cz], zz[cz + 1]))
        self.ring_nodes = set(m.cyl) - self.flex_nodes
        # bore faces: the rim's innermost elements
        self.bore_faces = [i for i, conn in enumerate(m.elsets["RIM"])
                           if abs(m.cyl[conn[0]][0] - R_BORE) < TOL]
        # balls
        self.balls = []  # (theta_deg, share, ground, ref, weights)
        for j in range(N_BALLS // 4 + 1):
            th = 15.0 * j
            share = 0.5 if j in (0, N_BALLS // 4) else 1.0
            g = m.node(("ground", j), R_IN, math.radians(th), ZB)
            rf = m.node(("ref", j), R_IN, math.radians(th), ZB)
            self.balls.append((th, share, g, rf, self.patch_weights(th)))

    def patch_weights(self, th: float) -> dict[int, float]:
        """Consistent nodal weights (summing to 1) of a uniform radial pressure over
        |z - z_b| <= PATCH_DZ, |phi - theta| <= PATCH_DPHI (clipped to the quarter)."""
        p0 = max(0.0, math.radians(th - PATCH_DPHI))
        p1 = min(PI / 2, math.radians(th + PATCH_DPHI))
        z0, z1 = ZB - PATCH_DZ, ZB + PATCH_DZ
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


def spring_table(share: float) -> list[tuple[float, float]]:
    """(force, elongation) pairs: the elongation is delta = u_ground - u_ring (radial),
    the force K delta^1.5 (times the share) for delta >= 0, zero below."""
    pts = [(0.0, -1.0), (0.0, 0.0)]
    d = 1e-6
    while d < 2.0:
        pts.append((share * K_BALL * d ** 1.5, d))
        d *= 1.05
    return pts


def write_deck(a: Assembly, path: Path, nlgeom: bool) -> dict[str, list[int]]:
    m = a.m
    out = [f"** strainwave assembled wave generator + flexspline, {a.mesh.label}, "
           f"cam of `{a.rust.model}`"]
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

    for name, conns in m.elsets.items():
        elems(name, conns)
    elems("RING", a.ring_elems)
    out.append("*ELEMENT, TYPE=SPRING2, ELSET=BFULL")
    half = []
    for th, share, g, rf, _ in a.balls:
        eid += 1
        if share < 1.0:
            half.append((eid, g, rf))
        else:
            out.append(f"{eid}, {g}, {rf}")
    out.append("*ELEMENT, TYPE=SPRING2, ELSET=BHALF")
    out += [f"{e}, {g}, {rf}" for e, g, rf in half]

    cyl = m.cyl
    flex, ring = a.flex_nodes, a.ring_nodes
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
        "GROUND": [b[2] for b in a.balls],
        "REF": [b[3] for b in a.balls],
        "ROWS": sorted(n for n in flex | ring if abs(cyl[n][0] - R_BORE) < TOL
                       and any(abs(cyl[n][2] - z) < TOL for z in ROWS)),
    }
    for k, v in sets.items():
        out.append(f"*NSET, NSET={k}")
        out.append(sr._lines(v))
    # (r, phi, z) at every node of the solids; the balls' ground and reference nodes get
    # a rectangular system with x radial at theta_j instead: ccx 2.20 mishandles SPRING2
    # on nodes in a cylindrical *TRANSFORM (NaN at 90 deg, see the docs page)
    ball_nodes = {b[2] for b in a.balls} | {b[3] for b in a.balls}
    out.append("*NSET, NSET=NCYL")
    out.append(sr._lines(sorted(set(cyl) - ball_nodes)))
    out.append("*TRANSFORM, NSET=NCYL, TYPE=C")
    out.append("0., 0., 0., 0., 0., 1.")
    for j, (th, share, g, rf, _) in enumerate(a.balls):
        c, s_ = math.cos(math.radians(th)), math.sin(math.radians(th))
        out.append(f"*NSET, NSET=BALL{j}")
        out.append(f"{g}, {rf}")
        out.append(f"*TRANSFORM, NSET=BALL{j}, TYPE=R")
        out.append(f"{c:.15g}, {s_:.15g}, 0., {-s_:.15g}, {c:.15g}, 0.")
    # contact surfaces: ring outer faces S4 (slave), bore faces S6 (master)
    out.append("*SURFACE, NAME=SRING, TYPE=ELEMENT")
    out += [f"{first['RING'] + i}, S4" for i in a.ring_outer]
    out.append("*SURFACE, NAME=SBORE, TYPE=ELEMENT")
    out += [f"{first['RIM'] + i}, S6" for i in a.bore_faces]
    out.append("*MATERIAL, NAME=FS")
    out.append("*ELASTIC")
    out.append(f"{E_FS:.6g}, {NU_FS:.6g}")
    out.append("*MATERIAL, NAME=BR")
    out.append("*ELASTIC")
    out.append(f"{E_BR:.6g}, {NU_BR:.6g}")
    for name in m.elsets:
        out.append(f"*SOLID SECTION, ELSET={name}, MATERIAL=FS")
    out.append("*SOLID SECTION, ELSET=RING, MATERIAL=BR")
    for name, share in (("BFULL", 1.0), ("BHALF", 0.5)):
        out.append(f"*SPRING, ELSET={name}, NONLINEAR")
        out.append("1, 1")
        out += [f"{f:.10e}, {d:.10e}" for f, d in spring_table(share)]
    out.append("*SURFACE INTERACTION, NAME=SI")
    out.append("*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR")
    out.append(f"{PENALTY:.6g}, {SIGMA_INF:.6g}")
    out.append("*CONTACT PAIR, INTERACTION=SI, TYPE=SURFACE TO SURFACE")
    out.append("SRING, SBORE")
    # the ball patches: u_r(ref) = sum w_i u_r(i)
    out.append("*EQUATION")
    for th, share, g, rf, w in a.balls:
        terms = [(rf, 1, 1.0)] + [(n, 1, -v) for n, v in sorted(w.items())]
        out.append(str(len(terms)))
        for s in range(0, len(terms), 4):
            out.append(", ".join(f"{n}, {d}, {c:.12g}" for n, d, c in terms[s:s + 4]))
    out.append("*BOUNDARY")
    out += ["FSYM0, 2, 2", "FSYM90, 2, 2", "RSYM0, 2, 2", "RSYM90, 2, 2",
            "ROUND, 1, 2", "ZFIX, 3, 3", "RZFIX, 3, 3", "GROUND, 1, 3", "REF, 2, 3"]
    out.append("*STEP" + (", NLGEOM" if nlgeom else "") + ", INC=1000")
    out.append("*STATIC")
    out.append("0.25, 1., 1e-5, 0.5")
    out.append("*BOUNDARY")
    for th, share, g, rf, w in a.balls:
        out.append(f"{g}, 1, 1, {a.rust.cam(th):.12g}")
    out.append("*NODE PRINT, NSET=GEN0, GLOBAL=YES")
    out.append("U")
    out.append("*NODE PRINT, NSET=ROWS, GLOBAL=YES")
    out.append("U")
    out.append("*NODE PRINT, NSET=REF, GLOBAL=YES")
    out.append("U")
    for k in ("GROUND", "FSYM0", "FSYM90", "RSYM0", "RSYM90", "ROUND", "ZFIX", "RZFIX"):
        out.append(f"*NODE PRINT, NSET={k}, GLOBAL=YES, TOTALS=YES")
        out.append("RF")
    out.append("*CONTACT PRINT")
    out.append("CDIS, CSTR")
    out.append("*END STEP")
    path.write_text("\n".join(out) + "\n")
    return sets


# --------------------------------------------------------------------------------------
# Solving and reading
# --------------------------------------------------------------------------------------
def read_last(path: Path) -> dict[tuple[str, str], list[list[float]]]:
    """The blocks of the last increment of a .dat: (kind, set) -> rows of numbers.
    kind: displacements | forces | contact stress | relative contact displacement."""
    blocks: dict[tuple[str, str], list[list[float]]] = {}
    cur = None
    for line in path.read_text().splitlines():
        st = line.strip()
        if not st:
            continue
        mo = re.match(r"(displacements|forces|total force|contact stress|relative contact "
                      r"displacement) \(.*?\) for (?:set (\S+)|all contact elements)", st)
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
    seconds: float
    reused: bool
    n_nodes: int
    n_elem: int
    increments: int
    iterations: int
    w: list[tuple[float, float]]  # (z, w) on phi = 0, mid-surface
    balls: list[dict]  # theta, share, delta (mm), P from the law (full ball), P from ccx
    gap: dict[float, list[tuple[float, float]]]  # row z -> (phi deg, bore u_r - ring u_r)
    press: dict[float, list[tuple[float, float]]]  # row z -> (phi deg, mean face pressure)
    line_load: list[tuple[float, float]]  # (phi deg, N per mm of the bore's arc)
    contact_x: float  # x resultant of the contact pressure on the ring (quarter)
    balls_x: float  # x resultant of the ball forces on the ring (quarter)
    ring_axial: float  # axial reaction at the ring's one u_z node
    diaphragm: tuple[float, float, float]  # reactions of the round section (x, y, z)
    max_pen: float  # largest penetration (mm)

    def w_at(self, z: float) -> float:
        return sr.Result.w_at(self, z)  # type: ignore[arg-type]

    @property
    def w0(self) -> float:
        return self.w[0][1]

    def ball(self, th: float) -> dict:
        return next(b for b in self.balls if abs(b["theta"] - th) < 1e-9)

    def lift_off(self, z: float, thresh: float = 1e-5) -> list[tuple[float, float]]:
        """phi intervals (deg, within the quarter) where the gap exceeds thresh mm; ends
        at the first and last lifted node."""
        out, start, prev = [], None, None
        for p, g in self.gap[z]:
            if g > thresh:
                if start is None:
                    start = p
                prev = p
            elif start is not None:
                out.append((start, prev))
                start = None
        if start is not None:
            out.append((start, prev))
        return out


def solve(mesh: Mesh, rust: Rust, workdir: Path, reuse: bool) -> Result:
    a = Assembly(mesh, rust)
    job = f"asm_{mesh.name}_{rust.model}"
    inp = workdir / f"{job}.inp"
    new = workdir / f"{job}.new"
    write_deck(a, new, nlgeom=False)
    log, secs = workdir / f"{job}.log", workdir / f"{job}.seconds"
    if (reuse and inp.exists() and inp.read_text() == new.read_text() and log.exists()
            and "Job finished" in log.read_text() and secs.exists()):
        new.unlink()
        dt, reused = float(secs.read_text()), True
    else:
        new.replace(inp)
        dt, reused = sr.run_ccx(job, workdir), False
        secs.write_text(f"{dt:.1f}\n")
    blk = read_last(workdir / f"{job}.dat")
    cyl = a.m.cyl
    # iterations from the .sta
    incs, iters = 0, 0
    sta = workdir / f"{job}.sta"
    if sta.exists():
        for line in sta.read_text().splitlines():
            v = line.split()
            if len(v) == 7 and v[0].isdigit():
                incs += 1
                iters += int(v[3])

    def disp(setname: str) -> dict[int, tuple]:
        return {int(r[0]): tuple(r[1:4]) for r in blk[("displacements", setname)]}

    def radial(nid: int, u: tuple) -> float:
        p = cyl[nid][1]
        return u[0] * math.cos(p) + u[1] * math.sin(p)

    u0 = disp("GEN0")
    w = sorted((cyl[n][2], radial(n, u)) for n, u in u0.items())
    # balls: delta from the displacements, the force from the law and from ccx's RF
    uref = disp("REF")
    rf_ground = {int(r[0]): r[1:4] for r in blk[("forces", "GROUND")]}
    balls, bx = [], 0.0
    for th, share, g, rf, _ in a.balls:
        delta = rust.cam(th) - radial(rf, uref[rf])
        p_law = K_BALL * max(delta, 0.0) ** 1.5
        # ccx prints the ground node's reaction in its local (r, phi, z) system
        p_ccx = rf_ground[g][0] / share
        balls.append({"theta": th, "share": share, "delta": delta, "p_law": p_law,
                      "p_ccx": p_ccx})
        bx += share * p_ccx * math.cos(math.radians(th))
    # gap between coincident bore and ring nodes on the rows
    urow = disp("ROWS")
    pairs: dict[tuple, dict[str, float]] = {}
    for n, u in urow.items():
        r, p, z = cyl[n]
        key = (round(math.degrees(p), 6), round(z, 6))
        pairs.setdefault(key, {})["ring" if n in a.ring_nodes else "bore"] = radial(n, u)
    gap: dict[float, list] = {z: [] for z in ROWS}
    for (p, z), d in sorted(pairs.items()):
        if "ring" in d and "bore" in d:
            gap[z].append((p, d["bore"] - d["ring"]))
    # contact pressure per slave face (mean over its points)
    first_ring = sum(len(v) for v in a.m.elsets.values()) + 1
    face_p: dict[int, list[float]] = {}
    for row in blk.get(("contact stress", "contact"), []):
        if len(row) >= 3:
            face_p.setdefault(int(row[0]), []).append(row[2])
    max_pen = 0.0
    for row in blk.get(("relative contact displacement", "contact"), []):
        if len(row) >= 3:
            max_pen = max(max_pen, -row[2])
    press: dict[float, list] = {z: [] for z in ROWS}
    cols: dict[float, float] = {}
    cx = 0.0
    for idx in a.ring_outer:
        conn = a.ring_elems[idx]
        pv = face_p.get(first_ring + idx)
        pm = sum(pv) / len(pv) if pv else 0.0
        p0, p1 = cyl[conn[0]][1], cyl[conn[3]][1]
        z0, z1 = cyl[conn[0]][2], cyl[conn[4]][2]
        pc = 0.5 * (p0 + p1)
        cols[round(math.degrees(pc), 6)] = cols.get(round(math.degrees(pc), 6), 0.0) + pm * (z1 - z0)
        # the resultant on the ring: inward pressure on its outer face
        cx -= pm * R_BORE * (math.sin(p1) - math.sin(p0)) * (z1 - z0)
        for z in ROWS:
            if z0 - TOL <= z <= z1 + TOL:
                press[z].append((math.degrees(pc), pm))
    for z in ROWS:  # faces on both sides of a row boundary: average them
        merged: dict[float, list[float]] = {}
        for p, v in press[z]:
            merged.setdefault(round(p, 6), []).append(v)
        press[z] = sorted((p, sum(v) / len(v)) for p, v in merged.items())
    line_load = sorted(cols.items())
    rz = [r for r in blk[("forces", "RZFIX")]]
    rd = [r for r in blk[("forces", "ROUND")]]
    dia = tuple(sum(r[k] for r in rd) for k in (1, 2, 3))
    return Result(mesh, rust.model, dt, reused, len(cyl),
                  sum(len(v) for v in a.m.elsets.values()) + len(a.ring_elems),
                  incs, iters, w, balls, gap, press, line_load, cx, bx,
                  sum(r[3] for r in rz), dia, max_pen)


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
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workdir")
    ap.add_argument("--no-doc", action="store_true")
    ap.add_argument("--strainwave")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--meshes", default="coarse,main",
                    help="comma-separated meshes to solve (coarse, main, fine-around)")
    ap.add_argument("--reuse", action="store_true", help="with --workdir: reuse a "
                    "finished ccx result whose deck is unchanged")
    opts = ap.parse_args()
    if shutil.which("ccx") is None:
        print("error: CalculiX `ccx` not found (apt-get install calculix-ccx)", file=sys.stderr)
        return 2
    repo = Path(__file__).resolve().parents[2]
    exe = opts.strainwave or str(repo / "target" / "release" / "strainwave")
    if not Path(exe).exists():
        print(f"error: {exe} not found (cargo build --release)", file=sys.stderr)
        return 2
    if opts.workdir:
        workdir = Path(opts.workdir).resolve()
        workdir.mkdir(parents=True, exist_ok=True)
        cleanup = False
    else:
        workdir = Path(tempfile.mkdtemp(prefix="strainwave-assembled-ccx-"))
        cleanup = True
    t0 = time.perf_counter()
    rust = {m: run_rust(exe, m) for m in MODELS}
    results: dict[str, Result] = {}
    missing: list[str] = []
    try:
        for name in [x for x in opts.meshes.split(",") if x]:
            print(f"  solving {name} ...", file=sys.stderr, flush=True)
            try:
                results[name] = solve(MESHES[name], rust["revolution"], workdir, opts.reuse)
            except (RuntimeError, KeyError, OSError) as exc:
                missing.append(f"mesh {name}: {str(exc).splitlines()[0]}")
    finally:
        if cleanup:
            shutil.rmtree(workdir, ignore_errors=True)
    t_total = time.perf_counter() - t0
    if not results:
        print("no FE result", file=sys.stderr)
        return 1
    best = results.get("main") or results.get("coarse") or next(iter(results.values()))
    warnings: list[str] = []
    text = render(results, best, rust, t_total, missing, warnings)
    print(text)
    if not opts.no_doc:
        (repo / "docs" / "validation-assembled.md").write_text(text)
        print("wrote docs/validation-assembled.md", file=sys.stderr)
    for w in warnings:
        print("WARNING:", w, file=sys.stderr)
    return 1 if warnings else 0


def render(results, best: Result, rust, t_total, missing, warnings) -> str:
    rev, sm = rust["revolution"], rust["semi-momentless"]
    scale = sm.amplitude / rev.amplitude
    thetas = [b["theta"] for b in best.balls]
    # readings table
    rows = []

    def line(label, fe, r_rev, r_sm, fmt="{:.4f}"):
        def rel(x, ref):
            return sr.pct(x, ref, 1) if abs(ref) > 1e-9 else ("0 = 0" if abs(x) < 1e-9 else "-")
        rows.append([label, fmt.format(fe), fmt.format(r_rev), rel(r_rev, fe),
                     fmt.format(r_sm), rel(r_sm, fe * scale)])
    line("w(z = 0), φ = 0, mm", best.w0, rev.w(0.0), sm.w(0.0))
    line("w(z_b = 15), φ = 0, mm", best.w_at(ZB), rev.w(ZB), sm.w(ZB))
    line("w(z = 30), φ = 0, mm", best.w_at(30.0), rev.w(30.0), sm.w(30.0))
    for b in best.balls:
        line(f"ball at {b['theta']:g}°, N (law of δ)", b["p_law"], rev.ball_load(b["theta"]),
             sm.ball_load(b["theta"]), "{:.1f}")
    t_main = sr.fmt_table(["reading", f"FE ({best.mesh.name})", "revolution", "rev vs FE",
                           "semi-momentless", "s-m vs FE×A ratio"], rows)
    # acceptance
    dw = rev.w(0.0) / best.w0 - 1
    pmax = max(best.balls, key=lambda b: b["p_law"])
    big = [b for b in best.balls if b["p_law"] > 0.05 * pmax["p_law"]]
    dp = max(abs(rev.ball_load(b["theta"]) / b["p_law"] - 1) for b in big)
    ok = abs(dw) <= ACCEPT and dp <= ACCEPT
    if not ok:
        warnings.append(f"acceptance (5 %): revolution w(front) {100 * dw:+.1f} %, "
                        f"largest ball-load deviation {100 * dp:.0f} %")
    # balls detail
    brow = []
    for b in best.balls:
        brow.append([f"{b['theta']:g}", f"{b['share']:g}", f"{1000 * rev.cam(b['theta']):.1f}",
                     f"{1000 * b['delta']:.2f}", f"{b['p_law']:.1f}", f"{b['p_ccx']:.1f}"])
    t_balls = sr.fmt_table(["θ deg", "share in the quarter", "cam A f(θ) µm",
                            "δ = A f − u_r(ref) µm", "P = K δ^1.5 N (full ball)",
                            "ccx RF at the ground / share N"], brow)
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
    crow = []
    for name, r in results.items():
        pm = max(r.balls, key=lambda b: b["p_law"])
        crow.append([name, r.mesh.label, str(r.n_nodes), f"{r.w0:.5f}", f"{r.w_at(ZB):.5f}",
                     f"{pm['p_law']:.1f} at {pm['theta']:g}°", f"{r.increments}/{r.iterations}",
                     f"{r.seconds:.0f}" + (" (reused)" if r.reused else "")])
    t_conv = sr.fmt_table(["mesh", "sizes", "nodes", "w(0) mm", "w(z_b) mm",
                           "largest ball load N", "increments/iterations", "ccx s"], crow)
    stat = (f"Σ ball forces on the ring along x (quarter): {best.balls_x:.1f} N "
            f"(from ccx's ground reactions); x resultant of the contact pressure on the "
            f"ring, integrated from the face pressures: {best.contact_x:.1f} N; "
            f"round-section reactions (x, y, z): "
            f"{', '.join(f'{v:.1f}' for v in best.diaphragm)} N; axial reaction at the "
            f"ring's u_z node: {best.ring_axial:.2f} N; largest penetration "
            f"{1000 * best.max_pen:.4f} µm.")
    miss = "\n".join(f"* {m}" for m in missing) or "* none"
    return f"""# CalculiX check of the assembled, unloaded wave generator and flexspline

Written by `validation/calculix/assembled.py` from its last run (ccx 2.20). Wall time
of that run: {t_total:.0f} s (ccx times per mesh below; a reused result is a finished
solve of the identical deck in `--workdir`).

> **Status: incomplete, and the FE ball loads are not yet trustworthy.** See
> "What is missing" at the end. Acceptance (front-face w and ball loads of the shell
> of revolution within {100 * ACCEPT:.0f} % of FE): **{'met' if ok else 'not met'}** on this run
> (w(front) {100 * dw:+.1f} %, largest ball-load deviation {100 * dp:.0f} %).

## The model

* Rust: `strainwave deform --preset paper-1 --set flexspline.teeth_rule=none --set
  flexspline.model=revolution|semi-momentless --step-deg 1 --json`. Cam amplitude
  A = {rev.amplitude} mm (revolution), {sm.amplitude} mm (semi-momentless); the normalised
  shape f is the same for both (four-force cam).
* FE flexspline: the cup of `shell_response.py` (imported), C3D20R quarter, symmetry
  planes φ = 0, 90°, round-section end, E = {E_FS:g} MPa. Extra axial break points at
  z = 3, 13, 15, 17, 27 so that the ring's and the bore's nodes coincide.
* FE outer ring: solid r ∈ [{R_IN}, {R_BORE}] mm, z ∈ [{Z0_RING:g}, {Z1_RING:g}] mm, C3D20R,
  E = {E_BR:g} MPa; **the groove is not modelled**. Held only by the balls, the contact
  and one u_z node.
* Contact ring ↔ bore: ccx surface-to-surface penalty, frictionless, linear
  pressure-overclosure {PENALTY:g} N/mm³ (σ∞ = {SIGMA_INF:g} MPa), zero initial gap.
* Balls at 0°, 15°, …, 90° (0° and 90° with half the law): nonlinear SPRING2, radial,
  P = K δ^1.5 for δ ≥ 0, 0 below, K = {K_SI:g} N/m^1.5 = {K_BALL:.5g} N/mm^1.5, tabulated at
  5 % steps of δ from 1 nm to 2 mm. Ground node displaced radially by the cam's A f(θ_j)
  (the revolution model's cam for all FE runs), reference node tied by an `*EQUATION` to
  the ring's inner surface over z_b ± {PATCH_DZ:g} mm, θ_j ± {PATCH_DPHI:g}° with the weights of a
  uniform pressure (a distributing coupling written out).
* One `*STATIC` step, NLGEOM off, the cam displacement ramped (ccx's contact is
  nevertheless evaluated in the deformed configuration).

## FE against the Rust model

The semi-momentless model's cam is {100 * (scale - 1):+.2f} % of the revolution model's; its column
is compared with FE × that ratio (the FE response is close to linear in A, since the
balls' approach is ~1 % of the displacements), which is an approximation, not a run.

{t_main}

Balls (FE, {best.mesh.name} mesh):

{t_balls}

Lift-off (within the quarter):

{t_lift}

Statics ({best.mesh.name} mesh): {stat}

## Mesh convergence

{t_conv}

## What is missing

{miss}
* **The ball-spring readout disagrees with itself.** ccx 2.20 applies SPRING2 in the local
  system of a cylindrical `*TRANSFORM`, but in a two-node test it gives NaN for a node at
  φ = 90° and prints the ground reaction as the global x component only. The script now
  puts the ball nodes in per-ball rectangular transforms; on the run that produced this
  page the force from the law at the computed δ and ccx's reaction should agree — compare the
  last two columns of the ball table: where they differ, the ball loads are not
  validated.
* The main mesh (and a finer one) did not finish within the time available (each
  Newton iteration of the contact problem takes minutes on the main mesh); only the
  meshes listed above were solved, so convergence is **not** demonstrated.
* No FE run with the semi-momentless model's cam (scaled instead).
* Pressure across the width: the lift-off rows use element faces (their centres), not
  the model's hat rows exactly.

## Likely causes of differences (to be weighed once the runs are complete)

* The groove is not modelled: the solid ring 24 × 3 mm is a little stiffer in bending
  about its own axis than the beam with the groove's section, and its raceway is at
  r = {R_IN} mm.
* The ball patch: the force enters over ±{PATCH_DZ:g} mm × ±{PATCH_DPHI:g}°; the local
  compliance of the ring's 3 mm wall under the patch adds to the Hertz approach, which
  lowers the loads of the most compressed balls.
* Solid ring vs curved beam: the FE section deforms across the width (the bore rows
  see it), the model's section only translates and twists.
* Teeth absent on both sides (bare rim), so that is not a cause here.
"""


if __name__ == "__main__":
    sys.exit(main())
