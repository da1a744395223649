"""Ratios for `beatlab frf` against numpy (see bench/README.md).

End to end: best wall-clock of each command from process start to the CSV
written. The script checks that beatlab's and numpy's H agree to 1e-9
(relative to max|H|) before timing.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from timing import wall  # noqa: E402


def agree(b_csv, p_csv, outputs):
    b = np.loadtxt(b_csv, delimiter=",", skiprows=1)
    p = np.loadtxt(p_csv, delimiter=",", skiprows=1)
    worst = 0.0
    for j in range(outputs):
        hb = b[:, 1 + 4 * j] + 1j * b[:, 2 + 4 * j]
        hp = p[:, 1 + 4 * j] + 1j * p[:, 2 + 4 * j]
        worst = max(worst, float(np.abs(hb - hp).max() / np.abs(hp).max()))
    assert worst < 1e-9, f"beatlab and numpy differ by {worst:e}"
    return worst


def main():
    subprocess.run(["cargo", "build", "-q", "--release"], cwd=ROOT, check=True)
    exe = os.path.join(ROOT, "target", "release", "beatlab")
    py = [sys.executable, os.path.join(HERE, "frf_numpy.py")]
    rows = []
    with tempfile.TemporaryDirectory() as d:
        chain = os.path.join(d, "chain200.toml")
        subprocess.run([*py, "chain", "--toml", chain], check=True)
        cases = [
            ("paper, Rayleigh 2 %, 2 outputs, 10⁵ frequencies", "paper", 2,
             [exe, "frf", os.path.join(ROOT, "models", "paper-damped.toml"), "--input", "x1",
              "--output", "x1", "x2", "--freq", "0:20:100000"], "numpy batched solve"),
            ("200-DOF chain, Rayleigh, 1 output, 10⁴ frequencies", "chain", 1,
             [exe, "frf", chain, "--input", "q1", "--output", "q200", "--freq", "0.01:30:10000"],
             "numpy solve per frequency"),
        ]
        for name, case, outs, cmd, what in cases:
            out = os.path.join(d, case)
            cmd = [*cmd, "--out", out]
            p_csv = os.path.join(d, f"{case}.csv")
            subprocess.run(cmd, check=True, capture_output=True)
            subprocess.run([*py, case, "--csv", p_csv], check=True)
            diff = agree(os.path.join(out, "frf.csv"), p_csv, outs)
            t_b = wall(cmd, n=5, out=out)
            t_p = wall([*py, case, "--csv", p_csv], n=2 if case == "chain" else 3, out=p_csv)
            rows.append((name, t_b, t_p, what, diff))
    print("| end to end (start → CSV written) | beatlab | numpy | ratio | agreement |")
    print("|---|---|---|---|---|")
    for name, t_b, t_p, what, diff in rows:
        print(f"| {name} | {t_b * 1e3:.1f} ms | {t_p * 1e3:.0f} ms ({what}) | **{t_p / t_b:.0f}×** | {diff:.1e} |")


if __name__ == "__main__":
    main()
