#!/usr/bin/env python3
"""Reference eigenvalues of graded pencils K φ = λ M φ at 50 digits (mpmath).

Writes crates/beatlab-tests/tests/fixtures/graded.json, read by
crates/beatlab-tests/tests/graded.rs. Each case stores M and K as the exact
binary64 values the test feeds to beatlab (printed with repr, which round-
trips) and the eigenvalues of that very pencil, ascending, computed in
50-digit arithmetic twice — Cholesky reduction + mpmath.eigsy, and the
eigenvalues of M⁻¹K by mpmath.eig — and required to agree.

Regenerate (from the repository root):
    python3 -m venv /tmp/mp && /tmp/mp/bin/pip install mpmath
    /tmp/mp/bin/python tools/graded_reference.py
"""
import json
import os

import mpmath as mp

mp.mp.dps = 50


def chain(masses, springs):
    """M = diag(masses); K of a fixed–fixed chain with len(masses)+1 springs."""
    n = len(masses)
    m = [[masses[i] if i == j else 0.0 for j in range(n)] for i in range(n)]
    k = [[0.0] * n for _ in range(n)]
    for i in range(n):
        k[i][i] = springs[i] + springs[i + 1]
        if i + 1 < n:
            k[i][i + 1] = k[i + 1][i] = -springs[i + 1]
    return m, k


def geometric(n, ratio):
    """n binary64 values from ratio**-0.5 to ratio**0.5, geometric."""
    return [float(ratio ** (i / (n - 1) - 0.5)) for i in range(n)]


def eigenvalues(m, k):
    n = len(m)
    M = mp.matrix([[mp.mpf(x) for x in row] for row in m])
    K = mp.matrix([[mp.mpf(x) for x in row] for row in k])
    L = mp.cholesky(M)
    Li = mp.inverse(L)
    C = Li * K * Li.T
    C = (C + C.T) / 2
    ev = sorted(mp.eigsy(C, eigvals_only=True))
    # Independent check: the nonsymmetric eigenproblem of M⁻¹K (mpmath.eig).
    other = sorted(mp.re(x) for x in mp.eig(mp.inverse(M) * K, left=False, right=False))
    for lam, mu in zip(ev, other):
        assert abs(lam - mu) <= mp.mpf(10) ** -30 * abs(lam), (lam, mu)
    assert len(ev) == n
    return ev


def cases():
    out = []
    two = [[2.0, -1.0], [-1.0, 2.0]]
    out.append(("issue: M = diag(1e-6, 1e6), K = [[2,-1],[-1,2]]",
                [[1e-6, 0.0], [0.0, 1e6]], two))
    out.append(("issue: K = [[1e6,-1],[-1,2e-6]], M = I",
                [[1.0, 0.0], [0.0, 1.0]], [[1e6, -1.0], [-1.0, 2e-6]]))
    for e in (4, 8, 12):
        r = 10.0 ** e
        s = 10.0 ** (e / 2)
        out.append((f"n = 2, mass ratio 1e{e}", [[1 / s, 0.0], [0.0, s]], two))
        out.append((f"n = 2, stiffness ratio 1e{e}", [[1.0, 0.0], [0.0, 1.0]],
                    [[s, -1.0], [-1.0, 2 / s]]))
        out.append((f"n = 2, coupled M, κ(M) ≈ 0.9e{e}", [[1.2 / s, 0.3], [0.3, s]],
                    [[3.0, -1.0], [-1.0, 2.0]]))
        m, k = chain(geometric(6, r), [1.0] * 7)
        out.append((f"n = 6 chain, mass ratio 1e{e}", m, k))
        m, k = chain([1.0] * 6, geometric(7, r))
        out.append((f"n = 6 chain, stiffness ratio 1e{e}", m, k))
        m, k = chain(geometric(5, r), list(reversed(geometric(6, r))))
        out.append((f"n = 5 chain, mass and stiffness ratios 1e{e}", m, k))
        lo, hi = 1 / s, s
        m, k = chain([lo, hi, lo, hi, lo], [1.0] * 6)
        out.append((f"n = 5 chain, alternating masses, ratio 1e{e}", m, k))
        m, k = chain([1.0] * 6, [hi, lo, hi, lo, hi, lo, hi])
        out.append((f"n = 6 chain, alternating springs, ratio 1e{e}", m, k))
    return out


def main():
    rows = []
    for name, m, k in cases():
        ev = eigenvalues(m, k)
        rows.append({
            "name": name,
            # repr strings: Rust's str::parse::<f64> reads them back exactly.
            "mass": [[repr(x) for x in row] for row in m],
            "stiffness": [[repr(x) for x in row] for row in k],
            "eigenvalues": [mp.nstr(v, 30) for v in ev],
            # Alternating springs: K_ii = hi + lo keeps lo only to ε·hi/lo,
            # so the entries of K do not determine λ₁ to 1e-12 (the spring
            # constants would); beatlab must certify or refuse, not 1e-12.
            "well_determined": "alternating springs" not in name,
        })
    path = os.path.join(os.path.dirname(__file__), "..", "crates", "beatlab-tests",
                        "tests", "fixtures", "graded.json")
    with open(path, "w") as f:
        json.dump({"generator": "tools/graded_reference.py (mpmath, 50 digits)",
                   "cases": rows}, f, indent=1)
        f.write("\n")
    print(f"{len(rows)} cases -> {os.path.normpath(path)}")


if __name__ == "__main__":
    main()
