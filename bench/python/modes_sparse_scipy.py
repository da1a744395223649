"""Baseline of `beatlab modes MODEL --sparse --count 10 --no-shapes --json`:
read M and K (Matrix Market, scipy's reader), the 10 lowest modes by
scipy.sparse.linalg.eigsh(K, k=10, M=M, sigma=0) (shift-invert Lanczos on
SuperLU), their residuals, and a JSON of eigenvalues, ω and f.

usage: modes_sparse_scipy.py M.mtx K.mtx OUT.json [COUNT]
"""
import json
import sys
import time

import numpy as np
import scipy.io
import scipy.sparse.linalg


def main():
    count = int(sys.argv[4]) if len(sys.argv) > 4 else 10
    t0 = time.perf_counter()
    m = scipy.io.mmread(sys.argv[1]).tocsc()
    k = scipy.io.mmread(sys.argv[2]).tocsc()
    t1 = time.perf_counter()
    w2, phi = scipy.sparse.linalg.eigsh(k, k=count, M=m, sigma=0)
    t2 = time.perf_counter()
    order = np.argsort(w2)
    w2, phi = w2[order], phi[:, order]
    r = k @ phi - (m @ phi) * w2
    residual = (np.linalg.norm(r, axis=0) / np.linalg.norm(phi, axis=0)).tolist()
    w = np.sqrt(np.maximum(w2, 0.0))
    out = {
        "modes": [
            {"index": i + 1, "eigenvalue": float(w2[i]), "omega_rad_s": float(w[i]),
             "frequency_hz": float(w[i] / (2 * np.pi)), "residual": residual[i]}
            for i in range(count)
        ]
    }
    with open(sys.argv[3], "w") as f:
        json.dump(out, f, indent=2)
    t3 = time.perf_counter()
    print(f"phases read={t1 - t0:.3f} eigsh={t2 - t1:.3f} rest={t3 - t2:.3f} total={t3 - t0:.3f}",
          file=sys.stderr)


if __name__ == "__main__":
    main()
