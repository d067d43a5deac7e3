#!/usr/bin/env bash
# The suite on TUM RGB-D sequences in their published layout
# (rgbd_dataset_freiburgN_NAME/: rgb.txt, rgb/*.png, groundtruth.txt; depth is
# not used): 'egotask report' on the colour images, 'egotask eval traj'
# against groundtruth.txt. The intrinsics are the published ones of the
# freiburg 1/2/3 Kinect named in the folder, or --calib FILE.
#
#   scripts/bench/datasets/tum_rgbd.sh [--calib FILE] SEQ... [-- egotask report options]
#   WORK=out/tum scripts/bench/datasets/tum_rgbd.sh ~/data/rgbd_dataset_freiburg1_xyz
#
# Prints a markdown table (docs/benchmarks.md, "Public datasets").
source "$(dirname "$0")/common.sh"
split_args "$@"
set -- "${ARGS[@]}"
calib=""
[ "${1:-}" = --calib ] && { calib=$2; shift 2; }
(($#)) || { echo "usage: $SCRIPT [--calib FILE] SEQ... [-- report options]" >&2; exit 2; }
suite_preamble "$@"
status=0
for seq in "$@"; do
  seq=${seq%/}
  name=$(basename "$seq")
  [ -f "$seq/rgb.txt" ] || { echo "$SCRIPT: $seq: no rgb.txt (not a TUM RGB-D sequence)" >&2; status=1; continue; }
  args=()
  if [ -n "$calib" ]; then
    args=(--calib "$calib")
  elif layout tum-rgbd-calib "$seq" "$WORK/$name.calib.json" >/dev/null; then
    args=(--calib "$WORK/$name.calib.json")
  else
    echo "$SCRIPT: $name: no freiburg number in the name and no --calib: egotask's default camera" >&2
  fi
  gt=-
  [ -f "$seq/groundtruth.txt" ] && gt=$seq/groundtruth.txt
  suite_run "$name" tum-rgbd "$seq" "$gt" - "${args[@]}" || status=1
done
echo
echo "$SCRIPT: results in $WORK" >&2
exit $status
