#!/usr/bin/env bash
# Request latency of `beatlab explore`'s API per route (median, p95), on the
# paper's model and a 100-mass chain: bench/benches/explore.rs.
# Run it under the bench lock: flock /work/wt/bench.lock bench/explore.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench -q -p beatlab-bench --bench explore
