#!/usr/bin/env bash
# Loop closure on real images (issue 5): the GoPro clip of ../shared/data
# played forward and then backward (frames 0, 1, ..., 314, 313, ..., 0:
# 629 frames, 21 s), so that the camera comes back along its own path. The
# way back's frames are the way out's images, so the true rotation between
# frame k and its mirror 628 - k is exactly the identity: the angle between
# their estimates is the rotation drift gathered over the time between them,
# measured without the IMU reference's own error (0.1-0.2 deg). The full
# engine against --no-loop-closure --no-rotation-averaging, as loops.sh.
#
#   scripts/bench/pingpong.sh
#   WORK=out/pingpong scripts/bench/pingpong.sh
#
# Caveat: the way back sees the very same pixels, so a loop between a frame
# and its mirror is measured more easily than one between two real glances
# (no parallax, no change of light); the frames between the two keyframes of
# a loop are still real video, and the way out's last 5 s are revisited
# within the loop window (10 s), the rest later.
# Prints a markdown table: breaks, rotation RMS against the mirrored IMU
# reference, the mirror angle over three ranges of time between the two,
# and between the first and the last frame (the whole 21 s).
set -euo pipefail
case "${1:-}" in
  -h | --help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
  ?*) echo "pingpong.sh: no arguments (SHARED and WORK come from the environment)" >&2; exit 2 ;;
esac
cd "$(dirname "$0")/../.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/egotask
[ -x "$BIN" ] || { echo "pingpong.sh: build first (scripts/build.sh)" >&2; exit 1; }
SHARED=${SHARED:-../shared/data}
g=$SHARED/gopro/max-heromode
[ -f "$g/video.mp4" ] || { echo "pingpong.sh: no GoPro clip at $g" >&2; exit 1; }
command -v ffmpeg >/dev/null || { echo "pingpong.sh: ffmpeg not found" >&2; exit 1; }
WORK=${WORK:-$(mktemp -d -t egotask-pingpong-XXXX)}
mkdir -p "$WORK"
FPS=29.97

# The clip's frames as grey PNGs, then the forward-and-back sequence as links.
if [ ! -f "$WORK/frames/000315.png" ]; then
  rm -rf "$WORK/frames" && mkdir -p "$WORK/frames"
  ffmpeg -v error -i "$g/video.mp4" -fps_mode passthrough -pix_fmt gray "$WORK/frames/%06d.png"
fi
n=$(find "$WORK/frames" -name '*.png' | wc -l)
[ "$n" = 315 ] || { echo "pingpong.sh: expected 315 frames from $g/video.mp4, got $n" >&2; exit 1; }
rm -rf "$WORK/pingpong" && mkdir -p "$WORK/pingpong"
last=$((2 * (n - 1)))
for k in $(seq 0 "$last"); do
  src=$k
  [ "$k" -ge "$n" ] && src=$((last - k))
  ln -s "../frames/$(printf %06d $((src + 1))).png" "$WORK/pingpong/$(printf %06d "$k").png"
done
# The reference: each frame's image orientation, at the sequence's own times.
python3 - "$g/orientation_image.csv" "$n" "$FPS" >"$WORK/reference.txt" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1]))]
n, fps = int(sys.argv[2]), float(sys.argv[3])
for k in range(2 * n - 1):
    r = rows[k if k < n else 2 * (n - 1) - k]
    print(f"{k / fps:.6f} 0 0 0 {r['qx']} {r['qy']} {r['qz']} {r['qw']}")
PY

echo "| engine | frames | breaks | rotation RMS deg (IMU) | mirror angle deg, 0-5 s apart | 5-10 s | 10-21 s | first and last frame (21 s) | loops, corrections | fps |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for variant in full ablated; do
  flags=(--loop-closure)
  [ "$variant" = ablated ] && flags=(--no-loop-closure --no-rotation-averaging)
  out=$WORK/$variant.txt
  /usr/bin/time -f "%e" -o "$out.time" "$BIN" egomotion "$WORK/pingpong" --fps "$FPS" \
    --calib "$g/calib.json" -o "$out" --no-progress "${flags[@]}" 2>"$out.log" ||
    { echo "pingpong.sh: egomotion failed:" >&2; cat "$out.log" >&2; exit 1; }
  "$BIN" eval traj --gt "$WORK/reference.txt" --est "$out" -o "$out.eval.json" >/dev/null
  line=$(grep -o '[0-9]* loops, [0-9]* rotation corrections' "$out.log" | tail -1)
  python3 - "$out" "$out.eval.json" "${out%.txt}.summary.json" "$n" "$FPS" "$variant" \
    "${line:-?}" "$(cat "$out.time")" <<'PY'
import json, math, sys
est_path, eval_path, summary_path, n, fps, variant, line, wall = sys.argv[1:9]
n, fps = int(n), float(fps)
poses = {}
for text in open(est_path):
    f = text.split()
    if not f or f[0].startswith("#"):
        continue
    poses[round(float(f[0]) * fps)] = [float(v) for v in f[4:8]]  # qx qy qz qw
def angle_deg(a, b):
    return math.degrees(2 * math.acos(min(1.0, abs(sum(x * y for x, y in zip(a, b))))))
bins = {"0-5": [], "5-10": [], "10-21": []}
last = 2 * (n - 1)
for k in range(n - 1):
    if k in poses and last - k in poses:
        gap = (last - 2 * k) / fps
        key = "0-5" if gap <= 5 else "5-10" if gap <= 10 else "10-21"
        bins[key].append(angle_deg(poses[k], poses[last - k]))
e = json.load(open(eval_path))
s = json.load(open(summary_path))
cells = [f"{sum(v) / len(v):.3f} (max {max(v):.3f})" if v else "n/a" for v in bins.values()]
ends = f"{angle_deg(poses[0], poses[last]):.3f}" if 0 in poses and last in poses else "n/a"
cells.append(ends)
print(f"| {variant} | {len(poses)} | {s['breaks']} | {e['rotation_rmse_deg']:.3f} | "
      + " | ".join(cells) + f" | {line} | {len(poses) / float(wall):.1f} |")
PY
done
