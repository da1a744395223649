#!/usr/bin/env bash
# beatlab frf vs numpy: end-to-end ratios (paper system, 200-DOF chain).
# Needs: pip install -r bench/python/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/python/compare_frf.py
