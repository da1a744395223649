"""Ratio for `beatlab sweep` against numpy (see bench/README.md).

10⁵ points (or N) of the paper's system, c3 = 100 … 20000 N/m, end to end
(process start to the CSV written): `beatlab sweep paper --param
c3=100:20000:N --out rs.csv --quiet` (the map engine's n = 2 closed form
per point, veering detection, the atomic and fsynced CSV) against
sweep_numpy.py (batched numpy.linalg.eigh, then numpy.savetxt of the same
seven columns). Best of 5 wall-clock runs each; the two files are compared
column by column (the largest relative difference of each, the degenerate
flags exactly). Also prints the peak RSS of each side (/usr/bin/time -f %M).

usage: python3 bench/python/compare_sweep.py [N]
"""
import csv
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


def read(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        rows = [[1.0 if x == "true" else 0.0 if x == "false" else float(x) for x in row] for row in r]
    return head, np.array(rows)


def peak_rss_kb(cmd):
    """Peak resident set of one run of `cmd`, kB, or None without GNU time."""
    if not os.path.exists("/usr/bin/time"):
        return None
    out = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, check=True, capture_output=True, text=True)
    return int(out.stderr.strip().splitlines()[-1])


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "beatlab-cli"], cwd=ROOT, check=True)
    with tempfile.TemporaryDirectory() as d:
        rs_csv, np_csv = os.path.join(d, "rs.csv"), os.path.join(d, "np.csv")
        rs = [EXE, "sweep", "paper", "--param", f"c3=100:20000:{n}", "--out", rs_csv, "--quiet"]
        py = [sys.executable, os.path.join(HERE, "sweep_numpy.py"), str(n), np_csv]
        t_rs, t_np = wall(rs, out=rs_csv), wall(py, out=np_csv)
        (h_rs, a), (h_np, b) = read(rs_csv), read(np_csv)
        assert h_rs == h_np, (h_rs, h_np)
        assert a.shape == b.shape == (n, 7), (a.shape, b.shape)
        assert (a[:, 6] == b[:, 6]).all(), "degenerate flags differ"
        finite = np.isfinite(a) & np.isfinite(b)
        assert (np.isinf(a) == np.isinf(b)).all(), "infinite T_b differ"
        diffs = [float(np.max(np.abs(a[finite[:, j], j] - b[finite[:, j], j]) / np.abs(b[finite[:, j], j])))
                 for j in range(6)]
        worst = max(diffs)
        assert worst < 1e-10, f"the two sweeps disagree: {dict(zip(h_rs, diffs))}"
        m_rs, m_np = peak_rss_kb(rs), peak_rss_kb(py)
        print(f"| {n} points, paper's system, c3 swept (start → CSV) | beatlab | numpy eigh + savetxt | ratio | max relative difference | peak RSS beatlab / numpy |")
        print("|---|---|---|---|---|---|")
        mem = f"{m_rs / 1024:.0f} MB / {m_np / 1024:.0f} MB" if m_rs and m_np else "—"
        print(f"| every column of the CSV | {t_rs * 1e3:.0f} ms | {t_np * 1e3:.0f} ms | {t_np / t_rs:.1f}× | {worst:.1e} | {mem} |")
        print("per column:", ", ".join(f"{h} {v:.1e}" for h, v in zip(h_rs, diffs)))


if __name__ == "__main__":
    main()
