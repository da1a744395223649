"""Ratios for time-domain identification (ERA, SSI-cov) against a textbook
numpy/scipy implementation (see bench/README.md, "Identification (time
domain)").

Data: identify_data.py's 10⁶ × 8 records (an 8-DOF chain at 200 Hz, 40 dB),
written once to DIR (default /tmp/beatlab-identify-bench). End to end: best
wall-clock from process start to the modes printed as JSON — beatlab's
`identify_npy` bench binary (`facade::identify`, the CLI's path minus the
argument parsing) and `era_numpy.py` (Python start-up and imports
included; one run of it, the best of --runs of beatlab's). Accuracy: for every true mode, the nearest identified one:
the largest relative frequency and damping errors, and how many of the 8
modes each found (a mode counts when within 1 % in frequency).

    python3 compare_identify.py [free|ambient|all] [--runs N] [--dir DIR] [--samples N]
"""
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from timing import wall  # noqa: E402


def arg(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def accuracy(modes, truth):
    ef, ez, found = 0.0, 0.0, 0
    for f, z in zip(truth["frequency_hz"], truth["damping_ratio"]):
        if not modes:
            break
        g = min(modes, key=lambda m: abs(m["frequency_hz"] - f))
        if abs(g["frequency_hz"] - f) <= 0.01 * f:
            found += 1
            ef = max(ef, abs(g["frequency_hz"] - f) / f)
            ez = max(ez, abs(g["damping_ratio"] - z) / z)
    return found, ef, ez


def main():
    case = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "all"
    runs = int(arg("--runs", "3"))
    d = arg("--dir", "/tmp/beatlab-identify-bench")
    samples = arg("--samples", str(10**6))
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "beatlab-bench", "--bin", "identify_npy"],
                   cwd=ROOT, check=True)
    exe = os.path.join(ROOT, "target", "release", "identify_npy")
    if not os.path.exists(os.path.join(d, "truth.json")) or arg("--samples", None):
        subprocess.run([sys.executable, os.path.join(HERE, "identify_data.py"), d, "--samples", samples],
                       check=True)
    truth = json.load(open(os.path.join(d, "truth.json")))
    rate = str(truth["rate_hz"])
    cases = [("free decay, ERA", "free.npy", "era"), ("ambient, SSI-cov", "ambient.npy", "ssi-cov")]
    rows = []
    for name, file, method in cases:
        if case != "all" and not file.startswith(case):
            continue
        record = os.path.join(d, file)
        b_cmd = [exe, record, rate, method]
        p_cmd = [sys.executable, os.path.join(HERE, "era_numpy.py"), record, rate, method]
        b = json.loads(subprocess.run(b_cmd, check=True, capture_output=True, text=True).stdout)
        t0 = time.perf_counter()
        p = json.loads(subprocess.run(p_cmd, check=True, capture_output=True, text=True).stdout)
        t_p = time.perf_counter() - t0  # one run: ~1 min and 2.5 GB each
        t_b = wall(b_cmd, n=runs)
        rows.append((name, t_b, t_p, accuracy(b["modes"], truth), accuracy(p["modes"], truth)))
    print("| record (10⁶ × 8) | beatlab | numpy/scipy | ratio | beatlab: modes, max δf, max δζ "
          "| numpy/scipy: modes, max δf, max δζ |")
    print("|---|---|---|---|---|---|")
    for name, t_b, t_p, ab, ap in rows:
        print(f"| {name} | {t_b:.2f} s | {t_p:.2f} s | {t_p / t_b:.0f}× | "
              f"{ab[0]}/8, {ab[1]:.1e}, {ab[2]:.1e} | {ap[0]}/8, {ap[1]:.1e}, {ap[2]:.1e} |")


if __name__ == "__main__":
    main()
