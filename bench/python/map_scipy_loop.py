"""Python-loop baseline of `beatlab map` on the general path.

For the 3-DOF chain models/three-mass.toml (wall -k1- m1 -k2- m2 -k3- m3 -k4-
wall), a loop over the grid k1 x k2 that builds K and calls
scipy.linalg.eigh(K, M, eigvals_only=True) at every point, then
T_b = 2 pi / (w2 - w1), and numpy.save. Prints the seconds per point of the
loop alone (imports and saving excluded). Run on a smaller grid than Rust's
and compared per point.

usage: python3 map_scipy_loop.py NX NY OUT.npy [K1_START K1_STOP K2_START K2_STOP]
"""
import sys
import time

import numpy as np
import scipy.linalg


def main():
    nx, ny, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    x0, x1, y0, y1 = (float(v) for v in (sys.argv[4:8] or (100, 5000, 100, 5000)))
    m = np.diag([1.0, 2.0, 1.5])
    k3, k4 = 800.0, 1200.0
    xs, ys = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    tb = np.empty((ny, nx))
    start = time.perf_counter()
    for i, k2 in enumerate(ys):
        for j, k1 in enumerate(xs):
            k = np.array([[k1 + k2, -k2, 0.0], [-k2, k2 + k3, -k3], [0.0, -k3, k3 + k4]])
            w = np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True))
            d = w[1] - w[0]
            tb[i, j] = np.inf if d <= 1e-9 * w[1] else 2.0 * np.pi / d
    per_point = (time.perf_counter() - start) / (nx * ny)
    np.save(out, tb)
    print(f"{per_point:.6e}")


if __name__ == "__main__":
    main()
