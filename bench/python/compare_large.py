"""Ratios for large models (see bench/README.md): `beatlab modes` on matrix
files against scipy, end to end (process start to JSON written), with the
peak resident memory of each process (/usr/bin/time).

- dense: the fixed–fixed chain of n = 1000 equal masses, every mode with its
  shapes, against scipy.linalg.eigh and the same JSON (modes_dense_scipy.py);
- sparse: the chain of n = 10⁶, lowest 10 modes, against
  scipy.sparse.linalg.eigsh(K, k=10, M=M, sigma=0) (modes_sparse_scipy.py).

Both results are checked against the closed form
λ_j = (4k/m)·sin²(jπ/(2(n + 1))) before timing.

usage: compare_large.py [dense|sparse]   (both by default)
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import scipy.io
import scipy.sparse as sp

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from timing import wall  # noqa: E402

K_SPRING, MASS = 1000.0, 1.0


def chain(d, n):
    k = sp.diags([-K_SPRING * np.ones(n - 1), 2 * K_SPRING * np.ones(n), -K_SPRING * np.ones(n - 1)],
                 [-1, 0, 1], format="coo")
    m = sp.identity(n, format="coo") * MASS
    mp, kp = os.path.join(d, f"M{n}.mtx"), os.path.join(d, f"K{n}.mtx")
    scipy.io.mmwrite(mp, m, symmetry="symmetric")
    scipy.io.mmwrite(kp, k, symmetry="symmetric")
    model = os.path.join(d, f"chain{n}.toml")
    with open(model, "w") as f:
        f.write(f'name = "chain{n}"\ncoordinates = {{ count = {n}, prefix = "q" }}\n'
                f'mass_matrix = {{ file = "M{n}.mtx" }}\nstiffness_matrix = {{ file = "K{n}.mtx" }}\n')
    return mp, kp, model


def closed_form(n, j):
    return 4 * K_SPRING / MASS * math.sin(j * math.pi / (2 * (n + 1))) ** 2


def check(path, n, count, tol):
    modes = json.load(open(path))["modes"][:count]
    worst = max(abs(m["eigenvalue"] - closed_form(n, m["index"])) / closed_form(n, m["index"])
                for m in modes)
    assert worst < tol, f"{path}: relative error {worst:e}"
    return worst


def peak_rss_mb(cmd):
    r = subprocess.run(["/usr/bin/time", "-f", "%M", *cmd], check=True, capture_output=True, text=True)
    return int(r.stderr.strip().splitlines()[-1]) / 1024


def to_file(cmd, path):
    """`cmd` with its stdout sent to `path` (beatlab prints the JSON)."""
    return ["sh", "-c", " ".join(f"'{c}'" for c in cmd) + f" > '{path}'"]


def main():
    subprocess.run(["cargo", "build", "-q", "--release"], cwd=ROOT, check=True)
    exe = os.path.join(ROOT, "target", "release", "beatlab")
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for name, n, count, b_args, script, p_args, tol in [
            ("dense: chain n = 1000, all modes and shapes", 1000, 1000, ["--json"],
             "modes_dense_scipy.py", [], 1e-9),
            ("sparse: chain n = 10⁶, lowest 10 modes", 10**6, 10,
             ["--sparse", "--count", "10", "--no-shapes", "--json"], "modes_sparse_scipy.py", ["10"], 1e-8),
        ]:
            if len(sys.argv) > 1 and not name.startswith(sys.argv[1]):
                continue
            mp, kp, model = chain(d, n)
            b_out, p_out = os.path.join(d, f"b{n}.json"), os.path.join(d, f"p{n}.json")
            b_cmd = to_file([exe, "modes", model, *b_args], b_out)
            p_cmd = [sys.executable, os.path.join(HERE, script), mp, kp, p_out, *p_args]
            subprocess.run(b_cmd, check=True)
            subprocess.run(p_cmd, check=True, capture_output=True)
            eb, ep = check(b_out, n, count, tol), check(p_out, n, count, tol)
            t_b = wall(b_cmd, n=3, out=b_out)
            t_p = wall(p_cmd, n=2, out=p_out)
            rss_b = peak_rss_mb([exe, "modes", model, *b_args])
            rss_p = peak_rss_mb(p_cmd)
            rows.append((name, t_b, t_p, rss_b, rss_p, eb, ep))
    print("| end to end (start → JSON written) | beatlab | scipy | ratio | peak RSS beatlab / scipy | error vs closed form (beatlab / scipy) |")
    print("|---|---|---|---|---|---|")
    for name, t_b, t_p, rb, rp, eb, ep in rows:
        print(f"| {name} | {t_b:.2f} s | {t_p:.2f} s | **{t_p / t_b:.1f}×** | {rb:.0f} MB / {rp:.0f} MB | {eb:.1e} / {ep:.1e} |")


if __name__ == "__main__":
    main()
