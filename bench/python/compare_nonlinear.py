"""Ratios for `beatlab simulate --nonlinear` on the double pendulum against
scipy (see bench/README.md).

Compute: divan medians (bench/benches/nonlinear.rs) against the best of 3
in-process solve_ivp runs. End to end: best of 5 wall-clock runs, process
start to the CSV written. Agreement: the two trajectories over the first
5 s (before chaos amplifies the 1e-11 tolerances beyond comparison), and both
energy drifts.
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from divan_parse import run_divan  # noqa: E402
from timing import wall  # noqa: E402


def main():
    subprocess.run(["cargo", "build", "-q", "--release"], cwd=ROOT, check=True)
    rust = run_divan("nonlinear", ROOT)
    py = json.loads(subprocess.run([sys.executable, os.path.join(HERE, "double_pendulum_scipy.py")],
                                   capture_output=True, text=True, check=True).stdout)
    exe = os.path.join(ROOT, "target", "release", "beatlab")
    model = os.path.join(ROOT, "models", "double-pendulum.toml")
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "b")
        args = [exe, "simulate", model, "--nonlinear", "--x0", "2,2.5", "--duration", "20",
                "--dt", "1 ms", "--rtol", "1e-11", "--atol", "1e-13", "--out", out]
        summary = json.loads(subprocess.run([*args, "--json"], capture_output=True, text=True,
                                            check=True).stdout)
        py_csv = os.path.join(d, "py.csv")
        py_cmd = [sys.executable, os.path.join(HERE, "double_pendulum_scipy.py"), "--csv", py_csv]
        subprocess.run(py_cmd, check=True)
        b = np.loadtxt(os.path.join(out, "response.csv"), delimiter=",", skiprows=1)
        p = np.loadtxt(py_csv, delimiter=",", skiprows=1)
        early = b[:, 0] <= 5.0
        agree = float(np.abs(b[early, 1:3] - p[early, 1:3]).max())
        assert agree < 1e-6, f"trajectories differ by {agree} rad in the first 5 s"
        e2e_b = wall(args, out=out)
        e2e_p = wall(py_cmd, n=3, out=py_csv)
    t_b = rust["double_pendulum_20s_rtol_1e11"]["median_s"]
    t_p = py["dop853_seconds"]
    print(f"agreement: max |θ_beatlab − θ_scipy| over 0–5 s = {agree:.1e} rad")
    print(f"energy drift: beatlab {summary['energy']['max_relative_drift']:.1e}, "
          f"scipy {py['max_relative_energy_drift']:.1e}; evaluations: beatlab "
          f"{summary['stats']['evaluations']} (rk45), scipy nfev {py['dop853_nfev']} (DOP853)")
    print(f"one acceleration (tape + 2×2 Cholesky): "
          f"{rust['double_pendulum_acceleration']['median_s'] * 1e9:.0f} ns")
    print("| double pendulum, 20 s, 20 001 samples | beatlab | scipy | ratio |")
    print("|---|---|---|---|")
    print(f"| compute (beatlab: whole run with energies and spectra) | {t_b * 1e3:.2f} ms | "
          f"{t_p * 1e3:.0f} ms | {t_p / t_b:.0f}× |")
    print(f"| end to end (start → CSV written) | {e2e_b * 1e3:.1f} ms | {e2e_p * 1e3:.0f} ms | "
          f"**{e2e_p / e2e_b:.0f}×** |")


if __name__ == "__main__":
    main()
