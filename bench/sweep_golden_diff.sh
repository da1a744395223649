#!/usr/bin/env bash
# The sweep CSVs of the golden test (crates/beatlab-cli/tests/golden.rs,
# `sweep MODEL --param P:21 --json --out s.csv`) by two binaries, and the
# largest relative difference of every column (bench/python/sweep_csv_diff.py).
#   bench/sweep_golden_diff.sh OLD_BINARY [NEW_BINARY]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(dirname "$here")"
old="$1"
new="${2:-$repo/target/release/beatlab}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cases=(
  "paper c3=1000:20000:21" "chain k=50:200:21" "pendulums k=5:20:21" "free-pair k=600:2400:21"
  "$repo/models/double-pendulum.toml L2=0.5:2:21" "$repo/models/paper-damped.toml c3=1000:20000:21"
  "$repo/models/paper-energies.toml c3=1000:20000:21" "$repo/models/pendulum-cart.toml k=100:400:21"
  "$repo/models/quarter-car.toml ks=8000:32000:21" "$repo/models/three-mass.toml k2=250:1000:21"
)
for c in "${cases[@]}"; do
  set -- $c
  "$old" sweep "$1" --param "$2" --json --out "$tmp/old.csv" > /dev/null
  "$new" sweep "$1" --param "$2" --json --out "$tmp/new.csv" > /dev/null
  if cmp -s "$tmp/old.csv" "$tmp/new.csv"; then
    echo "== $(basename "$1" .toml) $2: identical"
  else
    echo "== $(basename "$1" .toml) $2: differs"
    python3 "$here/python/sweep_csv_diff.py" "$tmp/old.csv" "$tmp/new.csv" | sed 's/^/  /' || true
  fi
done
