#!/usr/bin/env bash
# beatlab modes on large models vs scipy, end to end with peak memory (issue 26):
# FE plates of scikit-fem (consistent and lumped mass) at n ≈ 1000, 3000, 5000,
# a random-spring chain n = 3000, a dense SPD pencil n = 2000 from .npy (every
# mode, --no-shapes --shapes-out S.npy), and the sparse chain n = 10⁶ (lowest
# 10 modes). Results are checked against each other (and a reference where
# one exists) before anything is timed.
# Needs: pip install -r bench/python/requirements.txt (or PYTHON=/path/to/venv/bin/python)
# usage: bench/large.sh [CASE ...] [--quick] [--repeat K] [--threads N] [--keep DIR]
#   e.g. bench/large.sh fe3000 dense2000      bench/large.sh --quick
#   (see bench/python/compare_large.py for the cases and the checks)
set -euo pipefail
cd "$(dirname "$0")/.."
"${PYTHON:-python3}" bench/python/compare_large.py "$@"
