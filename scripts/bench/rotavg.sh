#!/usr/bin/env bash
# Rotation averaging on synthetic view graphs (core/rotavg/rotavg_bench.cc):
# ours (Chatterjee-Govindu L1 + IRLS-GM) against chordal L2, a Ceres solve
# with a Cauchy loss and the least-squares optimum on the inlier edges alone
# (the noise floor), on 100, 500 and 2000 cameras with 0, 10 and 30% of the
# edges replaced by random rotations, 2 deg RMS noise. Prints the machine
# line and a markdown table for docs/benchmarks.md ("Rotation averaging").
#
#   scripts/bench/rotavg.sh                      # the table of docs/benchmarks.md
#   scripts/bench/rotavg.sh --sizes 100 --seed 3 # any rotavg_bench option
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/rotavg_bench
[ -x "$BIN" ] || { echo "rotavg.sh: build first (ninja -C build rotavg_bench)" >&2; exit 1; }
CPU=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
echo "Machine: $(nproc) cores, $CPU; $(date -u '+%Y-%m-%d %H:%M UTC'); load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
"$BIN" "$@"
