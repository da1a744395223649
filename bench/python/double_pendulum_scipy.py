"""Baseline for `beatlab simulate models/double-pendulum.toml --nonlinear`.

The double pendulum (m1 = m2 = 1 kg, L1 = L2 = 1 m, g = 9.81 m/s²) from
θ = (2, 2.5) rad at rest, 20 s at 1 ms (20 001 samples), with hand-written
equations of motion and scipy's solve_ivp(method="DOP853", rtol=1e-11,
atol=1e-13); energies T, U (U measured from the hanging equilibrium) and E.

    python3 double_pendulum_scipy.py            # JSON: compute time, nfev, energy drift
    python3 double_pendulum_scipy.py --csv F    # end to end: also writes the CSV beatlab writes
"""
import json
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

M1, M2, L1, L2, G = 1.0, 1.0, 1.0, 1.0, 9.81
DT, T_END = 1e-3, 20.0
t = np.arange(int(round(T_END / DT)) + 1) * DT
Y0 = np.array([2.0, 2.5, 0.0, 0.0])


def accel(th1, th2, w1, w2):
    """Lagrange's equations solved for the angular accelerations."""
    d = th1 - th2
    c, s = np.cos(d), np.sin(d)
    a11, a12, a22 = (M1 + M2) * L1 * L1, M2 * L1 * L2 * c, M2 * L2 * L2
    f1 = -M2 * L1 * L2 * s * w2 * w2 - (M1 + M2) * G * L1 * np.sin(th1)
    f2 = M2 * L1 * L2 * s * w1 * w1 - M2 * G * L2 * np.sin(th2)
    det = a11 * a22 - a12 * a12
    return (a22 * f1 - a12 * f2) / det, (a11 * f2 - a12 * f1) / det


def rhs(_t, y):
    a1, a2 = accel(*y)
    return [y[2], y[3], a1, a2]


def energies(th1, th2, w1, w2):
    kin = 0.5 * (M1 + M2) * L1**2 * w1**2 + 0.5 * M2 * L2**2 * w2**2 \
        + M2 * L1 * L2 * w1 * w2 * np.cos(th1 - th2)
    pot = -(M1 + M2) * G * L1 * np.cos(th1) - M2 * G * L2 * np.cos(th2) + (M1 + M2) * G * L1 + M2 * G * L2
    return kin, pot


def integrate():
    sol = solve_ivp(rhs, (0.0, T_END), Y0, method="DOP853", rtol=1e-11, atol=1e-13, t_eval=t)
    return sol.y, sol.nfev


def main():
    if "--csv" in sys.argv:
        path = sys.argv[sys.argv.index("--csv") + 1]
        y, _ = integrate()
        a1, a2 = accel(*y)
        kin, pot = energies(*y)
        data = np.column_stack([t, y[0], y[1], y[2], y[3], a1, a2, kin, pot, kin + pot])
        np.savetxt(path, data, delimiter=",", header="t,th1,th2,v_th1,v_th2,a_th1,a_th2,T,U,E",
                   comments="", fmt="%.17g")
        return
    best, out = float("inf"), None
    for _ in range(3):
        t0 = time.perf_counter()
        out = integrate()
        best = min(best, time.perf_counter() - t0)
    y, nfev = out
    kin, pot = energies(*y)
    e = kin + pot
    print(json.dumps({
        "samples": len(t),
        "dop853_seconds": best,
        "dop853_nfev": int(nfev),
        "max_relative_energy_drift": float(np.abs(e - e[0]).max() / e[0]),
    }))


if __name__ == "__main__":
    main()
