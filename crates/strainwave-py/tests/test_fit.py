"""fit, as `strainwave fit`: recovers a loss key from the model's own points."""

import pytest

import strainwave as sw


@pytest.fixture(scope="module")
def points(drive):
    made = sw.Model(drive.with_(**{"mesh.friction_coefficient": 0.1}))
    lines = ["output_torque_nm,eta_generator,eta_mesh"]
    for t in (400.0, 800.0):
        e = made.efficiency(t)
        lines.append(f"{t!r},{e.eta_generator!r},{e.eta_mesh!r}")
    return "\n".join(lines) + "\n"


def test_fit_recovers_the_key(drive, points, tmp_path):
    # From 0.07: paper-1's own 0.02 is on the lower bound, and the fit would start
    # from the middle of the range instead.
    drive = drive.with_(**{"mesh.friction_coefficient": 0.07})
    p = tmp_path / "rig.csv"
    p.write_text(points)
    seen = []
    r = sw.fit(drive, p, free={"mesh.friction_coefficient": (0.02, 0.2)}, progress=lambda *a: seen.append(a))
    assert isinstance(r, sw.FitResult)
    assert r.fitted["mesh.friction_coefficient"] == pytest.approx(0.1, rel=1e-4)
    assert r.forces_reused and r.converged
    assert seen and len(seen[0]) == 3
    assert r.drive.overrides[-1].startswith("mesh.friction_coefficient=")
    assert r.to_dict()["cost"] == r.cost
    # Text and a DataFrame give the same fit.
    assert sw.fit(drive, points, free={"mesh.friction_coefficient": (0.02, 0.2)}).fitted == r.fitted
    pd = pytest.importorskip("pandas")
    import io

    df = pd.read_csv(io.StringIO(points))
    assert sw.fit(drive, df, free={"mesh.friction_coefficient": (0.02, 0.2)}).fitted == r.fitted


def test_fit_errors(drive, points):
    with pytest.raises(sw.DriveError) as e:
        sw.fit(drive, points, free={"gears.no_such_key": (0, 1)})
    assert e.value.key == "gears.no_such_key"
    with pytest.raises(sw.DriveError) as e:
        sw.fit(drive, "output_torque_nm,eta_generator\n800,abc\n", free={"mesh.friction_coefficient": (0.02, 0.2)})
    assert e.value.line == 2
