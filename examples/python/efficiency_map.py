"""η_H over the circular-spline shift X_b × the output torque, from one sweep, saved as
a PNG with matplotlib.

    python examples/python/efficiency_map.py [--quick] [--out efficiency-map.png]

The drive is paper-1; --quick takes reduced numerics (a smoke run of about a minute on
two cores, whose numbers show the plumbing, not the model).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import strainwave as sw

QUICK = {
    "numerics.harmonics": 32,
    "numerics.bore_hats": 32,
    "numerics.face_hats": 4,
    "numerics.generator_positions": 2,
    "numerics.branch_steps": 0,
}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="reduced numerics")
    p.add_argument("--out", default="efficiency-map.png")
    a = p.parse_args()
    drive = sw.Drive.preset("paper-1")
    if a.quick:
        drive = drive.with_(**QUICK)
    shifts = [4.30, 4.32, 4.34] if a.quick else list(np.round(np.arange(4.28, 4.345, 0.01), 4))
    torques = [200, 800] if a.quick else [100, 200, 400, 600, 800, 1000, 1200]
    df = sw.sweep(drive, vary={"gears.shift_circular": shifts, "load.output_torque_nm": torques})
    eta = df.pivot(index="gears.shift_circular", columns="load.output_torque_nm", values="eta_generator")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    mesh = ax.pcolormesh(eta.columns, eta.index, eta.to_numpy(), shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="η_H")
    ax.set_xlabel("output torque M_c, N·m")
    ax.set_ylabel("circular-spline shift X_b")
    ax.set_title(f"paper-1: generator efficiency η_H{' (quick numerics)' if a.quick else ''}")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out} ({len(df)} points, {int((df['status'] != 'ok').sum())} failed)")


if __name__ == "__main__":
    main()
