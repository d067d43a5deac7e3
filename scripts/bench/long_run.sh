#!/usr/bin/env bash
# A long run of the engine: a 20,000-frame synthetic long_walk through
# `egotask egomotion`, with the process's peak RSS (VmHWM) sampled against the
# frames done, so that memory at 2,000 and at 20,000 frames comes from the
# same run; then the breaks and accuracy of the whole run. The numbers go to
# docs/benchmarks.md ("Long run") and docs/reliability.md.
#
#   nice -n 19 scripts/bench/long_run.sh                # 20,000 frames, 640x480
#   FRAMES=5000 SIZE=320x240 scripts/bench/long_run.sh  # shorter
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/egotask
[ -x "$BIN" ] || { echo "long_run.sh: build first (scripts/build.sh)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "long_run.sh: needs /usr/bin/time (apt-get install time)" >&2; exit 1; }
FRAMES=${FRAMES:-20000}
SIZE=${SIZE:-640x480}
SEED=${SEED:-1}
WORK=${WORK:-$(mktemp -d -t egotask-long-XXXX)}
mkdir -p "$WORK"
dir=$WORK/long_walk-$FRAMES
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

if [ ! -f "$dir/video.mp4" ]; then
  start=$SECONDS
  "$BIN" synth --scenario long_walk --seed "$SEED" --frames "$FRAMES" --size "$SIZE" --no-blur \
    -o "$dir" --quiet
  echo "synth: $FRAMES frames in $((SECONDS - start)) s"
fi

# The engine under /usr/bin/time -v; the progress lines (every 10 s when
# stderr is not a terminal) give the frames done, /proc the peak RSS so far.
log=$dir/egomotion.log
/usr/bin/time -v -o "$dir/time.txt" "$BIN" egomotion "$dir/video.mp4" -o "$dir/est.txt" \
  2>"$log" &
time_pid=$!
samples=$dir/rss_samples.txt
: >"$samples"
engine_pid=""
while kill -0 "$time_pid" 2>/dev/null; do
  [ -n "$engine_pid" ] || engine_pid=$(pgrep -P "$time_pid" || true)
  if [ -n "$engine_pid" ] && [ -r "/proc/$engine_pid/status" ]; then
    hwm=$(awk '/VmHWM/ {print $2}' "/proc/$engine_pid/status" 2>/dev/null || true)
    done_frames=$(grep -oE 'egomotion: [0-9]+/' "$log" | tail -1 | grep -oE '[0-9]+' || true)
    [ -n "$hwm" ] && [ -n "$done_frames" ] && echo "$done_frames $hwm" >>"$samples"
  fi
  sleep 2
done
wait "$time_pid" || { echo "long_run.sh: egomotion failed:" >&2; tail -5 "$log" >&2; exit 1; }

peak_mb=$(awk -F: '/Maximum resident set size/ {printf "%.0f", $2 / 1024}' "$dir/time.txt")
wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$dir/time.txt")
# Peak RSS when the run had done 2,000 frames (the first sample at or past it).
at() { awk -v n="$1" '$1 >= n {printf "%.0f (at frame %d)", $2 / 1024, $1; exit}' "$samples"; }
"$BIN" eval traj --gt "$dir/groundtruth.txt" --est "$dir/est.txt" -o "$dir/eval.json" >/dev/null
s=$dir/est.summary.json
e=$dir/eval.json
echo "| frames | size | peak RSS at 2,000 frames MB | at 5,000 | at 10,000 | at 20,000 (end) | breaks | lost | completeness | ATE % of path | rotation RMS deg | wall |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
printf "| %s | %s | %s | %s | %s | %s | %s | %s | %.3f | %.3f | %.3f | %s |\n" "$FRAMES" "$SIZE" \
  "$(at 2000)" "$(at 5000)" "$(at 10000)" "$peak_mb" "$(field "$s" "d['breaks']")" \
  "$(field "$s" "d['lost']")" "$(field "$e" "d['completeness']")" "$(field "$e" "d['ate_percent']")" \
  "$(field "$e" "d['rotation_rmse_deg']")" "$wall"
echo
echo "samples (frames done, peak RSS kB): $samples"
echo "work folder: $WORK"
