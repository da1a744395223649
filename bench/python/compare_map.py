"""Ratios for `beatlab map` against numpy and a scipy loop (see bench/README.md).

1. The 2000 x 2000 beat-period map of the paper's system, end to end (process
   start to map.npy written): `beatlab map --files npy` (the n = 2 closed form,
   coalescence search and summary.json included) against map_numpy.py (the
   same closed form, vectorised, then numpy.save). Best of 5 wall-clock runs
   each; the two arrays are compared cell by cell.
2. The general path on models/three-mass.toml (n = 3): `beatlab map` on
   2000 x 2000 cells end to end, against map_scipy_loop.py, a Python loop
   calling scipy.linalg.eigh per cell, timed on 200 x 200 cells (loop only,
   imports excluded) and compared per cell. Both are also run on the same
   200 x 200 grid and compared cell by cell.

usage: python3 bench/python/compare_map.py
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EXE = os.path.join(ROOT, "target", "release", "beatlab")
sys.path.insert(0, HERE)
from timing import wall  # noqa: E402


def rel_diff(a, b):
    finite = np.isfinite(a) & np.isfinite(b)
    assert (np.isinf(a) == np.isinf(b)).all(), "degenerate cells differ"
    return float(np.max(np.abs(a[finite] - b[finite]) / np.abs(b[finite])))


def main():
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "beatlab-cli"], cwd=ROOT, check=True)
    with tempfile.TemporaryDirectory() as d:
        n = 2000
        rs = [EXE, "map", "--x", f"c1=100:8000:{n}", "--y", f"c2=100:8000:{n}",
              "--files", "npy", "--quiet", "--out", os.path.join(d, "rs")]
        py = [sys.executable, os.path.join(HERE, "map_numpy.py"), str(n), str(n), os.path.join(d, "np.npy")]
        t_rs, t_np = wall(rs, out=os.path.join(d, "rs")), wall(py, out=os.path.join(d, "np.npy"))
        diff = rel_diff(np.load(os.path.join(d, "rs", "map.npy")), np.load(os.path.join(d, "np.npy")))
        print("| 2000 × 2000 T_b map, paper's system (start → map.npy) | beatlab | numpy | ratio | max relative difference |")
        print("|---|---|---|---|---|")
        print(f"| closed form n = 2 | {t_rs * 1e3:.0f} ms | {t_np * 1e3:.0f} ms | {t_np / t_rs:.1f}× | {diff:.1e} |")
        print()

        model = os.path.join(ROOT, "models", "three-mass.toml")
        big = [EXE, "map", model, "--x", f"k1=100:5000:{n}", "--y", f"k2=100:5000:{n}",
               "--files", "npy", "--quiet", "--out", os.path.join(d, "g")]
        t_big = wall(big, n=3, out=os.path.join(d, "g"))
        m = 200
        small = [EXE, "map", model, "--x", f"k1=100:5000:{m}", "--y", f"k2=100:5000:{m}",
                 "--files", "npy", "--quiet", "--out", os.path.join(d, "gs")]
        subprocess.run(small, check=True, capture_output=True)
        out = subprocess.run([sys.executable, os.path.join(HERE, "map_scipy_loop.py"), str(m), str(m),
                              os.path.join(d, "loop.npy")], check=True, capture_output=True, text=True)
        per_py = float(out.stdout.split()[-1])
        per_rs = t_big / (n * n)
        diff = rel_diff(np.load(os.path.join(d, "gs", "map.npy")), np.load(os.path.join(d, "loop.npy")))
        print("| general path, 3-DOF model (per cell) | beatlab (2000², end to end) | Python loop + scipy.linalg.eigh (200², loop only) | ratio | max relative difference (200²) |")
        print("|---|---|---|---|---|")
        print(f"| models/three-mass.toml | {per_rs * 1e9:.0f} ns ({t_big:.2f} s total) | {per_py * 1e6:.1f} µs | {per_py / per_rs:.0f}× | {diff:.1e} |")


if __name__ == "__main__":
    main()
