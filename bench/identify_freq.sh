#!/usr/bin/env bash
# beatlab's LSCF + LSFD vs sdypy-EMA's LSCF + LSFD on the same noisy FRFs
# (40 dB SNR; the paper system and the close-pairs 6-DOF model): accuracy
# against the exact damped modes and end-to-end time (bench/README.md,
# "Identification (frequency domain)").
# Needs: pip install sdypy-EMA (PY: the python with it, default python3).
# Run under the lock on a shared machine: flock /work/wt/bench.lock bench/identify_freq.sh
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-python3}
DIR="$PWD/target/identify_freq"
cargo bench -q -p beatlab-bench --bench identify_freq -- "$DIR"
for case in paper close-pairs; do
  "$PY" bench/python/lscf_sdypy.py "$DIR" "$case"
done
