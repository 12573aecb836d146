"""The overhead of a call from Python: the same Model call timed from Python and in Rust
alone (`strainwave._native._time_rust`), interleaved, the median of each.

    python examples/python/overhead.py [--repeat 7]
"""

import argparse
import statistics
import time

import strainwave as sw
from strainwave import _native

QUICK = {
    "numerics.harmonics": 32,
    "numerics.bore_hats": 32,
    "numerics.face_hats": 4,
    "numerics.generator_positions": 2,
    "numerics.branch_steps": 0,
    "gears.shift_circular": 4.34,
}


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=7)
    a = p.parse_args()
    m = sw.Model(sw.Drive.preset("paper-1").with_(**QUICK))
    print("| call | Rust alone, median | from Python, median | overhead |")
    print("|---|---|---|---|")
    for name, angle in (("m.efficiency(800)", None), ("m.analyze(800, angle_deg=0)", 0.0)):
        rust, py = [], []
        for _ in range(a.repeat):
            rust += _native._time_rust(m._native, 800.0, 1, angle)
            t = time.perf_counter()
            if angle is None:
                m.efficiency(800, progress=False)
            else:
                a_ = m.analyze(800, angle_deg=angle)
                a_.ball_load_n, a_.q_n_per_mm  # the arrays a user takes
            py.append(time.perf_counter() - t)
        r, q = statistics.median(rust), statistics.median(py)
        print(f"| `{name}` | {r * 1e3:.1f} ms | {q * 1e3:.1f} ms | {100 * (q / r - 1):+.1f} % |")
    t = time.perf_counter()
    sw.Drive.preset("paper-1").with_(**QUICK)
    print(f"\n`Drive.preset(...).with_(...)`: {1e6 * (time.perf_counter() - t):.0f} µs")


if __name__ == "__main__":
    main()
