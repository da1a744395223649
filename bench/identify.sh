#!/usr/bin/env bash
# Time-domain identification: beatlab's ERA and SSI-cov (facade::identify,
# through bench's identify_npy binary) vs a textbook numpy/scipy ERA and
# SSI-cov (bench/python/era_numpy.py) on the same 10⁶-sample, 8-channel
# records (free decay, ambient), end to end, with the accuracy of both.
# `bench/identify.sh free|ambient|all [--runs N]`.
# Needs: pip install -r bench/python/requirements.txt
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/python/compare_identify.py "$@"
