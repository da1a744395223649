#!/usr/bin/env bash
# Where `beatlab modes` spends its time on one case of bench/python/large_cases.py
# (issue 26; bench/README.md, "Dense modes at scale"): perf record with DWARF
# call graphs, then the inclusive share of each beatlab:: and faer::linalg
# function and the hottest kernels.
#
# usage: bench/profile.sh CASE [THREADS]      e.g. bench/profile.sh fe3000
#   THREADS (default 1): RAYON_NUM_THREADS. With 1, every sample has its
#   beatlab caller (rayon workers' stacks start at the pool, not at the caller);
#   with more, the shares are of the parallel run but callers are partial.
# env: BEATLAB=path/to/beatlab to profile that binary (default: a release build
#   with line tables in target/profiling, made here); PYTHON (default python3,
#   needs numpy, scipy, scikit-fem); OUT (default /tmp/beatlab-profile-CASE).
# Needs perf (linux-perf) and permission to use it (perf_event_paranoid ≤ 2 for
# one's own processes).
set -euo pipefail
cd "$(dirname "$0")/.."
case_name=${1:?usage: bench/profile.sh CASE [THREADS]}
threads=${2:-1}
out=${OUT:-/tmp/beatlab-profile-$case_name}
if [ -z "${BEATLAB:-}" ]; then
  CARGO_PROFILE_RELEASE_DEBUG=line-tables-only \
    cargo build -q --release -p beatlab-cli --target-dir target/profiling
  BEATLAB=$PWD/target/profiling/release/beatlab
fi
mkdir -p "$out"
"${PYTHON:-python3}" bench/python/large_cases.py "$out" "$case_name" >&2
cd "$out"
RAYON_NUM_THREADS=$threads perf record -q --call-graph dwarf,16384 -F 499 -o perf.data \
  "$BEATLAB" modes "$case_name.toml" --json --no-shapes --shapes-out S.npy > out.json
echo "## $case_name, RAYON_NUM_THREADS=$threads: inclusive share (children), beatlab:: and faer::linalg ≥ 2 %"
perf report -i perf.data --children --sort symbol -g none --stdio --percent-limit 2 2>/dev/null \
  | grep -E '^ +[0-9]' | grep -E 'beatlab::|faer::linalg' | awk '{ $2 = ""; $3 = ""; print }' | sed 's/ - -$//' | cut -c1-160
echo
echo "## hottest symbols (self) ≥ 1 %"
perf report -i perf.data --no-children --sort symbol -g none --stdio --percent-limit 1 2>/dev/null \
  | grep -E '^ +[0-9]' | awk '{ $2 = ""; print }' | sed 's/ - -$//' | cut -c1-160
echo
echo "(perf.data, the case and its outputs are in $out; perf report -i $out/perf.data for the call graphs)"
