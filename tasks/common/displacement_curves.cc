#include "tasks/common/displacement_curves.h"

#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/stats.h"

namespace ego {

Status DisplacementCurveOptions::Validate() const {
  if (grid_cols < 1 || grid_rows < 1) {
    return InvalidArgumentError("the block grid needs at least one block");
  }
  if (window_px < 5) return InvalidArgumentError("window_px must be at least 5");
  if (pyramid_levels < 1) return InvalidArgumentError("pyramid_levels must be at least 1");
  if (!(max_step_fraction > 0.0)) return InvalidArgumentError("max_step_fraction must be positive");
  return Status::Ok();
}

DisplacementCurveBuilder::DisplacementCurveBuilder(const DisplacementCurveOptions& options)
    : options_(options) {
  curves_.grid_cols = options_.grid_cols;
  curves_.grid_rows = options_.grid_rows;
}

Status DisplacementCurveBuilder::Add(const cv::Mat& gray, double timestamp_s) {
  EGO_RETURN_IF_ERROR(options_.Validate());
  if (gray.empty() || gray.type() != CV_8UC1) {
    return InvalidArgumentError("displacement curves need 8-bit gray frames");
  }
  const int blocks = curves_.num_blocks();
  if (previous_.empty()) {
    centres_.clear();
    for (int r = 0; r < options_.grid_rows; ++r) {
      for (int c = 0; c < options_.grid_cols; ++c) {
        centres_.emplace_back(static_cast<float>((c + 0.5) * gray.cols / options_.grid_cols),
                              static_cast<float>((r + 0.5) * gray.rows / options_.grid_rows));
      }
    }
    curves_.x.assign(1, std::vector<double>(blocks, 0.0));
    curves_.y.assign(1, std::vector<double>(blocks, 0.0));
    curves_.timestamps_s.assign(1, timestamp_s);
    gray.copyTo(previous_);
    return Status::Ok();
  }
  if (gray.size() != previous_.size()) {
    return InvalidArgumentError("displacement curves need frames of one size");
  }
  // Each frame's flow starts from the fixed block centres again: the curves
  // accumulate the per-frame displacements, as in the paper.
  std::vector<cv::Point2f> moved;
  std::vector<uint8_t> found;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(previous_, gray, centres_, moved, found, error,
                           cv::Size(options_.window_px, options_.window_px),
                           options_.pyramid_levels - 1);
  const double max_step = options_.max_step_fraction * gray.cols;
  std::vector<double> dx(blocks, 0.0);
  std::vector<double> dy(blocks, 0.0);
  std::vector<bool> good(blocks, false);
  std::vector<double> good_dx;
  std::vector<double> good_dy;
  for (int b = 0; b < blocks; ++b) {
    dx[b] = moved[b].x - centres_[b].x;
    dy[b] = moved[b].y - centres_[b].y;
    good[b] = found[b] != 0 && std::isfinite(dx[b]) && std::isfinite(dy[b]) &&
              std::hypot(dx[b], dy[b]) <= max_step;
    if (good[b]) {
      good_dx.push_back(dx[b]);
      good_dy.push_back(dy[b]);
    }
  }
  const double fill_dx = Median(good_dx);
  const double fill_dy = Median(good_dy);
  std::vector<double> x = curves_.x.back();
  std::vector<double> y = curves_.y.back();
  for (int b = 0; b < blocks; ++b) {
    x[b] += good[b] ? dx[b] : fill_dx;
    y[b] += good[b] ? dy[b] : fill_dy;
  }
  curves_.x.push_back(std::move(x));
  curves_.y.push_back(std::move(y));
  curves_.timestamps_s.push_back(timestamp_s);
  gray.copyTo(previous_);
  return Status::Ok();
}

}  // namespace ego
