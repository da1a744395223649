"""Baseline of `beatlab modes MODEL --json --no-shapes --shapes-out S.npy`
for a model given as matrix files, doing the same work with scipy:

1. read M and K (Matrix Market with scipy.io.mmread, or `.npy`);
2. every mode by scipy.linalg.eigh(K, M) (LAPACK dsygvd: Cholesky of M,
   reduction, tridiagonal divide and conquer, back-transformation);
3. the self-checks beatlab reports, numpy-style: the normwise backward error
   maxᵢ ‖Kφᵢ − λᵢMφᵢ‖/((‖K‖_F + |λᵢ|‖M‖_F)‖φᵢ‖), max|ΦᵀMΦ − I|, the
   asymmetry of M and K, and κ(M) — here LAPACK's 1-norm estimate from a
   Cholesky factor (dpotrf + dpocon, O(n³/3)), cheaper than an exact κ₂(M);
   products with the sparse M and K when the files are sparse;
4. the JSON of the per-mode numbers (index, λ, ω, f, period, rigid_body),
   the beats of adjacent pairs and the checks, pretty-printed like beatlab's;
5. np.save of the mass-normalised shapes (n × n, column j = mode j, the
   first component of magnitude > √ε·‖φ‖∞ positive, as beatlab signs them).

No dense M or K in the JSON (beatlab leaves them out above small n).
Phase times go to stderr as one line `phases read=… eigh=… checks=…
write=… total=…` (seconds).

usage: modes_dense_scipy.py M K OUT.json SHAPES.npy
"""
import json
import sys
import time

import numpy as np
import scipy.io
import scipy.linalg
import scipy.sparse as sp


def read(path):
    """(dense array, the sparse matrix or None)."""
    if path.endswith(".npy"):
        return np.load(path), None
    a = scipy.io.mmread(path)
    if sp.issparse(a):
        a = a.tocsr()
        return a.toarray(), a
    return np.asarray(a), None


def checks(m, k, m_sp, k_sp, w2, phi):
    """The self-checks of the module doc; products with the sparse matrices when given."""
    mm = m_sp if m_sp is not None else m
    kk = k_sp if k_sp is not None else k
    mphi = mm @ phi
    r = kk @ phi - mphi * w2
    scale = (np.linalg.norm(k) + np.abs(w2) * np.linalg.norm(m)) * np.linalg.norm(phi, axis=0)
    residual = float(np.max(np.linalg.norm(r, axis=0) / scale))
    gram = phi.T @ mphi
    gram[np.diag_indices_from(gram)] -= 1.0
    orth = float(np.max(np.abs(gram)))
    sym = max(float(np.max(np.abs(a - a.T)) / np.max(np.abs(a))) for a in (m, k))
    c, info = scipy.linalg.lapack.dpotrf(m, lower=1)
    if info != 0:
        raise SystemExit("M is not positive definite")
    rcond, info = scipy.linalg.lapack.dpocon(c, np.linalg.norm(m, 1), uplo="L")
    return {"residual_max": residual, "orthogonality_max": orth, "symmetry_max": sym,
            "mass_condition_number": float(1.0 / rcond)}


def signed(phi):
    """Columns signed so that the first component above √ε·‖φ‖∞ is positive."""
    cut = np.sqrt(np.finfo(float).eps) * np.max(np.abs(phi), axis=0)
    first = np.argmax(np.abs(phi) > cut, axis=0)
    s = np.sign(phi[first, np.arange(phi.shape[1])])
    return phi * np.where(s == 0, 1.0, s)


def report(w2, chk):
    w = np.sqrt(np.maximum(w2, 0.0))
    modes = [{"index": i + 1, "eigenvalue": float(w2[i]), "omega_rad_s": float(w[i]),
              "frequency_hz": float(w[i] / (2 * np.pi)),
              "period_s": float(2 * np.pi / w[i]) if w[i] > 0 else None,
              "rigid_body": False}
             for i in range(len(w2))]
    beats = []
    for i in range(len(w2) - 1):
        dw = float(w[i + 1] - w[i])
        beats.append({"modes": [i + 1, i + 2], "omega_difference_rad_s": dw,
                      "beat_period_s": 2 * np.pi / dw if dw > 0 else None})
    return {"modes": modes, "beat_periods": beats, "checks": chk}


def main():
    if len(sys.argv) != 5:
        raise SystemExit(__doc__)
    m_path, k_path, out_json, out_npy = sys.argv[1:]
    t0 = time.perf_counter()
    m, m_sp = read(m_path)
    k, k_sp = read(k_path)
    t1 = time.perf_counter()
    w2, phi = scipy.linalg.eigh(k, m)
    t2 = time.perf_counter()
    chk = checks(m, k, m_sp, k_sp, w2, phi)
    t3 = time.perf_counter()
    with open(out_json, "w") as f:
        json.dump(report(w2, chk), f, indent=2)
    np.save(out_npy, signed(phi))
    t4 = time.perf_counter()
    print(f"phases read={t1 - t0:.3f} eigh={t2 - t1:.3f} checks={t3 - t2:.3f} "
          f"write={t4 - t3:.3f} total={t4 - t0:.3f}", file=sys.stderr)


if __name__ == "__main__":
    main()
