#!/usr/bin/env bash
# The suite on the Hyperlapse sample videos (Joshi et al. 2015; plain video
# files, no ground truth): 'egotask report' on each video given, or on every
# video in each folder given (a calib.json beside a video is used, else
# egotask's default camera; -- --camera/--calib to change it). The
# fast-forward column is EgoSampling at the report's --speedup (10).
#
#   scripts/bench/datasets/hyperlapse.sh DIR|VIDEO... [-- egotask report options]
#
# Prints a markdown table (docs/benchmarks.md, "Public datasets").
source "$(dirname "$0")/common.sh"
split_args "$@"
set -- "${ARGS[@]}"
(($#)) || { echo "usage: $SCRIPT DIR|VIDEO... [-- report options]" >&2; exit 2; }
suite_preamble "$@"
status=0
for path in "$@"; do
  if [ -d "$path" ]; then
    mapfile -t videos < <(find -L "$path" -maxdepth 1 -type f \( -iname '*.mp4' -o -iname '*.avi' \
      -o -iname '*.mov' -o -iname '*.mkv' \) | sort)
  else
    videos=("$path")
  fi
  ((${#videos[@]})) || { echo "$SCRIPT: $path: no videos" >&2; status=1; continue; }
  for video in "${videos[@]}"; do
    [ -f "$video" ] || { echo "$SCRIPT: $video: no such file" >&2; status=1; continue; }
    suite_run "$(basename "${video%.*}")" hyperlapse "$video" - - || status=1
  done
done
echo
echo "$SCRIPT: results in $WORK" >&2
exit $status
