#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/se3.h"

namespace ego {

// How the engine starts a segment (TwoViewInitializer).
struct TwoViewOptions {
  // Corners tracked (KLT) from the reference frame. Default 600; more help a
  // scene of little texture, fewer start faster. At least 20.
  int corners = 600;
  // The median corner motion from the reference at which the essential
  // matrix is first tried [px]. Default 18, for a 640-pixel working image:
  // scale it with the working width.
  double min_parallax_px = 18.0;
  // Frames buffered for the two-view start; beyond them the segment starts
  // from the paper's random depth map (a camera that only rotates never
  // gives parallax) [frames]. Default 45, 1.5 s at 30 Hz. At least 2.
  int max_frames = 45;

  Status Validate() const;
};

// The relative pose of two views and the reference's triangulated points.
struct TwoViewStart {
  SE3d current_from_reference;  // Translation in the points' unit.
  // Reference pixels and their inverse depths, normalised to a mean of 1.
  std::vector<std::pair<Eigen::Vector2d, double>> points;
};

// The relative pose and triangulated inverse depths from corner tracks
// (`reference[k]` seen at `current[k]`) of one pinhole camera: an essential
// matrix (RANSAC), at least 30 points in front of both views and a median
// parallax of at least 1 deg. None when the motion is too close to a pure
// rotation to triangulate.
std::optional<TwoViewStart> TwoViewGeometry(const std::vector<cv::Point2f>& reference,
                                            const std::vector<cv::Point2f>& current,
                                            const PinholeCamera& camera);

// A frame held back while the two-view start waits for parallax.
struct BufferedFrame {
  int64_t index = 0;
  double timestamp_s = 0.0;
  cv::Mat working;                   // CV_8UC1 working image.
  std::vector<cv::Point2f> corners;  // Positions of the reference's tracked corners.
};

// Buffers the first frames of a segment and tracks the reference's corners
// through them (KLT), until they show enough parallax for TwoViewGeometry.
// When the corners are lost the latest frame becomes the reference; the
// frames before it stay buffered for a random start.
class TwoViewInitializer {
 public:
  explicit TwoViewInitializer(const TwoViewOptions& options) : options_(options) {}

  enum class Next {
    kWait,         // Buffer more frames.
    kTry,          // Try TryTwoView.
    kForceRandom,  // More than max_frames: start from random depth.
  };
  Next Add(const cv::Mat& working, double timestamp_s, int64_t index);

  // The two-view start from the reference to the last frame, when the median
  // corner motion reaches min_parallax_px and the geometry is good.
  std::optional<TwoViewStart> TryTwoView(const PinholeCamera& camera) const;

  bool empty() const { return buffer_.empty(); }
  size_t size() const { return buffer_.size(); }
  size_t reference_index() const { return reference_; }
  const BufferedFrame& reference() const { return buffer_[reference_]; }
  const BufferedFrame& frame(size_t k) const { return buffer_[k]; }
  // Hands out the frames after the reference and empties the buffer.
  std::vector<BufferedFrame> TakeFramesAfterReference();
  void Clear();

 private:
  void DetectCorners(BufferedFrame* frame) const;

  TwoViewOptions options_;
  std::vector<BufferedFrame> buffer_;
  size_t reference_ = 0;
};

}  // namespace ego
