#!/usr/bin/env bash
# The dataset scripts of scripts/bench/datasets/ on the real sequences of
# ../shared/data that use their layouts, and on a tiny sample of every layout
# built from 'egotask synth' output (the self-check: each script runs end to
# end on its layout, the EuRoC body-to-cam0 ground truth conversion
# reproduces the rendered poses, and the numbers are sane). Prints markdown
# tables; run.sh puts them in docs/benchmarks.md ("Public datasets").
#
#   scripts/bench/datasets.sh                  # FRAMES=150 frames a sample (320x240)
#   WORK=out/datasets scripts/bench/datasets.sh
set -euo pipefail
case "${1:-}" in
  -h | --help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
  ?*) echo "datasets.sh: no arguments (FRAMES, SHARED and WORK come from the environment)" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/egotask
[ -x "$BIN" ] || { echo "datasets.sh: build first (scripts/build.sh)" >&2; exit 1; }
export EGOTASK_BIN=$PWD/$BIN
FRAMES=${FRAMES:-150}
SHARED=${SHARED:-../shared/data}
WORK=${WORK:-$(mktemp -d -t egotask-datasets-XXXX)}
mkdir -p "$WORK"
D=scripts/bench/datasets
layout() { python3 $D/layout.py "$@"; }
status=0
# Runs a dataset script, its stdout to ours; a failure is noted and counted.
run() {
  WORK=$WORK/$1 "${@:2}" >"$WORK/$1.md" || { echo "datasets.sh: ${*:2} failed" >&2; status=1; }
  cat "$WORK/$1.md"
}

echo "### Real sequences of \`../shared/data\`"
echo
if [ -d "$SHARED/euroc_v101_micro" ]; then
  echo "EuRoC layout (\`euroc_v101_micro\`: the first 95 frames of V1_01_easy, standing on the ground)."
  echo
  run euroc $D/euroc.sh "$SHARED/euroc_v101_micro"
  echo
fi
if [ -f "$SHARED/gopro/max-heromode/video.mp4" ]; then
  echo "Hyperlapse layout (a plain video): the GoPro MAX walk, with its calib.json."
  echo
  run hyperlapse $D/hyperlapse.sh "$SHARED/gopro/max-heromode/video.mp4"
  echo
  # EgoSeg layout from the real videos whose activity is known (../shared/data/README.md):
  # the GoPro walk is walking throughout; vtest.avi's camera never moves.
  g=$WORK/egoseg_gopro
  mkdir -p "$g/videos" "$g/annotations"
  ln -sf "$(cd "$SHARED/gopro/max-heromode" && pwd)/video.mp4" "$g/videos/gopro_walk.mp4"
  cp "$SHARED/gopro/max-heromode/calib.json" "$g/videos/calib.json"
  printf 'start_s,end_s,class\n0,11,walking\n' >"$g/annotations/gopro_walk.csv"
  echo "EgoSeg layout built around the GoPro walk (labelled walking throughout):"
  echo
  run egoseg_gopro $D/egoseg.sh "$g"
  echo
fi
if [ -f "$SHARED/static_camera/vtest.avi" ]; then
  v=$WORK/egoseg_static
  mkdir -p "$v/videos" "$v/annotations"
  ln -sf "$(cd "$SHARED/static_camera" && pwd)/vtest.avi" "$v/videos/vtest.avi"
  printf 'start_s,end_s,class\n0,80,static\n' >"$v/annotations/vtest.csv"
  echo "EgoSeg layout built around OpenCV's vtest.avi (a fixed camera: labelled static):"
  echo
  run egoseg_static $D/egoseg.sh "$v" -- --camera pinhole-90
  echo
fi

# Samples of every layout from one rendered walk (fisheye; pinhole for monoVO,
# whose camera.txt here is a pinhole with omega 0).
s=$WORK/synth
[ -f "$s/video.mp4" ] || "$BIN" synth --scenario mixed_day --seed 3 --frames "$FRAMES" --size 320x240 \
  --no-blur --png --quiet -o "$s"
p=$WORK/synth_pinhole
[ -f "$p/video.mp4" ] || "$BIN" synth --scenario mixed_day --seed 3 --frames "$FRAMES" --size 320x240 \
  --no-blur --no-distortion --png --quiet -o "$p"
for kind in tum-rgbd euroc egoseg hyperlapse; do layout sample $kind "$s" "$WORK/sample-$kind"; done
layout sample tum-mono "$p" "$WORK/sample-tum-mono"
# The EuRoC reader's ground truth: body poses and T_BS back to the rendered cam0 poses.
layout euroc-gt "$WORK/sample-euroc" "$WORK/sample-euroc.gt.txt" >/dev/null
python3 - "$s/groundtruth.txt" "$WORK/sample-euroc.gt.txt" <<'PY'
import sys
a = [l.split() for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
b = [l.split() for l in open(sys.argv[2]) if l.strip() and not l.startswith("#")]
assert len(a) == len(b), (len(a), len(b))
worst = 0.0
for x, y in zip(a, b):
    dt = abs(float(x[0]) + 1403715273.0 - float(y[0]))
    dp = max(abs(float(u) - float(v)) for u, v in zip(x[1:4], y[1:4]))
    dq = min(max(abs(float(u) - float(v)) for u, v in zip(x[4:], y[4:])),
             max(abs(float(u) + float(v)) for u, v in zip(x[4:], y[4:])))
    worst = max(worst, dp, dq)
    assert dt < 1e-6, dt
assert worst < 1e-6, worst
PY
python3 $D/layout.py fov-check >/dev/null

echo "### Layout samples (self-check)"
echo
echo "One rendered walk (\`egotask synth --scenario mixed_day --seed 3 --frames $FRAMES --size 320x240 --no-blur --png\`;"
echo "\`--no-distortion\` for monoVO) written in each published layout by \`scripts/bench/datasets/layout.py sample\`,"
echo "then the dataset script of that layout on it. Ground truth (TUM, monoVO: start and end thirds only, EuRoC:"
echo "body poses through T_BS) and activity labels (EgoSeg: intervals named walking / standing / stairs) as the"
echo "layouts publish them. The EuRoC conversion reproduces the rendered cam0 poses to 1e-6."
echo
run tum-rgbd $D/tum_rgbd.sh --calib "$s/calib.json" "$WORK/sample-tum-rgbd"
echo
run tum-mono $D/tum_mono.sh "$WORK/sample-tum-mono"
echo
run euroc-sample $D/euroc.sh "$WORK/sample-euroc"
echo
run egoseg $D/egoseg.sh "$WORK/sample-egoseg"
echo
run hyperlapse-sample $D/hyperlapse.sh "$WORK/sample-hyperlapse"
# Sanity of the samples: every script produced its row, tracking held, and
# the layouts with ground truth were scored.
python3 - "$WORK"/{tum-rgbd,tum-mono,euroc-sample,egoseg,hyperlapse-sample}.md <<'PY'
import sys
rows = [l.split("|")[1:-1] for p in sys.argv[1:] for l in open(p)
        if l.startswith("| ") and not l.startswith("| sequence")]
kinds = {r[1].strip(): r for r in rows}
assert set(kinds) == {"tum-rgbd", "tum-mono", "euroc", "egoseg", "hyperlapse"}, sorted(kinds)
for kind, r in kinds.items():
    assert "failed" not in "".join(r), r
    assert float(r[4]) > 90.0, (kind, "tracked %", r[4])
for kind in ("tum-rgbd", "tum-mono", "euroc"):
    assert kinds[kind][7].strip() != "n/a", (kind, "no trajectory evaluation")
    assert float(kinds[kind][9]) < 5.0, (kind, "rotation RMS", kinds[kind][9])
assert kinds["egoseg"][13].strip() != "n/a", "egoseg: no label accuracy"
PY
echo
echo "datasets.sh: data and results in $WORK" >&2
exit $status
