"""Run a divan benchmark and return {name: median_seconds}."""
import re
import subprocess

UNITS = {"ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def run_divan(bench, cwd):
    out = subprocess.run(["cargo", "bench", "-q", "-p", "beatlab-bench", "--bench", bench],
                         cwd=cwd, capture_output=True, text=True, check=True).stdout
    result = {}
    for line in out.splitlines():
        m = re.match(r"^[│├╰─\s]*([A-Za-z0-9_]+)\s+([\d.]+)\s*(ns|µs|us|ms|s)\s+│\s+([\d.]+)\s*(ns|µs|us|ms|s)\s+│\s+([\d.]+)\s*(ns|µs|us|ms|s)", line)
        if m:
            result[m.group(1)] = {"fastest_s": float(m.group(2)) * UNITS[m.group(3)],
                                  "median_s": float(m.group(6)) * UNITS[m.group(7)]}
    return result
