#!/usr/bin/env python3
"""Finite-element check (CalculiX) of the flexspline cup alone under a local radial load.

What
    The flexspline of paper drive 1 (`paper-1`) as a cylindrical steel cup, meshed in
    3D with CalculiX and loaded by F newtons per wave, radially inward, spread
    uniformly over |phi| < A about both major axes (phi = 0 and phi = pi): either a
    uniform pressure over the toothed face z in [0, b] (`face`) or a uniform line load
    along the open-end edge z = 0 (`front-edge`). z runs from the open end (z = 0) to
    the diaphragm (z = L). Readings: the radial displacement w(z) of the mid-surface
    along the phi = 0 generator (negative inward, a node every 1 mm) and the front-face
    stiffness F/|w(0)|. Geometry as in the Rust shell model: one mid-surface radius
    R = 79.08 mm for the whole length; the toothed rim z in [0, b] is a bare rim
    (no teeth, thickness h0 = 3.16 mm), the smooth wall z in [b, L] has h1 = 1.6 mm.
    Diaphragm end at z = L: `round-section` (u_r = u_phi = 0 on the z = L section,
    u_z and rotations free) or `plate` (an annular plate in the plane z = L from R to
    the hub radius r_h, clamped at r_h). Ball plane z = z_b: `held` (u_r = 0 on the
    whole circle) or `free`. The case table (CASES) varies L, z_b, A, the load, the
    ball plane and the diaphragm one or two at a time around the paper-1 cup.

How
    A quarter of the cup, 0 <= phi <= pi/2, with symmetry on the phi = 0 and
    phi = pi/2 planes, meshed with 20-node bricks (C3D20R): 2 elements through the
    wall h1 and 4 through the rim (the two extra layers are the rim's overhang, so the
    rim/wall step is conforming), 2 mm axially, 2.5 deg around. Every node is in a
    cylindrical *TRANSFORM, so the symmetry, ball-plane and diaphragm conditions and
    the radial loads (consistent nodal forces) are in (r, phi, z). Every run checks
    the statics (reactions + loads = 0 in x, y, z). A refinement study on three
    cases halves the element size in each direction, a check with ccx's S8R shell
    elements documents why they are not the main model, and the ball-plane support
    on the mid-surface line only is a sensitivity. If the strainwave CLI has
    `shell-response`, the script runs it on every arc-load case for every flexspline
    model value (load scaled up for precision, w scaled back) and tabulates FE against
    model, plus a thin-cup check (h0 and h1 halved, FE and model) on four cases.

Usage
    python3 validation/calculix/shell_response.py [--workdir DIR] [--no-doc]
        [--strainwave PATH] [--quick] [--only REGEX] [--hub-radius MM]
        [--plate-thickness MM] [--load-n F]

    --workdir DIR      keep the .inp/.dat/.log files in DIR (default: a temporary
                       directory, removed afterwards; validation/calculix/out/ is
                       git-ignored for this use)
    --no-doc           do not rewrite docs/validation-shell.md
    --strainwave PATH  the strainwave binary (default target/release/strainwave)
    --quick            only the case table (no refinement study, no shell-element
                       check); the docs page is then not rewritten
    --only REGEX       only the cases whose name matches (implies --quick)
    --hub-radius MM, --plate-thickness MM   the `plate` diaphragm (default 25, 3.0)
    --load-n F         the force per wave (default 1000 N; linear, only ratios matter)

    Needs Python 3 (standard library only) and CalculiX `ccx`
    (Debian: apt-get install calculix-ccx). ccx runs with OMP_NUM_THREADS=1 under
    `nice -n 10`. About 8-10 minutes of wall time in all (a main-mesh solve 4-15 s, the
    largest refinement solve 35-50 s).
    Exit status: 0 all checks passed (and, when the CLI has `shell-response`, the
    shell of revolution within 10 % of FE); 1 a statics check, a statement of the
    docs page or the 10 % acceptance failed (printed as warnings); 2 ccx missing.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

PI = math.pi

# --------------------------------------------------------------------------------------
# The cup (mm, N, MPa): paper drive 1, bare rim
# --------------------------------------------------------------------------------------
R = 79.08  # mid-surface radius, the same for rim and wall (as the Rust model)
B = 30.0  # face width: the toothed rim is z in [0, b]
H0 = 3.16  # rim thickness (no teeth)
H1 = 1.6  # smooth wall thickness
E = 2.1e5
NU = 0.3
DEFAULT_HUB = 25.0  # plate diaphragm: hub radius r_h
DEFAULT_TPLATE = 3.0  # plate diaphragm: thickness t_p
DEFAULT_F = 1000.0  # force per wave, N

TOL = 1e-6
ACCEPT = 0.10  # the shell of revolution: within 10 % of FE
NODE_FRAC = 0.2  # |w_FE(0)| below this share of max |w_FE|: w(0) is near a node
KNOWN_SOFTER = 2.3  # earlier FE: front face ~2.3x softer than semi-momentless (see docs)
KNOWN_CONING = 1.346  # earlier FE: w(front)/w(z_b), ball plane free, n = 2 cos load


@dataclass
class Case:
    name: str
    length: float = 58.0  # L
    zb: float = 15.0  # ball plane
    arc_deg: float = 10.0  # A, half-angle of each wave's patch
    over: str = "face"  # face | front-edge | cos2 (FE only: p ~ cos 2 phi over the face)
    ball: str = "held"  # held | free
    diaphragm: str = "round-section"  # round-section | plate
    why: str = ""
    h_scale: float = 1.0  # the thin-cup check: h0 and h1 times this

    @property
    def h0(self) -> float:
        return H0 * self.h_scale

    @property
    def h1(self) -> float:
        return H1 * self.h_scale

    @property
    def arc_load(self) -> bool:
        return self.over in ("face", "front-edge")


def _c(length=58.0, zb=15.0, arc=10.0, over="face", ball="held", diaphragm="round-section",
       why=""):
    tag = {"round-section": "round", "plate": "plate"}[diaphragm]
    name = (f"L{length:g}-zb{zb:g}-A{arc:g}-{over}-{ball}-{tag}" if over != "cos2"
            else f"L{length:g}-zb{zb:g}-cos2-{ball}-{tag}")
    return Case(name, length, zb, arc, over, ball, diaphragm, why)


# The cases: the paper-1 cup (L = 58, z_b = 15, A = 10 deg, face load, ball plane held,
# round-section diaphragm) and variations of one or two variables at a time.
CASES = [
    _c(why="base case (the earlier FE's case)"),
    _c(arc=30.0, why="A"),
    _c(arc=45.0, why="A"),
    _c(over="front-edge", why="load at the open edge"),
    _c(over="front-edge", arc=30.0, why="load x A"),
    _c(ball="free", why="ball plane free"),
    _c(ball="free", arc=30.0, why="free x A"),
    _c(ball="free", arc=45.0, why="free x A"),
    _c(ball="free", over="front-edge", why="free x load"),
    _c(length=40.0, why="L"),
    _c(length=80.0, why="L"),
    _c(length=40.0, ball="free", why="free x L"),
    _c(length=80.0, ball="free", why="free x L"),
    _c(zb=10.0, why="z_b"),
    _c(zb=20.0, why="z_b"),
    _c(zb=10.0, over="front-edge", why="z_b x load"),
    _c(zb=20.0, over="front-edge", why="z_b x load"),
    _c(diaphragm="plate", why="plate diaphragm"),
    _c(diaphragm="plate", over="front-edge", why="plate x load"),
    _c(diaphragm="plate", ball="free", why="plate x free"),
    _c(diaphragm="plate", ball="free", arc=30.0, why="plate x free x A"),
    _c(diaphragm="plate", ball="free", length=80.0, why="plate x free x L"),
    _c(over="cos2", ball="free", why="n = 2 cos load (FE only): the coning check"),
]
BASE = CASES[0].name
BASE_FREE = _c(ball="free").name
BASE_EDGE = _c(over="front-edge").name
COS2 = _c(over="cos2", ball="free").name
CONVERGENCE_CASES = [BASE, BASE_FREE, BASE_EDGE]
SHELL_CHECK_CASES = [BASE, BASE_FREE]
LINE_CHECK_CASES = [BASE, BASE_EDGE]
# The thin-cup check: the same cup with h0 and h1 halved, on the four base load cases.
THIN_CASES = []
for _case in (_c(), _c(ball="free"), _c(over="front-edge"), _c(over="front-edge", ball="free")):
    _case.name += "-thin"
    _case.h_scale = 0.5
    _case.why = "h0, h1 halved"
    THIN_CASES.append(_case)


@dataclass
class MeshSpec:
    kind: str = "solid"  # solid (C3D20R) | shell (S8R)
    dz: float = 2.0  # axial element size, mm (also the radial size in the plate)
    nphi: int = 36  # elements over a quarter (a multiple of 18: patch edges on nodes)
    nh1: int = 2  # solid: elements through h1 (the rim has nh1 + 2)
    full: bool = False  # shell check: the whole circumference, no symmetry planes
    ball_line: bool = False  # solid: hold the ball plane on the mid-surface line only

    @property
    def label(self) -> str:
        if self.kind == "solid":
            return (f"C3D20R dz {self.dz:g} mm, {90.0 / self.nphi:g} deg, "
                    f"{self.nh1}/{self.nh1 + 2} through h1/h0"
                    + (", ball plane held on the mid-surface line" if self.ball_line else ""))
        return f"S8R dz {self.dz:g} mm, {90.0 / self.nphi:g} deg" + (
            ", full circle" if self.full else ", quarter")


MAIN_MESH = MeshSpec()


# --------------------------------------------------------------------------------------
# Meshes
# --------------------------------------------------------------------------------------
def divisions(points: list[float], size: float) -> list[float]:
    """Corner coordinates: each interval between the break points in equal parts of at
    most `size`."""
    pts = sorted(set(round(p, 9) for p in points))
    out = [pts[0]]
    for a, b in zip(pts, pts[1:]):
        n = max(1, math.ceil((b - a) / size - 1e-9))
        out += [a + (b - a) * q / n for q in range(1, n + 1)]
    return out


def brick20(node, start: tuple, rq: list[float], phis: list[float], zq: list[float]):
    """The 20 nodes of the C3D20(R) brick whose first corner is at index `start` =
    (i0, j0, k0) of the quadratic node lines rq, phis, zq (r, phi, z): `node(ijk, r,
    phi, z)` gives the id of the node at index ijk. Returns (n, conn): n[(di, dj, dk)]
    the ids by offset (0..2, at most one mid-side), conn the ccx order ((r, phi, z) is
    right-handed, so the usual brick order is positive)."""
    i0, j0, k0 = start
    n = {}
    for di in range(3):
        for dj in range(3):
            for dk in range(3):
                if (di == 1) + (dj == 1) + (dk == 1) > 1:
                    continue
                n[(di, dj, dk)] = node((i0 + di, j0 + dj, k0 + dk),
                                       rq[i0 + di], phis[j0 + dj], zq[k0 + dk])
    conn = [n[(0, 0, 0)], n[(2, 0, 0)], n[(2, 2, 0)], n[(0, 2, 0)],
            n[(0, 0, 2)], n[(2, 0, 2)], n[(2, 2, 2)], n[(0, 2, 2)],
            n[(1, 0, 0)], n[(2, 1, 0)], n[(1, 2, 0)], n[(0, 1, 0)],
            n[(1, 0, 2)], n[(2, 1, 2)], n[(1, 2, 2)], n[(0, 1, 2)],
            n[(0, 0, 1)], n[(2, 0, 1)], n[(2, 2, 1)], n[(0, 2, 1)]]
    return n, conn


def quad_lines(corners: list[float]) -> list[float]:
    """Quadratic node coordinates: corners and mid-points."""
    out = []
    for a, b in zip(corners, corners[1:]):
        out += [a, 0.5 * (a + b)]
    return out + [corners[-1]]


def shape8(x: float, y: float) -> list[float]:
    """Serendipity quad: corners (-1,-1) (1,-1) (1,1) (-1,1), then mid-sides 12 23 34 41."""
    c = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    n = [0.25 * (1 + x * a) * (1 + y * b) * (x * a + y * b - 1) for a, b in c]
    n += [0.5 * (1 - x * x) * (1 - y), 0.5 * (1 + x) * (1 - y * y),
          0.5 * (1 - x * x) * (1 + y), 0.5 * (1 - x) * (1 - y * y)]
    return n


def shape3(x: float) -> list[float]:
    """Quadratic line: the two ends, then the middle."""
    return [0.5 * x * (x - 1), 0.5 * x * (x + 1), 1 - x * x]


GAUSS4 = [(-0.8611363115940526, 0.3478548451374538), (-0.3399810435848563, 0.6521451548625461),
          (0.3399810435848563, 0.6521451548625461), (0.8611363115940526, 0.3478548451374538)]


class Model:
    """Nodes in cylindrical coordinates, elements by set, and the faces a load can act on
    (parametrised by (phi, z) or (phi, r), so consistent nodal forces are exact)."""

    def __init__(self, case: Case, spec: MeshSpec, r_hub: float, t_plate: float, f_wave: float):
        self.case, self.spec = case, spec
        self.r_hub, self.t_plate, self.f_wave = r_hub, t_plate, f_wave
        self.key: dict[tuple, int] = {}
        self.cyl: dict[int, tuple[float, float, float]] = {}
        self.elsets: dict[str, list[list[int]]] = {}
        self.load_faces: list[tuple] = []
        if spec.nphi % 18:
            raise ValueError("nphi must be a multiple of 18 (5 deg)")
        self.nq = spec.nphi * (4 if spec.full else 1)
        dphi = (PI / 2) / spec.nphi
        self.phis = quad_lines([q * dphi for q in range(self.nq + 1)])
        if case.arc_load:
            na = case.arc_deg / (90.0 / spec.nphi)
            if abs(na - round(na)) > 1e-9:
                raise ValueError(f"{case.name}: the patch edge is not on an element boundary")
        (self._build_shell if spec.kind == "shell" else self._build_solid)()

    def node(self, idx: tuple, r: float, phi: float, z: float) -> int:
        if self.spec.full and idx[1] == 2 * self.nq:  # phi = 2 pi is phi = 0
            idx, phi = (idx[0], 0) + tuple(idx[2:]), 0.0
        nid = self.key.get(idx)
        if nid is None:
            nid = len(self.key) + 1
            self.key[idx] = nid
            self.cyl[nid] = (r, phi, z)
        return nid

    def _zbreaks(self, end: float) -> list[float]:
        c = self.case
        pts = [0.0, B, end]
        if 0.0 < c.zb < end:
            pts.append(c.zb)
        return divisions(pts, self.spec.dz)

    def _build_shell(self) -> None:
        """S8R on the mid-surface: i along the meridian (the wall, then the plate
        inwards), j around; the normal e_phi x (meridian tangent) points outwards on
        the wall and along +z on the plate."""
        c, s = self.case, self.spec
        zc = self._zbreaks(c.length)
        st = [(R, z) for z in zc]
        seg = ["RIM" if 0.5 * (a + b) < B else "WALL" for a, b in zip(zc, zc[1:])]
        if c.diaphragm == "plate":
            rc = divisions([self.r_hub, R], s.dz)[::-1]
            st += [(r, c.length) for r in rc[1:]]
            seg += ["PLATE"] * (len(rc) - 1)
        mer = []
        for (r0, z0), (r1, z1) in zip(st, st[1:]):
            mer += [(r0, z0), (0.5 * (r0 + r1), 0.5 * (z0 + z1))]
        mer.append(st[-1])
        for e, name in enumerate(seg):
            for jb in range(self.nq):
                i0, j0 = 2 * e, 2 * jb
                ids = {}
                for di in range(3):
                    for dj in range(3):
                        if di == 1 and dj == 1:
                            continue
                        r, z = mer[i0 + di]
                        ids[(di, dj)] = self.node((i0 + di, j0 + dj), r, self.phis[j0 + dj], z)
                conn = [ids[(0, 0)], ids[(0, 2)], ids[(2, 2)], ids[(2, 0)],
                        ids[(0, 1)], ids[(1, 2)], ids[(2, 1)], ids[(1, 0)]]
                self.elsets.setdefault(name, []).append(conn)
                p0, p1 = self.phis[j0], self.phis[j0 + 2]
                if name == "RIM":
                    self.load_faces.append(("face", conn, p0, p1, mer[i0][1], mer[i0 + 2][1]))
                    if i0 == 0:
                        self.load_faces.append(
                            ("edge", [ids[(0, 0)], ids[(0, 2)], ids[(0, 1)]], p0, p1, 0.0, 0.0))

    def _build_solid(self) -> None:
        """C3D20R on a rectangular (r, z) cell grid swept around. Rim: r in R +- h0/2,
        z in [0, b]; wall: R +- h1/2, z in [b, L] (to L - t_p/2 with a plate); plate:
        z in L +- t_p/2, r in [r_h, R + h1/2] (its corner block is shared with the
        wall's last section)."""
        c, s = self.case, self.spec
        L, tp = c.length, self.t_plate
        lw = L if c.diaphragm != "plate" else L - tp / 2
        h0, h1 = c.h0, c.h1
        rr = [R - h1 / 2 + h1 * q / s.nh1 for q in range(s.nh1 + 1)]
        rr = sorted(set(round(x, 9) for x in [R - h0 / 2] + rr + [R + h0 / 2]))
        zz = self._zbreaks(lw)
        if c.diaphragm == "plate":
            rr = divisions([self.r_hub, R - h1 / 2], s.dz)[:-1] + rr
            zz = zz + [L, L + tp / 2]
        rq, zq = quad_lines(rr), quad_lines(zz)

        def material(rc: float, zc: float) -> str | None:
            if zc < B and abs(rc - R) < h0 / 2:
                return "RIM"
            if B < zc < lw and abs(rc - R) < h1 / 2:
                return "WALL"
            if c.diaphragm == "plate" and lw < zc < L + tp / 2 and self.r_hub < rc < R + h1 / 2:
                return "PLATE"
            return None

        for cz in range(len(zz) - 1):
            for ca in range(len(rr) - 1):
                name = material(0.5 * (rr[ca] + rr[ca + 1]), 0.5 * (zz[cz] + zz[cz + 1]))
                if name is None:
                    continue
                for cb in range(self.nq):
                    i0, j0, k0 = 2 * ca, 2 * cb, 2 * cz
                    n, conn = brick20(self.node, (i0, j0, k0), rq, self.phis, zq)
                    self.elsets.setdefault(name, []).append(conn)
                    p0, p1 = self.phis[j0], self.phis[j0 + 2]
                    if name == "RIM" and abs(rr[ca + 1] - (R + h0 / 2)) < TOL:
                        # the outer (toothed) surface r = R + h0/2, parametrised (phi, z)
                        face = [n[(2, 0, 0)], n[(2, 2, 0)], n[(2, 2, 2)], n[(2, 0, 2)],
                                n[(2, 1, 0)], n[(2, 2, 1)], n[(2, 1, 2)], n[(2, 0, 1)]]
                        self.load_faces.append(("face", face, p0, p1, zz[cz], zz[cz + 1]))
                    if name == "RIM" and cz == 0:
                        # the open-end face z = 0, parametrised (phi, r)
                        face = [n[(0, 0, 0)], n[(0, 2, 0)], n[(2, 2, 0)], n[(2, 0, 0)],
                                n[(0, 1, 0)], n[(1, 2, 0)], n[(2, 1, 0)], n[(1, 0, 0)]]
                        self.load_faces.append(("end", face, p0, p1, rr[ca], rr[ca + 1]))

    def nodes_where(self, pred) -> list[int]:
        return sorted(n for n, (r, p, z) in self.cyl.items() if pred(r, p, z))

    def n_elements(self) -> int:
        return sum(len(v) for v in self.elsets.values())

    def loads(self) -> dict[int, float]:
        """Consistent radial nodal forces (outward positive, so negative here).

        face: F/(2A b) per radian and mm over |phi| < A, z in [0, b] (each wave's
        pressure integrates to F); front-edge: F/(2A) per radian along z = 0 (spread
        uniformly over the rim's end face in the solid); cos2: F cos(2 phi)/b per
        radian and mm over the face (integrates to F over |phi| < pi/4)."""
        c = self.case
        a = math.radians(c.arc_deg)
        f_w = self.f_wave
        f: dict[int, float] = {}

        def in_patch(u0: float, u1: float) -> bool:
            um = 0.5 * (u0 + u1)
            return any(abs(um - centre) < a for centre in (0.0, PI, 2 * PI))

        for kind, conn, u0, u1, v0, v1 in self.load_faces:
            if c.over == "face" and kind == "face":
                if not in_patch(u0, u1) or v1 > B + TOL:
                    continue
                dens = lambda u, v: f_w / (2 * a * B)  # noqa: E731
            elif c.over == "cos2" and kind == "face":
                dens = lambda u, v: f_w * math.cos(2 * u) / B  # noqa: E731
            elif c.over == "front-edge" and kind in ("edge", "end"):
                if not in_patch(u0, u1):
                    continue
                if kind == "edge":
                    dens = lambda u, v: f_w / (2 * a)  # noqa: E731
                else:
                    dens = lambda u, v: f_w / (2 * a * c.h0)  # noqa: E731
            else:
                continue
            if kind == "edge":
                for gx, wx in GAUSS4:
                    u = 0.5 * (u0 + u1) + 0.5 * (u1 - u0) * gx
                    for nid, nn in zip(conn, shape3(gx)):
                        f[nid] = f.get(nid, 0.0) + nn * wx * 0.5 * (u1 - u0) * dens(u, 0.0)
            else:
                jac = 0.25 * (u1 - u0) * (v1 - v0)
                for gx, wx in GAUSS4:
                    u = 0.5 * (u0 + u1) + 0.5 * (u1 - u0) * gx
                    for gy, wy in GAUSS4:
                        v = 0.5 * (v0 + v1) + 0.5 * (v1 - v0) * gy
                        for nid, nn in zip(conn, shape8(gx, gy)):
                            f[nid] = f.get(nid, 0.0) + nn * wx * wy * jac * dens(u, v)
        return {n: -v for n, v in f.items() if v != 0.0}


# --------------------------------------------------------------------------------------
# The ccx deck
# --------------------------------------------------------------------------------------
def _lines(ids: list[int], per: int = 12) -> str:
    return "\n".join(", ".join(str(x) for x in ids[s:s + per]) for s in range(0, len(ids), per))


def write_deck(m: Model, path: Path) -> tuple[dict[str, list[int]], dict[int, float]]:
    c, s = m.case, m.spec
    L = c.length
    shell = s.kind == "shell"
    out = [f"** strainwave flexspline cup, {c.name}, {s.label}"]
    out.append("*NODE, NSET=NALL")
    for nid in sorted(m.cyl):
        r, p, z = m.cyl[nid]
        out.append(f"{nid}, {r * math.cos(p):.12g}, {r * math.sin(p):.12g}, {z:.12g}")
    eid = 0
    for name, conns in m.elsets.items():
        out.append(f"*ELEMENT, TYPE={'S8R' if shell else 'C3D20R'}, ELSET={name}")
        for conn in conns:
            eid += 1
            if len(conn) > 10:
                out.append(f"{eid}, " + ", ".join(map(str, conn[:10])) + ",")
                out.append(", ".join(map(str, conn[10:])))
            else:
                out.append(f"{eid}, " + ", ".join(map(str, conn)))

    def on_wall(r, p, z):  # the cup wall (not the plate)
        return abs(r - R) < TOL if shell else abs(r - R) <= c.h0 / 2 + TOL

    def on_ball(r, p, z):  # the section z = z_b through the thickness, or its mid-line
        return abs(z - c.zb) < TOL and (abs(r - R) < TOL if s.ball_line else on_wall(r, p, z))

    sets: dict[str, list[int]] = {
        "GEN0": m.nodes_where(lambda r, p, z: abs(p) < TOL and abs(r - R) < TOL
                              and z <= L + TOL),
    }
    if not s.full:
        sets["SYM0"] = m.nodes_where(lambda r, p, z: abs(p) < TOL)
        sets["SYM90"] = m.nodes_where(lambda r, p, z: abs(p - PI / 2) < TOL)
    if c.ball == "held":
        sets["BALL"] = m.nodes_where(on_ball)
    if c.diaphragm == "round-section":
        sets["ROUND"] = m.nodes_where(lambda r, p, z: abs(z - L) < TOL and on_wall(r, p, z))
        sets["ZFIX"] = m.nodes_where(lambda r, p, z: abs(z - L) < TOL and abs(p) < TOL
                                     and abs(r - R) < TOL)
    else:
        sets["HUB"] = m.nodes_where(lambda r, p, z: abs(r - m.r_hub) < TOL)
    for k, v in sets.items():
        out.append(f"*NSET, NSET={k}")
        out.append(_lines(v))
    # local (r, phi, z) at every node: 1 = radial, 2 = tangential, 3 = axial
    out.append("*TRANSFORM, NSET=NALL, TYPE=C")
    out.append("0., 0., 0., 0., 0., 1.")
    out.append("*MATERIAL, NAME=STEEL")
    out.append("*ELASTIC")
    out.append(f"{E:.6g}, {NU:.6g}")
    thick = {"RIM": c.h0, "WALL": c.h1, "PLATE": m.t_plate}
    for name in m.elsets:
        if shell:
            out.append(f"*SHELL SECTION, ELSET={name}, MATERIAL=STEEL, OFFSET=0")
            out.append(f"{thick[name]:.12g}")
        else:
            out.append(f"*SOLID SECTION, ELSET={name}, MATERIAL=STEEL")
    out.append("*BOUNDARY")
    if "SYM0" in sets:
        out.append("SYM0, 2, 2")
        out.append("SYM90, 2, 2")
        if shell:  # ccx: a translation on a shell node fixes only its mean (see docs)
            out += ["SYM0, 4, 4", "SYM0, 6, 6", "SYM90, 4, 4", "SYM90, 6, 6"]
    if "BALL" in sets:
        out.append("BALL, 1, 1")
    if "ROUND" in sets:
        out.append("ROUND, 1, 2")
        out.append("ZFIX, 3, 3")
    if "HUB" in sets:
        out.append("HUB, 1, 3")
        if shell:
            out.append("HUB, 4, 6")
    out.append("*STEP")
    out.append("*STATIC")
    out.append("*CLOAD")
    loads = m.loads()
    for nid in sorted(loads):
        out.append(f"{nid}, 1, {loads[nid]:.12g}")
    out.append("*NODE PRINT, NSET=GEN0, GLOBAL=YES")
    out.append("U")
    for k in sets:
        if k != "GEN0":
            out.append(f"*NODE PRINT, NSET={k}, GLOBAL=YES")
            out.append("RF")
    out.append("*END STEP")
    path.write_text("\n".join(out) + "\n")
    return sets, loads


# --------------------------------------------------------------------------------------
# Running ccx and reading its output
# --------------------------------------------------------------------------------------
FLOAT = r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?"


def run_ccx(job: str, workdir: Path) -> float:
    env = dict(os.environ, OMP_NUM_THREADS="1")
    cmd = ["ccx", "-i", job]
    if shutil.which("nice"):
        cmd = ["nice", "-n", "10"] + cmd
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    (workdir / f"{job}.log").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0 or "*ERROR" in proc.stdout:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-20:])
        raise RuntimeError(f"ccx failed on {job} (see {workdir}/{job}.log):\n{tail}")
    return dt


def read_dat(path: Path) -> dict[tuple[str, str], dict[int, tuple]]:
    """Blocks ('displacements' | 'forces', set) -> node -> (x, y, z)."""
    blocks: dict[tuple[str, str], dict[int, tuple]] = {}
    cur = None
    for line in path.read_text().splitlines():
        st = line.strip()
        if not st:
            continue
        mo = re.match(r"(displacements|forces) \(\w+,\w+,\w+\) for set (\S+)", st)
        if mo:
            cur = (mo.group(1), mo.group(2))
            blocks.setdefault(cur, {})
            continue
        if st[0].isalpha():
            cur = None
            continue
        v = re.findall(FLOAT, st)
        if cur and len(v) == 4:
            blocks[cur][int(v[0])] = tuple(float(x) for x in v[1:])
    return blocks


@dataclass
class Result:
    case: Case
    spec: MeshSpec
    seconds: float
    n_nodes: int
    n_elem: int
    w: list[tuple[float, float]]  # (z, w) along phi = 0, mid-surface
    residual: float  # largest |sum of reactions + loads| over x, y, z, N
    stray: float  # largest reaction on a free DOF (after the loads), N
    applied_r: float  # sum of the radial nodal loads (negative inward), N
    shares: dict[str, float] = field(default_factory=dict)  # x-force share per support

    def w_at(self, z: float) -> float:
        pts = self.w
        if z <= pts[0][0]:
            return pts[0][1]
        for (z0, w0), (z1, w1) in zip(pts, pts[1:]):
            if z0 <= z <= z1:
                return w0 + (w1 - w0) * (z - z0) / (z1 - z0) if z1 > z0 else w0
        return pts[-1][1]

    @property
    def w0(self) -> float:
        return self.w[0][1]

    @property
    def stiffness(self) -> float:
        return self.f_wave / abs(self.w0)

    f_wave: float = DEFAULT_F


def solve(case: Case, spec: MeshSpec, workdir: Path, opts) -> Result:
    m = Model(case, spec, opts.hub_radius, opts.plate_thickness, opts.load_n)
    job = re.sub(r"[^A-Za-z0-9_.-]", "_", f"{case.name}__{spec.kind}_{spec.dz:g}_{spec.nphi}"
                 f"_{spec.nh1}{'_full' if spec.full else ''}{'_line' if spec.ball_line else ''}")
    sets, loads = write_deck(m, workdir / f"{job}.inp")
    dt = run_ccx(job, workdir)
    blk = read_dat(workdir / f"{job}.dat")
    u = blk[("displacements", "GEN0")]
    w = sorted((m.cyl[n][2], u[n][0]) for n in u)  # at phi = 0 global x is radial

    # Statics. ccx's RF in a node is reaction + the concentrated load there, so the
    # load is taken off first; then each constrained local component is given to its
    # support (diaphragm before ball plane before symmetry plane).
    rf: dict[int, tuple] = {}
    for (kind, _), vals in blk.items():
        if kind == "forces":
            rf.update(vals)
    owner: dict[int, dict[int, str]] = {}

    def own(setname: str, dofs: tuple, label: str) -> None:
        for n in sets.get(setname, []):
            d = owner.setdefault(n, {})
            for k in dofs:
                d.setdefault(k, label)

    own("HUB", (0, 1, 2), "diaphragm")
    own("ROUND", (0, 1), "diaphragm")
    own("ZFIX", (2,), "diaphragm")
    own("BALL", (0,), "ball plane")
    own("SYM0", (1,), "symmetry")
    own("SYM90", (1,), "symmetry")
    tot = [0.0, 0.0, 0.0]
    shares: dict[str, float] = {}
    stray = 0.0
    for n, (fx, fy, fz) in rf.items():
        _, p, _ = m.cyl[n]
        cp, sp = math.cos(p), math.sin(p)
        fr = loads.get(n, 0.0)
        fx, fy = fx - fr * cp, fy - fr * sp
        tot[0] += fx
        tot[1] += fy
        tot[2] += fz
        loc = (fx * cp + fy * sp, -fx * sp + fy * cp, fz)
        for k in range(3):
            lab = owner.get(n, {}).get(k)
            if lab is None:
                stray = max(stray, abs(loc[k]))
                continue
            gx = (loc[0] * cp) if k == 0 else (-loc[1] * sp if k == 1 else 0.0)
            shares[lab] = shares.get(lab, 0.0) + gx
    app = [sum(f * math.cos(m.cyl[n][1]) for n, f in loads.items()),
           sum(f * math.sin(m.cyl[n][1]) for n, f in loads.items()), 0.0]
    residual = max(abs(tot[k] + app[k]) for k in range(3))
    if abs(app[0]) > 0:
        shares = {k: -v / app[0] for k, v in shares.items()}
    res = Result(case, spec, dt, len(m.cyl), m.n_elements(), w, residual, stray,
                 sum(loads.values()), shares)
    res.f_wave = opts.load_n
    return res


# --------------------------------------------------------------------------------------
# The strainwave CLI
# --------------------------------------------------------------------------------------
@dataclass
class CliInfo:
    path: str
    available: bool = False
    note: str = ""
    models: list[tuple[str, str]] = field(default_factory=list)  # (value, kind)
    keys: dict[str, str] = field(default_factory=dict)  # our name -> drive-file key
    diaphragm_values: dict[str, str] = field(default_factory=dict)  # round/plate -> value
    bearing_width: float = float("nan")  # the preset's bearing width, mm
    version: str = ""


def _drive_file_keys(text: str) -> dict[str, dict[str, tuple[str, str]]]:
    """section -> key -> (value, the comment line above it) of a drive file; keys
    that are commented out (`# key =`) have the value ''."""
    out: dict[str, dict[str, tuple[str, str]]] = {}
    section, comment = "", ""
    for line in text.splitlines():
        st = line.strip()
        mo = re.match(r"^\[(\w+)\]", st)
        if mo:
            section, comment = mo.group(1), ""
            out.setdefault(section, {})
            continue
        mo = re.match(r"^(#\s*)?(\w+)\s*=\s*(.*)$", st)
        if mo and section:
            out[section][mo.group(2)] = ("" if mo.group(1) else mo.group(3).strip(), comment)
            comment = ""
            continue
        if st.startswith("#"):
            comment = st.lstrip("# ")
    return out


def probe_cli(path: str) -> CliInfo:
    """Does the binary have `shell-response`, and which model values and drive-file
    keys does `strainwave preset paper-1` list?"""
    info = CliInfo(path)
    if not Path(path).exists():
        info.note = f"`{path}` does not exist (build it with cargo build --release)"
        return info
    try:
        help_ = subprocess.run([path, "--help"], capture_output=True, text=True, timeout=60)
        ver = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=60)
        info.version = ver.stdout.strip()
        if "shell-response" not in help_.stdout:
            info.note = (f"`{path}` has no `shell-response` command yet (its --help lists: "
                         + ", ".join(re.findall(r"^  ([a-z][\w-]*)\s", help_.stdout, re.M))
                         + ")")
            return info
        pre = subprocess.run([path, "preset", "paper-1"], capture_output=True, text=True,
                             timeout=60)
    except (OSError, subprocess.SubprocessError) as exc:
        info.note = f"could not run `{path}`: {exc}"
        return info
    keys = _drive_file_keys(pre.stdout)
    flex = keys.get("flexspline", {})
    if "model" in flex:
        comment = flex["model"][1]
        for name, desc in re.findall(r"`([\w-]+)`\s*\(([^)]*)\)", comment):
            # the name, else the first clause of its description (later clauses may
            # mention the other models)
            first = re.split(r"[;,:]", desc)[0].lower()
            low = name.lower()
            if "semi" in low or "moment" in low or "vlasov" in first or "semi" in first:
                kind = "semi-momentless"
            elif low == "ring" or "plane ring" in first:
                kind = "ring"
            elif "revolution" in low or "revolution" in first:
                kind = "shell of revolution"
            else:
                kind = "other"
            info.models.append((name, kind))
        if not info.models:
            info.models = [(v, "shell of revolution") for v in re.findall(r"`([\w-]+)`", comment)]
    for ours, pat in (("length", r"^length_mm$"), ("zb", r"^bearing_position_mm$"),
                      ("rim", r"^rim_thickness_mm$"), ("wall", r"^wall_thickness_mm$"),
                      ("face", r"^face_width_mm$"), ("E", r"^young_modulus_mpa$"),
                      ("nu", r"^poisson_ratio$"), ("diaphragm", r"^diaphragm$"),
                      ("hub_d", r"^hub_diameter_mm$"), ("hub_r", r"^hub_radius_mm$"),
                      ("tplate", r"^(plate|diaphragm)_thickness_mm$")):
        for k in flex:
            if re.search(pat, k):
                info.keys[ours] = "flexspline." + k
                break
    if "diaphragm" in flex:
        for val in re.findall(r"`([\w-]+)`", flex["diaphragm"][1]):
            if "plate" in val:
                info.diaphragm_values["plate"] = val
            elif "round" in val or "section" in val:
                info.diaphragm_values["round-section"] = val
    try:
        info.bearing_width = float(keys.get("bearing", {}).get("width_mm", ("nan", ""))[0])
    except ValueError:
        pass
    info.available = True
    return info


@dataclass
class Comparison:
    case: str
    model: str
    kind: str
    ok: bool
    note: str = ""
    w0_ratio: float = float("nan")
    k_ratio: float = float("nan")
    dw_rel: float = float("nan")
    w0: float = float("nan")
    k: float = float("nan")
    seconds: float = 0.0
    scale: float = 1.0
    args: list[str] = field(default_factory=list)
    near_node: bool = False  # |w_FE(0)| < NODE_FRAC max |w_FE|: ratios ill-conditioned

    @property
    def within(self) -> bool:
        """All three measures within 10 %; only the profile when w(0) is near a node."""
        if not self.ok:
            return False
        if self.near_node:
            return self.dw_rel <= ACCEPT
        return max(abs(self.w0_ratio - 1), abs(self.k_ratio - 1), self.dw_rel) <= ACCEPT


def _clean_error(text: str) -> str:
    """miette's boxed error as one line."""
    lines = [re.sub(r"[×│╭╰─┬┴]+", " ", ln).strip() for ln in text.strip().splitlines()]
    msg = " ".join(ln for ln in lines if ln and not ln.startswith("help:"))
    return re.sub(r"\s+", " ", msg.replace("Error:", "")).strip()[:140]


def run_cli(info: CliInfo, res: Result, model: str, kind: str, opts,
            bare: bool = True) -> Comparison:
    """One `strainwave shell-response` run against one FE result. The command is
    linear, and its JSON has w to 0.1 micrometre, so it is run with the load scaled
    up (by a power of ten that makes the largest |w| at least 1 mm) and w is scaled
    back; the stiffness does not depend on the load."""
    c = res.case
    cmp_ = Comparison(c.name, model, kind, False)
    wmax = max(abs(w) for _, w in res.w)
    scale = 10.0 ** max(0, math.ceil(-math.log10(wmax))) if wmax > 0 else 1.0
    cmp_.scale = scale
    args = [info.path, "shell-response", "--preset", "paper-1",
            "--load-n", f"{opts.load_n * scale:g}", "--arc-deg", f"{c.arc_deg:g}",
            "--over", c.over, "--ball-plane", c.ball, "--json"] + (["--bare-rim"] if bare else [])
    sets = [f"flexspline.model={model}"]
    want = {"length": f"{c.length:g}", "zb": f"{c.zb:g}", "rim": f"{c.h0:g}",
            "wall": f"{c.h1:g}", "face": f"{B:g}", "E": f"{E:g}", "nu": f"{NU:g}"}
    for ours, val in want.items():
        if ours in info.keys:
            sets.append(f"{info.keys[ours]}={val}")
        elif ours in ("length", "zb"):
            cmp_.note = f"no drive-file key for {ours}"
            return cmp_
    # the bearing (not used by shell-response) must fit on the cup around z_b
    room = 2.0 * min(c.zb, c.length - c.zb)
    if not math.isnan(info.bearing_width) and info.bearing_width > room:
        sets.append(f"bearing.width_mm={room:g}")
    if c.diaphragm == "plate":
        if "diaphragm" not in info.keys:
            cmp_.note = "no flexspline.diaphragm key"
            return cmp_
        sets.append(f"{info.keys['diaphragm']}={info.diaphragm_values.get('plate', 'plate')}")
        if "hub_d" in info.keys:
            sets.append(f"{info.keys['hub_d']}={2 * opts.hub_radius:g}")
        elif "hub_r" in info.keys:
            sets.append(f"{info.keys['hub_r']}={opts.hub_radius:g}")
        if "tplate" in info.keys:
            sets.append(f"{info.keys['tplate']}={opts.plate_thickness:g}")
    elif "diaphragm" in info.keys and "round-section" in info.diaphragm_values:
        sets.append(f"{info.keys['diaphragm']}={info.diaphragm_values['round-section']}")
    for st in sets:
        args += ["--set", st]
    cmp_.args = args[1:]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(args, capture_output=True, text=True, timeout=300)
    except subprocess.TimeoutExpired:
        cmp_.note = "timed out"
        return cmp_
    cmp_.seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        cmp_.note = "error: " + _clean_error(proc.stderr or proc.stdout)
        return cmp_
    try:
        data = json.loads(proc.stdout)
        samples = sorted((float(x["z_mm"]), float(x["w_mm"]) / scale) for x in data["samples"])
        k = data["front_face_stiffness_n_per_mm"]
    except (ValueError, KeyError, TypeError) as exc:
        cmp_.note = f"unreadable JSON ({exc})"
        return cmp_
    if k is None or not samples or all(w == 0.0 for _, w in samples):
        cmp_.note = "no response (w = 0, stiffness null)"
        return cmp_
    k = float(k)

    def interp(z: float) -> float:
        if z <= samples[0][0]:
            return samples[0][1]
        for (z0, w0), (z1, w1) in zip(samples, samples[1:]):
            if z0 <= z <= z1:
                return w0 + (w1 - w0) * (z - z0) / (z1 - z0) if z1 > z0 else w0
        return samples[-1][1]

    cmp_.k = k
    cmp_.w0 = interp(0.0)
    cmp_.w0_ratio = cmp_.w0 / res.w0
    cmp_.k_ratio = k / res.stiffness
    cmp_.dw_rel = max(abs(interp(z) - w) for z, w in res.w) / wmax
    cmp_.near_node = abs(res.w0) < NODE_FRAC * wmax
    cmp_.ok = True
    if samples[-1][0] < c.length - 1e-6 or samples[0][0] > 1e-6:
        cmp_.note = f"samples cover z in [{samples[0][0]:g}, {samples[-1][0]:g}] only"
    return cmp_


# --------------------------------------------------------------------------------------
# Report helpers
# --------------------------------------------------------------------------------------
def fmt_table(header: list[str], rows: list[list[str]]) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def pct(a: float, ref: float, digits: int = 2) -> str:
    return f"{100.0 * (a - ref) / abs(ref):+.{digits}f}%"


def describe(c: Case) -> list[str]:
    load = {"face": "face", "front-edge": "front edge", "cos2": "cos 2φ over the face"}[c.over]
    return [f"{c.length:g}", f"{c.zb:g}",
            "-" if c.over == "cos2" else f"±{c.arc_deg:g}°", load, c.ball, c.diaphragm]


def richardson(coarse: float, mid: float, fine: float) -> tuple[float, float, bool]:
    """Extrapolated value and observed order from three values at halving sizes; the
    order falls back to 2 when the differences do not shrink monotonically."""
    d1, d2 = mid - coarse, fine - mid
    if d2 == 0.0:
        return fine, float("inf"), True
    ratio = d1 / d2
    if ratio > 1.0:
        p = math.log(ratio, 2)
        ok = True
    else:
        p, ok = 2.0, False
    p = min(max(p, 1.0), 8.0)
    return fine + d2 / (2.0**p - 1.0), p, ok


# --------------------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------------------
def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workdir", help="keep meshes and ccx results here (default: a "
                    "temporary directory, removed afterwards)")
    ap.add_argument("--no-doc", action="store_true", help="do not rewrite "
                    "docs/validation-shell.md")
    ap.add_argument("--strainwave", help="the strainwave binary (default "
                    "target/release/strainwave of this repository)")
    ap.add_argument("--quick", action="store_true", help="the case table only (no "
                    "refinement study, no shell-element check; implies --no-doc)")
    ap.add_argument("--only", help="regular expression: only the matching cases "
                    "(implies --quick)")
    ap.add_argument("--hub-radius", type=float, default=DEFAULT_HUB,
                    help="plate diaphragm: hub radius r_h in mm (default 25)")
    ap.add_argument("--plate-thickness", type=float, default=DEFAULT_TPLATE,
                    help="plate diaphragm: thickness t_p in mm (default 3.0)")
    ap.add_argument("--load-n", type=float, default=DEFAULT_F,
                    help="force per wave in N (default 1000)")
    opts = ap.parse_args()
    if opts.only:
        opts.quick = True
    if opts.quick:
        opts.no_doc = True

    if shutil.which("ccx") is None:
        print("error: CalculiX `ccx` not found on PATH.\nInstall it, e.g. on Debian/Ubuntu:  "
              "apt-get update && apt-get install -y calculix-ccx", file=sys.stderr)
        return 2
    ver = subprocess.run(["ccx", "-v"], capture_output=True, text=True).stdout
    mo = re.search(r"Version\s+(\S+)", ver)
    ccx_version = mo.group(1) if mo else "unknown"

    repo = Path(__file__).resolve().parents[2]
    exe = opts.strainwave or str(repo / "target" / "release" / "strainwave")
    if opts.workdir:
        workdir = Path(opts.workdir).resolve()
        workdir.mkdir(parents=True, exist_ok=True)
        cleanup = False
    else:
        workdir = Path(tempfile.mkdtemp(prefix="strainwave-shell-ccx-"))
        cleanup = True

    cases = [c for c in CASES if not opts.only or re.search(opts.only, c.name)]
    if not cases:
        print(f"error: no case matches {opts.only!r}", file=sys.stderr)
        return 1
    by_name = {c.name: c for c in CASES}

    t_start = time.perf_counter()
    res: dict[str, Result] = {}
    conv: dict[str, dict[str, Result]] = {}
    shellchk: dict[str, list[Result]] = {}
    linechk: dict[str, list[Result]] = {}
    both_fine = None
    thin: dict[str, Result] = {}
    try:
        for c in cases:
            print(f"  solving {c.name} ...", flush=True, file=sys.stderr)
            res[c.name] = solve(c, MAIN_MESH, workdir, opts)
        if not opts.quick:
            variants = {
                "dz 4": MeshSpec(dz=4.0), "dz 1": MeshSpec(dz=1.0),
                "5 deg": MeshSpec(nphi=18), "1.25 deg": MeshSpec(nphi=72),
                "1/3 through": MeshSpec(nh1=1), "4/6 through": MeshSpec(nh1=4),
            }
            for name in CONVERGENCE_CASES:
                conv[name] = {"main": res[name]}
                for tag, spec in variants.items():
                    print(f"  refinement {name}: {tag} ...", flush=True, file=sys.stderr)
                    conv[name][tag] = solve(by_name[name], spec, workdir, opts)
            for name in SHELL_CHECK_CASES:
                shellchk[name] = []
                for spec in (MeshSpec("shell", 4.0, 18, full=True),
                             MeshSpec("shell", 2.0, 36, full=True),
                             MeshSpec("shell", 1.0, 72, full=True),
                             MeshSpec("shell", 2.0, 36)):
                    print(f"  shell check {name}: {spec.label} ...", flush=True,
                          file=sys.stderr)
                    shellchk[name].append(solve(by_name[name], spec, workdir, opts))
            for name in LINE_CHECK_CASES:
                linechk[name] = []
                for spec in (MeshSpec(ball_line=True), MeshSpec(dz=1.0, ball_line=True)):
                    print(f"  mid-line support {name}: {spec.label} ...", flush=True,
                          file=sys.stderr)
                    linechk[name].append(solve(by_name[name], spec, workdir, opts))
            print(f"  refinement {BASE}: both in-plane directions ...", flush=True,
                  file=sys.stderr)
            both_fine = solve(by_name[BASE], MeshSpec(dz=1.0, nphi=72), workdir, opts)
            for c in THIN_CASES:
                print(f"  thin cup {c.name} ...", flush=True, file=sys.stderr)
                thin[c.name] = solve(c, MAIN_MESH, workdir, opts)
    finally:
        if cleanup:
            shutil.rmtree(workdir, ignore_errors=True)
    t_fe = time.perf_counter() - t_start

    # ---- the CLI
    cli = probe_cli(exe)
    comps: list[Comparison] = []
    thin_comps: list[Comparison] = []
    teeth_comp = None
    if cli.available:
        for c in cases:
            if not c.arc_load:
                continue
            for model, kind in cli.models:
                print(f"  strainwave {c.name} model={model} ...", flush=True, file=sys.stderr)
                comps.append(run_cli(cli, res[c.name], model, kind, opts))
        for model, kind in cli.models:
            if kind == "semi-momentless" and BASE in res:
                teeth_comp = run_cli(cli, res[BASE], model, kind, opts, bare=False)
        for c in THIN_CASES:
            if c.name not in thin:
                continue
            for model, kind in cli.models:
                if kind == "ring":
                    continue
                thin_comps.append(run_cli(cli, thin[c.name], model, kind, opts))
    t_total = time.perf_counter() - t_start

    # ---- checks
    warnings: list[str] = []
    everything = list(res.values()) + [r for d in conv.values() for r in d.values()] + \
        [r for v in shellchk.values() for r in v] + \
        [r for v in linechk.values() for r in v] + ([both_fine] if both_fine else []) + \
        list(thin.values())
    for r in everything:
        if r.residual > 1e-4 * opts.load_n:
            warnings.append(f"{r.case.name} ({r.spec.label}): reactions + loads = "
                            f"{r.residual:.3g} N")
        if r.stray > 1e-4 * opts.load_n:
            warnings.append(f"{r.case.name} ({r.spec.label}): reaction {r.stray:.3g} N on "
                            "a free degree of freedom")
        if r.case.arc_load and abs(r.applied_r + opts.load_n * (2 if r.spec.full else 0.5)) \
                > 1e-9 * opts.load_n:
            warnings.append(f"{r.case.name}: applied radial load {r.applied_r:.6g} N")
        if r.spec.kind == "solid" and r.case.ball == "held" and abs(r.w_at(r.case.zb)) > 1e-12:
            warnings.append(f"{r.case.name}: w(z_b) = {r.w_at(r.case.zb):.3g} mm, not 0")

    # ---- tables
    head = ["case", "L mm", "z_b mm", "arc", "load", "ball plane", "diaphragm", "w(0) µm",
            "F/|w(0)| N/mm", "w(z_b) µm", "w(0)/w(z_b)", "w(b) µm", "x-load to ball plane",
            "to diaphragm", "nodes", "ccx s"]
    rows = []
    for i, c in enumerate(cases, 1):
        r = res[c.name]
        wzb = r.w_at(c.zb)
        rows.append([str(i)] + describe(c) + [
            f"{1000 * r.w0:.3f}", f"{r.stiffness:.0f}" if c.over != "cos2" else "-",
            f"{1000 * wzb:.3f}", f"{r.w0 / wzb:.4f}" if abs(wzb) > 1e-12 else "-",
            f"{1000 * r.w_at(B):.3f}",
            f"{100 * r.shares.get('ball plane', 0.0):.1f}%"
            if c.ball == "held" and c.arc_load else "-",
            f"{100 * r.shares.get('diaphragm', 0.0):.1f}%" if c.arc_load else "-",
            str(r.n_nodes), f"{r.seconds:.1f}"])
    table_cases = fmt_table(head, rows)

    zcols = [0, 2, 5, 10, 15, 20, 25, 30, 35, 40, 50, 58, 70, 80]
    prof_rows = []
    for i, c in enumerate(cases, 1):
        r = res[c.name]
        prof_rows.append([str(i)] + [f"{1000 * r.w_at(z):.2f}" if z <= c.length + 1e-9 else ""
                                     for z in zcols])
    table_profiles = fmt_table(["case"] + [f"z={z}" for z in zcols], prof_rows)

    table_conv = ""
    conv_summary: dict[str, tuple[float, float]] = {}
    if conv:
        crow = []
        for name in CONVERGENCE_CASES:
            d = conv[name]
            main_w = d["main"].w0
            total = 0.0
            for label, (a, b_) in (("axial", ("dz 4", "dz 1")),
                                   ("around", ("5 deg", "1.25 deg")),
                                   ("through", ("1/3 through", "4/6 through"))):
                ex, p, ok = richardson(d[a].w0, main_w, d[b_].w0)
                total += ex - main_w
                crow.append([f"{CASES.index(by_name[name]) + 1}", label,
                             f"{d[a].w0:.6f} ({d[a].seconds:.0f} s)",
                             f"{main_w:.6f} ({d['main'].seconds:.0f} s)",
                             f"{d[b_].w0:.6f} ({d[b_].seconds:.0f} s)",
                             f"{p:.1f}" + ("" if ok else " (assumed)"), f"{ex:.6f}",
                             pct(main_w, ex, 3)])
            ex_all = main_w + total
            conv_summary[name] = (ex_all, (main_w - ex_all) / abs(ex_all))
            crow.append([f"{CASES.index(by_name[name]) + 1}", "**all three**", "", "", "", "",
                         f"**{ex_all:.6f}**", f"**{pct(main_w, ex_all, 3)}**"])
        table_conv = fmt_table(
            ["case", "refined direction", "coarse w(0) mm", "main w(0) mm", "fine w(0) mm",
             "observed order", "extrapolated", "main vs extrapolated"], crow)
        for name, (ex, err) in conv_summary.items():
            if abs(err) > 0.01:
                warnings.append(f"{name}: main mesh w(0) {100 * err:+.2f}% from the "
                                "extrapolated value (more than 1 %)")

    table_shell = ""
    if shellchk:
        srow = []
        for name in SHELL_CHECK_CASES:
            ref = res[name]
            srow.append([f"{CASES.index(by_name[name]) + 1}", MAIN_MESH.label + " (main)",
                         str(ref.n_nodes), f"{ref.w0:.5f}", "", f"{ref.seconds:.1f}"])
            for r in shellchk[name]:
                srow.append([f"{CASES.index(by_name[name]) + 1}", r.spec.label,
                             str(r.n_nodes), f"{r.w0:.5f}", pct(r.w0, ref.w0),
                             f"{r.seconds:.1f}"])
        table_shell = fmt_table(["case", "model", "nodes (before expansion)", "w(0) mm",
                                 "vs C3D20R", "ccx s"], srow)

    table_line = ""
    if linechk:
        lrow = []
        for name in LINE_CHECK_CASES:
            ref = res[name]
            lrow.append([f"{CASES.index(by_name[name]) + 1}", "whole section z = z_b (main)",
                         MAIN_MESH.label, f"{ref.w0:.6f}", ""])
            for r in linechk[name]:
                lrow.append([f"{CASES.index(by_name[name]) + 1}", "mid-surface line r = R",
                             r.spec.label.split(', ball')[0], f"{r.w0:.6f}",
                             pct(r.w0, ref.w0)])
        table_line = fmt_table(["case", "u_r = 0 on", "mesh", "w(0) mm", "vs main"], lrow)

    # ---- the two known numbers
    cos2 = res.get(COS2)
    coning = cos2.w0 / cos2.w_at(cos2.case.zb) if cos2 else float("nan")
    coning_patch = (res[BASE_FREE].w0 / res[BASE_FREE].w_at(15.0)) if BASE_FREE in res \
        else float("nan")
    sm_base = [x for x in comps if x.case == BASE and x.kind == "semi-momentless" and x.ok]
    softer = sm_base[0].k_ratio if sm_base else float("nan")
    if cos2 and abs(coning / KNOWN_CONING - 1.0) > 0.01:
        warnings.append(f"coning ratio {coning:.4f}, not within 1 % of {KNOWN_CONING}")

    table_cmp = ""
    table_thin = ""
    kinds_order = ["shell of revolution", "semi-momentless", "ring"]
    models_sorted = sorted(cli.models, key=lambda mk: kinds_order.index(mk[1])
                           if mk[1] in kinds_order else 9)

    def cmp_table(results: dict[str, Result], comp_list: list[Comparison], names: list[str],
                  numbers: dict[str, str], models) -> str:
        header = ["case", "FE w(0) mm", "FE F/|w(0)| N/mm"]
        for model, kind in models:
            if kind == "shell of revolution":
                header += [f"`{model}` w(0)/FE", "stiffness/FE", "max|Δw|/max|w|", "≤ 10 %"]
            else:
                header += [f"`{model}` stiffness/FE", "max|Δw|/max|w|"]
        rows_, notes = [], []
        dagger: set[str] = set()
        for name in names:
            r = results[name]
            row = [numbers[name], f"{r.w0:.6f}", f"{r.stiffness:.0f}"]
            for model, kind in models:
                x = next((y for y in comp_list if y.case == name and y.model == model), None)
                width = 4 if kind == "shell of revolution" else 2
                if x is None or not x.ok:
                    cell = "n/a"
                    if x is not None:
                        notes.append(f"case {numbers[name]}, `{model}`: {x.note}")
                        cell = f"n/a [{len(notes)}]"
                    row += [cell] + [""] * (width - 1)
                    continue
                dag = " †" if x.near_node else ""
                if x.near_node:
                    dagger.add(numbers[name])
                if kind == "shell of revolution":
                    row += [f"{x.w0_ratio:.3f}{dag}", f"{x.k_ratio:.3f}{dag}",
                            f"{100 * x.dw_rel:.1f}%",
                            ("yes" if x.within else "**no**") + (" (profile)" if dag else "")]
                else:
                    row += [f"{x.k_ratio:.3f}{dag}", f"{100 * x.dw_rel:.1f}%"]
            rows_.append(row)
        text = fmt_table(header, rows_)
        if dagger:
            text += ("\n\n† case " + ", ".join(sorted(dagger, key=lambda t: int(t.split(',')[0])))
                     + f": |w_FE(0)| is below {100 * NODE_FRAC:.0f} % of max |w_FE| (the front face is"
                     " near a node of the deflection), so the w(0) and stiffness ratios are"
                     " ill-conditioned; the acceptance uses the profile measure alone.")
        if notes:
            text += "\n\n" + "\n".join(f"[{i}] {n}" for i, n in enumerate(notes, 1))
        return text

    numbers = {c.name: str(i) for i, c in enumerate(cases, 1)}
    if comps:
        table_cmp = cmp_table(res, comps, [c.name for c in cases if c.arc_load], numbers,
                              models_sorted)
        for x in comps:
            if x.kind != "shell of revolution":
                continue
            if not x.ok:
                warnings.append(f"shell of revolution on {x.case}: {x.note}")
            elif not x.within:
                warnings.append(f"shell of revolution on {x.case}: w(0) ratio "
                                f"{x.w0_ratio:.3f}, stiffness ratio {x.k_ratio:.3f}, "
                                f"max |dw| {100 * x.dw_rel:.1f}% (acceptance 10 %)")
    if thin_comps:
        tnum = {c.name: f"{numbers.get(c.name[:-5], '?')}, thin" for c in THIN_CASES}
        table_thin = cmp_table(thin, thin_comps, [c.name for c in THIN_CASES if c.name in thin],
                               tnum, [mk for mk in models_sorted if mk[1] != "ring"])

    # the statements of the docs page, checked against this run
    claims: dict[str, bool] = {}
    if conv and linechk and shellchk and not opts.only:
        claims["free: stiffness rises with the arc (n = 2 content falls)"] = (
            res[BASE_FREE].stiffness < res[_c(ball="free", arc=30.0).name].stiffness
            < res[_c(ball="free", arc=45.0).name].stiffness)
        claims["mid-line support softer than the section, and mesh-independent (0.1 %)"] = all(
            all(r.w0 < res[n].w0 for r in linechk[n])
            and abs(linechk[n][1].w0 / linechk[n][0].w0 - 1) < 1e-3 for n in LINE_CHECK_CASES)
        full = {n: [r for r in shellchk[n] if r.spec.full] for n in SHELL_CHECK_CASES}
        claims["S8R full circle within 1.5 % of the bricks on case 1"] = all(
            abs(r.w0 / res[BASE].w0 - 1) < 0.015 for r in full[BASE])
        ff = full[BASE_FREE]
        claims["S8R free case: more than 3 % off, the finest mesh further than the medium"] = (
            max(abs(r.w0 / res[BASE_FREE].w0 - 1) for r in ff) > 0.03
            and abs(ff[2].w0 / res[BASE_FREE].w0 - 1) > abs(ff[1].w0 / res[BASE_FREE].w0 - 1))
        claims["S8R quarter (rotations fixed on the symmetry planes) more than 3 % off the "
               "full circle"] = all(
            abs(next(r for r in shellchk[n] if not r.spec.full).w0
                / next(r for r in shellchk[n] if r.spec.full and r.spec.dz == 2.0).w0 - 1) > 0.03
            for n in SHELL_CHECK_CASES)
        claims["mid-line support matters more for the face load than the front edge"] = (
            linechk[BASE][0].w0 / res[BASE].w0 > linechk[BASE_EDGE][0].w0 / res[BASE_EDGE].w0)
        sor_ok = [x for x in comps if x.ok and x.kind == "shell of revolution"
                  and not x.near_node]
        if sor_ok:
            held = [x.k_ratio for x in sor_ok if by_name[x.case].ball == "held"]
            freek = [x.k_ratio for x in sor_ok if by_name[x.case].ball == "free"]
            claims["shell of revolution stiffer than FE in every case, most with the ball "
                   "plane held"] = (min(x.k_ratio for x in sor_ok) > 1.0
                                    and (not held or not freek or max(held) > max(freek)))
        sm_ok = [x for x in comps if x.ok and x.kind == "semi-momentless" and not x.near_node]
        if sm_ok:
            claims["semi-momentless too stiff held, too soft free"] = all(
                (x.k_ratio > 1.0) == (by_name[x.case].ball == "held") for x in sm_ok)
        if comps and thin_comps:
            for over in ("face", "front-edge"):
                for ball in ("held", "free"):
                    nm = _c(over=over, ball=ball).name
                    a = next((x for x in comps if x.case == nm and x.ok
                              and x.kind == "shell of revolution"), None)
                    b_ = next((x for x in thin_comps if x.case == nm + "-thin" and x.ok
                               and x.kind == "shell of revolution"), None)
                    if a and b_:
                        claims[f"thin cup closer to FE ({over}, {ball})"] = (
                            abs(b_.k_ratio - 1) < abs(a.k_ratio - 1) or abs(b_.k_ratio - 1) < 0.01)
    for text, ok in claims.items():
        if not ok:
            warnings.append(f"claim no longer holds: {text}")

    # ---- print
    print()
    print("CalculiX check of the flexspline cup (paper-1, bare rim), "
          f"F = {opts.load_n:g} N per wave")
    print(table_cases)
    print()
    print("w(z) along phi = 0, micrometres:")
    print(table_profiles)
    if table_conv:
        print()
        print("Refinement study, w(0):")
        print(table_conv)
    if table_shell:
        print()
        print("S8R shell elements against the C3D20R main model:")
        print(table_shell)
    print()
    print(f"coning w(0)/w(z_b), ball plane free, n = 2 cos load: {coning:.4f} "
          f"(earlier FE {KNOWN_CONING}); +-10 deg patch: {coning_patch:.4f}")
    if comps:
        print()
        print("strainwave shell-response against FE:")
        print(table_cmp)
        print(f"semi-momentless stiffness / FE on the base case: {softer:.3f} "
              f"(earlier FE: ~{KNOWN_SOFTER})")
        if table_thin:
            print()
            print("thin cup (h0, h1 halved):")
            print(table_thin)
    else:
        print(f"strainwave: {cli.note}")
    print(f"ccx {ccx_version}; FE wall time {t_fe:.0f} s, total {t_total:.0f} s")
    for wmsg in warnings:
        print(f"WARNING: {wmsg}")

    if not opts.no_doc:
        doc = repo / "docs" / "validation-shell.md"
        doc.write_text(render_doc(locals()))
        print(f"wrote {doc.relative_to(repo)}")
    return 1 if warnings else 0


def render_doc(v: dict) -> str:
    res, cases, opts, cli, comps = v["res"], v["cases"], v["opts"], v["cli"], v["comps"]
    by_name = v["by_name"]

    def num(name: str) -> int:
        return CASES.index(by_name[name]) + 1

    def k(name: str) -> float:
        return res[name].stiffness

    base, free, edge = res[BASE], res[BASE_FREE], res[BASE_EDGE]
    a30, a45 = res[_c(arc=30.0).name], res[_c(arc=45.0).name]
    f30, f45 = res[_c(ball="free", arc=30.0).name], res[_c(ball="free", arc=45.0).name]
    l40, l80 = res[_c(length=40.0).name], res[_c(length=80.0).name]
    fl40, fl80 = res[_c(length=40.0, ball="free").name], res[_c(length=80.0, ball="free").name]
    zb10, zb20 = res[_c(zb=10.0).name], res[_c(zb=20.0).name]
    plate, pfree = res[_c(diaphragm="plate").name], res[_c(diaphragm="plate", ball="free").name]
    conv_summary = v["conv_summary"]
    worst = max(abs(e) for _, e in conv_summary.values())
    sh = v["shellchk"]
    sh_base, sh_free = sh[BASE], sh[BASE_FREE]
    line = v["linechk"]
    both = v["both_fine"]
    times = sorted(r.seconds for r in res.values())
    coning, coning_patch = v["coning"], v["coning_patch"]
    warn = ""
    if v["warnings"]:
        warn = ("\n> **Warning: the last run flagged the following; the discussion below may"
                " not match the numbers.**\n" + "".join(f"> * {w}\n" for w in v["warnings"]))
    case_rows = [[str(i)] + describe(c) + [c.why] for i, c in enumerate(cases, 1)]
    table_case_list = fmt_table(["case", "L mm", "z_b mm", "arc ±A", "load", "ball plane",
                                 "diaphragm", "what it varies"], case_rows)
    a_rad = {a: math.radians(a) for a in (10.0, 30.0, 45.0)}
    sinc = ", ".join(f"{math.sin(r) / r:.3f} at {a:g}°" for a, r in a_rad.items())

    if comps:
        sm = [x for x in comps if x.kind == "semi-momentless" and x.ok and not x.near_node]
        sor_all = [x for x in comps if x.kind == "shell of revolution" and x.ok]
        sor = [x for x in sor_all if not x.near_node]
        n_ok = sum(1 for x in sor_all if x.within)
        n_sor = sum(1 for x in comps if x.kind == "shell of revolution")
        worst_k = max(sor, key=lambda x: abs(x.k_ratio - 1)) if sor else None
        worst_dw = max(sor_all, key=lambda x: x.dw_rel) if sor_all else None
        keys_used = sorted(set(st.split("=")[0] for x in comps for st in x.args
                               if "=" in st and st.split("=")[0].count(".") == 1))
        sor_text = ""
        if sor:
            sor_text = f"""**Shell of revolution: {n_ok} of {n_sor} cases within 10 %** (all three
measures; † cases on the profile). Apart from the † cases its front-face stiffness is
{min(x.k_ratio for x in sor):.3f}–{max(x.k_ratio for x in sor):.3f} times FE's, the largest deviation on case {num(worst_k.case)}
({worst_k.k_ratio:.3f}); the largest profile error is {100 * worst_dw.dw_rel:.1f} % (case {num(worst_dw.case)}). The model is stiffer than FE in
every case, by most where the ball plane is held (a short rim span of z_b ≈ 5 h0
between the ball plane and the open end)."""
        sm_text = ""
        if sm:
            sm_text = f"""Semi-momentless, for context (without the † cases): its front-face stiffness is
{min(x.k_ratio for x in sm):.2f}–{max(x.k_ratio for x in sm):.2f} times FE's (too stiff with the ball plane held,
too soft with it free), profile errors up to {100 * max(x.dw_rel for x in sm):.0f} %."""
        thin_text = ""
        pairs: list[tuple[int, float, float]] = []
        for tc in THIN_CASES:
            base_name = tc.name[:-len("-thin")]
            xa = next((x for x in comps if x.case == base_name and x.ok
                       and x.kind == "shell of revolution"), None)
            xb = next((x for x in v["thin_comps"] if x.case == tc.name and x.ok
                       and x.kind == "shell of revolution"), None)
            if xa and xb:
                pairs.append((num(base_name), xa.k_ratio, xb.k_ratio))
        if pairs:
            held_p = [(n, a_, b_) for n, a_, b_ in pairs if CASES[n - 1].ball == "held"]
            free_p = [(n, a_, b_) for n, a_, b_ in pairs if CASES[n - 1].ball == "free"]
            thin_text = ("Shell of revolution, stiffness/FE at the real and at half the "
                         "thickness: " + "; ".join(f"case {n}: {a_:.3f} → {b_:.3f}"
                                                   for n, a_, b_ in pairs) + ".")
            if held_p:
                thin_text += (" With the ball plane held the excess over FE falls by a factor "
                              "of " + " and ".join(f"{(a_ - 1) / (b_ - 1):.1f}"
                                                   for n, a_, b_ in held_p
                                                   if abs(b_ - 1) > 1e-6)
                              + " (a thickness-squared effect would give 4).")
            if free_p:
                thin_text += (" With it free the model comes to within "
                              f"{100 * max(abs(b_ - 1) for n, a_, b_ in free_p):.1f} % of FE.")
            thin_text += (f" So the {100 * min(x.k_ratio - 1 for x in sor):.0f}–"
                          f"{100 * max(x.k_ratio - 1 for x in sor):.0f} % excess at the real "
                          "thickness behaves like the "
                          "thick-shell effect (transverse shear, through-thickness strain) "
                          "that a thin-shell theory leaves out, and the model approaches the "
                          "3D solution as the shell gets thinner.")
        cmp_text = f"""`strainwave shell-response` (`{cli.version}`) was run for every arc-load case
with `--bare-rim`, for each value of `flexspline.model` that `strainwave preset paper-1`
lists: {", ".join(f"`{m}` ({kd})" for m, kd in cli.models)}. Drive-file keys set per case:
{", ".join(f"`{key}`" for key in keys_used)}, to the values of this page (the hub
diameter is 2 r_h; `bearing.width_mm` only where the preset's bearing would not fit
around z_b, which the shell response does not use). The command's JSON gives w to
0.1 µm, so it is run with the load scaled up by a power of ten (it is linear) and w
scaled back. Ratios are model/FE; max|Δw|/max|w| is the largest |w_model − w_FE| over
the FE nodes along z (the model's samples interpolated linearly) over the largest
|w_FE|. The acceptance for the shell of revolution is all three within 10 %.

{v["table_cmp"]}

{sor_text}

{sm_text}
"""
        if v["table_thin"]:
            cmp_text += f"""
### The thin-cup check

The remaining difference is what a Kirchhoff–Love shell leaves out (transverse shear
and through-thickness effects), if it shrinks with (h/ℓ)², ℓ an axial length of the
deformation. The same four base load cases with h0 and h1 halved (FE and model both;
the FE mesh as above, with 2 and 4 layers through the halved thicknesses):

{v["table_thin"]}

{thin_text}
"""
    else:
        cmp_text = f"""**No comparison yet: {cli.note}.** The tables above are FE only. When the
command exists (`strainwave shell-response DRIVE --load-n F --arc-deg A [--over
face|front-edge] [--ball-plane held|free] [--bare-rim] [--json]`), re-run the script:
it calls it for every arc-load case and every value of `flexspline.model` listed by
`strainwave preset paper-1`, and tabulates the w(0) ratio, the front-face stiffness
ratio and the largest |Δw| along z over the largest |w_FE| (acceptance for the shell of
revolution: within 10 %; the semi-momentless model for context)."""

    softer = v["softer"]
    teeth = v["teeth_comp"]
    if math.isnan(softer):
        softer_text = (f"The FE front-face stiffness of the base case is {k(BASE):.0f} N/mm. "
                       "The semi-momentless number it is to be compared with comes from "
                       "`strainwave shell-response`, which is not available yet, so the "
                       f"~{KNOWN_SOFTER}× is **not yet confirmed** (re-run the script).")
    else:
        verdict = ("confirmed" if abs(softer / KNOWN_SOFTER - 1) < 0.15 else "not confirmed")
        line_w = v["linechk"][BASE][0].w0 if v["linechk"] else float("nan")
        softer_text = (
            f"FE gives {k(BASE):.0f} N/mm on the front face, the semi-momentless model "
            f"(bare rim) {softer * k(BASE):.0f} N/mm: FE is **{softer:.2f}× softer**, so the "
            f"earlier ~{KNOWN_SOFTER}× is **{verdict}** (taken as within 15 %). The "
            "direction and the size (about twice) stand.")
        if teeth is not None and teeth.ok:
            softer_text += (
                f" With the teeth rule (no `--bare-rim`) the semi-momentless model gives "
                f"{teeth.k:.0f} N/mm, {teeth.k_ratio:.2f}× this FE")
            if not math.isnan(line_w):
                softer_text += (
                    f", and {teeth.k_ratio * abs(line_w) / abs(base.w0):.2f}× the FE with the ball plane "
                    "held on the mid-surface line only (the sensitivity above)")
            softer_text += (
                "; neither reaches 2.3. The earlier model's details (mesh, element, "
                "support, load placement, the model version it was compared with) are not "
                "recorded, so the difference cannot be traced further here.")
        coning_verdict = "confirmed" if abs(coning / KNOWN_CONING - 1) < 0.01 else "not confirmed"
    line_text = ""
    xr = next((x for x in comps if x.case == BASE and x.ok and x.kind == "shell of revolution"),
              None)
    if xr is not None and line:
        kl = xr.k_ratio * abs(line[BASE][0].w0) / abs(base.w0)
        line_text = (f" Against the line-supported FE, the shell of revolution's stiffness ratio on "
                     f"case 1 would be {kl:.3f} instead of {xr.k_ratio:.3f}"
                     + (" — outside 10 %: for the held face cases the acceptance depends on "
                        "this choice." if kl > 1 + ACCEPT else "."))

    return f"""# CalculiX check of the flexspline as a shell (the cup alone)

This page is written by `validation/calculix/shell_response.py`: every number on it was
measured by that script's last run (CalculiX ccx {v['ccx_version']}, F = {opts.load_n:g} N per
wave). Re-run the script to regenerate it.
{warn}
## What is checked

The flexspline is being modelled as a thin shell of revolution (Fourier harmonics in φ,
one-dimensional finite elements along the axis), with the semi-momentless (Vlasov)
shell kept for comparison (docs/elasticity.md). This page is an independent 3D
finite-element model of the flexspline cup alone, loaded by a local radial load on each
wave, to check the shell models against: the radial displacement w(z) along the major
axis and the front-face stiffness F/|w(0)|.

## The cup, the loads and the cases

* Paper drive 1 (`paper-1`), a cylindrical cup. **One mid-surface radius R = {R} mm for
  the whole length**, as in the Rust model (the wall is centred on the rim's
  mid-surface; the step at z = b is symmetric about R). z from the open end (z = 0) to
  the diaphragm (z = L).
* Toothed rim z ∈ [0, b], b = {B:g} mm, as a **bare rim**: a plain shell of thickness
  h0 = {H0} mm, no teeth (what `--bare-rim` asks of the Rust model). Smooth wall
  z ∈ [b, L], h1 = {H1} mm. Steel, E = {E:.4g} MPa, ν = {NU}. Linear elastic, small
  displacements.
* Diaphragm at z = L: `round-section`: u_r = u_φ = 0 on the z = L section, u_z and the
  rotations free (the axial rigid mode is removed at one node, whose reaction is zero
  to round-off); or `plate`: an annular plate in the plane z = L from R down to the hub
  radius r_h = {opts.hub_radius:g} mm, thickness t_p = {opts.plate_thickness:g} mm
  (`--hub-radius`, `--plate-thickness`), joined to the wall along the z = L circle and
  clamped (all displacements) on r = r_h.
* Ball plane z = z_b: `held`, u_r = 0 on the whole circle; `free`, nothing.
* Load: F per wave, radially inward, uniform over |φ| < A about both major axes
  (φ = 0 and φ = π). `face`: a uniform pressure over z ∈ [0, b], |φ| < A;
  `front-edge`: a uniform line load along the open edge z = 0, |φ| < A. "F per wave" is
  the integral of the load intensity, F/(2A b) per radian and mm (face) or F/(2A) per
  radian (edge), so the resultant of one wave along its axis is F sin A/A
  ({sinc}). A model that took F as the resultant would differ by that factor.
* Readings: w(z), the radial displacement of the mid-surface r = R at φ = 0 (negative
  inward), at every node, i.e. every {MAIN_MESH.dz / 2:g} mm from z = 0 to L; the front-face
  stiffness F/|w(0)|.

The cases: the paper-1 cup (case 1: L = 58 mm, z_b = 15 mm, ±10°, face load, ball plane
held, round section) and variations of one or two variables at a time. Case
{num(COS2)} is the n = 2 cos load of the earlier FE model's coning check (pressure
F cos 2φ/b per radian and mm over the face, ball plane free), not comparable with the CLI.

{table_case_list}

## The finite-element model

* A quarter of the cup, 0 ≤ φ ≤ π/2, with symmetry conditions on the φ = 0 and φ = π/2
  planes (u_φ = 0). The load is symmetric about both, so the quarter carries half of the
  φ = 0 patch (F/2); the φ = π patch is the image.
* Main mesh: 20-node bricks ({MAIN_MESH.label}). Through the thickness: the wall
  has {MAIN_MESH.nh1} layers between R ± h1/2, the rim the same two plus one layer on each side out
  to R ± h0/2, so the rim/wall step at z = b is conforming. Axially elements of at most
  {MAIN_MESH.dz:g} mm between the break points 0, z_b, b, L; around {90 / MAIN_MESH.nphi:g}° (the patch
  edges 10°, 30°, 45° fall on element boundaries). Nodes on the exact circles.
* Every node carries a cylindrical `*TRANSFORM` (1 = radial, 2 = tangential, 3 =
  axial), so the boundary conditions and the radial loads are written in (r, φ, z).
* Loads as consistent nodal forces (4 × 4 Gauss points on the quadratic faces, exact
  for the uniform intensity): the face pressure on the outer (toothed) surface
  r = R + h0/2, the front-edge load spread uniformly over the rim's end face z = 0.
* Ball plane held: u_r = 0 at all nodes of the section z = z_b through the thickness
  (see the sensitivity below); round section: u_r = u_φ = 0 at all nodes of the section
  z = L.
* Plate diaphragm in 3D: the wall runs to the plate's underside z = L − t_p/2; the plate
  is the block z ∈ L ± t_p/2, r ∈ [r_h, R + h1/2] (mid-plane at z = L), 2 layers thick,
  radial elements of at most {MAIN_MESH.dz:g} mm; the face r = r_h is clamped.
* Statics on every run: ccx's nodal RF includes the concentrated load at that node, so
  the loads are taken off; then the reactions plus the loads must vanish in x, y and z
  (largest residual in this run: {max(r.residual for r in v['everything']):.1e} N), and no free
  degree of freedom may carry a reaction. The tables give the share of the quarter's
  x load (F sin A/(2A)) taken by the ball plane and by the diaphragm; the rest goes
  around the ring as hoop force through the φ = π/2 plane.

## How to run

    apt-get update && apt-get install -y calculix-ccx   # Debian package, binary ccx
    python3 validation/calculix/shell_response.py

Standard-library Python 3. ccx runs with OMP_NUM_THREADS=1 under `nice -n 10`. Meshes
and results go to a temporary directory that is removed afterwards;
`--workdir validation/calculix/out` keeps them (git-ignored). `--no-doc` leaves this page
alone, `--quick` runs the case table only, `--only REGEX` a subset,
`--strainwave PATH` names the binary (default `target/release/strainwave`). Exit status
0 when all checks pass, 1 when a statics check, a statement of this page or the 10 %
acceptance fails, 2 when ccx is missing. The last run took {v['t_total']:.0f} s of wall time
({v['t_fe']:.0f} s of it FE, {len(v['everything'])} ccx solves); a main-mesh solve takes
{times[0]:.0f}–{times[-1]:.0f} s.

## Results

{v['table_cases']}

w(z) along φ = 0 in micrometres (negative inward), at selected z (the script reads
every node):

{v['table_profiles']}

## Mesh convergence

On three cases (base, ball plane free, front-edge load) the element size is halved and
doubled in each direction separately (axial dz 4 / 2 / 1 mm; around 5° / 2.5° / 1.25°;
through the wall 1 / 2 / 4 layers). Each direction's Richardson value uses the observed
order (or 2 when the changes do not shrink monotonically); the "all three" row adds the
three corrections to the main mesh.

{v['table_conv']}

The main mesh's w(0) is within {100 * worst:.2f} % of the extrapolated value on all three
(the requirement was 1 %). As a cross-check of the additive extrapolation, halving both
in-plane directions at once on case 1 (dz 1 mm, 1.25°, {both.n_nodes} nodes,
{both.seconds:.0f} s) gives w(0) = {both.w0:.6f} mm, {pct(both.w0, base.w0, 3)} from the main
mesh.

## ccx's S8R shell elements: why they are not the main model

The same cases with 8-node shells S8R (ccx expands them into one layer of C3D20R
through the thickness, `OFFSET=0`, the thickness per segment):

{v['table_shell']}

* In ccx 2.20 a translation fixed on a shell node fixes only the mean of its expanded
  nodes: a cantilever strip clamped with DOFs 1–3 alone is a mechanism (tip deflection
  ~1e8 times the beam value) and needs DOFs 4–6 as well. Symmetry planes therefore need
  the rotations 4 and 6 fixed too, and those constraints change the result: the quarter
  S8R rows are {pct(sh_base[-1].w0, sh_base[1].w0, 1)} and {pct(sh_free[-1].w0, sh_free[1].w0, 1)} off the full-circle S8R of the
  same mesh, which needs no symmetry plane.
* On the whole circumference (no symmetry planes) S8R agrees with the bricks on the
  held case ({pct(sh_base[0].w0, base.w0, 1)}, {pct(sh_base[1].w0, base.w0, 1)}, {pct(sh_base[2].w0, base.w0, 1)} for 4, 2, 1 mm elements) and
  converges towards them, but not on the free case ({pct(sh_free[0].w0, free.w0, 1)},
  {pct(sh_free[1].w0, free.w0, 1)}, {pct(sh_free[2].w0, free.w0, 1)}): the finest S8R mesh, with in-plane sizes below the rim
  thickness, jumps to the other side. The brick model converges cleanly (above), so it
  is the reference here.

## Sensitivity: how the ball plane is held

The shell theory holds the mid-surface. The main model holds the whole section z = z_b
(all nodes through the thickness radially); holding only the mid-surface line r = R is
softer:

{v['table_line']}

The line support does not drift with refinement, so this is a modelling difference
(the local through-thickness compliance around a line support), not a discretisation
error. It is largest for the face load, which acts right at the support. The whole
section is the support that matches the shell's kinematics (w the same through the
thickness), so it is the main model's choice.{line_text}

## The two numbers from the earlier FE model

* **Coning, ball plane free, n = 2 cos load** (case {num(COS2)}): w(0)/w(z_b) =
  {coning:.4f} against the earlier ≈{KNOWN_CONING}: **{coning_verdict}** (within 1 %). With the
  ±10° patch instead of the cos load the ratio is {coning_patch:.4f} (case {num(BASE_FREE)}): the
  coning of a free cup is set by the n = 2 part of the load.
* **Front face ~{KNOWN_SOFTER}× softer than the semi-momentless model** (case 1: round section,
  L = 58, z_b = 15, ball plane held, 1 kN per wave over ±10° of the face). {softer_text}

## Comparison with `strainwave shell-response`

{cmp_text}

## Observations (FE)

* Ball plane: holding the ball plane stiffens the front face {k(BASE) / k(BASE_FREE):.0f}-fold
  (case 1: {k(BASE):.0f} N/mm, case {num(BASE_FREE)}: {k(BASE_FREE):.0f} N/mm). Held, the ball plane takes
  {100 * base.shares.get('ball plane', 0):.0f} % of the quarter's x load and the diaphragm
  {100 * base.shares.get('diaphragm', 0):+.1f} %; free, the diaphragm takes
  {100 * free.shares.get('diaphragm', 0):.0f} % and the rest goes around the ring.
* Load position: the front-edge load is {k(BASE) / k(BASE_EDGE):.1f}× softer than the face
  load with the ball plane held ({k(BASE_EDGE):.0f} against {k(BASE):.0f} N/mm).
* Arc: with the ball plane held the front-face stiffness is {k(BASE):.0f}, {a30.stiffness:.0f} and
  {a45.stiffness:.0f} N/mm at ±10°, ±30°, ±45°; free {k(BASE_FREE):.0f}, {f30.stiffness:.0f} and
  {f45.stiffness:.0f} N/mm. The free cup responds to the load's n = 2 content, which
  falls as the patch widens.
* Length: held {l40.stiffness:.0f} / {k(BASE):.0f} / {l80.stiffness:.0f} N/mm and free {fl40.stiffness:.0f} /
  {k(BASE_FREE):.0f} / {fl80.stiffness:.0f} N/mm at L = 40 / 58 / 80 mm.
* Ball-plane position (held, face load): w(0) = {1000 * zb10.w0:.2f} / {1000 * base.w0:.2f} /
  {1000 * zb20.w0:.2f} µm at z_b = 10 / 15 / 20 mm. With z_b = 10 mm the front face is close
  to a node of the deflection (the rim at z = b moves {1000 * zb10.w_at(B):.2f} µm), so its
  front-face stiffness ({zb10.stiffness:.0f} N/mm) says little and the profile is the
  measure there.
* Plate diaphragm against the round section: held {plate.stiffness:.0f} against {k(BASE):.0f} N/mm;
  free {pfree.stiffness:.0f} against {k(BASE_FREE):.0f} N/mm (the plate also restrains the
  rotation of the wall's end, which the round-section condition leaves free), and the
  free coning ratio w(0)/w(z_b) is {pfree.w0 / pfree.w_at(15.0):.3f} against
  {free.w0 / free.w_at(15.0):.3f}.

## ccx pitfalls met

* Translations fixed on an expanded-shell node constrain only the node's mean motion
  (see above); rotations must be fixed explicitly for clamps and symmetry planes.
* `RF` in `*NODE PRINT` is the reaction plus any `*CLOAD` on the same node (here the
  loaded nodes on the φ = 0 plane and on the ball plane): subtract the load before
  summing reactions. Summing per node set double-counts nodes that are in two sets.
* Reactions of nodes in a `*TRANSFORM` are delivered correctly by ccx 2.20
  (`GLOBAL=YES` prints them in x, y, z); the statics close to round-off.
"""


if __name__ == "__main__":
    sys.exit(main())
