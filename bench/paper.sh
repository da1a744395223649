#!/usr/bin/env bash
# `beatlab paper` vs its numpy/scipy/matplotlib baseline
# (bench/python/paper_matplotlib.py): end-to-end wall clock, process start to
# last file written, median of RUNS (default 3) runs each, interleaved; then a
# check that the headline numbers of both results.json agree.
# Needs: pip install -r bench/python/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."

cargo build --release -p beatlab-cli

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

python3 - "$TMP" "${RUNS:-3}" <<'EOF'
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

tmp, runs = sys.argv[1], int(sys.argv[2])
cmds = {
    "beatlab paper": ["target/release/beatlab", "paper", "--out", f"{tmp}/rs"],
    "python (numpy/scipy/matplotlib)": ["python3", "bench/python/paper_matplotlib.py", f"{tmp}/py"],
}
times = {name: [] for name in cmds}
for _ in range(runs):
    for name, cmd in cmds.items():
        shutil.rmtree(cmd[-1], ignore_errors=True)
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        times[name].append(time.perf_counter() - t0)

med = {name: statistics.median(t) for name, t in times.items()}
print(f"end-to-end wall clock, median of {runs} runs ({os.cpu_count()} CPUs):")
for name, t in times.items():
    print(f"  {name:<32} {med[name]:8.3f} s   [{' '.join(f'{v:.3f}' for v in t)}]")
rs_t, py_t = med.values()
print(f"  {'ratio python/beatlab':<32} {py_t / rs_t:8.1f} x")

rs = json.load(open(f"{tmp}/rs/results.json"))
py = json.load(open(f"{tmp}/py/results.json"))


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


failed = []


def check(label, get, tol, hard=True):
    a, b = get(rs), get(py)
    r = rel(a, b)
    ok = r <= tol
    if hard and not ok:
        failed.append(label)
    tag = ("ok  " if ok else "FAIL") if hard else ("info" if ok else "diff")
    print(f"  {tag} {label:<34} beatlab {a:<22.16g} python {b:<22.16g} rel {r:.1e} (tol {tol:g})")


print("agreement of results.json:")
check("ω1 (rad/s)", lambda d: d["modes"]["modes"][0]["omega_rad_s"], 1e-9)
check("ω2 (rad/s)", lambda d: d["modes"]["modes"][1]["omega_rad_s"], 1e-9)
check("T_b (s)", lambda d: d["modes"]["beat_period_s"], 1e-9)
n_rs, n_py = len(rs["map"]["coalescence"]), len(py["map"]["coalescence"])
if n_rs != n_py or n_rs == 0:
    failed.append("coalescence count")
    print(f"  FAIL coalescence points: beatlab {n_rs}, python {n_py}")
else:
    check("coalescence c1 (N/m)", lambda d: d["map"]["coalescence"][0]["x"], 1e-6)
    check("coalescence c2 (N/m)", lambda d: d["map"]["coalescence"][0]["y"], 1e-6)
# Further numbers, reported but not enforced.
check("map min T_b (s)", lambda d: d["map"]["min"], 1e-9, hard=False)
check("map longest finite T_b (s)", lambda d: d["map"]["max_finite"], 1e-9, hard=False)
check("FFT peak x1/f1 (Hz)", lambda d: d["simulation"]["spectrum_peaks"][0]["frequency_hz"], 1e-9,
      hard=False)
for i, m in enumerate(["verlet", "newmark", "rk45"]):
    check(f"{m} max error vs exact", lambda d, i=i: d["integrators"][i]["max_error_vs_exact"],
          1e-6 if m != "rk45" else 1e-3, hard=False)
check("c3 veering, min-gap c3 (N/m)",
      lambda d: d["sweeps"][0]["veering"][0]["min_gap_value"], 1e-6, hard=False)
same = [c["verdict"] for c in rs["claims"]] == [c["verdict"] for c in py["claims"]]
print(f"  {'info' if same else 'diff'} claim verdicts identical: {same}")
if failed:
    sys.exit(f"results disagree: {', '.join(failed)}")
EOF
