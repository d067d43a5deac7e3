#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace ego {

// What the tasks produce: plain types, no files (their files, read by
// `egotask eval` and `egotask report` and written by the task commands, are
// datasets/task_results.h; formats: docs/formats.md).

// segment: labels "stationary" | "transit"; stairs: "static" | "stairs".
struct FrameClassification {
  static constexpr const char* kSegmentFormat = "egotask.segment/1";
  static constexpr const char* kStairsFormat = "egotask.stairs/1";

  struct Frame {
    int64_t index = 0;
    double timestamp_s = 0.0;
    std::string label;
    double probability = -1.0;  // Of the label; < 0 when not given.
  };
  struct Segment {
    double start_s = 0.0;
    double end_s = 0.0;
    std::string label;
  };
  std::string format;  // kSegmentFormat or kStairsFormat.
  double fps = 0.0;
  std::vector<Frame> frames;
  std::vector<Segment> segments;
};

struct FixationResult {
  static constexpr const char* kFormat = "egotask.gaze/1";
  struct Fixation {
    double start_s = 0.0;
    double end_s = 0.0;
    Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();
    std::vector<int64_t> frames;
  };
  std::vector<Fixation> fixations;
};

struct FastForwardResult {
  static constexpr const char* kFormat = "egotask.fastforward/1";
  double speedup = 0.0;                  // Requested.
  std::string method;                    // "egosampling", "hyperlapse", "uniform".
  std::vector<int64_t> selected_frames;  // Increasing source frame indices.
};

}  // namespace ego
