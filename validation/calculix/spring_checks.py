#!/usr/bin/env python3
"""Small CalculiX decks that show how ccx 2.20 treats spring elements, and check the
construction `assembled.py` uses for the balls instead.

Why
    The first version of `assembled.py` modelled each ball as a nonlinear SPRING2
    (table P = K delta^1.5) between a ground node displaced by the cam and a node tied
    to the outer ring, both in a rectangular *TRANSFORM with x along the ball. Its
    ball forces disagreed with themselves (law at the FE approach vs ccx's reaction)
    and the ring's statics did not close. These decks isolate the causes:

    1. a linear SPRING2 (k = 1000 N/mm) between a node with a prescribed displacement
       0.01 mm and a free node that a second spring (k = 1000 N/mm) holds to ground:
       the free node should move 0.005 mm;
    2. a linear SPRING2 "1, 1" between two nodes in a rectangular *TRANSFORM whose x
       axis is at 30 deg, the first moved 0.01 mm along that axis, the second fixed:
       the force should be 10 N along the axis;
    3. the nonlinear SPRING2 table of the first version (K = 1.115e10 N/m^1.5) at an
       elongation of 0.01 mm, the second node fixed: P should be K 0.01^1.5 = 352.6 N;
    4. the replacement: a one-node SPRING1 on an auxiliary node (no *TRANSFORM) whose
       x displacement an *EQUATION ties to the local x (the ball direction, 30 deg) of
       a node in a rectangular *TRANSFORM; the cam's displacement g enters as the
       force k g on the auxiliary node (a spring of stiffness k to a ground moved by
       g, written exactly); a second spring (k2 = 3000 N/mm, SPRING1 on another
       auxiliary node tied the same way) holds the node (its local y, z fixed): the
       node should move
       g k/(k + k2) along the axis and nothing across it, and the force k (g - u)
       should balance k2 u.

Usage
    python3 validation/calculix/spring_checks.py [--workdir DIR]
    Exit status 0 when the replacement (4) behaves as expected, 1 otherwise; the
    findings on 1-3 are printed (they are ccx's behaviour, not a pass/fail of ours).
    Needs Python 3 and ccx.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

K = 1.115e10 * 1e-3 ** 1.5  # N/mm^1.5
FLOAT = r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?"


def run(workdir: Path, job: str, text: str) -> dict:
    (workdir / f"{job}.inp").write_text(text)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    subprocess.run(["nice", "-n", "10", "ccx", "-i", job], cwd=workdir, env=env,
                   capture_output=True, text=True, check=True)
    out: dict = {}
    cur = None
    for line in (workdir / f"{job}.dat").read_text().splitlines():
        mo = re.match(r"\s*(displacements|forces) .* for set (\S+)", line)
        if mo:
            cur = mo.group(1)
            out[cur] = {}
            continue
        v = re.findall(FLOAT, line)
        if cur and len(v) >= 4:
            out[cur][int(v[0])] = tuple(float(x) for x in v[1:4])
    sta = (workdir / f"{job}.sta").read_text().split("\n")
    out["iterations"] = sum(int(r.split()[3]) for r in sta if len(r.split()) == 7
                            and r.split()[0].isdigit())
    return out


def nodes(th: float, n: int) -> str:
    c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
    return "*NODE, NSET=NALL\n" + "\n".join(f"{i}, {74.5 * c:.12g}, {74.5 * s:.12g}, 0"
                                            for i in range(1, n + 1))


def rect(th: float, nset: str) -> str:
    c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
    return f"*TRANSFORM, NSET={nset}, TYPE=R\n{c:.12g}, {s:.12g}, 0., {-s:.12g}, {c:.12g}, 0."


PRINT = "*NODE PRINT, NSET=NALL, GLOBAL=YES\nU\nRF\n*END STEP\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workdir")
    opts = ap.parse_args()
    workdir = Path(opts.workdir or tempfile.mkdtemp(prefix="strainwave-springs-"))
    workdir.mkdir(parents=True, exist_ok=True)
    ok = True

    # 1. prescribed displacement through a linear SPRING2
    r = run(workdir, "spring1", f"""{nodes(0, 3)}
*ELEMENT, TYPE=SPRING2, ELSET=SA
1, 1, 2
*ELEMENT, TYPE=SPRING2, ELSET=SB
2, 2, 3
*SPRING, ELSET=SA
1, 1
1000.
*SPRING, ELSET=SB
1, 1
1000.
*BOUNDARY
1, 2, 3
2, 2, 3
3, 1, 3
*STEP
*STATIC
*BOUNDARY
1, 1, 1, 0.01
{PRINT}""")
    u2, f2 = r["displacements"][2][0], r["forces"][2][0]
    print(f"1. linear SPRING2, prescribed 0.01 mm on node 1: free node 2 moves {u2:.6g} mm "
          f"(expected 0.005); the 'reaction' printed at its free DOF is {f2:.6g} N "
          f"(expected 0): the prescribed displacement is not carried into the free "
          f"DOFs through the spring.")

    # 2. SPRING2 in a rectangular transform at 30 deg
    r = run(workdir, "spring2", f"""{nodes(30, 2)}
*ELEMENT, TYPE=SPRING2, ELSET=SA
1, 1, 2
*NSET, NSET=N
1, 2
{rect(30, 'N')}
*SPRING, ELSET=SA
1, 1
1000.
*BOUNDARY
1, 2, 3
2, 1, 3
*STEP
*STATIC
*BOUNDARY
1, 1, 1, 0.01
{PRINT}""")
    f1 = r["forces"][1]
    print(f"2. linear SPRING2 '1, 1' in a rectangular *TRANSFORM at 30°, node 1 moved "
          f"0.01 mm along it: force on node 1 (global) = ({f1[0]:.4g}, {f1[1]:.4g}) N, "
          f"expected ({10 * math.cos(math.radians(30)):.4g}, "
          f"{10 * math.sin(math.radians(30)):.4g}): the spring acts along global x "
          f"(k u_x), the *TRANSFORM is ignored; at 90° it would carry nothing.")

    # 3. the nonlinear table
    tab = [(0.0, -1.0), (0.0, 0.0)]
    d = 1e-6
    while d < 2.0:
        tab.append((K * d ** 1.5, d))
        d *= 1.05
    rows = "\n".join(f"{f:.10e}, {x:.10e}" for f, x in tab)
    r = run(workdir, "spring3", f"""{nodes(0, 2)}
*ELEMENT, TYPE=SPRING2, ELSET=SA
1, 1, 2
*SPRING, ELSET=SA, NONLINEAR
1, 1
{rows}
*BOUNDARY
1, 2, 3
2, 1, 3
*STEP, INC=100
*STATIC
0.25, 1., 1e-5, 0.5
*BOUNDARY
1, 1, 1, 0.01
{PRINT}""")
    p3 = r["forces"][1][0]
    print(f"3. nonlinear SPRING2 (the P = K δ^1.5 table), elongation 0.01 mm, no "
          f"transform, second node fixed: P = {p3:.5g} N after {r['iterations']} "
          f"iteration(s), the law gives {K * 0.01 ** 1.5:.5g} N "
          f"({100 * (p3 / (K * 0.01 ** 1.5) - 1):+.1f} %).")

    # 4. the replacement
    th, k, k2, g = 30.0, 1000.0, 3000.0, 0.01
    r = run(workdir, "spring4", f"""{nodes(th, 3)}
*NSET, NSET=N
1
{rect(th, 'N')}
*ELEMENT, TYPE=SPRING1, ELSET=SA
1, 2
*ELEMENT, TYPE=SPRING1, ELSET=SB
2, 3
*SPRING, ELSET=SA
1
{k}
*SPRING, ELSET=SB
1
{k2}
*EQUATION
2
2, 1, 1., 1, 1, -1.
2
3, 1, 1., 1, 1, -1.
*BOUNDARY
1, 2, 3
2, 2, 3
3, 2, 3
*STEP
*STATIC
*CLOAD
2, 1, {k * g}
{PRINT}""")
    u = r["displacements"][1]
    c, s = math.cos(math.radians(th)), math.sin(math.radians(th))
    ua, ut = u[0] * c + u[1] * s, -u[0] * s + u[1] * c
    exp = g * k / (k + k2)
    ball, hold = k * (g - ua), k2 * ua
    good = abs(ua / exp - 1) < 1e-6 and abs(ut) < 1e-9 and abs(ball - hold) < 1e-6 * ball
    ok &= good
    print(f"4. replacement (SPRING1 on an *EQUATION-tied auxiliary node, cam as a force "
          f"k g), ball at 30°: u along = {ua:.7g} mm (expected {exp:.7g}), across = "
          f"{ut:.2g} mm; ball force k (g - u) = {ball:.6g} N, holding spring k2 u = "
          f"{hold:.6g} N: {'as expected' if good else 'NOT as expected'}.")
    print(f"(decks and ccx output in {workdir})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
