#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/status.h"

namespace ego {

// Ground-truth labels of a video (written by `egotask synth`, read by
// `egotask eval` and the training commands). Format: docs/formats.md.

enum class Activity { kTransit, kStationary, kStairs };
const char* ActivityName(Activity activity);  // "transit", "stationary", "stairs"
bool ParseActivity(const std::string& name, Activity* activity);

struct FrameLabel {
  int64_t index = 0;
  double timestamp_s = 0.0;
  Activity activity = Activity::kTransit;
  int fixation_id = -1;  // -1: no fixation in this frame.
};

struct FixationLabel {
  int id = 0;
  int64_t start_frame = 0;  // First frame of the fixation.
  int64_t end_frame = 0;    // Last frame (inclusive).
  double start_s = 0.0;
  double end_s = 0.0;  // Timestamp of the last frame.
  Eigen::Vector3d target_in_world = Eigen::Vector3d::Zero();
};

struct Labels {
  static constexpr const char* kFormat = "egotask.labels/1";
  double fps = 0.0;
  std::vector<FrameLabel> frames;        // One per frame, by increasing index.
  std::vector<FixationLabel> fixations;  // By increasing start; never overlapping.
};

// Checks order and consistency: frame indices increase, fixations do not
// overlap and lie inside the video, every frame's fixation id names one.
Status ValidateLabels(const Labels& labels);

}  // namespace ego
