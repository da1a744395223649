"""Baseline for beatlab's LSCF + LSFD (bench/README.md, "Identification
(frequency domain)"): sdypy-EMA's LSCF poles, the stable poles (its own
stability test) nearest to the true frequencies (an oracle pick, the most
favourable to sdypy; see `pick_closest_stable`), and its LSFD constants, on the same noisy FRFs
beatlab identifies (written by `cargo bench -p beatlab-bench --bench
identify_freq -- DIR`: DIR/<case>.csv and DIR/<case>.truth.json).

    pip install sdypy-EMA
    python3 lscf_sdypy.py DIR CASE [--order 40]

Prints one JSON line: end-to-end time (Model + get_poles +
the pick + get_constants; best and median of repeats) and the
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
        pick_closest_stable(m, approx)
        m.get_constants()
    return m


def pick_closest_stable(m, approx):
    """sdypy's `select_closest_poles` without its window search: that
    search's windows are whole hertz (f_window // i, at least 2 Hz), wider
    than these modes' spacing, and it drifts to a zero entry (f = 0 picked).
    This keeps its stability test (`stabilization._stabilization`, default
    tolerances 0.1 % and 5 %) and picks, for each true frequency, the stable
    pole nearest to it at any order: an oracle pick, the most favourable to
    sdypy."""
    from sdypy.EMA import stabilization

    fn, xi, test_fn, test_xi = stabilization._stabilization(
        m.all_poles, m.n_bands * m.pol_order_high, err_fn=0.001, err_xi=0.05
    )
    ok = (test_fn > 0) & (test_xi > 0) & (xi > 0)
    f_stable = np.where(ok, fn, np.inf)
    pole_ind, nat_freq, nat_xi = [], [], []
    for fr in approx:
        k = np.unravel_index(np.argmin(np.abs(f_stable - fr)), f_stable.shape)
        target = -xi[k] * 2 * np.pi * fn[k] + 1j * 2 * np.pi * fn[k] * np.sqrt(1 - xi[k] ** 2)
        j = np.argmin(np.abs(m.all_poles[k[1]] - target))
        pole_ind.append([k[1], j])
        nat_freq.append(fn[k])
        nat_xi.append(xi[k])
    m.pole_ind = np.asarray(pole_ind, dtype=int)
    m.nat_freq = np.asarray(nat_freq)
    m.nat_xi = np.asarray(nat_xi)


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
