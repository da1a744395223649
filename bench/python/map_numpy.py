"""Vectorised numpy baseline of `beatlab map` for the paper's system.

The same closed form as beatlab's n = 2 fast path (characteristic polynomial
A k^4 - B k^2 + C = 0 with the cancellation-free discriminant), over the grid
c1 x c2 with m1, m2, m3, R, c3 as in the paper, then numpy.save. Timed from
process start (imports included) to the file written, like `map-npy`.

usage: python3 map_numpy.py NX NY OUT.npy [C1_START C1_STOP C2_START C2_STOP]
"""
import sys

import numpy as np


def closed_form(c1s, c2s, m1=2.0, m2=3.0, m3=8.0, r=0.4, c3=3000.0):
    """T_b (s) over c1s (columns) × c2s (rows), the paper's other parameters."""
    # Inertia coefficients (kg) from T, Eq. (1)-(2): translation + rolling of m3.
    j3 = m3 * r * r / 2.0
    a11 = m1 + m3 + j3 / r**2
    a12 = 0.5 * m3 + j3 / (2.0 * r**2)
    a22 = m2 + 0.25 * m3 + j3 / (4.0 * r**2)
    c1 = np.asarray(c1s)[np.newaxis, :]
    c2 = np.asarray(c2s)[:, np.newaxis]
    c11 = c1 + c3
    c12 = 0.5 * c3
    c22 = c2 + 0.25 * c3
    a = a11 * a22 - a12 * a12
    b = a11 * c22 + a22 * c11 - 2.0 * a12 * c12
    c = c11 * c22 - c12 * c12
    d1 = a11 * c22 - a22 * c11
    disc = np.maximum(d1 * d1 + 4.0 * (a11 * c12 - a12 * c11) * (a22 * c12 - a12 * c22), 0.0)
    q = 0.5 * (b + np.sqrt(disc))
    k2_lo, k2_hi = c / q, q / a
    w1, w2 = np.sqrt(k2_lo), np.sqrt(k2_hi)
    diff = (k2_hi - k2_lo) / (w1 + w2)
    with np.errstate(divide="ignore"):
        return np.where(diff <= 1e-9 * w2, np.inf, 2.0 * np.pi / diff)


def main():
    nx, ny, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    x0, x1, y0, y1 = (float(v) for v in (sys.argv[4:8] or (100, 8000, 100, 8000)))
    np.save(out, closed_form(np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)))

if __name__ == "__main__":
    main()
