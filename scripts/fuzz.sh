#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan + coverage)
# in build-fuzz/ and runs each for a bounded time, starting from a seed corpus
# of valid files made here (calibration, trajectories, labels, models, small
# videos). Crashes are written to build-fuzz/crashes/<target>/ and make the
# script fail; turn each into a regression test (datasets/*_test.cc) after
# fixing it. Ends with one line a target: executions, time, corpus size.
#
#   scripts/fuzz.sh                 # 60 s each
#   scripts/fuzz.sh 5               # 5 s each (CI)
#   scripts/fuzz.sh 600 video       # one target for 10 minutes
#
# EGOTASK_FUZZ_SEED=N fixes libFuzzer's seed (CI sets 1, so that a CI run
# explores the same inputs each time and a crash it finds is found again);
# unset, each run draws a new seed and explores further.
#
# Needs clang++ and its libFuzzer runtime (Debian: clang, libclang-rt-14-dev);
# without them it says so and exits 0 when EGOTASK_FUZZ_OPTIONAL=1 (CI), else 1.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache keys on paths relative to the checkout: a clone elsewhere hits too.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
SECONDS_EACH=${1:-60}
shift || true
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then TARGETS=(calibration trajectory labels model video); fi
BUILD_DIR=${EGOTASK_FUZZ_BUILD_DIR:-build-fuzz}
JOBS=${EGOTASK_JOBS:-2}

CXX=$(command -v clang++ || true)
C=$(command -v clang || true)
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
if [ -n "$CXX" ]; then
  printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' \
    >"$probe/f.cc"
  "$CXX" -fsanitize=fuzzer "$probe/f.cc" -o "$probe/f" 2>/dev/null || CXX=""
fi
if [ -z "$CXX" ] || [ -z "$C" ]; then
  echo "fuzz.sh: clang++ with libFuzzer not found (apt-get install clang libclang-rt-14-dev)"
  [ "${EGOTASK_FUZZ_OPTIONAL:-0}" = 1 ] && exit 0
  exit 1
fi

if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER="$C" -DCMAKE_CXX_COMPILER="$CXX" \
    -DEGOTASK_FUZZ=ON -DEGOTASK_BUILD_TESTS=OFF -DEGOTASK_WERROR=OFF >/dev/null
fi
cmake --build "$BUILD_DIR" -j "$JOBS" --target $(printf '%s_fuzzer ' "${TARGETS[@]}")

# Seed corpora: valid files of each kind (from the source tree and made here).
seeds="$BUILD_DIR/seeds"
mkdir -p "$seeds"/{calibration,trajectory,labels,model,video}
if [ ! -f "$seeds/.done" ]; then
  # Calibration: first byte 0 = .json, 1 = .yaml, 2 = .xml (calibration_fuzzer.cc).
  printf '\x00{"model":"equidistant","width":640,"height":480,"fx":300,"fy":300,"cx":319.5,"cy":239.5,"distortion":[0.1,0.01,0,0]}' \
    >"$seeds/calibration/json"
  printf '\x00{"model":"radtan","width":640,"height":480,"fx":500,"fy":500,"cx":320,"cy":240,"distortion":[0.1,-0.2,0.001,0.001,0]}' \
    >"$seeds/calibration/radtan"
  printf '\x01%%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n  rows: 3\n  cols: 3\n  dt: d\n  data: [500, 0, 320, 0, 500, 240, 0, 0, 1]\ndistortion_coefficients: !!opencv-matrix\n  rows: 1\n  cols: 5\n  dt: d\n  data: [0.1, -0.2, 0, 0, 0]\n' \
    >"$seeds/calibration/opencv"
  printf '\x01sensor_type: camera\nresolution: [752, 480]\ncamera_model: pinhole\nintrinsics: [458.654, 457.296, 367.215, 248.375]\ndistortion_model: radial-tangential\ndistortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n' \
    >"$seeds/calibration/euroc"
  # Trajectories: 0 = .txt (TUM or KITTI), 1 = .csv (EuRoC), 2 = summary JSON.
  { printf '\x00# timestamp tx ty tz qx qy qz qw\n'
    for i in 0 1 2 3 4; do echo "$i.0 0.$i 0 0 0 0 0 1"; done; } >"$seeds/trajectory/tum"
  { printf '\x00'; for i in 0 1 2; do echo "1 0 0 0.$i 0 1 0 0 0 0 1 0"; done; } >"$seeds/trajectory/kitti"
  { printf '\x01#timestamp, p_x, p_y, p_z, q_w, q_x, q_y, q_z\n'
    for i in 0 1 2; do echo "140365889${i}000000000,0.$i,0,0,1,0,0,0"; done; } >"$seeds/trajectory/euroc"
  printf '\x02{"format":"egotask.trajectory_summary/1","frames":2,"tracked":2,"interpolated":0,"lost":0,"keyframes":1,"partial":false,"per_frame":[{"t":0.0,"status":"tracked","keyframe":0,"quality":0.9},{"t":0.033,"status":"lost"}]}' \
    >"$seeds/trajectory/summary"
  # Labels: 0 = labels.json, 1 = CSV, 2-4 = task results.
  printf '\x00{"format":"egotask.labels/1","fps":30,"frames":[{"index":0,"t":0,"activity":"transit","fixation":-1},{"index":1,"t":0.0333,"activity":"stationary","fixation":0}],"fixations":[{"id":0,"start_frame":1,"end_frame":1,"start_s":0.0333,"end_s":0.0333,"target":[0,0,1]}]}' \
    >"$seeds/labels/labels"
  printf '\x01start_s,end_s,label\n0,1.5,static\n1.5,3,stairs\n' >"$seeds/labels/csv"
  printf '\x02{"format":"egotask.segment/1","fps":30,"frames":[{"index":0,"t":0,"label":"transit","probability":0.8}],"segments":[{"start_s":0,"end_s":0,"label":"transit"}]}' \
    >"$seeds/labels/segment"
  printf '\x03{"format":"egotask.gaze/1","fixations":[{"start_s":0,"end_s":1,"point":[0,0,1],"frames":[0,1]}]}' \
    >"$seeds/labels/gaze"
  printf '\x04{"format":"egotask.fastforward/1","speedup":10,"method":"egosampling","selected_frames":[0,10,20]}' \
    >"$seeds/labels/fastforward"
  cp models/*.json "$seeds/model/"
  # Videos: a few frames in several containers and codecs.
  if command -v ffmpeg >/dev/null; then
    ff() { ffmpeg -nostdin -v error -y -f lavfi -i testsrc2=size=64x48:rate=10 -frames:v 3 "$@"; }
    ff -c:v libx264 -g 2 "$seeds/video/h264.mp4"
    ff -c:v mjpeg "$seeds/video/mjpeg.avi"
    ff -c:v mpeg4 "$seeds/video/mpeg4.mkv"
    ff -c:v libx264 -f mpegts "$seeds/video/h264.ts"
    ff -c:v ffv1 "$seeds/video/ffv1.mkv"
  fi
  touch "$seeds/.done"
fi

seed_arg=()
if [ -n "${EGOTASK_FUZZ_SEED:-}" ]; then seed_arg=(-seed="$EGOTASK_FUZZ_SEED"); fi
status=0
summary=()
for target in "${TARGETS[@]}"; do
  corpus="$BUILD_DIR/corpus/$target"
  crashes="$BUILD_DIR/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  log="$BUILD_DIR/$target.log"
  echo "fuzz.sh: $target for $SECONDS_EACH s"
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
      "$BUILD_DIR/bin/${target}_fuzzer" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$crashes/" "${seed_arg[@]}" "$corpus" "$seeds/$target" \
      >"$log" 2>&1; then
    echo "fuzz.sh: $target FAILED; see $log and $crashes/"
    grep -m3 -E "ERROR|SUMMARY|Test unit written" "$log" || true
    status=1
  fi
  runs=$(grep -m1 -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  summary+=("$target: $runs executions in $SECONDS_EACH s, corpus $(ls "$corpus" | wc -l) files")
done
printf 'fuzz.sh: %s\n' "${summary[@]}"
exit $status
