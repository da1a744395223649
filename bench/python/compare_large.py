"""Ratios for large models (bench/README.md, "Dense modes at scale" and
"Large models"): `beatlab modes` on matrix files against scipy doing the
same work, end to end (process start to every file written), with the peak
resident memory of each process (/usr/bin/time -f %M).

Dense cases (large_cases.py: FE plates of scikit-fem with consistent and
lumped mass, a random-spring chain, a dense SPD pencil from .npy, the
uniform chain): every mode,

    beatlab modes MODEL --json --no-shapes --shapes-out S.npy > out.json
    python modes_dense_scipy.py M K out.json S.npy      (eigh, checks, JSON, np.save)

Sparse case sparse<N> (the uniform chain): the lowest 10 modes,
`beatlab modes MODEL --sparse --count 10 --no-shapes --json` against
modes_sparse_scipy.py (eigsh(K, k=10, M=M, sigma=0)).

Before anything is timed, the two results are checked (`agreement`; a case
that fails is reported and nothing of it is timed, and the script exits
non-zero):

- eigenvalues: |λ_b − λ_s| ≤ tol_i = max(1e-9·|λ_s|, min(e_s, 1e-9·λ_max)),
  where e_s = ‖L⁻¹(Kφ_s − λ_sMφ_s)‖₂ (M = LLᵀ, φ_s M-normalised) is
  scipy's own residual bound: some eigenvalue lies within e_s of λ_s. The
  tolerance is relative to each eigenvalue, and to λ_max only for the modes
  where scipy itself is less accurate than 1e-9 relative (counted as
  "fallback");
- with a reference (closed form for uchain/sparse, a bisection in extended
  precision for chain): both sides' largest relative error, beatlab's
  ≤ 1e-9 required;
- shapes, from the two .npy files: each side's normwise backward error
  maxᵢ ‖Kφ − λMφ‖/((‖K‖_F + |λ|‖M‖_F)‖φ‖) and max|ΦᵀMΦ − I|, both
  ≤ 1e-10 required (beatlab's own tolerance is 256·n·ε·κ(M), 2.8e-10 at
  n = 5000 for κ(M) = 1; both are ≈ 1e-16 and 1e-14 in practice), and per mode ‖φ_b ∓ φ_s‖_M against the Davis–Kahan bound
  1.1·(e_b + e_s)/gap + 64nε + 2·max|ΦᵀMΦ − I| (gap = distance to the
  neighbouring eigenvalues), for every mode whose bound is below 0.1; modes
  in tighter clusters are covered by the residual and orthogonality checks.

Then each side runs K times, alternating beatlab and scipy, each run writing
fresh files; the table gives the best wall time, the largest peak RSS, and
scipy's `eigh` alone and its checks (from its own phase times, best of the
runs; scipy without the checks, as the issue first measured it, takes about
its time minus the checks).

usage: compare_large.py [CASE ...] [--quick] [--repeat K] [--threads N]
                        [--keep DIR] [--no-build]
  CASE     fe<N>, fe<N>-lumped, chain<N>, dense<N>, uchain<N>, sparse<N>
           (large_cases.py); default: fe1000 fe1000-lumped fe3000
           fe3000-lumped fe5000 fe5000-lumped chain3000 dense2000
           sparse1000000; `dense` = all of these but the last,
           `sparse` = sparse1000000
  --quick  fe300 fe300-lumped chain300 dense300 uchain300 sparse10000,
           one run each (a check that the script works, not a measurement)
  --repeat K       runs per side (default 3; 1 with --quick)
  --threads N      RAYON_NUM_THREADS, OPENBLAS_NUM_THREADS, OMP_NUM_THREADS
                   for both sides (default: unset, every core)
  --keep DIR       write the cases and outputs into DIR and keep them
  --no-build       use target/release/beatlab as it is
"""
import argparse
import json
import mmap
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy.io
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import large_cases  # noqa: E402

DEFAULT = ["fe1000", "fe1000-lumped", "fe3000", "fe3000-lumped", "fe5000", "fe5000-lumped",
           "chain3000", "dense2000", "sparse1000000"]
QUICK = ["fe300", "fe300-lumped", "chain300", "dense300", "uchain300", "sparse10000"]
EIG_RTOL = 1e-9
ORTH_TOL = 1e-10  # max|ΦᵀMΦ − I| and the normwise backward error
SPARSE_COUNT = 10
EPS = np.finfo(float).eps
EIGENVALUE = re.compile(rb'"eigenvalue":\s*(-?[0-9.]+(?:[eE][-+]?[0-9]+)?)')


def eigenvalues(path):
    """The "eigenvalue" numbers of a JSON file, in order, without parsing the
    rest (beatlab's JSON may still hold the dense M and K: ~0.5 GB at n = 5000)."""
    with open(path, "rb") as f, mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as mm:
        return np.array([float(x) for x in EIGENVALUE.findall(mm)])


def read(path):
    if path.endswith(".npy"):
        return np.load(path)
    return scipy.io.mmread(path).tocsr()


def run(cmd, stdout_path, env):
    """(wall seconds, peak RSS in MB, stderr) of one run of `cmd`."""
    with tempfile.NamedTemporaryFile("r", suffix=".rss") as rss:
        with open(stdout_path, "wb") as out:
            t0 = time.perf_counter()
            r = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss.name, *cmd], stdout=out,
                               stderr=subprocess.PIPE, env=env)
            t = time.perf_counter() - t0
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr.decode()[-2000:]}")
        return t, int(open(rss.name).read().split()[-1]) / 1024, r.stderr.decode()


def remove(*paths):
    for p in paths:
        if os.path.exists(p):
            os.remove(p)


class Side:
    """One solver's eigenvalues and M-normalised shapes, with its residual
    bounds e_i = ‖L⁻¹rᵢ‖₂, normwise backward errors and max|ΦᵀMΦ − I|."""

    def __init__(self, lam, phi, m, k, chol):
        n = len(lam)
        if phi.shape != (n, n):
            raise AssertionError(f"shapes file is {phi.shape}, expected {(n, n)}")
        self.lam, self.phi = lam, phi
        self.mphi = m @ phi
        r = k @ phi - self.mphi * lam
        knorm, mnorm = fro(k), fro(m)
        self.backward = float(np.max(np.linalg.norm(r, axis=0)
                                     / ((knorm + np.abs(lam) * mnorm) * np.linalg.norm(phi, axis=0))))
        g = phi.T @ self.mphi
        g[np.diag_indices_from(g)] -= 1.0
        self.orth = float(np.max(np.abs(g)))
        del g
        self.bound = np.linalg.norm(chol(r), axis=0)


def fro(a):
    return scipy.sparse.linalg.norm(a) if sp.issparse(a) else np.linalg.norm(a)


def cholesky_solver(m):
    """x ↦ L⁻¹x for M = LLᵀ (M diagonal: its square root)."""
    if sp.issparse(m) and m.nnz == m.shape[0] and (m.indices == np.arange(m.shape[0])).all():
        d = np.sqrt(m.diagonal())
        return lambda x: x / d[:, None]
    dense = m.toarray() if sp.issparse(m) else m
    low = scipy.linalg.cholesky(dense, lower=True)
    return lambda x: scipy.linalg.solve_triangular(low, x, lower=True, check_finite=False)


def agreement(case, b_json, b_npy, p_json, p_npy):
    """The checks of the module doc; returns the row of the accuracy table,
    raises AssertionError naming what failed."""
    n = case["n"]
    m, k = read(case["M"]), read(case["K"])
    chol = cholesky_solver(m)
    lb, ls = eigenvalues(b_json), eigenvalues(p_json)
    if len(lb) != n or len(ls) != n:
        raise AssertionError(f"{len(lb)} / {len(ls)} eigenvalues, expected {n}")
    b = Side(lb, np.load(b_npy), m, k, chol)
    s = Side(ls, np.load(p_npy), m, k, chol)
    lam_max = float(np.max(np.abs(ls)))
    d = np.abs(lb - ls)
    tol = np.maximum(EIG_RTOL * np.abs(ls), np.minimum(s.bound, EIG_RTOL * lam_max))
    fallback = int(np.count_nonzero(tol > EIG_RTOL * np.abs(ls)))
    failures = []
    worst = int(np.argmax(d / tol))
    if d[worst] > tol[worst]:
        failures.append(f"eigenvalue {worst + 1}: beatlab {float(lb[worst])!r}, scipy {float(ls[worst])!r}, "
                        f"|Δ| = {d[worst]:.3e} > {tol[worst]:.3e}")
    for name, side in (("beatlab", b), ("scipy", s)):
        if not side.backward <= ORTH_TOL:
            failures.append(f"{name}: normwise backward error {side.backward:.2e} > {ORTH_TOL:g}")
        if not side.orth <= ORTH_TOL:
            failures.append(f"{name}: max|ΦᵀMΦ − I| = {side.orth:.2e} > {ORTH_TOL:g}")
    # Shapes up to sign, where the Davis–Kahan bound resolves them.
    sign = np.sign(np.einsum("ij,ij->j", b.phi, s.mphi))
    diff = b.phi - s.phi * np.where(sign == 0, 1.0, sign)
    dist = np.sqrt(np.maximum(np.einsum("ij,ij->j", diff, m @ diff), 0.0))
    del diff
    gaps = np.full(n, np.inf)
    gaps[1:] = np.minimum(gaps[1:], np.diff(ls))
    gaps[:-1] = np.minimum(gaps[:-1], np.diff(ls))
    dk = 1.1 * (b.bound + s.bound) / gaps
    compared = dk < 0.1
    allowed = dk + 64 * n * EPS + 2 * max(b.orth, s.orth)
    if compared.any():
        j = int(np.argmax(np.where(compared, dist / allowed, 0.0)))
        if dist[j] > allowed[j]:
            failures.append(f"shape {j + 1}: ‖φ_b ∓ φ_s‖_M = {dist[j]:.2e} > {allowed[j]:.2e}")
    ref = {}
    if case["reference"] is not None or case["name"].startswith("chain"):
        t0 = time.perf_counter()
        exact = case["reference"]
        if exact is None:
            exact = large_cases.chain_reference(case["M"], case["K"], ls)
            case["reference_name"] = "bisection, long double"
        for name, lam in (("beatlab", lb), ("scipy", ls)):
            ref[name] = float(np.max(np.abs(lam - exact) / np.abs(exact)))
        ref["seconds"] = time.perf_counter() - t0
        if ref["beatlab"] > EIG_RTOL:
            failures.append(f"beatlab vs {case['reference_name']}: {ref['beatlab']:.2e} > {EIG_RTOL:g}")
    row = {
        "eig_rel_max": float(np.max(d / np.abs(ls))),
        "eig_abs_over_lmax": float(np.max(d) / lam_max),
        "fallback": fallback,
        "kappa_spread": lam_max / float(np.min(np.abs(ls))),
        "backward": (b.backward, s.backward),
        "orth": (b.orth, s.orth),
        "bound_rel": (float(np.max(b.bound / np.abs(lb))), float(np.max(s.bound / np.abs(ls)))),
        "shapes_compared": int(np.count_nonzero(compared)),
        "shape_dist_max": float(np.max(dist[compared])) if compared.any() else float("nan"),
        "reference": ref,
    }
    if failures:
        raise AssertionError("; ".join(failures))
    return row


def sparse_agreement(case, b_json, p_json):
    exact = large_cases.uniform_chain_eigenvalues(case["n"], SPARSE_COUNT)
    out = {}
    for name, path in (("beatlab", b_json), ("scipy", p_json)):
        lam = eigenvalues(path)[:SPARSE_COUNT]
        if len(lam) != SPARSE_COUNT:
            raise AssertionError(f"{name}: {len(lam)} eigenvalues, expected {SPARSE_COUNT}")
        out[name] = float(np.max(np.abs(lam - exact) / exact))
    if out["beatlab"] > 1e-8:
        raise AssertionError(f"beatlab vs closed form: {out['beatlab']:.2e} > 1e-8")
    return {"reference": out}


def phases(stderr):
    m = re.search(r"phases (.*)", stderr)
    return dict(kv.split("=") for kv in m.group(1).split()) if m else {}


def measure(case, exe, d, repeat, env):
    name, sparse = case["name"], case["name"].startswith("sparse")
    b_json, p_json = os.path.join(d, f"{name}.beatlab.json"), os.path.join(d, f"{name}.scipy.json")
    b_npy, p_npy = os.path.join(d, f"{name}.beatlab.npy"), os.path.join(d, f"{name}.scipy.npy")
    if sparse:
        b_cmd = [exe, "modes", case["model"], "--sparse", "--count", str(SPARSE_COUNT),
                 "--no-shapes", "--json"]
        p_cmd = [sys.executable, os.path.join(HERE, "modes_sparse_scipy.py"), case["M"], case["K"],
                 p_json, str(SPARSE_COUNT)]
    else:
        b_cmd = [exe, "modes", case["model"], "--json", "--no-shapes", "--shapes-out", b_npy]
        p_cmd = [sys.executable, os.path.join(HERE, "modes_dense_scipy.py"), case["M"], case["K"],
                 p_json, p_npy]
    # One untimed run each (file cache, and the results to check).
    run(b_cmd, b_json, env)
    run(p_cmd, os.devnull, env)
    acc = sparse_agreement(case, b_json, p_json) if sparse else \
        agreement(case, b_json, b_npy, p_json, p_npy)
    t_b = t_p = float("inf")
    rss_b = rss_p = 0.0
    eigh = chk = float("inf")
    for _ in range(repeat):
        remove(b_json, b_npy)
        t, rss, _ = run(b_cmd, b_json, env)
        t_b, rss_b = min(t_b, t), max(rss_b, rss)
        remove(p_json, p_npy)
        t, rss, err = run(p_cmd, os.devnull, env)
        t_p, rss_p = min(t_p, t), max(rss_p, rss)
        ph = phases(err)
        eigh = min(eigh, float(ph.get("eigh", ph.get("eigsh", "inf"))))
        chk = min(chk, float(ph.get("checks", "nan")))
    size = (os.path.getsize(b_json) / 1e6, os.path.getsize(p_json) / 1e6)
    return {"case": case, "t": (t_b, t_p), "rss": (rss_b, rss_p), "eigh": eigh, "checks": chk,
            "json_mb": size,
            **acc}


def seconds(t):
    return f"{t:.2f} s" if np.isfinite(t) else "—"


def table(rows, repeat):
    print(f"End to end (process start → JSON and shapes written), best of {repeat}; "
          "peak RSS the largest of the runs (/usr/bin/time %M).")
    print()
    print("| case | n | beatlab | scipy | ratio scipy/beatlab | scipy `eigh` alone / its checks | peak RSS beatlab / scipy | RSS ratio | JSON beatlab / scipy |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        c = r["case"]
        (t_b, t_p), (m_b, m_p), (j_b, j_p) = r["t"], r["rss"], r["json_mb"]
        print(f"| {c['name']}: {c['kind']} | {c['n']} | {t_b:.2f} s | {t_p:.2f} s | **{t_p / t_b:.2f}×** "
              f"| {r['eigh']:.2f} s / {seconds(r['checks'])} | {m_b:.0f} MB / {m_p:.0f} MB | {m_b / m_p:.2f} | {j_b:.1f} MB / {j_p:.1f} MB |")
    print()
    print("Agreement, checked before timing (see compare_large.py). Δλ = |λ_beatlab − λ_scipy|; "
          "fallback = modes where scipy's own residual bound exceeds 1e-9·λ (tolerance then "
          "min(bound, 1e-9·λ_max)); residual = normwise backward error; e/λ = largest residual "
          "bound ‖L⁻¹r‖/λ (float64, so ≥ ≈ ε·λ_max/λ); shapes = largest ‖φ_b ∓ φ_s‖_M over the "
          "modes the Davis–Kahan bound resolves.")
    print()
    print("| case | λ_max/λ_min | max Δλ/λ | max Δλ/λ_max | fallback | residual b / s | max\\|ΦᵀMΦ−I\\| b / s | e/λ b / s | shapes (compared) | vs reference: beatlab / scipy |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        c = r["case"]
        ref = r["reference"]
        ref_text = (f"{ref['beatlab']:.1e} / {ref['scipy']:.1e} ({c['reference_name']})"
                    if ref else "—")
        if "eig_rel_max" not in r:
            print(f"| {c['name']} | — | — | — | — | — | — | — | — | {ref_text} |")
            continue
        print(f"| {c['name']} | {r['kappa_spread']:.1e} | {r['eig_rel_max']:.1e} | {r['eig_abs_over_lmax']:.1e} "
              f"| {r['fallback']} of {c['n']} | {r['backward'][0]:.1e} / {r['backward'][1]:.1e} "
              f"| {r['orth'][0]:.1e} / {r['orth'][1]:.1e} | {r['bound_rel'][0]:.1e} / {r['bound_rel'][1]:.1e} "
              f"| {r['shape_dist_max']:.1e} ({r['shapes_compared']} of {c['n']}) | {ref_text} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="*")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int)
    ap.add_argument("--threads", type=int)
    ap.add_argument("--keep")
    ap.add_argument("--no-build", action="store_true")
    a = ap.parse_args()
    names = a.cases or (QUICK if a.quick else DEFAULT)
    aliases = {"dense": DEFAULT[:-1], "sparse": DEFAULT[-1:]}
    names = [x for name in names for x in aliases.get(name, [name])]
    for name in names:
        large_cases.parse(name)
    repeat = a.repeat or (1 if a.quick else 3)
    env = dict(os.environ)
    if a.threads:
        for var in ("RAYON_NUM_THREADS", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
            env[var] = str(a.threads)
    if not a.no_build:
        subprocess.run(["cargo", "build", "-q", "--release", "-p", "beatlab-cli"], cwd=ROOT, check=True)
    exe = os.path.join(ROOT, "target", "release", "beatlab")
    rows, failed = [], []
    with tempfile.TemporaryDirectory() as tmp:
        d = a.keep or tmp
        os.makedirs(d, exist_ok=True)
        for name in names:
            case = large_cases.make(name, d)
            print(f"{name}: n = {case['n']} ({case['kind']})", file=sys.stderr)
            try:
                rows.append(measure(case, exe, d, repeat, env))
            except AssertionError as e:
                print(f"{name}: NOT TIMED, the results disagree: {e}", file=sys.stderr)
                failed.append(name)
            except RuntimeError as e:
                print(f"{name}: NOT TIMED, a run failed: {e}", file=sys.stderr)
                failed.append(name)
    table(rows, repeat)
    if failed:
        print(f"\nNot timed (results disagree or a run failed, see stderr): {', '.join(failed)}")
        sys.exit(1)


if __name__ == "__main__":
    main()
