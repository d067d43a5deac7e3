#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "core/base/status.h"

namespace ego::synth {

// The camera of the synthetic generator: pinhole, or equidistant fisheye in
// the Kannala-Brandt form of OpenCV's cv::fisheye:
//   theta = atan2(|(x, y)|, z),  theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4
//   theta^8), u = fx * theta_d * x / r + cx,  v = fy * theta_d * y / r + cy,   r = |(x, y)|.
// Pixel centres are at integer coordinates (OpenCV convention): pixel (0, 0)
// covers [-0.5, 0.5]^2.
//
// The same math as core/camera's PinholeCamera and EquidistantCamera (the
// tests check that they agree), kept separate because the renderer's rays
// and pixel footprints are computed from it: core's Unproject evaluates in
// another order and stops Newton at 1e-13 rad instead of 1e-15, which moves
// the last bits of about a fifth of the rays, and through them rendered
// bytes of every synthetic video.
struct SynthCamera {
  enum class Model { kPinhole, kFisheye };

  Model model = Model::kFisheye;
  int width = 640;                                 // pixels
  int height = 480;                                // pixels
  double fx = 300.0, fy = 300.0;                   // pixels (per radian of theta_d for the fisheye)
  double cx = 319.5, cy = 239.5;                   // pixels
  std::array<double, 4> k = {0.0, 0.0, 0.0, 0.0};  // Kannala-Brandt k1..k4 (fisheye only)

  // A pinhole with the given horizontal field of view (degrees), square pixels.
  static SynthCamera Pinhole(int width, int height, double horizontal_fov_deg);
  // A GoPro-like wide camera: fisheye with mild Kannala-Brandt terms and
  // the given horizontal field of view (default about 110 degrees).
  static SynthCamera Fisheye(int width, int height, double horizontal_fov_deg = 110.0);

  // False for points behind a pinhole or beyond the fisheye's valid angle.
  bool Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel) const;
  // The unit viewing ray through `pixel`; false where no ray maps there.
  // Fisheye: Newton iterations on theta_d(theta) = r_d (converges to 1e-15).
  bool Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam) const;
  // Largest theta (radians) the model is used for: theta_d is monotonic below it.
  double MaxTheta() const;

  // InvalidArgument when the size or focal lengths are out of range or a
  // fisheye's image corners lie beyond the valid angle.
  Status Validate() const;
};

}  // namespace ego::synth
