"""The largest relative difference of every column of two sweep CSVs.

    python3 sweep_csv_diff.py A.csv B.csv [--max-rel TOL]

Both files must have the same header and row count; numbers are compared as
|a − b| / max(|a|, |b|) (0 where both are equal, including inf = inf),
booleans and integers must be equal. Prints one line per column with the
largest relative difference and the row where it occurs; with --max-rel,
exits 1 when a column exceeds TOL (or a boolean differs).
"""

import argparse
import csv
import math
import sys


def rel(a: float, b: float) -> float:
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    if math.isinf(a) or math.isinf(b) or math.isnan(a) or math.isnan(b):
        return math.inf
    return abs(a - b) / max(abs(a), abs(b))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--max-rel", type=float, default=None)
    args = ap.parse_args()
    with open(args.a, newline="") as fa, open(args.b, newline="") as fb:
        ra, rb = csv.reader(fa), csv.reader(fb)
        ha, hb = next(ra), next(rb)
        if ha != hb:
            print(f"headers differ:\n  {ha}\n  {hb}")
            return 1
        worst = [(0.0, -1)] * len(ha)
        flags = [0] * len(ha)
        rows = 0
        for row_a, row_b in zip(ra, rb, strict=True):
            for j, (x, y) in enumerate(zip(row_a, row_b, strict=True)):
                if x in ("true", "false") or y in ("true", "false"):
                    flags[j] += x != y
                    continue
                d = rel(float(x), float(y))
                if d > worst[j][0]:
                    worst[j] = (d, rows)
            rows += 1
    ok = True
    print(f"{rows} rows, {len(ha)} columns")
    for j, name in enumerate(ha):
        d, at = worst[j]
        extra = f", {flags[j]} rows differ" if flags[j] else ""
        print(f"  {name:>24}: max relative difference {d:.3g}" + (f" (row {at})" if at >= 0 else "") + extra)
        if flags[j] or (args.max_rel is not None and d > args.max_rel):
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
