"""Baselines for `beatlab frf` (see bench/README.md).

paper: the paper's system (M = [[14, 6], [6, 6]] kg, K = [[5000, 1500],
[1500, 4750]] N/m) with Rayleigh damping of 2 % in both modes, a unit force
on x1, outputs x1 and x2, 100 000 frequencies 0–20 Hz: numpy's batched
solve of (K − Ω²M + iΩC) X = e1 over all frequencies at once, then savetxt
of f, re, im, abs, phase per output.

chain: a fixed–fixed chain of 200 masses (m = 1 kg, k = 1e4 N/m) with
Rayleigh damping (α = 0.5 1/s, β = 1e-5 s), force at mass 1, output mass
200, 10 000 frequencies 0.01–30 Hz: numpy.linalg.solve per frequency.

    python3 frf_numpy.py paper|chain [--csv FILE] [--toml FILE]
"""
import json
import sys
import time

import numpy as np


def paper():
    M = np.array([[14.0, 6.0], [6.0, 6.0]])
    K = np.array([[5000.0, 1500.0], [1500.0, 4750.0]])
    lam = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    wa, wb = np.sqrt(lam)
    za = zb = 0.02
    beta = 2 * (zb * wb - za * wa) / (wb**2 - wa**2)
    alpha = 2 * wa * wb * (za * wb - zb * wa) / (wb**2 - wa**2)
    C = alpha * M + beta * K
    f = np.linspace(0.0, 20.0, 100_000)
    return M, C, K, f, 0, [0, 1]


def chain(n=200, m=1.0, k=1e4, alpha=0.5, beta=1e-5):
    M = np.eye(n) * m
    K = np.diag(np.full(n, 2 * k)) - np.diag(np.full(n - 1, k), 1) - np.diag(np.full(n - 1, k), -1)
    C = alpha * M + beta * K
    f = np.linspace(0.01, 30.0, 10_000)
    return M, C, K, f, 0, [n - 1]


def chain_toml(path, n=200):
    names = ", ".join('"q%d"' % (i + 1) for i in range(n))
    lines = [f'name = "chain{n}"', f"coordinates = [{names}]",
             "rayleigh = { alpha = 0.5, beta = 1e-5 }", "[parameters]", "m = 1", "k = 1e4"]
    for i in range(n):
        lines += ["[[inertia]]", 'value = "m"', f"velocity = {{ q{i + 1} = 1 }}"]
    lines += ["[[spring]]", 'value = "k"', "stretch = { q1 = 1 }"]
    for i in range(n - 1):
        lines += ["[[spring]]", 'value = "k"', f"stretch = {{ q{i + 1} = -1, q{i + 2} = 1 }}"]
    lines += ["[[spring]]", 'value = "k"', f"stretch = {{ q{n} = 1 }}"]
    with open(path, "w") as fh:
        fh.write("\n".join(lines) + "\n")


def solve_batched(M, C, K, f, inp):
    w = 2 * np.pi * f
    A = K[None, :, :] - (w**2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None]
    b = np.zeros((len(f), M.shape[0]), dtype=complex)
    b[:, inp] = 1.0
    return np.linalg.solve(A, b[..., None])[..., 0]


def solve_loop(M, C, K, f, inp):
    n = M.shape[0]
    out = np.empty((len(f), n), dtype=complex)
    e = np.zeros(n, dtype=complex)
    e[inp] = 1.0
    for i, fi in enumerate(f):
        w = 2 * np.pi * fi
        out[i] = np.linalg.solve(K - w * w * M + 1j * w * C, e)
    return out


def main():
    case = sys.argv[1]
    if "--toml" in sys.argv:
        chain_toml(sys.argv[sys.argv.index("--toml") + 1])
        return
    M, C, K, f, inp, outs = paper() if case == "paper" else chain()
    solve = solve_batched if case == "paper" else solve_loop
    t0 = time.perf_counter()
    X = solve(M, C, K, f, inp)
    dt = time.perf_counter() - t0
    if "--csv" in sys.argv:
        path = sys.argv[sys.argv.index("--csv") + 1]
        cols = [f]
        for j in outs:
            h = X[:, j]
            cols += [h.real, h.imag, np.abs(h), np.degrees(np.angle(h))]
        np.savetxt(path, np.column_stack(cols), delimiter=",", comments="", fmt="%.17g",
                   header="f_hz," + ",".join(f"q{j}_{s}" for j in outs for s in ("re", "im", "abs", "phase_deg")))
        return
    print(json.dumps({"solve_seconds": dt, "frequencies": len(f), "dof": M.shape[0]}))


if __name__ == "__main__":
    main()
