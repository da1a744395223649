"""Baseline for beatlab's LSCF + LSFD (bench/README.md, "Identification
(frequency domain)"): sdypy-EMA's LSCF poles, its automatic pick of the
stable poles closest to given frequencies (the true ones: the most favourable
pick a user could make), and its LSFD constants, on the same noisy FRFs
beatlab identifies (written by `cargo bench -p beatlab-bench --bench
identify_freq -- DIR`: DIR/<case>.csv and DIR/<case>.truth.json).

    pip install sdypy-EMA
    python3 lscf_sdypy.py DIR CASE [--order 40]

Prints one JSON line: end-to-end time (Model + get_poles +
select_closest_poles + get_constants; best and median of repeats) and the
largest relative frequency and damping errors and the smallest MAC against
the truth. The data are receptance (frf_form='receptance'), the band all
lines, the highest polynomial order that of beatlab's default (40).
"""
import json
import sys
import time
import warnings

import numpy as np
import sdypy.EMA as ema


def load(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    freq = data[:, 0]
    names = [h[:-3] for h in header[1::2]]
    frf = np.array(
        [data[:, 1 + 2 * o] + 1j * data[:, 2 + 2 * o] for o in range(len(names))]
    )
    return freq, frf


def mac(a, b):
    return abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real)


def run(freq, frf, order, approx):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = ema.Model(
            frf=frf,
            freq=freq,
            lower=freq[0],
            upper=freq[-1],
            pol_order_high=order,
            frf_form="receptance",
        )
        m.get_poles(show_progress=False)
        m.select_closest_poles(approx)
        m.get_constants()
    return m


def main():
    args = sys.argv[1:]
    order = 40
    if "--order" in args:
        i = args.index("--order")
        order = int(args[i + 1])
        del args[i : i + 2]
    folder, case = args
    freq, frf = load(f"{folder}/{case}.csv")
    truth = json.load(open(f"{folder}/{case}.truth.json"))["modes"]
    approx = [t["frequency_hz"] for t in truth]
    times = []
    for _ in range(3):
        t = time.perf_counter()
        m = run(freq, frf, order, approx)
        times.append(time.perf_counter() - t)
    times.sort()
    df = dz = 0.0
    mc = 1.0
    for i, t in enumerate(truth):
        df = max(df, abs(m.nat_freq[i] - t["frequency_hz"]) / t["frequency_hz"])
        dz = max(dz, abs(m.nat_xi[i] - t["damping_ratio"]) / t["damping_ratio"])
        shape = np.array([complex(*z) for z in t["shape"]])
        mc = min(mc, mac(m.A[:, i], shape))
    print(
        json.dumps(
            {
                "case": case,
                "tool": "sdypy-EMA",
                "modes_found": len(m.nat_freq),
                "modes_true": len(truth),
                "best_s": times[0],
                "median_s": times[len(times) // 2],
                "max_rel_frequency_error": df,
                "max_rel_damping_error": dz,
                "min_mac": mc,
            }
        )
    )


if __name__ == "__main__":
    main()
