"""Drives: presets, TOML text, files, overrides, pickling."""

import pickle

import pytest

import strainwave as sw


def test_preset_and_overrides():
    d = sw.Drive.preset("paper-1")
    assert d.source == "preset paper-1"
    assert ("paper-1" in [n for n, _ in sw.Drive.presets()])
    e = d.with_(**{"gears.shift_circular": 4.306})
    assert e.overrides == ["gears.shift_circular=4.306"]
    assert e is not d and d.overrides == []
    # A dict works as well as keyword arguments, and several keys are validated once.
    f = d.with_({"gears.shift_circular": 4.306})
    assert f == e
    assert "shift_circular = 4.306" in e.to_toml()


def test_toml_round_trip(tmp_path):
    d = sw.Drive.preset("paper-1").with_(**{"gears.shift_circular": 4.306})
    text = d.to_toml()
    back = sw.Drive.from_toml(text)
    assert back.to_toml() == text
    p = tmp_path / "drive.toml"
    p.write_text(text)
    loaded = sw.Drive.load(p)
    assert loaded.source == str(p)
    assert loaded.to_toml() == text
    assert sw.Drive.load(str(p)).to_toml() == text


def test_pickle_is_the_toml_text():
    d = sw.Drive.preset("paper-1").with_(**{"gears.shift_circular": 4.306})
    back = pickle.loads(pickle.dumps(d))
    assert back.to_toml() == d.to_toml()
    assert back.source == d.source


def test_values_of_each_type(drive):
    assert drive.with_(**{"numerics.solver": "restoring-forces"}).to_toml() != drive.to_toml()
    # An integer key takes a Python int; a float key takes an int too, as in TOML text.
    drive.with_(**{"numerics.harmonics": 48})
    drive.with_(**{"load.output_torque_nm": 500})
    import numpy as np

    drive.with_(**{"gears.shift_circular": np.float64(4.3)})
    drive.with_(**{"numerics.harmonics": np.int64(48)})


def test_commented_toml_and_metadata():
    d = sw.Drive.preset("paper-1")
    assert d.commented_toml().startswith("#")
    assert abs(d.gear_ratio) > 1  # signed: u = -98 for paper-1 (the output turns against the generator)
    assert isinstance(d.defaults_used, list)
    assert all(len(c) == 2 for c in d.calibrations)
    assert "paper-1" in repr(d)
