#pragma once

#include "core/base/status.h"

namespace ego {

// When the tracked frame becomes the next keyframe (NeedsNewKeyframe).
struct KeyframeOptions {
  // Frames between keyframes, at most. Default 10 [frames]; at least 1.
  int interval = 10;
  // Or when the camera has moved |t| * mean inverse depth beyond this from
  // the keyframe. Default 0.12 [1]; positive.
  double distance = 0.12;
  // Or when fewer of the keyframe's points than this stay in view. Default
  // 0.6, in [0, 1].
  double min_usage = 0.6;
  // A new keyframe whose propagated depth covers less than this fraction of
  // its gradient pixels gets the rest at its mean inverse depth with a large
  // variance (DepthMapper::FillUnknown). Default 0.15, in [0, 1]; 0 turns it
  // off.
  double fill_below_coverage = 0.15;

  Status Validate() const;
};

// Whether a frame tracked `frames_since_keyframe` frames after the keyframe,
// at distance `distance` (|t| in keyframe units) and with `point_usage` of
// the keyframe's points in view, becomes the next keyframe.
inline bool NeedsNewKeyframe(const KeyframeOptions& options, int frames_since_keyframe,
                             double distance, double point_usage) {
  return frames_since_keyframe >= options.interval || distance > options.distance ||
         point_usage < options.min_usage;
}

}  // namespace ego
