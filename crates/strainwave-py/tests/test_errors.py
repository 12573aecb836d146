"""Bad input is a Python exception that names the key; a solve that cannot converge is
a SolveError; nothing crashes the interpreter (the bad inputs run again in a
subprocess, whose exit status tells a crash)."""

import subprocess
import sys
import textwrap

import pytest

import strainwave as sw


def test_a_wrong_key_names_it(drive):
    with pytest.raises(sw.DriveError) as e:
        drive.with_(**{"gears.no_such_key": 1.0})
    assert e.value.key == "gears.no_such_key"
    assert "gears.no_such_key" in str(e.value)
    assert isinstance(e.value, sw.StrainwaveError)


def test_a_string_for_a_number_names_the_key(drive):
    with pytest.raises(sw.DriveError) as e:
        drive.with_(**{"gears.shift_circular": "abc"})
    assert e.value.key == "gears.shift_circular"


def test_a_value_of_no_drive_type_names_the_key(drive):
    with pytest.raises(sw.DriveError) as e:
        drive.with_(**{"gears.shift_circular": [1, 2]})
    assert e.value.key == "gears.shift_circular"


def test_a_negative_torque_names_the_key(drive, model):
    with pytest.raises(sw.DriveError) as e:
        drive.with_(**{"load.output_torque_nm": -5.0})
    assert e.value.key == "load.output_torque_nm"
    with pytest.raises(sw.DriveError) as e:
        model.efficiency(-800)
    assert e.value.key == "load.output_torque_nm"
    with pytest.raises(sw.DriveError) as e:
        model.analyze(float("nan"))
    assert e.value.key == "load.output_torque_nm"


def test_an_error_in_a_file_gives_its_line(tmp_path):
    text = sw.Drive.preset("paper-1").to_toml()
    lines = text.splitlines()
    i = next(n for n, l in enumerate(lines) if l.startswith("teeth_flexspline"))
    lines[i] = "teeth_flexspline = -3"
    p = tmp_path / "bad.toml"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(sw.DriveError) as e:
        sw.Drive.load(p)
    assert e.value.key == "gears.teeth_flexspline"
    assert e.value.line == i + 1
    # An unknown key in the text: a parse error on its line.
    lines[i] = "teeth_flexspline_typo = 196"
    with pytest.raises(sw.DriveError) as e:
        sw.Drive.from_toml("\n".join(lines) + "\n")
    assert e.value.line == i + 1
    assert e.value.kind == "Parse"


def test_unknown_preset_and_missing_file(tmp_path):
    with pytest.raises(sw.DriveError) as e:
        sw.Drive.preset("paper-9")
    assert e.value.kind == "UnknownPreset"
    with pytest.raises(sw.DriveError) as e:
        sw.Drive.load(tmp_path / "none.toml")
    assert e.value.kind == "Io"


def test_a_solve_that_cannot_converge(drive):
    # A contact tolerance of 1e-15 holds for the unloaded drive but not for the loaded
    # one (the library's tests/loaded.rs: a_drive_that_cannot_converge_is_an_answer).
    stuck = sw.Model(
        sw.Drive.preset("paper-1").with_(
            **{
                "numerics.harmonics": 64,
                "numerics.bore_hats": 64,
                "gears.shift_circular": 4.34,
                "numerics.tolerance": 1e-15,
                "numerics.bore_width_hats": 1,
                "flexspline.model": "semi-momentless",
            }
        )
    )
    with pytest.raises(sw.SolveError) as e:
        stuck.analyze(800, angle_deg=2.0)
    assert e.value.angle_deg == pytest.approx(2.0)
    assert e.value.kind == "SolveFailed"


SCRIPT = textwrap.dedent(
    """
    import strainwave as sw
    d = sw.Drive.preset("paper-1")
    caught = 0
    for bad in ({"gears.no_such_key": 1.0}, {"gears.shift_circular": "abc"},
                {"load.output_torque_nm": -1.0}, {"gears.teeth_flexspline": 2**70},
                {"numerics.harmonics": 1.5}, {"cam.fourier": "x"}):
        try:
            d.with_(**bad)
        except sw.DriveError as e:
            assert e.key is not None, (bad, e)
            caught += 1
    for text in ("not toml [", "[gears]\\nmodule_mm = 'x'\\n", ""):
        try:
            sw.Drive.from_toml(text)
        except sw.DriveError:
            caught += 1
    print("caught", caught)
    """
)


def test_bad_input_does_not_crash_the_interpreter():
    r = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    # The empty text may be a valid drive of defaults; every other one is refused.
    assert r.stdout.split()[-1] in ("8", "9"), r.stdout
