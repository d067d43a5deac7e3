#pragma once

// Rotation-only stabilisation of the selected frames: a virtual pinhole
// camera sits where the real one is but turns with a smoothed version of its
// rotation; each output pixel reads the source pixel that sees the same ray.
// The output is a fixed-size crop (the virtual camera keeps the source focal
// length, so a crop of 0.8 keeps 80% of the field in each direction), which
// leaves room for the correction at the borders.

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/camera/camera_model.h"
#include "core/geometry/so3.h"

namespace ego {

// Gaussian smoothing of a rotation sequence: each rotation moved to the
// weighted mean (one Karcher step in its tangent space) of its neighbours
// within 3 sigma. sigma in samples; 0 returns the input.
std::vector<SO3d> SmoothRotations(const std::vector<SO3d>& world_from_cam, double sigma);

struct StabilizerOptions {
  // Of the virtual camera's rotation [output frames], default 3: larger is
  // steadier but lets the view lag behind turns (and leave the crop); 0
  // follows the egomotion exactly.
  double smoothing_sigma = 3.0;
  // Output field / source field, in (0, 1], default 0.8: smaller leaves more
  // margin for the smoothing to turn into (fewer black borders) at the cost
  // of field of view.
  double crop = 0.8;
  int output_width = 0;  // [px]; 0: crop x source size (rounded down to even).
  int output_height = 0;

  Status Validate() const;
};

class RotationStabilizer {
 public:
  // `world_from_cam`: the rotation of each frame to be warped, in order.
  static StatusOr<RotationStabilizer> Create(const CameraModel& source_camera,
                                             const std::vector<SO3d>& world_from_cam,
                                             const StabilizerOptions& options);

  // Frame k of the sequence, `image` of the source camera's size, warped
  // into the virtual camera (black where the source does not see).
  cv::Mat Warp(size_t k, const cv::Mat& image) const;

  int width() const { return width_; }
  int height() const { return height_; }
  // Of the virtual camera, from the real one, per frame.
  const std::vector<SO3d>& virtual_from_cam() const { return virtual_from_cam_; }

 private:
  RotationStabilizer() = default;

  std::shared_ptr<const CameraModel> camera_;  // Shared: stabilisers are cheap to move.
  int width_ = 0;
  int height_ = 0;
  std::vector<SO3d> virtual_from_cam_;
  std::vector<Eigen::Vector3d> rays_in_virtual_;  // One an output pixel, row-major.
};

}  // namespace ego
