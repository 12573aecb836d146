"""Model: efficiency and analyze, their attributes, arrays and dicts."""

import math
import sys
import threading

import numpy as np

import strainwave as sw


def test_efficiency_attributes(model):
    e = model.efficiency(800)
    assert isinstance(e, sw.Efficiency)
    assert 0 < e.eta_generator < 1 and 0 < e.eta_mesh < 1
    assert e.eta_total == e.eta_generator * e.eta_mesh
    d = e.to_dict()
    assert d["eta_generator"] == e.eta_generator
    assert len(e.positions) == 2
    d["eta_generator"] = 0.0
    assert e.to_dict()["eta_generator"] == e.eta_generator, "to_dict is a copy"
    assert "eta_generator" in repr(e)


def test_progress_callback(model, monkeypatch):
    raised = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: raised.append(u.exc_type))
    calls = []
    model.efficiency(800, progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1][0] == calls[-1][1] == 4  # two states per position
    # False shows nothing; a callback that raises is reported, not raised.
    model.efficiency(800, progress=False)
    model.efficiency(800, progress=lambda d, t: 1 / 0)
    assert raised and raised[0] is ZeroDivisionError


def test_analyze_arrays(model):
    a = model.analyze(800, angle_deg=0)
    assert isinstance(a, sw.Analysis)
    n_balls = len(a.to_dict()["balls"])
    assert a.ball_load_n.shape == a.ball_angle_deg.shape == (n_balls,)
    assert (a.ball_load_n >= 0).all() and a.ball_load_n.max() > 0
    q = a.q_n_per_mm
    assert q.shape == (len(a.tooth_index), len(a.z_mm))
    assert np.allclose(q.sum(axis=1) > 0, a.tooth_force_n > 0)
    # The torque balance.
    assert abs(a.tooth_torque_nm - 800) < 1.0
    phi, z, w = a.w_map(phi_deg=np.arange(0, 360, 30.0))
    assert w.shape == (12, len(z))
    # w(φ, z) is the wave: outward on the major axis, inward on the minor.
    assert w[0, 0] > 0 > w[3, 0]
    assert a.deflection_um(0.0, float(z[0])) == w[0, 0]


def test_solves_release_the_gil(model):
    # While a solve runs in a thread, the interpreter goes on in this one.
    ticks = []
    t = threading.Thread(target=model.efficiency, args=(800,), kwargs={"progress": False})
    t.start()
    while t.is_alive():
        ticks.append(1)
        t.join(0.001)
    assert len(ticks) > 5


def test_model_from_any_drive(drive):
    m = sw.Model(drive.with_(**{"load.output_torque_nm": 400}))
    assert math.isfinite(m.efficiency(400).eta_generator)
    assert m.drive.overrides[-1] == "load.output_torque_nm=400"
