#!/usr/bin/env bash
# beatlab sweep vs numpy (batched eigh + savetxt), 10⁵ points of the paper's
# system, every column of the CSV. Needs: pip install -r bench/python/requirements.txt
#   bench/sweep.sh [N]   (default 100000)
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/python/compare_sweep.py "$@"
