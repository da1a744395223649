"""Ratio for `beatlab tune --tolerance` (the Monte Carlo of 10^6 samples)
against numpy batched (see bench/README.md).

The paper's system with c1, c2, c3 = 5 % (uniform), 10^6 samples: beatlab
end to end (process start to the JSON printed: sampling, the quantities by
the batched closed form with their self-checks, mean, std, seven exact
quantiles and a histogram per quantity, first order and the worst case over
the box; the samples themselves are not written) against tolerance_numpy.py
end to end (python start, numpy import, sampling, the batched closed form —
and, second row, batched np.linalg.eigvalsh — mean, std, five quantiles,
histograms). Best of 5 wall-clock runs each.
The generators differ, so the results are compared statistically: each
mean within 5 standard errors of the difference, each std within 1 %.

usage: python3 bench/python/compare_tolerance.py [N]
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EXE = os.path.join(ROOT, "target", "release", "beatlab")
sys.path.insert(0, HERE)
from timing import wall  # noqa: E402


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "beatlab-cli"], cwd=ROOT, check=True)
    rs = [EXE, "tune", "paper", "--tolerance", "c1=5%", "--tolerance", "c2=5%", "--tolerance", "c3=5%",
          "--distribution", "uniform", "--samples", str(n), "--seed", "1", "--json"]
    r = json.loads(subprocess.run(rs, check=True, capture_output=True, text=True).stdout)
    rows = []
    for flag in ([], ["--eigh"]):
        py = [sys.executable, os.path.join(HERE, "tolerance_numpy.py"), str(n), "1", *flag]
        p = json.loads(subprocess.run(py, check=True, capture_output=True, text=True).stdout)
        for q, name in zip(r["frequencies_hz"] + [r["beat_period_s"]], ["f1", "f2", "T_b"]):
            mc, pq = q["monte_carlo"], p["quantities"][name]
            se = mc["std"] / n ** 0.5
            assert abs(mc["mean"] - pq["mean"]) <= 5 * 2 ** 0.5 * se, (name, mc["mean"], pq["mean"])
            assert abs(mc["std"] - pq["std"]) <= 0.01 * pq["std"], (name, mc["std"], pq["std"])
        rows.append((flag, wall(py), p["seconds"]))
    t_rs = wall(rs)
    print(f"| Monte Carlo, {n} samples, paper's system (3 parameters) | beatlab | numpy | ratio | numpy compute only |")
    print("|---|---|---|---|---|")
    for flag, t_np, compute in rows:
        how = "batched eigvalsh" if flag else "batched closed form"
        print(f"| numpy {how} | {t_rs * 1e3:.0f} ms | {t_np * 1e3:.0f} ms | {t_np / t_rs:.1f}× | {compute * 1e3:.0f} ms |")


if __name__ == "__main__":
    main()
