#!/usr/bin/env bash
# The suite on EuRoC MAV sequences in their published layout (SEQ/mav0/:
# cam0/data/*.png, cam0/data.csv, cam0/sensor.yaml,
# state_groundtruth_estimate0/data.csv): 'egotask report' on cam0 with its
# sensor.yaml calibration, 'egotask eval traj' against the ground truth of
# the body moved to cam0 by sensor.yaml's T_BS (layout.py euroc-gt; a
# groundtruth_cam0_tum.txt beside mav0/ serves when data.csv is absent, as
# in ../shared/data/euroc_v101_micro).
#
#   scripts/bench/datasets/euroc.sh SEQ... [-- egotask report options]
#   scripts/bench/datasets/euroc.sh ../shared/data/euroc_v101_micro
#
# Prints a markdown table (docs/benchmarks.md, "Public datasets").
source "$(dirname "$0")/common.sh"
split_args "$@"
set -- "${ARGS[@]}"
(($#)) || { echo "usage: $SCRIPT SEQ... [-- report options]" >&2; exit 2; }
suite_preamble "$@"
status=0
for seq in "$@"; do
  seq=${seq%/}
  [ "$(basename "$seq")" = mav0 ] && seq=$(dirname "$seq")
  name=$(basename "$seq")
  [ -f "$seq/mav0/cam0/data.csv" ] || { echo "$SCRIPT: $seq: no mav0/cam0/data.csv (not a EuRoC sequence)" >&2; status=1; continue; }
  gt=-
  if layout euroc-gt "$seq" "$WORK/$name.gt.txt" >"$WORK/$name.gt.log"; then
    gt=$WORK/$name.gt.txt
  fi
  suite_run "$name" euroc "$seq" "$gt" - --calib "$seq/mav0/cam0/sensor.yaml" || status=1
done
echo
echo "$SCRIPT: results in $WORK" >&2
exit $status
