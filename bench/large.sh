#!/usr/bin/env bash
# beatlab modes on large models vs scipy: dense n = 1000 and sparse n = 10⁶,
# end to end with peak memory. Needs: pip install -r bench/python/requirements.txt
# usage: bench/large.sh [dense|sparse]   (both by default)
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/python/compare_large.py "$@"
