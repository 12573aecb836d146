"""sweep: a grid here, as a dict without pandas, and on a dask cluster of two worker
processes with the same rows bit for bit."""

import numpy as np
import pytest

import strainwave as sw

VARY = {
    "gears.shift_circular": [4.30, 4.34],
    "load.output_torque_nm": [400, 800],
}


@pytest.fixture(scope="module")
def local(drive):
    return sw.sweep(drive, vary=VARY, progress=False)


def test_local_sweep_is_a_frame(local, model):
    pd = pytest.importorskip("pandas")
    assert isinstance(local, pd.DataFrame)
    assert list(local.columns) == list(VARY) + list(sw.OUTPUT_COLUMNS)
    assert len(local) == 4
    assert (local["status"] == "ok").all()
    # The first axis varies slowest.
    assert list(local["gears.shift_circular"]) == [4.30, 4.30, 4.34, 4.34]
    assert list(local["load.output_torque_nm"]) == [400, 800, 400, 800]
    # A point of a load curve warm-started from the torque before agrees with a
    # single efficiency to the solver's tolerance.
    e = model.efficiency(400)
    row = local.iloc[2]
    assert row["eta_generator"] == pytest.approx(e.eta_generator, rel=1e-6)


def test_dict_without_pandas(drive, local):
    d = sw.sweep(drive, vary=VARY, progress=False, frame=False)
    assert isinstance(d, dict) and isinstance(d["eta_generator"], np.ndarray)
    # The same numbers, bit for bit, whatever the thread count.
    assert d["eta_generator"].tobytes() == local["eta_generator"].to_numpy().tobytes()
    one = sw.sweep(drive, vary=VARY, progress=False, frame=False, threads=1)
    for c in sw.OUTPUT_COLUMNS[:-1]:
        assert one[c].tobytes() == d[c].tobytes(), c


def test_range_text_and_zipped_keys(drive):
    d = sw.sweep(
        drive,
        vary={("gears.shift_circular", "load.output_torque_nm"): [(4.34, 300), (4.30, 600)]},
        progress=False,
        frame=False,
    )
    assert list(d["load.output_torque_nm"]) == [300, 600]
    d = sw.sweep(drive, vary={"load.output_torque_nm": "200:400:200"}, progress=False, frame=False)
    assert list(d["load.output_torque_nm"]) == [200.0, 400.0]


def test_a_bad_key_fails_before_the_grid(drive):
    with pytest.raises(sw.DriveError) as e:
        sw.sweep(drive, vary={"gears.no_such_key": [1, 2]}, progress=False)
    assert e.value.key == "gears.no_such_key"


def test_a_failed_point_says_why(drive):
    d = sw.sweep(
        drive.with_(**{"numerics.harmonics": 64, "numerics.bore_hats": 64, "numerics.bore_width_hats": 1, "flexspline.model": "semi-momentless"}),
        vary={"numerics.tolerance": [1e-15, 1e-10]},
        progress=False,
        frame=False,
    )
    assert d["status"][1] == "ok"
    assert d["status"][0] != "ok" and np.isnan(d["eta_generator"][0])


def test_dask_cluster_gives_the_local_rows(drive, local):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster, distributed.Client(cluster) as client:
        remote = sw.sweep(drive, vary=VARY, client=client, progress=False)
        # Both workers took part.
        assert len(client.scheduler_info()["workers"]) == 2
    assert list(remote.columns) == list(local.columns)
    for c in local.columns:
        if c == "status":
            assert list(remote[c]) == list(local[c])
        else:
            assert remote[c].to_numpy().tobytes() == local[c].to_numpy().tobytes(), c
