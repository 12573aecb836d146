"""Every number is the command line's: `efficiency --json` and `analyze --json` of the
same drive, to 1e-12 relative."""

import json
import math

import pytest

from conftest import REDUCED, run_cli, set_args


def close(py, cli, path="$"):
    """Asserts that every number of `py` is `cli`'s to 1e-12 relative (and every other
    value equal); keys of `cli` that `py` lacks (`drive`, `plots`) are not compared."""
    if isinstance(py, dict):
        for k, v in py.items():
            assert k in cli, f"{path}.{k} not in the CLI's JSON"
            close(v, cli[k], f"{path}.{k}")
    elif isinstance(py, list):
        assert len(py) == len(cli), path
        for i, (a, b) in enumerate(zip(py, cli)):
            close(a, b, f"{path}[{i}]")
    elif isinstance(py, float) or isinstance(cli, float):
        a, b = float(py), float(cli)
        assert abs(a - b) <= 1e-12 * max(abs(a), abs(b)) or (math.isnan(a) and math.isnan(b)), f"{path}: {a!r} vs {b!r}"
    else:
        assert py == cli, f"{path}: {py!r} vs {cli!r}"


def test_efficiency_is_the_clis(cli, model):
    r = run_cli(cli, "efficiency", "--preset", "paper-1", *set_args(REDUCED), "--torque", "800", "--json")
    close(model.efficiency(800).to_dict(), json.loads(r.stdout))


@pytest.mark.parametrize("angle", [0.0, 1.5])
def test_analyze_is_the_clis(cli, model, angle):
    r = run_cli(
        cli, "analyze", "--preset", "paper-1", *set_args(REDUCED),
        "--torque", "800", "--angle-deg", repr(angle), "--json",
    )
    close(model.analyze(800, angle_deg=angle).to_dict(), json.loads(r.stdout))
