"""The models of the large-model benchmarks (compare_large.py,
compare_modes_dense.py), written as matrix files and a model file into a
folder, reproducibly (fixed seeds, no reordering).

A case is named NAME<N> with N the target number of coordinates:

- fe<N>, fe<N>-lumped: a steel plate 1 m × 0.5 m × 10 mm in plane stress
  (E = 210 GPa, ν = 0.3, ρ = 7850 kg/m³), P1 triangles of scikit-fem on a
  tensor mesh, clamped along x = 0; consistent mass, or the row-sum lumped
  (diagonal) mass of the same element. The node order is scikit-fem's, as
  an FE code writes it: K is sparse but not banded until reordered. The mesh
  has ny nodes across and nx along, n = 2·ny·(nx − 1) as close to N as
  square-ish elements allow, and never above beatlab's dense limit (5000).
  Matrix Market files (symmetric, lower triangle).
- chain<N>: a fixed–fixed chain of N masses with random springs,
  k_i = 1000·e^u N/m, m_i = e^v kg, u ~ U(−1, 1), v ~ U(−0.5, 0.5):
  tridiagonal K, diagonal M (Matrix Market). Reference: bisection of the
  tridiagonal pencil in extended precision (`chain_reference`).
- dense<N>: a genuinely dense SPD pencil, K = A Aᵀ/N·10⁴,
  M = I + B Bᵀ/N with B = 0.1·randn: NumPy `.npy` files.
- uchain<N>, sparse<N>: the fixed–fixed chain of N equal masses (1 kg)
  and springs (1000 N/m), Matrix Market; closed form
  λ_j = 4000·sin²(jπ/(2(N + 1))). compare_large.py runs sparse<N> on the
  sparse path (lowest 10 modes), uchain<N> on the dense one.

Each case returns a dict: name, n, kind, model (the .toml), M, K (file
paths), reference (the exact eigenvalues ascending, or None) and
reference_name.

usage (to write cases for a profile or a manual run): large_cases.py DIR CASE ...
"""
import math
import os
import re

import numpy as np
import scipy.io
import scipy.sparse as sp

MAX_DENSE_DOF = 5000
SEED = 1
CASE = re.compile(r"^(fe|chain|dense|uchain|sparse)(\d+)(-lumped)?$")


def parse(name):
    """(family, N, lumped) of a case name, or ValueError."""
    m = CASE.match(name)
    if not m or (m.group(3) and m.group(1) != "fe"):
        raise ValueError(f"unknown case {name!r}: expected fe<N>, fe<N>-lumped, chain<N>, "
                         "dense<N>, uchain<N> or sparse<N>")
    return m.group(1), int(m.group(2)), bool(m.group(3))


def write_model(d, name, n, mass, stiffness, fmt):
    mp, kp = os.path.join(d, f"M_{name}.{fmt}"), os.path.join(d, f"K_{name}.{fmt}")
    if fmt == "mtx":
        scipy.io.mmwrite(mp, sp.coo_matrix(mass), symmetry="symmetric")
        scipy.io.mmwrite(kp, sp.coo_matrix(stiffness), symmetry="symmetric")
    else:
        np.save(mp, np.ascontiguousarray(mass))
        np.save(kp, np.ascontiguousarray(stiffness))
    model = os.path.join(d, f"{name}.toml")
    with open(model, "w") as f:
        f.write(f'name = "{name}"\ncoordinates = {{ count = {n}, prefix = "q" }}\n'
                f'mass_matrix = {{ file = "{os.path.basename(mp)}" }}\n'
                f'stiffness_matrix = {{ file = "{os.path.basename(kp)}" }}\n')
    return mp, kp, model


def plate_mesh(target):
    """(nx, ny) with n = 2·ny·(nx − 1) closest to `target`, elements near square."""
    ny = max(2, round((1 + math.sqrt(1 + target)) / 2))
    nx = 1 + max(1, round(target / (2 * ny)))
    while 2 * ny * (nx - 1) > MAX_DENSE_DOF:
        nx -= 1
    return nx, ny


def fe_plate(target, lumped):
    """(M, K) of the clamped steel plate, scipy sparse, scikit-fem's order."""
    import skfem
    from skfem.helpers import dot
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    nx, ny = plate_mesh(target)
    thickness, density = 0.01, 7850.0
    mesh = skfem.MeshTri.init_tensor(np.linspace(0.0, 1.0, nx), np.linspace(0.0, 0.5, ny))
    basis = skfem.Basis(mesh, skfem.ElementVector(skfem.ElementTriP1()))
    k = skfem.asm(linear_elasticity(*lame_parameters(210e9, 0.3)), basis) * thickness

    @skfem.BilinearForm
    def mass(u, v, w):
        return density * thickness * dot(u, v)

    m = skfem.asm(mass, basis)
    clamped = basis.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
    free = np.setdiff1d(np.arange(k.shape[0]), clamped)
    k = k[free][:, free].tocsr()
    m = m[free][:, free].tocsr()
    if lumped:
        m = sp.diags(np.asarray(m.sum(axis=1)).ravel()).tocsr()
    return m, k


def random_chain(n, seed):
    rng = np.random.default_rng(seed)
    ks = 1000.0 * np.exp(rng.uniform(-1.0, 1.0, n + 1))
    ms = np.exp(rng.uniform(-0.5, 0.5, n))
    k = sp.diags([-ks[1:n], ks[:n] + ks[1:], -ks[1:n]], [-1, 0, 1])
    return sp.diags(ms), k


def dense_pencil(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    k = a @ a.T / n * 1e4
    b = rng.standard_normal((n, n)) * 0.1
    m = np.eye(n) + b @ b.T / n
    # Exactly symmetric whatever kernel made the products.
    return (m + m.T) / 2, (k + k.T) / 2


def uniform_chain(n):
    k = sp.diags([-1000.0 * np.ones(n - 1), 2000.0 * np.ones(n), -1000.0 * np.ones(n - 1)],
                 [-1, 0, 1])
    return sp.identity(n), k


def uniform_chain_eigenvalues(n, count=None):
    j = np.arange(1, (count or n) + 1)
    return 4000.0 * np.sin(j * math.pi / (2 * (n + 1))) ** 2


def chain_reference(m_path, k_path, guess):
    """The eigenvalues of the file's tridiagonal pencil (K − λM) by bisection
    on Sturm counts in extended precision (x87 long double, ε = 5.4e-20),
    started from brackets around `guess` (any solver's values, ascending;
    each bracket is verified by its counts and widened until it holds) and
    halved to 1e-17 relative.

    The count ν(σ) = #{d_i < 0}, d_1 = k_11 − σm_1,
    d_i = (k_ii − σm_i) − k_{i,i−1}²/d_{i−1}, is exact for a matrix within a
    few ε of the data in every entry (Kahan), so each λ_j is found to
    ≈ ε_ext·|x|ᵀ(|K| + λ|M|)|x|/(λ xᵀMx) ≈ ε_ext·λ_max/λ relative: at
    most ≈ 1e-12 for the lowest mode of chain3000, far below the 1e-9
    asked of beatlab and scipy's ≈ 4e-10. Checked at n = 300 against a
    40-digit bisection of the same float64 entries: ≤ 6e-17 on chain300
    (modes 1, 2, 3, 300), ≤ 2.7e-16 on uchain300. (The decimal text of the
    file is not the problem solved: every reader rounds it to float64 first,
    and at n = 300 the lowest eigenvalue of the exact decimals differs from
    that of the float64 entries by 1.2e-13.)"""
    ld = np.longdouble
    if np.finfo(ld).eps > 1e-18:
        raise RuntimeError("chain_reference needs an extended-precision long double (x86-64)")
    k = scipy.io.mmread(k_path).tocsr()
    m = scipy.io.mmread(m_path).tocsr().diagonal().astype(ld)
    diag = k.diagonal().astype(ld)
    off = k.diagonal(-1).astype(ld)
    off2 = off * off
    n = len(diag)
    tiny = ld(np.finfo(np.float64).tiny)

    def count(sigma):
        d = diag[0] - sigma * m[0]
        neg = (d < 0).astype(np.int64)
        for i in range(1, n):
            d = np.where(d == 0, tiny, d)
            d = (diag[i] - sigma * m[i]) - off2[i - 1] / d
            neg += d < 0
        return neg

    guess = np.asarray(guess, dtype=ld)
    idx = np.arange(1, n + 1)
    lo, hi = guess * (1 - ld(1e-6)), guess * (1 + ld(1e-6))
    # Widen each bracket until ν(lo) < j ≤ ν(hi).
    for _ in range(60):
        bad_lo, bad_hi = count(lo) >= idx, count(hi) < idx
        if not bad_lo.any() and not bad_hi.any():
            break
        lo = np.where(bad_lo, lo - (hi - lo) * 4, lo)
        hi = np.where(bad_hi, hi + (hi - lo) * 4, hi)
    else:
        raise RuntimeError("chain_reference: no bracket")
    for _ in range(200):
        # 1e-17 relative is far below any float64 solver's error (≥ ε).
        if ((hi - lo) <= ld(1e-17) * hi).all():
            break
        mid = (lo + hi) / 2
        if not ((mid > lo) & (mid < hi)).any():
            break
        below = count(mid) >= idx
        hi = np.where(below, mid, hi)
        lo = np.where(below, lo, mid)
    return ((lo + hi) / 2).astype(np.float64)


def make(name, d, seed=SEED):
    """Writes case `name` into folder `d`; see the module doc."""
    family, target, lumped = parse(name)
    reference, reference_name = None, None
    if family == "fe":
        m, k = fe_plate(target, lumped)
        fmt, kind = "mtx", f"FE plate, {'lumped' if lumped else 'consistent'} mass"
    elif family == "chain":
        m, k = random_chain(target, seed)
        fmt, kind = "mtx", "random-spring chain, diagonal M"
    elif family == "dense":
        m, k = dense_pencil(target, seed)
        fmt, kind = "npy", "dense SPD pencil"
    else:
        m, k = uniform_chain(target)
        fmt, kind = "mtx", "uniform chain"
        reference, reference_name = uniform_chain_eigenvalues(target), "closed form"
    n = m.shape[0]
    mp, kp, model = write_model(d, name, n, m, k, fmt)
    return {"name": name, "n": n, "kind": kind, "model": model, "M": mp, "K": kp,
            "reference": reference, "reference_name": reference_name}


if __name__ == "__main__":
    import sys

    if len(sys.argv) < 3:
        raise SystemExit("usage: large_cases.py DIR CASE ...   (writes the cases into DIR)")
    os.makedirs(sys.argv[1], exist_ok=True)
    for name in sys.argv[2:]:
        c = make(name, sys.argv[1])
        print(f"{c['model']}: n = {c['n']} ({c['kind']})")
