#!/usr/bin/env bash
# In-process dense modal analysis at n ≈ 1000 (issue 26): the divan bench
# benches/modes_dense.rs (ModalAnalysis::new, Study::modes) against
# scipy.linalg.eigh in one Python process, on the same matrix files.
# Needs: pip install -r bench/python/requirements.txt (or PYTHON=/path/to/venv/bin/python)
# usage: bench/modes_dense.sh [--size N] [--repeat K]
set -euo pipefail
cd "$(dirname "$0")/.."
"${PYTHON:-python3}" bench/python/compare_modes_dense.py "$@"
