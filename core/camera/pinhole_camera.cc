#include "core/camera/pinhole_camera.h"

#include <cmath>

#include "core/base/check.h"

namespace ego {

PinholeCamera::PinholeCamera(int width, int height, double fx, double fy, double cx, double cy)
    : PinholeCamera(width, height, Params(fx, fy, cx, cy)) {}

PinholeCamera::PinholeCamera(int width, int height, const Params& params)
    : width_(width), height_(height), params_(params) {
  EGO_CHECK(width > 0 && height > 0 && params[0] > 0 && params[1] > 0);
}

bool PinholeCamera::Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel,
                            Eigen::Matrix<double, 2, 3>* d_pixel_d_point,
                            Eigen::Matrix<double, 2, kNumParams>* d_pixel_d_params) const {
  const double z = point_in_cam.z();
  if (!(z > internal::kMinProjectionDepth)) return false;
  const double inv_z = 1.0 / z;
  const double a = point_in_cam.x() * inv_z;
  const double b = point_in_cam.y() * inv_z;
  *pixel = Eigen::Vector2d(fx() * a + cx(), fy() * b + cy());
  if (d_pixel_d_point != nullptr) {
    *d_pixel_d_point << fx() * inv_z, 0.0, -fx() * a * inv_z,  //
        0.0, fy() * inv_z, -fy() * b * inv_z;
  }
  if (d_pixel_d_params != nullptr) {
    *d_pixel_d_params << a, 0.0, 1.0, 0.0,  //
        0.0, b, 0.0, 1.0;
  }
  return true;
}

bool PinholeCamera::Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam,
                              Eigen::Matrix<double, 3, 2>* d_ray_d_pixel) const {
  const Eigen::Vector2d point_on_plane((pixel.x() - cx()) / fx(), (pixel.y() - cy()) / fy());
  Eigen::Matrix<double, 3, 2> d_ray_d_plane;
  *ray_in_cam =
      internal::NormalizedRay(point_on_plane, d_ray_d_pixel != nullptr ? &d_ray_d_plane : nullptr);
  if (d_ray_d_pixel != nullptr) {
    d_ray_d_pixel->col(0) = d_ray_d_plane.col(0) / fx();
    d_ray_d_pixel->col(1) = d_ray_d_plane.col(1) / fy();
  }
  return true;
}

PinholeCamera PinholeCamera::ScaledTo(int new_width, int new_height) const {
  const double sx = static_cast<double>(new_width) / width_;
  const double sy = static_cast<double>(new_height) / height_;
  return PinholeCamera(new_width, new_height, sx * fx(), sy * fy(), sx * (cx() + 0.5) - 0.5,
                       sy * (cy() + 0.5) - 0.5);
}

namespace internal {

Eigen::Vector3d NormalizedRay(const Eigen::Vector2d& point_on_plane,
                              Eigen::Matrix<double, 3, 2>* d_ray_d_point_on_plane) {
  const Eigen::Vector3d unnormalized(point_on_plane.x(), point_on_plane.y(), 1.0);
  const double inv_norm = 1.0 / unnormalized.norm();
  const Eigen::Vector3d ray = unnormalized * inv_norm;
  if (d_ray_d_point_on_plane != nullptr) {
    // d(v / |v|)/dv = (I - r r^T) / |v|; only the x and y columns vary.
    const Eigen::Matrix3d d_ray_d_v =
        (Eigen::Matrix3d::Identity() - ray * ray.transpose()) * inv_norm;
    *d_ray_d_point_on_plane = d_ray_d_v.leftCols<2>();
  }
  return ray;
}

}  // namespace internal
}  // namespace ego
