"""Ratios for `beatlab simulate` against scipy (see bench/README.md).

Compute time: divan medians (bench/benches/simulate.rs) against the best of
several in-process runs of simulate_scipy.py. End to end: best of 5 wall-clock
runs of each command, from process start to the CSV written.
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from divan_parse import run_divan  # noqa: E402
from timing import wall  # noqa: E402


def main():
    subprocess.run(["cargo", "build", "-q", "--release"], cwd=ROOT, check=True)
    rust = run_divan("simulate", ROOT)
    py = json.loads(subprocess.run([sys.executable, os.path.join(HERE, "simulate_scipy.py")],
                                   capture_output=True, text=True, check=True).stdout)
    exe = os.path.join(ROOT, "target", "release", "beatlab")
    with tempfile.TemporaryDirectory() as d:
        args = ["simulate", "--duration", "10", "--dt", "0.1 ms", "--out", d]
        r_exact = json.loads(subprocess.run([exe, *args, "--json"], capture_output=True, text=True, check=True).stdout)
        # beatlab's exact response against numpy's independent modal superposition
        # (scipy.linalg.eigh, vectorised), over all 100 001 samples of x1, x2.
        import numpy as np
        import simulate_scipy
        xs = np.loadtxt(os.path.join(d, "response.csv"), delimiter=",", skiprows=1, usecols=(1, 2))
        xe = simulate_scipy.exact()[0]
        exact_err = float(np.abs(xs - xe).max() / np.abs(xe).max())
        r_rk = json.loads(subprocess.run([exe, *args, "--method", "rk45", "--rtol", "1e-10", "--json"],
                                         capture_output=True, text=True, check=True).stdout)
        fresh = os.path.join(d, "e2e")
        args = ["simulate", "--duration", "10", "--dt", "0.1 ms", "--out", fresh]
        py_csv = os.path.join(d, "py.csv")
        py_cmd = [sys.executable, os.path.join(HERE, "simulate_scipy.py"), "--csv", py_csv]
        e2e_exact = wall([exe, *args], out=fresh)
        e2e_rk = wall([exe, *args, "--method", "rk45", "--rtol", "1e-10"], out=fresh)
        e2e_py = wall(py_cmd, n=3, out=py_csv)
        # The same, replacing the files of the previous run.
        rep_exact = wall([exe, *args])
        rep_py = wall(py_cmd, n=3)
    t_py = py["dop853_seconds"]
    rows = [
        ("exact, 1e5 samples (fresh buffers)", rust["exact_1e5"]["median_s"], t_py, exact_err),
        ("exact, 1e5 samples (reused buffer)", rust["exact_1e5_reused_buffer"]["median_s"], t_py, exact_err),
        ("rk45 rtol 1e-10, 1e5 samples", rust["rk45_rtol_1e10_1e5"]["median_s"], t_py, r_rk["max_error_vs_exact"]),
    ]
    print("beatlab error of `exact` = max |x_beatlab - x_numpy_modal| / max |x| over all samples;")
    print("of rk45 = its own report against beatlab's exact.")
    print("| compute | beatlab | scipy DOP853 | ratio | beatlab error vs exact | scipy error vs exact |")
    print("|---|---|---|---|---|---|")
    for name, t_r, t_p, err in rows:
        print(f"| {name} | {t_r * 1e3:.3f} ms | {t_p * 1e3:.1f} ms | {t_p / t_r:.0f}× | {err:.1e} | {py['dop853_max_error_vs_exact']:.1e} |")
    print()
    print("| end to end (start → CSV written) | beatlab | python (scipy + savetxt) | ratio |")
    print("|---|---|---|---|")
    print(f"| exact | {e2e_exact * 1e3:.1f} ms | {e2e_py * 1e3:.0f} ms | {e2e_py / e2e_exact:.0f}× |")
    print(f"| rk45 rtol 1e-10 | {e2e_rk * 1e3:.1f} ms | {e2e_py * 1e3:.0f} ms | {e2e_py / e2e_rk:.0f}× |")
    print(f"| exact, replacing the previous run's files | {rep_exact * 1e3:.1f} ms | {rep_py * 1e3:.0f} ms | {rep_py / rep_exact:.0f}× |")
    print()
    print(f"numpy vectorised modal superposition (same 1e5 samples): {py['numpy_exact_seconds'] * 1e3:.2f} ms, "
          f"{py['numpy_exact_seconds'] / rust['exact_1e5']['median_s']:.0f}x beatlab exact")
    print(f"exact energy drift {r_exact['energy']['max_relative_drift']:.1e}; scipy DOP853 nfev {py['dop853_nfev']}, "
          f"beatlab rk45 evaluations {r_rk['stats']['evaluations']}")


if __name__ == "__main__":
    main()
