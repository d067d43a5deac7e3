#!/usr/bin/env bash
# Trains the default activity models shipped in models/ (segment.json,
# stairs.json) from synthetic video with fixed seeds: egotask synth
# (mixed_day, seeds 1-4, 1800 frames at 320x240) -> egotask egomotion ->
# egotask train on the estimated trajectories and the labels.json.
#
#   scripts/train_models.sh              # WORK=DIR keeps (and reuses) the rendered data
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${EGOTASK_BUILD_DIR:-build}/bin/egotask
[ -x "$BIN" ] || { echo "train_models.sh: build first (scripts/build.sh)" >&2; exit 1; }
WORK=${WORK:-$(mktemp -d -t egotask-models-XXXX)}
SEEDS=${SEEDS:-1 2 3 4}
source scripts/activity_data.sh
mkdir -p "$WORK" models
for seed in $SEEDS; do activity_video "$seed"; done
# Without the rotation-rate features: they teach segment that standing means
# looking around, so that a still camera (EuRoC) would be walking, and on the
# test videos of scripts/bench/activity.sh they do not help stairs either
# (docs/activity.md). The other options are the defaults of 'egotask train':
# gravity levelled with the motion, and for stairs the edge windows and the
# motion gate (feature version 2).
for task in segment stairs; do
  # shellcheck disable=SC2046
  "$BIN" train "$task" $(activity_data_args est.txt $SEEDS) --no-rotation -o "models/$task.json" --quiet
done
echo "train_models.sh: data in $WORK"
