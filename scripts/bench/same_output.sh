#!/usr/bin/env bash
# Checks that two egotask binaries give the same output, byte for byte: the
# synthetic generator, the engine and every task, on the benchmark videos.
# For refactors that must not change behaviour (docs/benchmarks.md, "Same
# output"). Timings are the only thing taken out: the "time_s" objects and
# the fields named *time_s / *_fps / fps / wall_s of the JSON files, and the
# times in HTML pages; and the name of each binary's output folder.
#
#   scripts/bench/same_output.sh BASE_BIN NEW_BIN [WORK_DIR]
#   QUICK=1 scripts/bench/same_output.sh ...   # two videos, fewer tasks
#   SHARED=/nonexistent ...                    # without the real recordings
# A WORK_DIR used again keeps the base binary's outputs (same binary, same
# arguments) and runs only the new one.
#
# Prints one line per compared output ("same" or "DIFFERENT: ...") and
# exits 0 only when every output is the same.
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ $# -lt 2 ] || [ "$1" = -h ] || [ "$1" = --help ]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
BASE=$(realpath "$1")
NEW=$(realpath "$2")
WORK=${3:-$(mktemp -d -t egotask-same-XXXX)}
SHARED=${SHARED:-../shared/data}
QUICK=${QUICK:-0}
for b in "$BASE" "$NEW"; do
  [ -x "$b" ] || { echo "same_output.sh: not an executable: $b" >&2; exit 2; }
done
mkdir -p "$WORK"
WORK=$(realpath "$WORK")
BASE_SUM=$(sha1sum "$BASE" | cut -d' ' -f1)
echo "same_output: base $BASE, new $NEW, work $WORK"

differences=0
compared=0

# Rewrites a result file to what must match: JSON without timings, other
# text and binary files as they are.
normalise() {
  python3 - "$1" "$WORK" <<'EOF'
import json, re, sys
path, work = sys.argv[1], sys.argv[2]
data = open(path, "rb").read()
# Each binary writes into its own folder, WORK/NAME/base or WORK/NAME/new.
data = re.sub(re.escape(work.encode()) + rb"/([^/]+)/(base|new)\b", rb"WORK/\1/RUN", data)
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if not (k in ("time_s", "timing_s") or k.endswith("time_s") or k.endswith("_fps")
                        or k in ("fps", "wall_s", "elapsed_s", "frames_per_second"))}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
if path.endswith(".json"):
    try:
        data = json.dumps(strip(json.loads(data)), sort_keys=True, indent=1).encode()
    except ValueError:
        pass
elif path.endswith(".html"):
    data = re.sub(rb"[0-9.]+ (s|frames/s|fps)\b", b"<time>", data)
sys.stdout.buffer.write(data)
EOF
}

# compare NAME DIR_A DIR_B: every file under the two folders.
compare() {
  local name=$1 a=$2 b=$3 f
  local listing_a listing_b
  listing_a=$(cd "$a" && find . -type f | LC_ALL=C sort)
  listing_b=$(cd "$b" && find . -type f | LC_ALL=C sort)
  compared=$((compared + 1))
  if [ "$listing_a" != "$listing_b" ]; then
    echo "DIFFERENT: $name: other files: $(diff <(echo "$listing_a") <(echo "$listing_b") | grep '^[<>]' | head -3 | tr '\n' ' ')"
    differences=$((differences + 1))
    return
  fi
  for f in $listing_a; do
    if ! cmp -s <(normalise "$a/$f") <(normalise "$b/$f"); then
      echo "DIFFERENT: $name: $f"
      differences=$((differences + 1))
      return
    fi
  done
  echo "same: $name ($(echo -n "$listing_a" | grep -c '^') files)"
}

# run NAME ARGS...: runs `egotask ARGS` with each binary, in WORK/NAME/{base,new}
# (the word OUT in ARGS is that folder), and compares what they wrote,
# their exit codes and their standard output.
run() {
  local name=$1
  shift
  local which bin out args a code recipe
  for which in base new; do
    bin=$BASE
    [ $which = new ] && bin=$NEW
    out=$WORK/$name/$which
    args=()
    for a in "$@"; do args+=("${a//OUT/$out}"); done
    # The base binary's outputs are kept for the next run with the same
    # binary and arguments (WORK reused).
    recipe="$BASE_SUM ${args[*]}"
    if [ $which = base ] && [ -f "$out.recipe" ] && [ "$(cat "$out.recipe")" = "$recipe" ]; then
      continue
    fi
    rm -rf "$out" "$out.recipe"
    mkdir -p "$out"
    code=0
    (cd "$out" && "$bin" "${args[@]}" >"$out.stdout" 2>"$out.stderr") || code=$?
    echo "$code" >"$out.code"
    [ $which = base ] && echo "$recipe" >"$out.recipe"
  done
  if ! cmp -s "$WORK/$name/base.code" "$WORK/$name/new.code"; then
    echo "DIFFERENT: $name: exit $(cat "$WORK/$name/base.code") vs $(cat "$WORK/$name/new.code")"
    differences=$((differences + 1))
    return
  fi
  if ! cmp -s <(normalise "$WORK/$name/base.stdout") <(normalise "$WORK/$name/new.stdout"); then
    echo "DIFFERENT: $name: standard output"
    differences=$((differences + 1))
    return
  fi
  compare "$name" "$WORK/$name/base" "$WORK/$name/new"
}

# --- Help texts ---------------------------------------------------------
for c in egomotion segment stairs train probe synth fastforward gaze eval report demo; do
  run "help-$c" "$c" --help
done
for c in traj segment gaze fastforward; do run "help-eval-$c" eval "$c" --help; done

# --- The generator --------------------------------------------------------
# name scenario seed frames size extra-flags
VIDEOS=(
  "sharp5 sharp_turns 5 240 424x320"
  "mixed1 mixed_day 1 450 320x240 --no-blur"
)
if [ "$QUICK" != 1 ]; then
  VIDEOS+=(
    "corridor2 corridor_walk 2 200 640x480 --no-blur"
    "stairs1 stair_climb 1 300 320x240 --no-blur --no-distortion"
    "street3 street_walk 3 150 640x480"
  )
fi
declare -A VIDEO
for v in "${VIDEOS[@]}"; do
  read -r name scenario seed frames size extra <<<"$v"
  # shellcheck disable=SC2086
  run "synth-$name" synth --scenario "$scenario" --seed "$seed" --frames "$frames" --size "$size" \
    --threads 2 -q $extra -o OUT/video
  VIDEO[$name]=$WORK/synth-$name/base/video
done

# --- The engine -----------------------------------------------------------
declare -A TRAJ
for name in "${!VIDEO[@]}"; do
  run "egomotion-$name" egomotion "${VIDEO[$name]}/video.mp4" --no-progress -o OUT/t.txt
  TRAJ[$name]=$WORK/egomotion-$name/base/t.txt
done
run "egomotion-sharp5-threads1" egomotion "${VIDEO[sharp5]}/video.mp4" --no-progress --threads 1 \
  -o OUT/t.txt
if [ "$QUICK" != 1 ]; then
  run "egomotion-mixed1-ablated" egomotion "${VIDEO[mixed1]}/video.mp4" --no-progress \
    --no-loop-closure --no-manhattan --no-ground-tilt --no-rotation-check -o OUT/t.txt
fi
if [ -d "$SHARED/gopro/max-heromode" ]; then
  gopro=$(realpath "$SHARED/gopro/max-heromode")
  run "egomotion-gopro" egomotion "$gopro/video.mp4" --calib "$gopro/calib.json" --no-progress \
    -o OUT/t.txt
  if [ "$QUICK" != 1 ]; then
    euroc=$(realpath "$SHARED/euroc_v101_micro")
    run "egomotion-euroc" egomotion "$euroc" --no-progress -o OUT/t.txt
    run "egomotion-vtest" egomotion "$(realpath "$SHARED/static_camera/vtest.avi")" --end 4 \
      --camera pinhole-90 --no-progress -o OUT/t.txt
  fi
else
  echo "same_output: no $SHARED/gopro: the real recordings are left out"
fi

# --- The tasks, on the base binary's trajectories -----------------------------
m=${VIDEO[mixed1]}
t=${TRAJ[mixed1]}
run "segment-mixed1" segment --trajectory "$t" -o OUT/s.json --plot OUT/s.png --labels "$m/labels.json"
run "stairs-mixed1" stairs --trajectory "$t" -o OUT/s.json --plot OUT/s.png
run "gaze-mixed1" gaze "$m/video.mp4" --trajectory "$t" -o OUT/g.json --thumbnails OUT/thumbs
run "fastforward-mixed1" fastforward "$m/video.mp4" --trajectory "$t" -o OUT/ff.mp4 \
  --frames OUT/f.json --summary OUT/sum.json
run "eval-traj-mixed1" eval traj --gt "$m/groundtruth.txt" --est "$t" --json -o OUT/e.json \
  --plot OUT/e.png
run "eval-segment-mixed1" eval segment --labels "$m/labels.json" \
  --result "$WORK/segment-mixed1/base/s.json" --json
run "eval-gaze-mixed1" eval gaze --labels "$m/labels.json" --result "$WORK/gaze-mixed1/base/g.json" \
  --json
run "eval-fastforward-mixed1" eval fastforward --gt "$m/groundtruth.txt" \
  --result "$WORK/fastforward-mixed1/base/f.json" --json
run "report-sharp5" report "${VIDEO[sharp5]}/video.mp4" -o OUT/report --no-progress
if [ "$QUICK" != 1 ]; then
  s=${VIDEO[stairs1]}
  run "stairs-stairs1" stairs --trajectory "${TRAJ[stairs1]}" -o OUT/s.json
  run "segment-corridor2" segment --trajectory "${TRAJ[corridor2]}" -o OUT/s.json
  run "gaze-flow-mixed1" gaze "$m/video.mp4" --trajectory "$t" --method flow -o OUT/g.json
  for method in hyperlapse uniform; do
    run "fastforward-$method-mixed1" fastforward "$m/video.mp4" --trajectory "$t" --method "$method" \
      --frames OUT/f.json --summary OUT/sum.json -o OUT/ff.mp4
  done
  run "fastforward-stabilize-sharp5" fastforward "${VIDEO[sharp5]}/video.mp4" \
    --trajectory "${TRAJ[sharp5]}" --stabilize -o OUT/ff.mp4 --frames OUT/f.json
  run "train-segment" train segment --data "$t" "$m/labels.json" --data "${TRAJ[stairs1]}" \
    "$s/labels.json" -o OUT/model.json
  run "train-stairs" train stairs --data "$t" "$m/labels.json" --data "${TRAJ[stairs1]}" \
    "$s/labels.json" -o OUT/model.json
  run "probe-mixed1" probe "$m/video.mp4" --json
fi

echo "same_output: $compared compared, $differences different"
[ "$differences" = 0 ]
