"""A fit of the mesh friction coefficient to a rig CSV (docs/fit.md), as `strainwave fit`.

    python examples/python/fit_rig.py [RIG.csv]

Only the loss formulas depend on mesh.friction_coefficient, so the fit solves the
force analysis once and takes seconds.
"""

import pathlib
import sys

import strainwave as sw

QUICK = {
    "numerics.harmonics": 32,
    "numerics.bore_hats": 32,
    "numerics.face_hats": 4,
    "numerics.generator_positions": 2,
    "numerics.branch_steps": 0,
    "gears.shift_circular": 4.34,
    # The start of the fit (paper-1's own 0.02 is on the lower bound below).
    "mesh.friction_coefficient": 0.07,
}


def main() -> None:
    rig = sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).with_name("rig.csv")
    drive = sw.Drive.preset("paper-1").with_(**QUICK)
    r = sw.fit(drive, rig, free={"mesh.friction_coefficient": (0.02, 0.2)})
    for k in r.keys:
        err = k["standard_error"]
        print(f"{k['key']} = {k['value']:.5f}" + (f" ± {err:.1e}" if err is not None else ""))
    for p in r.points:
        print(f"  line {p['line']}: {p['quantity']} at {p['output_torque_nm']} N·m: measured {p['measured']}, model {p['model']:.4f}")
    print(f"cost {r.cost:.3e}, {r.evaluations} evaluations, {r.termination}")
    print("the fitted drive:", r.drive.overrides)


if __name__ == "__main__":
    main()
