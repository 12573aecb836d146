"""Shared fixtures: a drive at reduced numerics (the tests check plumbing and equality
with the command line, not the model's resolution), and the command line's binary."""

import os
import pathlib
import subprocess

import pytest

import strainwave as sw

ROOT = pathlib.Path(__file__).resolve().parents[3]

#: paper-1 at reduced resolution with X_b = 4.34 (almost no interference: fast solves),
#: as the library's own fit tests take it.
REDUCED = {
    "numerics.harmonics": 32,
    "numerics.bore_hats": 32,
    "numerics.face_hats": 4,
    "numerics.generator_positions": 2,
    "numerics.branch_steps": 0,
    "gears.shift_circular": 4.34,
}


def set_args(values):
    """The command line's `--set` arguments of `values`."""
    out = []
    for k, v in values.items():
        out += ["--set", f"{k}={v!r}"]
    return out


@pytest.fixture(scope="session")
def drive():
    return sw.Drive.preset("paper-1").with_(**REDUCED)


@pytest.fixture(scope="session")
def model(drive):
    return sw.Model(drive)


@pytest.fixture(scope="session")
def cli():
    """The `strainwave` binary: $STRAINWAVE_CLI (CI sets it; then it must exist), else
    the workspace's debug or release build; the test is skipped without one."""
    given = os.environ.get("STRAINWAVE_CLI")
    if given:
        assert pathlib.Path(given).is_file(), f"STRAINWAVE_CLI={given} does not exist"
        return given
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "strainwave"
        if p.is_file():
            return str(p)
    pytest.skip("no strainwave binary: `cargo build -p strainwave-cli` or set STRAINWAVE_CLI")


def run_cli(cli, *args, check=True):
    r = subprocess.run([cli, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"strainwave {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r
