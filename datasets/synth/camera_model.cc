#include "datasets/synth/camera_model.h"

#include <algorithm>
#include <cmath>

#include "core/base/math.h"

namespace ego::synth {
namespace {

constexpr double kThetaCap = DegToRad(100.0);

double DistortTheta(const std::array<double, 4>& k, double theta) {
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

double DistortThetaDerivative(const std::array<double, 4>& k, double theta) {
  const double t2 = theta * theta;
  return 1.0 + t2 * (3.0 * k[0] + t2 * (5.0 * k[1] + t2 * (7.0 * k[2] + t2 * 9.0 * k[3])));
}

}  // namespace

SynthCamera SynthCamera::Pinhole(int width, int height, double horizontal_fov_deg) {
  SynthCamera camera;
  camera.model = Model::kPinhole;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * width / std::tan(DegToRad(0.5 * horizontal_fov_deg));
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  camera.k = {0.0, 0.0, 0.0, 0.0};
  return camera;
}

SynthCamera SynthCamera::Fisheye(int width, int height, double horizontal_fov_deg) {
  SynthCamera camera;
  camera.model = Model::kFisheye;
  camera.width = width;
  camera.height = height;
  // Mild terms of the size found in calibrations of GoPro-like lenses.
  camera.k = {0.035, -0.008, 0.002, -0.0003};
  const double theta_edge = DegToRad(0.5 * horizontal_fov_deg);
  camera.fx = camera.fy = 0.5 * width / DistortTheta(camera.k, theta_edge);
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

double SynthCamera::MaxTheta() const {
  if (model == Model::kPinhole) return 0.5 * M_PI - 1e-6;
  // Where d theta_d / d theta first reaches zero, capped at 100 degrees.
  for (double theta = 0.0; theta < kThetaCap; theta += 1e-3) {
    if (DistortThetaDerivative(k, theta) <= 0.0) return theta;
  }
  return kThetaCap;
}

bool SynthCamera::Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel) const {
  const double x = point_in_cam.x(), y = point_in_cam.y(), z = point_in_cam.z();
  if (model == Model::kPinhole) {
    if (z <= 1e-12) return false;
    *pixel = Eigen::Vector2d(fx * x / z + cx, fy * y / z + cy);
    return true;
  }
  const double r = std::hypot(x, y);
  const double theta = std::atan2(r, z);
  // Cheap validity test (MaxTheta() scans): beyond the cap, or where theta_d
  // stops growing, the model is not used.
  if (theta > kThetaCap || DistortThetaDerivative(k, theta) <= 0.0) return false;
  if (r < 1e-15) {
    if (z <= 0.0) return false;
    *pixel = Eigen::Vector2d(cx, cy);
    return true;
  }
  const double scale = DistortTheta(k, theta) / r;
  *pixel = Eigen::Vector2d(fx * x * scale + cx, fy * y * scale + cy);
  return true;
}

bool SynthCamera::Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam) const {
  const double xd = (pixel.x() - cx) / fx;
  const double yd = (pixel.y() - cy) / fy;
  if (model == Model::kPinhole) {
    *ray_in_cam = Eigen::Vector3d(xd, yd, 1.0).normalized();
    return true;
  }
  const double rd = std::hypot(xd, yd);
  if (rd < 1e-15) {
    *ray_in_cam = Eigen::Vector3d::UnitZ();
    return true;
  }
  if (rd > DistortTheta(k, kThetaCap)) return false;
  double theta = rd;  // equidistant guess; the terms are small corrections
  for (int i = 0; i < 30; ++i) {
    const double step = (DistortTheta(k, theta) - rd) / DistortThetaDerivative(k, theta);
    theta -= step;
    if (std::abs(step) < 1e-15) break;
  }
  if (!(theta >= 0.0 && theta <= kThetaCap) || DistortThetaDerivative(k, theta) <= 0.0)
    return false;
  const double s = std::sin(theta) / rd;
  *ray_in_cam = Eigen::Vector3d(xd * s, yd * s, std::cos(theta));
  return true;
}

Status SynthCamera::Validate() const {
  if (width < 8 || height < 8)
    return InvalidArgumentError("camera size must be at least 8x8 pixels");
  if (!(fx > 0.0) || !(fy > 0.0)) return InvalidArgumentError("focal lengths must be positive");
  if (model == Model::kFisheye) {
    // Every pixel of the image must map to a ray (corners included).
    const double corner_x = std::max(cx, width - 1 - cx) / fx;
    const double corner_y = std::max(cy, height - 1 - cy) / fy;
    if (std::hypot(corner_x, corner_y) > DistortTheta(k, MaxTheta())) {
      return InvalidArgumentError("fisheye image corners lie beyond the model's valid angle");
    }
  }
  return Status::Ok();
}

}  // namespace ego::synth
