"""beatlab from Python against numpy/scipy in the same process (issue 14).

1. A 2000 × 2000 beat-period map of the paper's system over c1 × c2:
   ``Model.map`` against the vectorised numpy closed form of
   ``map_numpy.py`` (the same characteristic polynomial, the same grid),
   best of 5 each, and their largest relative difference.
2. The call overhead of ``Model.modes()`` on the paper's system (2 × 2,
   with every self-check and certified bound) against
   ``scipy.linalg.eigh(K, M)`` on the same matrices: median of many calls.

Needs the package installed (``pip install ./python``), numpy and scipy.
usage: python3 bench/python/python_api.py
"""
import time
import timeit

import numpy as np
import scipy.linalg

import beatlab
from map_numpy import closed_form as numpy_map  # the same script as bench/map.sh's

N = 2000
X0, X1 = 100.0, 8000.0


def best(f, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return min(times), out


def main():
    paper = beatlab.Model.preset("paper")
    xs = np.linspace(X0, X1, N)
    t_bl, tb = best(lambda: paper.map("c1", xs, "c2", xs))
    t_np, ref = best(lambda: numpy_map(xs, xs))
    finite = np.isfinite(ref)
    assert np.array_equal(finite, np.isfinite(tb)), "the degenerate cells differ"
    rel = np.max(np.abs(tb[finite] - ref[finite]) / ref[finite])
    print(f"map {N} x {N} (beat period, paper): beatlab {t_bl * 1e3:.1f} ms, "
          f"numpy {t_np * 1e3:.1f} ms, ratio {t_np / t_bl:.1f}x, "
          f"max relative difference {rel:.1e}")
    assert rel < 1e-11

    d = paper.modes().to_dict()
    M, K = np.array(d["mass_matrix"]), np.array(d["stiffness_matrix"])
    lam = scipy.linalg.eigh(K, M, eigvals_only=True)
    assert np.allclose(lam, paper.modes().eigenvalues, rtol=1e-13)
    number = 2000
    bl = min(timeit.repeat(paper.modes, number=number, repeat=7)) / number
    sp = min(timeit.repeat(lambda: scipy.linalg.eigh(K, M), number=number, repeat=7)) / number
    print(f"modes() call, paper (2 x 2): beatlab {bl * 1e6:.1f} us, "
          f"scipy.linalg.eigh(K, M) {sp * 1e6:.1f} us, ratio {sp / bl:.2f}x "
          f"(>= 1: no slower)")
    r = paper.modes()
    shapes = min(timeit.repeat(lambda: (r.eigenvalues, r.shapes, r.beat_period), number=number,
                               repeat=3)) / number
    print(f"  reading eigenvalues, shapes and T_b from the result: {shapes * 1e6:.2f} us")


if __name__ == "__main__":
    main()
