"""A sweep on a local dask cluster of two worker processes; the rows are the local
sweep's, bit for bit.

    python examples/python/dask_sweep.py
"""

import strainwave as sw

QUICK = {
    "numerics.harmonics": 32,
    "numerics.bore_hats": 32,
    "numerics.face_hats": 4,
    "numerics.generator_positions": 2,
    "numerics.branch_steps": 0,
}


def main() -> None:
    from dask.distributed import Client, LocalCluster

    drive = sw.Drive.preset("paper-1").with_(**QUICK)
    vary = {"gears.shift_circular": [4.30, 4.34], "load.output_torque_nm": [400, 800]}
    with LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as cluster, Client(cluster) as client:
        remote = sw.sweep(drive, vary=vary, client=client)
    local = sw.sweep(drive, vary=vary)
    print(remote[["gears.shift_circular", "load.output_torque_nm", "eta_generator", "eta_mesh", "status"]])
    same = all(
        (remote[c].to_numpy().tobytes() == local[c].to_numpy().tobytes()) for c in sw.OUTPUT_COLUMNS[:-1]
    )
    print("the same rows as the local sweep, bit for bit:", same)


if __name__ == "__main__":
    main()
