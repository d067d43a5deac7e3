#!/usr/bin/env bash
# The suite on TUM monoVO sequences in their published layout (sequence_NN/:
# images.zip or images/, times.txt, camera.txt, groundtruthSync.txt): the
# images listed with their times.txt timestamps as a TUM folder, camera.txt's
# FOV model converted to the closest equidistant model (layout.py; pinhole
# when omega is 0), then 'egotask report' and 'egotask eval traj' against the
# rows of groundtruthSync.txt that have a pose (the start and the end).
# pcalib.txt and vignette.png (photometric calibration) are not used.
#
#   scripts/bench/datasets/tum_mono.sh SEQ... [-- egotask report options]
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
  name=$(basename "$seq")
  for f in times.txt camera.txt; do
    [ -f "$seq/$f" ] || { echo "$SCRIPT: $seq: no $f (not a TUM monoVO sequence)" >&2; status=1; continue 2; }
  done
  view=$WORK/$name.tum
  layout tum-mono "$seq" "$view" >/dev/null
  gt=-
  [ -s "$view/groundtruth.txt" ] && gt=$view/groundtruth.txt
  suite_run "$name" tum-mono "$view" "$gt" - --calib "$view/calib.json" || status=1
done
echo
echo "$SCRIPT: results in $WORK" >&2
exit $status
