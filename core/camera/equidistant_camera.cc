#include "core/camera/equidistant_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/check.h"

namespace ego {
namespace {

constexpr int kMaxUndistortIterations = 30;
constexpr double kUndistortTolerance = 1e-13;  // radians
// Below this off-axis distance (relative to the range) the model is the
// pinhole one to machine precision, and theta_d / r would be 0 / 0.
constexpr double kSmallRadius = 1e-10;
// Straight backwards (theta = pi) the direction of x / r is undefined.
constexpr double kLargestTheta = std::numbers::pi - 1e-6;

struct Polynomial {
  double k1, k2, k3, k4;
  // theta_d(theta)
  double Value(double theta) const {
    const double t2 = theta * theta;
    return theta * (1.0 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4))));
  }
  // d theta_d / d theta
  double Slope(double theta) const {
    const double t2 = theta * theta;
    return 1.0 + t2 * (3.0 * k1 + t2 * (5.0 * k2 + t2 * (7.0 * k3 + t2 * 9.0 * k4)));
  }
};

Polynomial PolynomialOf(const EquidistantCamera::Params& params) {
  return {params[4], params[5], params[6], params[7]};
}

double FindMaxTheta(const Polynomial& poly) {
  constexpr int kSteps = 4000;
  double previous = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    const double theta = kLargestTheta * i / kSteps;
    if (poly.Slope(theta) <= 0.0) {
      double good = previous, bad = theta;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (good + bad);
        (poly.Slope(mid) > 0.0 ? good : bad) = mid;
      }
      return good;
    }
    previous = theta;
  }
  return kLargestTheta;
}

}  // namespace

EquidistantCamera::EquidistantCamera(int width, int height, const Params& params)
    : width_(width), height_(height), params_(params) {
  EGO_CHECK(width > 0 && height > 0 && params[0] > 0 && params[1] > 0);
  const Polynomial poly = PolynomialOf(params_);
  max_theta_ = FindMaxTheta(poly);
  max_theta_d_ = poly.Value(max_theta_);
}

bool EquidistantCamera::Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel,
                                Eigen::Matrix<double, 2, 3>* d_pixel_d_point,
                                Eigen::Matrix<double, 2, kNumParams>* d_pixel_d_params) const {
  const double fx = params_[0], fy = params_[1], cx = params_[2], cy = params_[3];
  const double x = point_in_cam.x(), y = point_in_cam.y(), z = point_in_cam.z();
  const double r2 = x * x + y * y;
  const double r = std::sqrt(r2);
  const double range2 = r2 + z * z;
  if (!(range2 > 0.0) || !std::isfinite(range2)) return false;

  if (r < kSmallRadius * std::sqrt(range2)) {
    // On the optical axis: theta_d ~ theta ~ r / z, so the model is the pinhole
    // one; behind the camera the direction is undefined.
    if (!(z > 0.0)) return false;
    const double inv_z = 1.0 / z;
    *pixel = Eigen::Vector2d(fx * x * inv_z + cx, fy * y * inv_z + cy);
    if (d_pixel_d_point != nullptr) {
      *d_pixel_d_point << fx * inv_z, 0.0, -fx * x * inv_z * inv_z,  //
          0.0, fy * inv_z, -fy * y * inv_z * inv_z;
    }
    if (d_pixel_d_params != nullptr) {
      d_pixel_d_params->setZero();
      (*d_pixel_d_params)(0, 0) = x * inv_z;
      (*d_pixel_d_params)(1, 1) = y * inv_z;
      (*d_pixel_d_params)(0, 2) = 1.0;
      (*d_pixel_d_params)(1, 3) = 1.0;
    }
    return true;
  }

  const double theta = std::atan2(r, z);
  if (theta > max_theta_) return false;
  const Polynomial poly = PolynomialOf(params_);
  const double theta_d = poly.Value(theta);
  const double inv_r = 1.0 / r;
  const double scale = theta_d * inv_r;  // m = scale * (x, y)
  const double mx = scale * x, my = scale * y;
  *pixel = Eigen::Vector2d(fx * mx + cx, fy * my + cy);

  if (d_pixel_d_point != nullptr) {
    // theta = atan2(r, z): d theta/d(x, y) = z (x, y) / (r range^2),
    // d theta/dz = -r / range^2; scale = theta_d(theta) / r.
    const double d_theta_d_d_theta = poly.Slope(theta);
    const double inv_range2 = 1.0 / range2;
    const double d_theta_dx = z * x * inv_r * inv_range2;
    const double d_theta_dy = z * y * inv_r * inv_range2;
    const double d_theta_dz = -r * inv_range2;
    // d scale / dx = (theta_d' d_theta_dx r - theta_d x / r) / r^2
    const double d_scale_dx = (d_theta_d_d_theta * d_theta_dx - scale * x * inv_r) * inv_r;
    const double d_scale_dy = (d_theta_d_d_theta * d_theta_dy - scale * y * inv_r) * inv_r;
    const double d_scale_dz = d_theta_d_d_theta * d_theta_dz * inv_r;
    *d_pixel_d_point << fx * (scale + x * d_scale_dx), fx * x * d_scale_dy, fx * x * d_scale_dz,
        fy * y * d_scale_dx, fy * (scale + y * d_scale_dy), fy * y * d_scale_dz;
  }
  if (d_pixel_d_params != nullptr) {
    const double ux = x * inv_r, uy = y * inv_r;  // unit direction in the image
    const double t3 = theta * theta * theta;
    const double t5 = t3 * theta * theta;
    const double t7 = t5 * theta * theta;
    const double t9 = t7 * theta * theta;
    *d_pixel_d_params << mx, 0.0, 1.0, 0.0, fx * ux * t3, fx * ux * t5, fx * ux * t7, fx * ux * t9,
        0.0, my, 0.0, 1.0, fy * uy * t3, fy * uy * t5, fy * uy * t7, fy * uy * t9;
  }
  return true;
}

bool EquidistantCamera::Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam,
                                  Eigen::Matrix<double, 3, 2>* d_ray_d_pixel) const {
  const double fx = params_[0], fy = params_[1], cx = params_[2], cy = params_[3];
  const Eigen::Vector2d m((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  const double theta_d = m.norm();
  if (!(theta_d <= max_theta_d_)) return false;

  if (theta_d < kSmallRadius) {
    // ray ~ (m, 1) normalized; to first order its derivative is [I; -m^T].
    *ray_in_cam = Eigen::Vector3d(m.x(), m.y(), 1.0).normalized();
    if (d_ray_d_pixel != nullptr) {
      *d_ray_d_pixel << 1.0 / fx, 0.0, 0.0, 1.0 / fy, -m.x() / fx, -m.y() / fy;
    }
    return true;
  }

  const Polynomial poly = PolynomialOf(params_);
  double theta = std::min(theta_d, max_theta_);
  bool converged = false;
  for (int i = 0; i < kMaxUndistortIterations; ++i) {
    const double step = (poly.Value(theta) - theta_d) / poly.Slope(theta);
    theta = std::clamp(theta - step, 0.0, max_theta_);
    if (std::abs(step) < kUndistortTolerance) {
      converged = true;
      break;
    }
  }
  if (!converged || std::abs(poly.Value(theta) - theta_d) > 1e-10) return false;

  const double sin_theta = std::sin(theta), cos_theta = std::cos(theta);
  const double h = sin_theta / theta_d;  // ray_xy = h * m
  *ray_in_cam = Eigen::Vector3d(h * m.x(), h * m.y(), cos_theta);

  if (d_ray_d_pixel != nullptr) {
    // theta = g(theta_d) with g' = 1 / theta_d'(theta); d theta_d / dm = m^T / theta_d.
    const double d_theta_d_rho = 1.0 / poly.Slope(theta);
    const Eigen::RowVector2d d_rho_d_m = m.transpose() / theta_d;
    const double d_h_d_rho =
        (cos_theta * d_theta_d_rho * theta_d - sin_theta) / (theta_d * theta_d);
    Eigen::Matrix<double, 3, 2> d_ray_d_m;
    d_ray_d_m.topRows<2>() = h * Eigen::Matrix2d::Identity() + m * (d_h_d_rho * d_rho_d_m);
    d_ray_d_m.row(2) = -sin_theta * d_theta_d_rho * d_rho_d_m;
    d_ray_d_pixel->col(0) = d_ray_d_m.col(0) / fx;
    d_ray_d_pixel->col(1) = d_ray_d_m.col(1) / fy;
  }
  return true;
}

EquidistantCamera EquidistantCamera::ScaledTo(int new_width, int new_height) const {
  const double sx = static_cast<double>(new_width) / width_;
  const double sy = static_cast<double>(new_height) / height_;
  Params scaled = params_;
  scaled[0] *= sx;
  scaled[1] *= sy;
  scaled[2] = sx * (params_[2] + 0.5) - 0.5;
  scaled[3] = sy * (params_[3] + 0.5) - 0.5;
  return EquidistantCamera(new_width, new_height, scaled);
}

}  // namespace ego
