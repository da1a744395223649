"""numpy baseline of `beatlab sweep` on the paper's system: c3 swept, the
other parameters as in models/paper.toml, every column of beatlab's CSV.

M (constant) = L Lᵀ once; K(c3) for every point as one (N, 2, 2) array;
C = L⁻¹ K L⁻ᵀ batched; numpy.linalg.eigh batched; ω = √λ, f = ω/2π,
T_b = 2π/(ω₂ − ω₁) with (λ₂ − λ₁)/(ω₁ + ω₂) for ω₂ − ω₁ and the degenerate
rule ω₂ − ω₁ ≤ 1e-9·ω₂ (T_b = inf); then numpy.savetxt of
c3, ω1, ω2, f1, f2, T_b, degenerate (0/1) with '%.17g' (round-trip digits).
Timed from process start (imports included) to the file written.

usage: python3 sweep_numpy.py N OUT.csv [C3_START C3_STOP]
"""
import sys

import numpy as np


def columns(c3s, m1=2.0, m2=3.0, m3=8.0, r=0.4, c1=2000.0, c2=4000.0):
    """(N, 7) array of the sweep's columns over the values c3s (N/m)."""
    # Inertia coefficients (kg) from T, Eq. (1)-(2): translation + rolling of m3.
    j3 = m3 * r * r / 2.0
    a11 = m1 + m3 + j3 / r**2
    a12 = 0.5 * m3 + j3 / (2.0 * r**2)
    a22 = m2 + 0.25 * m3 + j3 / (4.0 * r**2)
    m = np.array([[a11, a12], [a12, a22]])
    linv = np.linalg.inv(np.linalg.cholesky(m))
    n = len(c3s)
    k = np.empty((n, 2, 2))
    k[:, 0, 0] = c1 + c3s
    k[:, 0, 1] = k[:, 1, 0] = 0.5 * c3s
    k[:, 1, 1] = c2 + 0.25 * c3s
    c = linv @ k @ linv.T
    lam, _ = np.linalg.eigh(c)
    lam = np.maximum(lam, 0.0)
    w = np.sqrt(lam)
    f = w / (2.0 * np.pi)
    diff = (lam[:, 1] - lam[:, 0]) / (w[:, 0] + w[:, 1])
    degenerate = diff <= 1e-9 * w[:, 1]
    with np.errstate(divide="ignore"):
        tb = np.where(degenerate, np.inf, 2.0 * np.pi / diff)
    return np.column_stack([c3s, w[:, 0], w[:, 1], f[:, 0], f[:, 1], tb, degenerate])


def main():
    n, out = int(sys.argv[1]), sys.argv[2]
    lo, hi = (float(v) for v in (sys.argv[3:5] or (100.0, 20000.0)))
    cols = columns(np.linspace(lo, hi, n))
    header = "c3,omega1_rad_s,omega2_rad_s,frequency1_hz,frequency2_hz,beat_period_s,degenerate"
    np.savetxt(out, cols, delimiter=",", fmt=["%.17g"] * 6 + ["%d"], header=header, comments="")


if __name__ == "__main__":
    main()
