"""`import strainwave` under 0.2 s (numpy, pandas and dask are imported when used)."""

import subprocess
import sys

CODE = "import time; t = time.perf_counter(); import strainwave; print(time.perf_counter() - t)"


def test_import_is_fast():
    # The best of three: the first may pay for a cold disk cache.
    times = []
    for _ in range(3):
        r = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, check=True)
        times.append(float(r.stdout))
    assert min(times) < 0.2, times


def test_import_takes_no_heavy_module():
    r = subprocess.run(
        [sys.executable, "-c", "import sys, strainwave; print(sorted(m for m in ('numpy', 'pandas', 'dask', 'tqdm') if m in sys.modules))"],
        capture_output=True, text=True, check=True,
    )
    assert r.stdout.strip() == "[]", r.stdout
