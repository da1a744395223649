"""Baseline of `beatlab modes MODEL --json` for a model given as matrix files:
read M and K (Matrix Market), scipy.linalg.eigh(K, M), and write the same
JSON content beatlab writes (the matrices, per mode the eigenvalue, ω, f,
period, unit and mass-normalised shapes and amplitude ratios, and the
residual and M-orthogonality self-checks), pretty-printed like beatlab's.

usage: modes_dense_scipy.py M.mtx K.mtx OUT.json
"""
import json
import sys
import time

import numpy as np
import scipy.io
import scipy.linalg


def main():
    t0 = time.perf_counter()
    m = scipy.io.mmread(sys.argv[1]).toarray()
    k = scipy.io.mmread(sys.argv[2]).toarray()
    t1 = time.perf_counter()
    w2, phi = scipy.linalg.eigh(k, m)
    t2 = time.perf_counter()
    # Self-checks: normwise residual and M-orthogonality.
    r = k @ phi - (m @ phi) * w2
    scale = (np.linalg.norm(k) + np.abs(w2) * np.linalg.norm(m)) * np.linalg.norm(phi, axis=0)
    residual = float(np.max(np.linalg.norm(r, axis=0) / scale))
    orth = float(np.max(np.abs(phi.T @ m @ phi - np.eye(len(w2)))))
    # Signs: first component positive, as beatlab.
    signs = np.where(phi[0] < 0, -1.0, 1.0)
    phi = phi * signs
    unit = phi / np.linalg.norm(phi, axis=0)
    w = np.sqrt(np.maximum(w2, 0.0))
    modes = []
    for i in range(len(w2)):
        modes.append({
            "index": i + 1,
            "eigenvalue": float(w2[i]),
            "omega_rad_s": float(w[i]),
            "frequency_hz": float(w[i] / (2 * np.pi)),
            "period_s": float(2 * np.pi / w[i]) if w[i] > 0 else None,
            "shape_unit": unit[:, i].tolist(),
            "shape_mass_normalized": phi[:, i].tolist(),
            "amplitude_ratios": (phi[:, i] / phi[0, i]).tolist(),
        })
    out = {
        "mass_matrix": m.tolist(),
        "stiffness_matrix": k.tolist(),
        "modes": modes,
        "checks": {"residual_max": residual, "orthogonality_max": orth},
    }
    with open(sys.argv[3], "w") as f:
        json.dump(out, f, indent=2)
    t3 = time.perf_counter()
    print(f"read {t1 - t0:.3f} s, eigh {t2 - t1:.3f} s, checks+json {t3 - t2:.3f} s, "
          f"total {t3 - t0:.3f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
