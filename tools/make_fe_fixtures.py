#!/usr/bin/env python3
"""A real finite-element pencil for the dense modal path (issue 24, items 21–22).

A plane-strain steel cantilever, L = 1 m long and H = 0.1 m deep, meshed
with P1 triangles (scikit-fem, MeshTri.init_tensor: nx × ny rectangles, each
cut in two), clamped on x = 0, in SI units: E = 200e9 Pa, ν = 0.3,
ρ = 7850 kg/m³, unit thickness. K is the linear-elasticity stiffness (N/m),
M the consistent mass (kg); the 2·nx·(ny + 1) coordinates are the free
nodal displacements. Eigenvalues are k² = ω² (rad²/s²).

Writes, into crates/beatlab-tests/tests/fixtures/fe_cantilever/ (or --out DIR):

- K.mtx, M.mtx: Matrix Market `coordinate real symmetric` (lower triangle,
  values printed with repr, which round-trips), of the symmetrised matrices
  ½(A + Aᵀ) (the assembly is symmetric to rounding);
- cantilever.toml: the model (`coordinates = { count = n }` and the files);
- reference.json: n, scipy.linalg.eigh(K, M)'s eigenvalues (LAPACK dsygvd,
  of the matrices exactly as written: they are read back first), its
  largest normwise backward error ‖Kφ − k²Mφ‖/((‖K‖_F + k²‖M‖_F)‖φ‖),
  κ₂(M), and the mesh.

The committed fixture is the default nx = 30, ny = 3 (n = 240). Larger ones
for measurements (not committed): --nx 40 --ny 5 (n = 480), --nx 80
--ny 11 (n = 1920).

Regenerate (from the repository root):
    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install numpy scipy scikit-fem
    /tmp/venv/bin/python tools/make_fe_fixtures.py
"""
import argparse
import json
import os

import numpy as np
import scipy.linalg as sl
import scipy.sparse as sp
from skfem import Basis, BilinearForm, ElementTriP1, ElementVector, MeshTri, asm
from skfem.helpers import dot
from skfem.models.elasticity import linear_elasticity

OUT = os.path.join(os.path.dirname(__file__), "..", "crates", "beatlab-tests", "tests", "fixtures", "fe_cantilever")
LENGTH_M, DEPTH_M = 1.0, 0.1
YOUNG_PA, POISSON, DENSITY = 200e9, 0.3, 7850.0


def cantilever(nx, ny):
    mesh = MeshTri.init_tensor(np.linspace(0, LENGTH_M, nx + 1), np.linspace(0, DEPTH_M, ny + 1))
    basis = Basis(mesh, ElementVector(ElementTriP1()))
    # Plane strain: the Lamé parameters of the material itself.
    lam = YOUNG_PA * POISSON / ((1 + POISSON) * (1 - 2 * POISSON))
    mu = YOUNG_PA / (2 * (1 + POISSON))
    k = asm(linear_elasticity(lam, mu), basis)

    @BilinearForm
    def mass(u, v, w):
        return DENSITY * dot(u, v)

    m = asm(mass, basis)
    clamped = basis.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
    free = np.setdiff1d(np.arange(basis.N), clamped)
    return k[free][:, free].tocsr(), m[free][:, free].tocsr()


def symmetric(a):
    a = (0.5 * (a + a.T)).tocsr()
    a.eliminate_zeros()
    return a


def write_mtx(path, a, comment):
    lower = sp.tril(a).tocoo()
    order = np.lexsort((lower.row, lower.col))  # by column, then row
    with open(path, "w") as f:
        f.write("%%MatrixMarket matrix coordinate real symmetric\n")
        f.write(f"% {comment}\n")
        f.write(f"{a.shape[0]} {a.shape[1]} {lower.nnz}\n")
        for k in order:
            f.write(f"{lower.row[k] + 1} {lower.col[k] + 1} {float(lower.data[k])!r}\n")


def read_mtx(path):
    rows, cols, vals = [], [], []
    with open(path) as f:
        lines = [line for line in f if not line.startswith("%")]
    n = int(lines[0].split()[0])
    for line in lines[1:]:
        i, j, v = line.split()
        rows.append(int(i) - 1)
        cols.append(int(j) - 1)
        vals.append(float(v))
    a = np.zeros((n, n))
    for i, j, v in zip(rows, cols, vals):
        a[i, j] = v
        a[j, i] = v
    return a


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nx", type=int, default=30)
    ap.add_argument("--ny", type=int, default=3)
    ap.add_argument("--out", default=OUT)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    k, m = cantilever(args.nx, args.ny)
    k, m = symmetric(k), symmetric(m)
    n = k.shape[0]
    mesh = f"plane-strain steel cantilever {LENGTH_M} m x {DEPTH_M} m, {args.nx} x {args.ny} x 2 P1 triangles, n = {n}"
    write_mtx(os.path.join(args.out, "K.mtx"), k, f"stiffness (N/m) of a {mesh}")
    write_mtx(os.path.join(args.out, "M.mtx"), m, f"consistent mass (kg) of a {mesh}")
    with open(os.path.join(args.out, "cantilever.toml"), "w") as f:
        f.write(f"# {mesh}; written by tools/make_fe_fixtures.py\n")
        f.write("name = \"fe-cantilever\"\n")
        f.write(f"coordinates = {{ count = {n} }}\n")
        f.write("mass_matrix = { file = \"M.mtx\" }\n")
        f.write("stiffness_matrix = { file = \"K.mtx\" }\n")
    kd = read_mtx(os.path.join(args.out, "K.mtx"))
    md = read_mtx(os.path.join(args.out, "M.mtx"))
    w, v = sl.eigh(kd, md)
    kn, mn = np.linalg.norm(kd), np.linalg.norm(md)
    r = kd @ v - (md @ v) * w
    backward = max(
        np.linalg.norm(r[:, j]) / ((kn + abs(w[j]) * mn) * np.linalg.norm(v[:, j])) for j in range(n)
    )
    me = np.linalg.eigvalsh(md)
    ref = {
        "description": mesh,
        "n": n,
        "nx": args.nx,
        "ny": args.ny,
        "eigenvalues": [float(x) for x in w],
        "scipy_backward_error_max": float(backward),
        "mass_condition": float(me[-1] / me[0]),
        "generator": "tools/make_fe_fixtures.py (scikit-fem P1, scipy.linalg.eigh)",
    }
    with open(os.path.join(args.out, "reference.json"), "w") as f:
        json.dump(ref, f, indent=1)
        f.write("\n")
    print(f"n = {n}: k² from {w[0]:.6e} to {w[-1]:.6e}, kappa(M) = {ref['mass_condition']:.3g}, "
          f"scipy backward error {backward:.2e}")


if __name__ == "__main__":
    main()
