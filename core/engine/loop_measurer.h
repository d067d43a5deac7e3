#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <deque>
#include <optional>

#include "core/engine/loop_options.h"
#include "core/geometry/sim3.h"
#include "core/image/image_pyramid.h"
#include "core/loop/local_loop_closer.h"
#include "core/vo/depth_map.h"
#include "core/vo/keyframe.h"
#include "core/vo/tracker.h"

namespace ego {

// A keyframe kept for loops back to it: its final depth map compacted to the
// valid pixels (a fifth of the full map's memory) and its image at 8 bits,
// whose pyramid (four float images over five levels, 20 times the memory)
// is rebuilt, the same, when a loop is measured.
struct LoopKeyframe {
  int id = -1;
  int64_t frame_index = -1;
  double timestamp_s = 0.0;
  cv::Mat image;
  CompactDepthMap depth;
};

// The keyframes of the loop window with their final depth, oldest first: at
// most LoopOptions::kept_keyframes, none older than the closer's window.
class LoopKeyframes {
 public:
  explicit LoopKeyframes(const LoopOptions& options) : options_(options) {}

  // Keeps `keyframe` (whose depth is final) when loops are detected and averaged.
  void Keep(const Keyframe& keyframe);
  const LoopKeyframe* Find(int id) const;
  void Clear() { kept_.clear(); }

 private:
  LoopOptions options_;
  std::deque<LoopKeyframe> kept_;
};

// What measuring a loop from an old keyframe to the new one reads.
struct DirectLoop {
  DirectTracker* tracker = nullptr;
  const Keyframe* old = nullptr;                // Expanded from its LoopKeyframe.
  const Keyframe* current = nullptr;            // The new keyframe.
  const ImagePyramid* current_frame = nullptr;  // Its pyramid.
  Sim3d old_from_new;                           // From the odometry.
  AffineBrightness brightness;
  double typical_residual = 0.0;  // Of the tracked frames; 0 while unknown.
  double residual_factor = 2.0;   // A loop's residual may be this times it, at most.
};

// The rotation of the new keyframe from the old one by direct tracking
// against the old keyframe's depth, from the odometry's relative pose; and,
// with max_loop_asymmetry_deg, back (the old image against the new depth): a
// loop whose two directions disagree converged wrongly in one of them, one
// that agrees is their mean. Its sigma grows with the view angle.
// `track_seconds` receives the time spent tracking.
std::optional<LocalLoopCloser::Measurement> MeasureDirectLoop(const DirectLoop& loop,
                                                              const LoopClosureOptions& options,
                                                              double* track_seconds);

}  // namespace ego
