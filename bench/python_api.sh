#!/usr/bin/env bash
# beatlab from Python vs numpy/scipy in the same process: a 2000 x 2000 map
# and the call overhead of Model.modes(). Builds and installs the package
# into the current Python first. Needs: pip install -r bench/python/requirements.txt maturin
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install -q ./python
python3 bench/python/python_api.py
