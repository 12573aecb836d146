"""`strainwave sweep --shard K/N` and `strainwave merge`: N shards merged are the whole
sweep's CSV, byte for byte; a missing shard is refused."""

import pytest

from conftest import REDUCED, run_cli, set_args

GRID = ["--vary", "gears.shift_circular=4.30,4.34", "--vary", "load.output_torque_nm=400,800", "--vary", "mesh.friction_coefficient=0.05,0.09"]


def test_shards_merged_are_the_whole_sweep(cli, tmp_path):
    base = ["sweep", "--preset", "paper-1", *set_args(REDUCED), *GRID]
    run_cli(cli, *base, "--out", str(tmp_path / "whole"))
    whole = (tmp_path / "whole" / "sweep.csv").read_bytes()
    n = 3
    shards = []
    for k in range(1, n + 1):
        run_cli(cli, *base, "--shard", f"{k}/{n}", "--out", str(tmp_path / f"s{k}"))
        shards.append(str(tmp_path / f"s{k}" / f"sweep.shard-{k}-of-{n}.csv"))
    run_cli(cli, "merge", *reversed(shards), "--out", str(tmp_path / "merged"))
    assert (tmp_path / "merged" / "sweep.csv").read_bytes() == whole
    r = run_cli(cli, "merge", *shards[:2], "--out", str(tmp_path / "part"), check=False)
    assert r.returncode == 1 and "missing" in r.stderr
    r = run_cli(cli, "merge", shards[0], shards[0], "--out", str(tmp_path / "twice"), check=False)
    assert r.returncode == 1 and "more than one shard" in r.stderr


def test_a_bad_shard_is_refused(cli, tmp_path):
    r = run_cli(cli, "sweep", "--preset", "paper-1", *GRID, "--shard", "4/3", "--out", str(tmp_path), check=False)
    assert r.returncode == 2 and "K/N" in r.stderr
