"""Baseline for `beatlab simulate`: the paper's system with numpy/scipy.

Computes the free response from x0 = (0.01, 0) m, v0 = 0 on 10 s at 0.1 ms
(100 001 samples) with scipy's solve_ivp(method="DOP853", rtol=1e-10) and,
for the error, the exact modal solution (scipy.linalg.eigh, vectorised).

    python3 simulate_scipy.py            # prints JSON with compute times and errors
    python3 simulate_scipy.py --csv F    # end to end: also writes the same CSV as beatlab
"""
import json
import sys
import time

import numpy as np
import scipy.linalg
from scipy.integrate import solve_ivp

M = np.array([[14.0, 6.0], [6.0, 6.0]])
K = np.array([[5000.0, 1500.0], [1500.0, 4750.0]])
X0 = np.array([0.01, 0.0])
V0 = np.zeros(2)
DT, T_END = 1e-4, 10.0
t = np.arange(int(round(T_END / DT)) + 1) * DT
MINV_K = np.linalg.solve(M, K)


def rhs(_t, y):
    return np.concatenate([y[2:], -MINV_K @ y[:2]])


def integrate():
    sol = solve_ivp(rhs, (0.0, T_END), np.concatenate([X0, V0]), method="DOP853",
                    rtol=1e-10, atol=1e-13, t_eval=t)
    x, v = sol.y[:2].T, sol.y[2:].T
    a = -(MINV_K @ x.T).T
    return x, v, a, sol.nfev


def exact():
    lam, phi = scipy.linalg.eigh(K, M)  # mass-normalised
    w = np.sqrt(lam)
    q0, qd0 = phi.T @ M @ X0, phi.T @ M @ V0
    c, s = np.cos(np.outer(t, w)), np.sin(np.outer(t, w))
    q = c * q0 + s * (qd0 / w)
    qd = -s * (q0 * w) + c * qd0
    return q @ phi.T, qd @ phi.T, -(q * w**2) @ phi.T


def best_of(f, n):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main():
    if "--csv" in sys.argv:
        path = sys.argv[sys.argv.index("--csv") + 1]
        x, v, a, _ = integrate()
        kin = 0.5 * np.einsum("ij,jk,ik->i", v, M, v)
        pot = 0.5 * np.einsum("ij,jk,ik->i", x, K, x)
        data = np.column_stack([t, x, v, a, kin, pot, kin + pot])
        np.savetxt(path, data, delimiter=",", header="t,x1,x2,v1,v2,a1,a2,T,U,E", comments="", fmt="%.17g")
        return
    t_rk, (x, v, a, nfev) = best_of(integrate, 3)
    t_ex, (xe, _, _) = best_of(exact, 5)
    scale = np.abs(xe).max()
    print(json.dumps({
        "samples": len(t),
        "dop853_seconds": t_rk,
        "dop853_nfev": int(nfev),
        "dop853_max_error_vs_exact": float(np.abs(x - xe).max() / scale),
        "numpy_exact_seconds": t_ex,
    }))


if __name__ == "__main__":
    main()
