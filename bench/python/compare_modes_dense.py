"""In-process ratios of the dense modal analysis at n ≈ 1000 (issue 26;
bench/README.md, "Dense modes at scale"): the divan bench
bench/benches/modes_dense.rs against scipy.linalg.eigh in one Python
process, on the same matrix files (large_cases.py: fe<N>, fe<N>-lumped,
dense<N>, N = 1000 by default), without process start-up, file reading or
output. The bench reads them as fe.toml, fe-lumped.toml and dense.toml.

beatlab (divan medians of 5 samples):
  ModalAnalysis::new   solve + every self-check + the relative-accuracy certificate
  Study::modes         the same from the model (assembly of M, K) to the result, no shapes
scipy (best of --repeat calls, after one untimed warm-up call, which on a
busy machine pays ~1 s for OpenBLAS's threads):
  eigh                 scipy.linalg.eigh(K, M) alone
  eigh + checks        with the self-checks of modes_dense_scipy.py (the same work)

usage: compare_modes_dense.py [--size N] [--repeat K] [--write-only] [--data DIR]
  --size N      the target n (default 1000; 300 for a quick check)
  --write-only  write the matrices (into DIR, default $BEATLAB_BENCH_DATA or
                target/bench-data/modes-dense) and stop: `cargo bench -p
                beatlab-bench --bench modes_dense` then reads them
"""
import argparse
import os
import re
import subprocess
import sys
import time

import scipy.linalg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import large_cases  # noqa: E402
from modes_dense_scipy import checks, read  # noqa: E402

ROLES = {"fe": "fe{}", "fe-lumped": "fe{}-lumped", "dense": "dense{}"}
UNITS = {"ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}
TIME = r"([\d.]+)\s*(ns|µs|us|ms|s)"


def divan(env):
    """{"group/case": median seconds} of the modes_dense bench."""
    out = subprocess.run(["cargo", "bench", "-q", "-p", "beatlab-bench", "--bench", "modes_dense"],
                         cwd=ROOT, env=env, capture_output=True, text=True, check=True).stdout
    result, groups = {}, []
    for line in out.splitlines():
        m = re.match(r"^([│├╰─\s]*)([A-Za-z0-9_.-]+)(.*)$", line)
        if not m:
            continue
        depth, name, rest = len(m.group(1)), m.group(2), m.group(3)
        groups = [(d, g) for d, g in groups if d < depth]
        times = re.findall(TIME, rest)
        if len(times) >= 3:
            value, unit = times[2]  # fastest │ slowest │ median │ mean
            # The first group is the bench's own name (modes_dense).
            result["/".join([g for _, g in groups][1:] + [name])] = float(value) * UNITS[unit]
        else:
            groups.append((depth, name))
    return result


def best(f, repeat):
    f()  # warm-up (thread pools, first touch)
    t = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t = min(t, time.perf_counter() - t0)
    return t


def write(size, d):
    """The cases at `size`, each also as ROLE.toml (the names the bench reads)."""
    cases = {}
    for role, pattern in ROLES.items():
        c = large_cases.make(pattern.format(size), d)
        with open(c["model"]) as src, open(os.path.join(d, f"{role}.toml"), "w") as dst:
            dst.write(src.read())
        cases[role] = c
    return cases


def scipy_times(case, repeat):
    m, m_sp = read(case["M"])
    k, k_sp = read(case["K"])

    def eigh_only():
        scipy.linalg.eigh(k, m)

    def eigh_checks():
        w2, phi = scipy.linalg.eigh(k, m)
        checks(m, k, m_sp, k_sp, w2, phi)

    return best(eigh_only, repeat), best(eigh_checks, repeat)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--write-only", action="store_true")
    ap.add_argument("--data", default=os.environ.get(
        "BEATLAB_BENCH_DATA", os.path.join(ROOT, "target", "bench-data", "modes-dense")))
    a = ap.parse_args()
    os.makedirs(a.data, exist_ok=True)
    cases = write(a.size, a.data)
    if a.write_only:
        names = ", ".join(f"{role}.toml = {c['name']} (n = {c['n']})" for role, c in cases.items())
        print(f"wrote {names} into {a.data}")
        return
    env = dict(os.environ, BEATLAB_BENCH_DATA=a.data)
    rust = divan(env)
    print(f"In process, n ≈ {a.size}: divan median of 5 (beatlab) against the best of {a.repeat} "
          "(scipy, after a warm-up call).")
    print()
    print("| case | n | `ModalAnalysis::new` | `Study::modes` | scipy `eigh` | scipy `eigh` + checks | ratio eigh / ModalAnalysis | ratio (eigh + checks) / ModalAnalysis |")
    print("|---|---|---|---|---|---|---|---|")
    for role, c in cases.items():
        t_eigh, t_checks = scipy_times(c, a.repeat)
        t_ma = rust.get(f"modal_analysis/{role}", float("nan"))
        t_sm = rust.get(f"study_modes/{role}", float("nan"))
        print(f"| {c['name']}: {c['kind']} | {c['n']} | {t_ma * 1e3:.0f} ms | {t_sm * 1e3:.0f} ms "
              f"| {t_eigh * 1e3:.0f} ms | {t_checks * 1e3:.0f} ms | **{t_eigh / t_ma:.2f}×** "
              f"| {t_checks / t_ma:.2f}× |")


if __name__ == "__main__":
    main()
