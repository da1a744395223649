"""A textbook numpy/scipy ERA and covariance-driven SSI, written the way a
user would (the baseline of bench/identify.sh):

- ERA: the block Hankel matrices H0 (block (i, k) = y_{i+k}) and H1 (shifted
  by one sample) formed with numpy, r block rows, s = N − r columns;
  scipy.linalg.svd(H0, full_matrices=False); M = U_kᵀ H1 V_k once for the
  largest order k; per order n: A = Σ^−½ M[:n, :n] Σ^−½, numpy.linalg.eig,
  λ = ln(μ)·f_s, shapes (U_n Σ^½)[:m] ψ;
- SSI-cov: the correlations R_0 … R_2r by scipy.signal.correlate(method="fft")
  for every channel pair, the block Hankel of R_1 … (H0) and R_2 … (H1),
  scipy.linalg.svd, the same realisation;
- the same stabilisation rule as beatlab (frequency 1 %, damping 5 %,
  MAC 0.98 against the order below, nearest pole; a mode is a pole stable
  at ≥ 5 consecutive orders up to the largest, 0 < ζ ≤ 0.2, duplicates
  within 1 % dropped).

r = max(2, ceil(2·n_max/m)) as beatlab's rule. Prints JSON: the modes and
the time from start (interpreter included, measured by the caller) — the
script itself prints `seconds`, its time after the imports.

    python3 era_numpy.py RECORD.npy RATE_HZ [era|ssi-cov] [--max-order 40]
"""
import json
import math
import sys
import time

import numpy as np
import scipy.linalg
import scipy.signal


def realise(U, S, M, m, fs, orders):
    diagram = []
    for n in orders:
        w = 1 / np.sqrt(S[:n])
        A = w[:, None] * M[:n, :n] * w[None, :]
        mu, psi = np.linalg.eig(A)
        lam = np.log(mu.astype(complex)) * fs
        C = U[:m, :n] * np.sqrt(S[:n])
        shapes = C @ psi
        keep = lam.imag > 0
        lam, shapes = lam[keep], shapes[:, keep]
        f = np.abs(lam) / (2 * np.pi)
        z = -lam.real / np.abs(lam)
        o = np.argsort(f)
        diagram.append((n, f[o], z[o], shapes[:, o]))
    return diagram


def era(y, fs, nmax, r):
    N, m = y.shape
    s = N - r
    H0 = np.vstack([y[i:i + s].T for i in range(r)])
    H1 = np.vstack([y[i + 1:i + 1 + s].T for i in range(r)])
    U, S, Vt = scipy.linalg.svd(H0, full_matrices=False)
    k = min(nmax, r * m)
    M = U[:, :k].T @ H1 @ Vt[:k].T
    return U, S, M, m


def ssi_cov(y, fs, nmax, r):
    N, m = y.shape
    L = 2 * r
    R = np.empty((L + 1, m, m))
    for i in range(m):
        for j in range(m):
            c = scipy.signal.correlate(y[:, i], y[:, j], mode="full", method="fft")
            R[:, i, j] = c[N - 1:N + L] / (N - np.arange(L + 1))
    H0 = np.block([[R[i + j + 1] for j in range(r)] for i in range(r)])
    H1 = np.block([[R[i + j + 2] for j in range(r)] for i in range(r)])
    U, S, Vt = scipy.linalg.svd(H0)
    k = min(nmax, r * m)
    M = U[:, :k].T @ H1 @ Vt[:k].T
    return U, S, M, m


def mac(a, b):
    return abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real)


def stabilise(diagram, df=0.01, dz=0.05, dmac=0.98, min_stable=5):
    run = None
    for k, (n, f, z, sh) in enumerate(diagram):
        count = np.zeros(len(f), dtype=int)
        if k > 0:
            _, f0, z0, sh0 = diagram[k - 1]
            for i in range(len(f)):
                if len(f0) == 0:
                    break
                j = int(np.argmin(np.abs(f0 - f[i])))
                if (abs(f[i] - f0[j]) <= df * f0[j] and abs(z[i] - z0[j]) <= dz * abs(z0[j])
                        and mac(sh[:, i], sh0[:, j]) >= dmac):
                    count[i] = run[j] + 1
        run = count
    n, f, z, sh = diagram[-1]
    modes = []
    for i in np.argsort(-run):
        if run[i] >= min_stable and 0 < z[i] <= 0.2:
            if all(abs(f[i] - g["frequency_hz"]) > df * g["frequency_hz"] for g in modes):
                modes.append({"frequency_hz": float(f[i]), "damping_ratio": float(z[i])})
    return sorted(modes, key=lambda g: g["frequency_hz"])


def main():
    t0 = time.perf_counter()
    path, fs = sys.argv[1], float(sys.argv[2])
    method = sys.argv[3] if len(sys.argv) > 3 and not sys.argv[3].startswith("--") else "era"
    nmax = int(sys.argv[sys.argv.index("--max-order") + 1]) if "--max-order" in sys.argv else 40
    y = np.load(path)
    m = y.shape[1]
    r = max(2, math.ceil(2 * nmax / m))
    U, S, M, m = (ssi_cov if method == "ssi-cov" else era)(y, fs, nmax, r)
    modes = stabilise(realise(U, S, M, m, fs, range(2, nmax + 1, 2)))
    print(json.dumps({"method": method, "modes": modes, "seconds": time.perf_counter() - t0}))


if __name__ == "__main__":
    main()
