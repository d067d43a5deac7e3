#!/usr/bin/env bash
# The suite on HUJI EgoSeg-style videos with activity labels: every video
# under DIR (mp4, avi, mov, mkv; any case), and its labels, a file of the same
# name with .csv or .txt in DIR/annotations/, DIR/labels/ or beside the video,
# rows "start,end,class" (comma, tab or space separated; seconds, or frame
# numbers when the header says start_frame; a header and '#' comments
# allowed). EgoSeg's classes map to the segment task's: walking, running,
# biking, driving, car, bus, passenger, riding, horseback, skiing, sailing ->
# transit; standing, sitting, static -> stationary; others are not scored.
# 'egotask report' on each video (a calib.json beside the videos is used, else
# egotask's default camera, the GoPro Hero3 wide of the EgoSeg recordings;
# -- --camera/--calib to change it), and the segment accuracy on the labels.
# The published annotation files were not available to check this reader
# against: convert them to these rows if they differ.
#
#   scripts/bench/datasets/egoseg.sh DIR... [-- egotask report options]
#
# Prints a markdown table (docs/benchmarks.md, "Public datasets").
source "$(dirname "$0")/common.sh"
split_args "$@"
set -- "${ARGS[@]}"
(($#)) || { echo "usage: $SCRIPT DIR... [-- report options]" >&2; exit 2; }
suite_preamble "$@"
status=0
for dir in "$@"; do
  dir=${dir%/}
  mapfile -t videos < <(find -L "$dir" -type f \( -iname '*.mp4' -o -iname '*.avi' -o -iname '*.mov' \
    -o -iname '*.mkv' \) | sort)
  ((${#videos[@]})) || { echo "$SCRIPT: $dir: no videos" >&2; status=1; continue; }
  for video in "${videos[@]}"; do
    stem=$(basename "${video%.*}")
    labels=-
    for candidate in "$dir/annotations/$stem" "$dir/labels/$stem" "${video%.*}"; do
      for ext in csv txt; do
        if [ "$labels" = - ] && [ -f "$candidate.$ext" ]; then labels=$candidate.$ext; fi
      done
    done
    [ "$labels" = - ] && echo "$SCRIPT: $stem: no labels found" >&2
    suite_run "$stem" egoseg "$video" - "$labels" || status=1
  done
done
echo
echo "$SCRIPT: results in $WORK" >&2
exit $status
