#include "core/camera/radtan_camera.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "core/base/check.h"
#include "core/camera/pinhole_camera.h"

namespace ego {
namespace {

constexpr int kMaxUndistortIterations = 30;
// On the z = 1 plane; 1e-12 is ~1e-9 px for any real focal length.
constexpr double kUndistortTolerance = 1e-12;
// Angles beyond this are never treated as valid, even when the polynomial
// stays monotonic: a perspective model cannot see 90 degrees off axis.
constexpr double kMaxAngleRad = 89.5 * std::numbers::pi / 180.0;

// d(r * radial(r^2)) / dr for the radial part of the model.
double RadialSlope(double k1, double k2, double k3, double r) {
  const double r2 = r * r;
  return 1.0 + r2 * (3.0 * k1 + r2 * (5.0 * k2 + r2 * 7.0 * k3));
}

// The first radius where the radial map stops increasing, searched in equal
// steps of angle (a radius grid would waste steps near 90 degrees), then
// refined by bisection.
double FindMaxValidRadius(double k1, double k2, double k3) {
  constexpr int kSteps = 4000;
  double previous_r = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    const double r = std::tan(kMaxAngleRad * i / kSteps);
    if (RadialSlope(k1, k2, k3, r) <= 0.0) {
      double good = previous_r, bad = r;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (good + bad);
        (RadialSlope(k1, k2, k3, mid) > 0.0 ? good : bad) = mid;
      }
      return good;
    }
    previous_r = r;
  }
  return std::tan(kMaxAngleRad);
}

}  // namespace

RadTanCamera::RadTanCamera(int width, int height, const Params& params)
    : width_(width),
      height_(height),
      params_(params),
      max_valid_radius_(FindMaxValidRadius(params[4], params[5], params[8])) {
  EGO_CHECK(width > 0 && height > 0 && params[0] > 0 && params[1] > 0);
}

Eigen::Vector2d RadTanCamera::Distort(const Eigen::Vector2d& undistorted,
                                      Eigen::Matrix2d* d_distorted_d_undistorted) const {
  const double k1 = params_[4], k2 = params_[5], p1 = params_[6], p2 = params_[7], k3 = params_[8];
  const double a = undistorted.x(), b = undistorted.y();
  const double r2 = a * a + b * b;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const Eigen::Vector2d distorted(a * radial + 2.0 * p1 * a * b + p2 * (r2 + 2.0 * a * a),
                                  b * radial + p1 * (r2 + 2.0 * b * b) + 2.0 * p2 * a * b);
  if (d_distorted_d_undistorted != nullptr) {
    const double d_radial_d_r2 = k1 + r2 * (2.0 * k2 + r2 * 3.0 * k3);
    const double cross = 2.0 * a * b * d_radial_d_r2 + 2.0 * p1 * a + 2.0 * p2 * b;
    *d_distorted_d_undistorted << radial + 2.0 * a * a * d_radial_d_r2 + 2.0 * p1 * b +
                                      6.0 * p2 * a,
        cross, cross, radial + 2.0 * b * b * d_radial_d_r2 + 6.0 * p1 * b + 2.0 * p2 * a;
  }
  return distorted;
}

bool RadTanCamera::Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel,
                           Eigen::Matrix<double, 2, 3>* d_pixel_d_point,
                           Eigen::Matrix<double, 2, kNumParams>* d_pixel_d_params) const {
  const double z = point_in_cam.z();
  if (!(z > internal::kMinProjectionDepth)) return false;
  const double inv_z = 1.0 / z;
  const Eigen::Vector2d undistorted(point_in_cam.x() * inv_z, point_in_cam.y() * inv_z);
  const double r2 = undistorted.squaredNorm();
  if (!(r2 <= max_valid_radius_ * max_valid_radius_)) return false;

  const double fx = params_[0], fy = params_[1], cx = params_[2], cy = params_[3];
  Eigen::Matrix2d d_distorted_d_undistorted;
  const Eigen::Vector2d distorted =
      Distort(undistorted, d_pixel_d_point != nullptr ? &d_distorted_d_undistorted : nullptr);
  *pixel = Eigen::Vector2d(fx * distorted.x() + cx, fy * distorted.y() + cy);

  if (d_pixel_d_point != nullptr) {
    Eigen::Matrix<double, 2, 3> d_undistorted_d_point;
    d_undistorted_d_point << inv_z, 0.0, -undistorted.x() * inv_z,  //
        0.0, inv_z, -undistorted.y() * inv_z;
    *d_pixel_d_point =
        Eigen::Vector2d(fx, fy).asDiagonal() * (d_distorted_d_undistorted * d_undistorted_d_point);
  }
  if (d_pixel_d_params != nullptr) {
    const double a = undistorted.x(), b = undistorted.y();
    const double r4 = r2 * r2;
    d_pixel_d_params->setZero();
    (*d_pixel_d_params)(0, 0) = distorted.x();
    (*d_pixel_d_params)(1, 1) = distorted.y();
    (*d_pixel_d_params)(0, 2) = 1.0;
    (*d_pixel_d_params)(1, 3) = 1.0;
    // k1, k2, p1, p2, k3.
    (*d_pixel_d_params).block<1, 5>(0, 4) << fx * a * r2, fx * a * r4, fx * 2.0 * a * b,
        fx * (r2 + 2.0 * a * a), fx * a * r4 * r2;
    (*d_pixel_d_params).block<1, 5>(1, 4) << fy * b * r2, fy * b * r4, fy * (r2 + 2.0 * b * b),
        fy * 2.0 * a * b, fy * b * r4 * r2;
  }
  return true;
}

bool RadTanCamera::Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam,
                             Eigen::Matrix<double, 3, 2>* d_ray_d_pixel) const {
  const double fx = params_[0], fy = params_[1], cx = params_[2], cy = params_[3];
  const Eigen::Vector2d distorted((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);

  // One fixed-point step: divide by the radial factor at the distorted radius.
  // Far better than starting at `distorted` when |k1| is large.
  const double k1 = params_[4], k2 = params_[5], k3 = params_[8];
  const double rd2 = distorted.squaredNorm();
  const double radial_guess = 1.0 + rd2 * (k1 + rd2 * (k2 + rd2 * k3));
  Eigen::Vector2d undistorted =
      radial_guess > 0.1 ? Eigen::Vector2d(distorted / radial_guess) : distorted;
  const double max_r2 = max_valid_radius_ * max_valid_radius_;
  if (undistorted.squaredNorm() > max_r2) {
    undistorted *= std::sqrt(max_r2 / undistorted.squaredNorm());
  }

  Eigen::Matrix2d d_distorted_d_undistorted;
  bool converged = false;
  for (int i = 0; i < kMaxUndistortIterations; ++i) {
    const Eigen::Vector2d residual = Distort(undistorted, &d_distorted_d_undistorted) - distorted;
    if (residual.norm() < kUndistortTolerance) {
      converged = true;
      break;
    }
    const Eigen::Vector2d step = d_distorted_d_undistorted.partialPivLu().solve(residual);
    if (!step.allFinite()) return false;
    undistorted -= step;
  }
  if (!converged || !(undistorted.squaredNorm() <= max_r2)) return false;

  Eigen::Matrix<double, 3, 2> d_ray_d_undistorted;
  *ray_in_cam = internal::NormalizedRay(undistorted,
                                        d_ray_d_pixel != nullptr ? &d_ray_d_undistorted : nullptr);
  if (d_ray_d_pixel != nullptr) {
    // Inverse function theorem: d undistorted / d distorted = J^-1.
    Distort(undistorted, &d_distorted_d_undistorted);
    const Eigen::Matrix2d d_undistorted_d_pixel =
        d_distorted_d_undistorted.inverse() * Eigen::Vector2d(1.0 / fx, 1.0 / fy).asDiagonal();
    *d_ray_d_pixel = d_ray_d_undistorted * d_undistorted_d_pixel;
  }
  return true;
}

RadTanCamera RadTanCamera::ScaledTo(int new_width, int new_height) const {
  const double sx = static_cast<double>(new_width) / width_;
  const double sy = static_cast<double>(new_height) / height_;
  Params scaled = params_;
  scaled[0] *= sx;
  scaled[1] *= sy;
  scaled[2] = sx * (params_[2] + 0.5) - 0.5;
  scaled[3] = sy * (params_[3] + 0.5) - 0.5;
  return RadTanCamera(new_width, new_height, scaled);
}

}  // namespace ego
