#pragma once

// Cumulative displacement curves (Poleg, Arora, Peleg, "Temporal
// segmentation of egocentric videos", CVPR 2014): the frame is cut into a
// grid of blocks; the sparse Lucas-Kanade flow of each block's centre from
// frame to frame, summed over time, gives one x and one y curve a block. The
// flow-based baselines of `segment`, `stairs` and `gaze` are built on them.

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "core/base/status.h"

namespace ego {

struct DisplacementCurveOptions {
  int grid_cols = 10;  // Blocks across.
  int grid_rows = 5;   // Blocks down.
  int window_px = 21;  // Lucas-Kanade window at the finest level [px].
  int pyramid_levels = 3;
  // A block whose flow fails (or moves more than this fraction of the image
  // width in one frame) takes the median displacement of the other blocks.
  double max_step_fraction = 0.25;
  Status Validate() const;
};

// x[f][b], y[f][b]: the accumulated displacement [px] of block b at frame f
// (frame 0 is 0). Rows in frame order; blocks in row-major grid order.
struct DisplacementCurves {
  int grid_cols = 0;
  int grid_rows = 0;
  std::vector<double> timestamps_s;
  std::vector<std::vector<double>> x;
  std::vector<std::vector<double>> y;
  int num_frames() const { return static_cast<int>(x.size()); }
  int num_blocks() const { return grid_cols * grid_rows; }
};

// Builds the curves one frame at a time (frames of one size, 8-bit gray).
class DisplacementCurveBuilder {
 public:
  explicit DisplacementCurveBuilder(const DisplacementCurveOptions& options = {});

  Status Add(const cv::Mat& gray, double timestamp_s);
  const DisplacementCurves& curves() const { return curves_; }
  DisplacementCurves TakeCurves() { return std::move(curves_); }

 private:
  DisplacementCurveOptions options_;
  DisplacementCurves curves_;
  cv::Mat previous_;
  std::vector<cv::Point2f> centres_;
};

}  // namespace ego
