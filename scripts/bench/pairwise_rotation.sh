#!/usr/bin/env bash
# Time and accuracy of the depth-free pairwise rotation at 640x480
# (core/loop/pairwise_rotation_bench.cc) on rendered pairs with known
# poses. Prints the machine line and a markdown table for
# docs/benchmarks.md ("Pairwise rotations").
#
#   scripts/bench/pairwise_rotation.sh              # 30 timed runs a pair
#   scripts/bench/pairwise_rotation.sh --repeats 100
# Then, when ../shared/data is there, the same on the real GoPro walking clip.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/pairwise_rotation_bench
[ -x "$BIN" ] || { echo "pairwise_rotation.sh: build first (ninja -C build pairwise_rotation_bench)" >&2; exit 1; }
CPU=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
echo "Machine: $(nproc) cores, $CPU; $(date -u '+%Y-%m-%d %H:%M UTC'); load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
"$BIN" "$@"

# Real walking video with a per-frame orientation reference (tests/pairwise_rotation_real_bench.cc).
REAL=${EGOTASK_BUILD_DIR:-build}/bin/pairwise_rotation_real_bench
DATA=${SHARED:-../shared/data}/gopro/max-heromode
if [ -x "$REAL" ] && [ -d "$DATA" ]; then
  echo
  "$REAL" --data "$DATA"
fi
