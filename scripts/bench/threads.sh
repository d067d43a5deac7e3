#!/usr/bin/env bash
# Speed of the engine's threads: `egotask egomotion` with --threads 1 and
# --threads 2 on the same synthetic 640x480 videos, runs interleaved, and
# whether the two give the same trajectory (they must, byte for byte:
# docs/architecture.md, "Depth mapping thread").
#
#   scripts/bench/threads.sh
#   RUNS=3 SEEDS="1 2" FRAMES=600 scripts/bench/threads.sh
#   BASELINE=/path/to/older/egotask scripts/bench/threads.sh   # before / after in one run
#
# BASELINE adds that binary's runs at its default threads, interleaved with
# the others, and checks it gives the same trajectory too (right when the
# change between the two was meant to change only the speed).
# Prints a markdown table; fps is frames over the median wall time.
set -euo pipefail
case "${1:-}" in
  -h | --help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
  ?*) echo "threads.sh: no arguments (RUNS, FRAMES, SEEDS, SCENARIOS, BASELINE and WORK come from the environment)" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/egotask
[ -x "$BIN" ] || { echo "threads.sh: build first (scripts/build.sh)" >&2; exit 1; }
BASELINE=${BASELINE:-}
[ -z "$BASELINE" ] || [ -x "$BASELINE" ] || { echo "threads.sh: no binary at $BASELINE" >&2; exit 1; }
RUNS=${RUNS:-2}
FRAMES=${FRAMES:-600}
SEEDS=${SEEDS:-5}
SCENARIOS=${SCENARIOS:-sharp_turns mixed_day}
WORK=${WORK:-$(mktemp -d -t egotask-threads-XXXX)}
mkdir -p "$WORK"

median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

echo "Load average before: $(cut -d' ' -f1-3 /proc/loadavg); $RUNS runs each, interleaved." >&2
echo "| input | frames | binary | threads | wall s (runs) | median wall s | fps | same trajectory as --threads 1 |"
echo "|---|---|---|---|---|---|---|---|"
for scenario in $SCENARIOS; do
  for seed in $SEEDS; do
    dir=$WORK/$scenario-$seed
    [ -f "$dir/video.mp4" ] || "$BIN" synth --scenario "$scenario" --seed "$seed" \
      --frames "$FRAMES" --no-blur -o "$dir" --quiet
    variants=("this 1" "this 2")
    [ -n "$BASELINE" ] && variants+=("baseline 2")
    for run in $(seq "$RUNS"); do
      for variant in "${variants[@]}"; do
        read -r which threads <<<"$variant"
        bin=$BIN
        flags=(--threads "$threads")
        if [ "$which" = baseline ]; then
          bin=$BASELINE
          flags=()
        fi
        out=$dir/$which-$threads.$run.txt
        /usr/bin/time -f "%e" -o "$out.time" "$bin" egomotion "$dir/video.mp4" -o "$out" \
          --no-progress -q "${flags[@]}" 2>"$out.log" ||
          { echo "threads.sh: egomotion failed on $dir/video.mp4:" >&2; cat "$out.log" >&2; exit 1; }
      done
    done
    for variant in "${variants[@]}"; do
      read -r which threads <<<"$variant"
      times=$(for run in $(seq "$RUNS"); do tail -1 "$dir/$which-$threads.$run.txt.time"; done)
      med=$(echo "$times" | median)
      same=yes
      for run in $(seq "$RUNS"); do
        cmp -s "$dir/$which-$threads.$run.txt" "$dir/this-1.1.txt" || same=no
      done
      label=$which
      [ "$which" = baseline ] && threads=default
      printf "| %s seed %s | %s | %s | %s | %s | %.2f | %.1f | %s |\n" "$scenario" "$seed" "$FRAMES" \
        "$label" "$threads" "$(echo $times | tr ' ' '/')" "$med" \
        "$(python3 -c "print($FRAMES / $med)")" "$same"
    done
  done
done
echo "Load average after: $(cut -d' ' -f1-3 /proc/loadavg)." >&2
