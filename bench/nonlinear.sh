#!/usr/bin/env bash
# beatlab simulate --nonlinear (double pendulum) vs scipy: compute and end-to-end ratios.
# Needs: pip install -r bench/python/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/python/compare_nonlinear.py
