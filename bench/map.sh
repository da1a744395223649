#!/usr/bin/env bash
# beatlab map vs numpy (closed form) and a scipy.linalg.eigh loop (general path).
# Needs: pip install -r bench/python/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/python/compare_map.py
