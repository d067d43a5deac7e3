#!/usr/bin/env bash
# Loop closure and rotation averaging (issue 5): the full engine against the
# engine with --no-loop-closure --no-rotation-averaging, on the same videos in
# one run: synthetic sharp_turns and mixed_day (three seeds) and the real
# recordings of ../shared/data. Prints a markdown table for docs/benchmarks.md
# ("Loop closure"). Beside each drift, in brackets, its fast part: the drift
# left with the estimate's rotation error slower than 1 s taken out
# (`egotask eval traj`, fast_rotation_deg_per_s), which no loop closure can
# reach.
#
#   scripts/bench/loops.sh                       # 600 frames a video, no blur
#   FRAMES=900 BLUR=1 SEEDS="1 2" scripts/bench/loops.sh
#   ENGINE_FLAGS="--no-ground-tilt --no-manhattan" scripts/bench/loops.sh  # both on another base
#   FRAMES=1800 SEEDS="1 2" RPE_WINDOWS="1 30" scripts/bench/loops.sh   # a minute; drift over 30 s
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/egotask
[ -x "$BIN" ] || { echo "loops.sh: build first (scripts/build.sh)" >&2; exit 1; }
FRAMES=${FRAMES:-600}
# RPE windows [s]: the table's drift columns are the first and the last.
read -r -a RPE <<<"${RPE_WINDOWS:-1 5}"
SEEDS=${SEEDS:-1 2 3}
SCENARIOS=${SCENARIOS-sharp_turns mixed_day}
SHARED=${SHARED:-../shared/data}
WORK=${WORK:-$(mktemp -d -t egotask-loops-XXXX)}
BLUR_FLAG=--no-blur
[ "${BLUR:-0}" = 1 ] && BLUR_FLAG=
mkdir -p "$WORK"

field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

# run_pair NAME VIDEO GT FRAMES [egomotion options...]: one row per variant.
run_pair() {
  local name=$1 input=$2 gt=$3 frames=$4; shift 4
  local slug=${name// /_}
  for variant in full ablated; do
    # ENGINE_FLAGS (word-split on purpose) go to both variants.
    # shellcheck disable=SC2206
    local flags=(${ENGINE_FLAGS:-} --loop-closure)
    # shellcheck disable=SC2206
    [ "$variant" = ablated ] && flags=(${ENGINE_FLAGS:-} --no-loop-closure --no-rotation-averaging)
    local out=$WORK/$slug.$variant.txt
    /usr/bin/time -f "%e" -o "$out.time" "$BIN" egomotion "$input" -o "$out" --no-progress "$@" \
      "${flags[@]}" 2>"$out.log" || { echo "egomotion failed on $input:" >&2; cat "$out.log" >&2; return 1; }
    "$BIN" eval traj --gt "$gt" --est "$out" -o "$out.eval.json" --rpe-windows "${RPE[@]}" >/dev/null
    local e=$out.eval.json line
    line=$(grep -o '[0-9]* loops, [0-9]* rotation corrections' "$out.log" | tail -1)
    printf "| %s | %s | %s | %.3f | %s | %s | %.3f | %.3f (%.2f) | %.2f (%.2f) | %.2f | %s | %.1f |\n" "$name" \
      "$variant" "$(field "$e" "d['ground_truth_frames']")" "$(field "$e" "d['completeness']")" \
      "$(field "${out%.txt}.summary.json" "d['breaks']")" "$(field "$e" "'%.3f' % d['ate_percent'] if d.get('ate_percent') is not None else 'n/a'")" \
      "$(field "$e" "d['rotation_rmse_deg']")" \
      "$(field "$e" "d['rpe'][0]['rotation_deg_per_s'] * 60")" \
      "$(field "$e" "d['rpe'][0]['fast_rotation_deg_per_s'] * 60")" \
      "$(field "$e" "d['rpe'][-1]['rotation_deg_per_s'] * 60")" \
      "$(field "$e" "d['rpe'][-1]['fast_rotation_deg_per_s'] * 60")" \
      "$(field "$e" "d['rpe'][-1]['window_s']")" "${line:-?}" \
      "$(python3 -c "print($frames / $(cat "$out.time"))")"
  done
}

echo "| input | engine | frames | completeness | breaks | ATE % of path | rotation RMS deg | drift 1 s deg/min (fast part) | drift long deg/min (fast part) | long window s | loops, corrections | fps |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for scenario in $SCENARIOS; do
  for seed in $SEEDS; do
    dir=$WORK/$scenario-$seed
    [ -f "$dir/video.mp4" ] || "$BIN" synth --scenario "$scenario" --seed "$seed" --frames "$FRAMES" \
      $BLUR_FLAG -o "$dir" --quiet
    run_pair "$scenario seed $seed" "$dir/video.mp4" "$dir/groundtruth.txt" "$FRAMES"
  done
done
if [ -d "$SHARED/gopro/max-heromode" ]; then
  g=$SHARED/gopro/max-heromode
  awk -F, 'NR > 1 {sub(/\r$/, ""); printf "%s 0 0 0 %s %s %s %s\n", $2, $4, $5, $6, $3}' \
    "$g/orientation_image.csv" > "$WORK/gopro_reference.txt"
  run_pair "GoPro MAX walk (rotation only)" "$g/video.mp4" "$WORK/gopro_reference.txt" 315 \
    --calib "$g/calib.json"
fi
if [ -d "$SHARED/euroc_v101_micro" ]; then
  m=$SHARED/euroc_v101_micro
  run_pair "EuRoC V1_01 first 95 frames" "$m" "$m/groundtruth_cam0_tum.txt" 95 \
    --calib "$m/mav0/cam0/sensor.yaml"
fi
