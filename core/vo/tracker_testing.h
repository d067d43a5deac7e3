#pragma once

// Rendered views of a textured box with exact semi-dense keyframes, for the
// tests and the benchmark of the direct tracker (core/vo). Header-only; not
// for the product.

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "core/base/math.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/se3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"

namespace ego::tracker_testing {

inline constexpr int kWidth = 640;
inline constexpr int kHeight = 480;

inline PinholeCamera TestCamera() {
  return PinholeCamera(kWidth, kHeight, 480.0, 480.0, 319.5, 239.5);
}

// A smooth solid texture, evaluated at the 3D surface point so that it is
// continuous across the planes and exact for any viewpoint:
// I(P) = 120 + 75 tanh(2 s(P)), s a sum of sinusoids of unit variance over
// wavelengths 0.14 m to 1 m (15 to 100 pixels on the back wall), which the
// tanh sharpens into blobs with edges, like real texture.
class SolidTexture {
 public:
  explicit SolidTexture(uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
    const double wavenumbers[] = {6.0, 9.0, 14.0, 21.0, 30.0, 45.0};  // [rad / m]
    for (double k : wavenumbers) {
      for (int copy = 0; copy < 2; ++copy) {
        const Eigen::Vector3d direction(normal(rng), normal(rng), normal(rng));
        waves_.push_back({k * direction.normalized(), phase(rng)});
      }
    }
    amplitude_ = std::sqrt(2.0 / static_cast<double>(waves_.size()));
  }

  double operator()(const Eigen::Vector3d& point_in_world) const {
    double s = 0.0;
    for (const Wave& wave : waves_) s += std::sin(wave.frequency.dot(point_in_world) + wave.phase);
    return 120.0 + 75.0 * std::tanh(1.2 * amplitude_ * s);
  }

 private:
  struct Wave {
    Eigen::Vector3d frequency;
    double phase;
  };
  std::vector<Wave> waves_;
  double amplitude_ = 1.0;
};

// The inside of a box (a room): back wall z = 3, floor y = 0.8, ceiling
// y = -1, side walls x = -1.4 and x = 1.6, a wall behind at z = -2. Rays
// from inside hit exactly one plane first, and depth is continuous.
struct Render {
  cv::Mat intensity;  // CV_32F, rounded to integer grey levels like an 8-bit camera.
  cv::Mat depth;      // CV_32F, z in the camera [m].
};

inline Render RenderBox(const SolidTexture& texture, const SE3d& world_from_cam) {
  const PinholeCamera camera = TestCamera();
  const Eigen::Vector3d normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 1, 0},
                                     {0, 1, 0}, {1, 0, 0}, {1, 0, 0}};
  const double offsets[] = {3.0, -2.0, 0.8, -1.0, -1.4, 1.6};
  const Eigen::Matrix3d world_from_cam_rotation = world_from_cam.rotation().matrix();
  const Eigen::Vector3d origin = world_from_cam.translation();
  Render render{cv::Mat(kHeight, kWidth, CV_32F), cv::Mat(kHeight, kWidth, CV_32F)};
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      // Ray with z = 1 in the camera, so the ray parameter is the depth.
      const Eigen::Vector3d ray_in_cam((u - camera.cx()) / camera.fx(),
                                       (v - camera.cy()) / camera.fy(), 1.0);
      const Eigen::Vector3d ray_in_world = world_from_cam_rotation * ray_in_cam;
      double depth = std::numeric_limits<double>::infinity();
      for (int p = 0; p < 6; ++p) {
        const double denominator = normals[p].dot(ray_in_world);
        if (std::abs(denominator) < 1e-12) continue;
        const double t = (offsets[p] - normals[p].dot(origin)) / denominator;
        if (t > 0.0 && t < depth) depth = t;
      }
      render.depth.at<float>(v, u) = static_cast<float>(depth);
      render.intensity.at<float>(v, u) =
          static_cast<float>(std::round(texture(origin + depth * ray_in_world)));
    }
  }
  return render;
}

inline void AddNoise(double sigma, uint32_t seed, cv::Mat* image) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma));
  for (int v = 0; v < image->rows; ++v) {
    float* row = image->ptr<float>(v);
    for (int u = 0; u < image->cols; ++u) row[u] += noise(rng);
  }
}

// A keyframe with exact inverse depth at the pixels whose gradient exceeds
// `min_gradient`, the semi-dense map a converged depth filter would hold.
inline Keyframe MakeKeyframe(const Render& render, double min_gradient, int id = 0) {
  Keyframe keyframe;
  keyframe.id = id;
  keyframe.pyramid = std::make_shared<ImagePyramid>(render.intensity, TestCamera());
  keyframe.depth = DepthMap(kWidth, kHeight);
  const cv::Mat& grad_sq = keyframe.pyramid->level(0).grad_sq;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      if (grad_sq.at<float>(v, u) < min_gradient * min_gradient) continue;
      DepthHypothesis& h = keyframe.depth.at(u, v);
      h.inverse_depth = 1.0f / render.depth.at<float>(v, u);
      h.variance = 1e-6f;
      h.inverse_depth_smoothed = h.inverse_depth;
      h.variance_smoothed = h.variance;
      h.validity = 10;
      h.valid = true;
    }
  }
  return keyframe;
}

// Errors of an estimated frame_from_keyframe against the truth [m], [deg].
struct PoseError {
  double translation_m;
  double rotation_deg;
};

inline PoseError ErrorOf(const SE3d& estimate, const SE3d& truth) {
  const SE3d difference = estimate * truth.inverse();
  return {difference.translation().norm(), RadToDeg(difference.rotation().Log().norm())};
}

inline SE3d Motion(const Eigen::Vector3d& translation, const Eigen::Vector3d& axis,
                   double degrees) {
  return SE3d(SO3d::Exp(axis.normalized() * degrees * M_PI / 180.0), translation);
}

// world_from_frame of the second view; the keyframe sits at the world origin.
inline std::vector<SE3d> TestMotions() {
  return {Motion({0.04, -0.02, 0.05}, {0.3, 1.0, 0.2}, 2.0),
          Motion({-0.06, 0.03, -0.04}, {1.0, 0.2, -0.5}, 3.0),
          Motion({0.02, 0.05, 0.08}, {0.1, -0.3, 1.0}, 4.0)};
}

}  // namespace ego::tracker_testing
