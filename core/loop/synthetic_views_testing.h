#pragma once

// Renders 8-bit views of simple textured scenes with known poses, for the
// tests and the benchmark of core/loop. Header-only; not for the product.
//
// The texture is a sum of two random grey-level voxel grids (cells of 0.31 m
// and 0.13 m) evaluated at the 3D surface point, so it is exact for any
// viewpoint and its cell boundaries meet in corners (what FAST detects):
//
// * RenderSky: the camera at the centre of a textured sphere of radius 6 m
//   -- the image depends only on the rotation (a pure rotation is exact);
// * RenderRoom: the inside of a 6 x 2 x 6 m box with the camera inside, so a
//   translation gives parallax.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/camera/pinhole_camera.h"
#include "core/geometry/se3.h"

namespace ego::testing_internal {

inline double HashToUnit(int64_t x, int64_t y, int64_t z, uint64_t seed) {
  uint64_t h = seed * 0x9E3779B97F4A7C15ull;
  for (int64_t v : {x, y, z}) {
    h ^= static_cast<uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
  }
  return static_cast<double>(h >> 11) / static_cast<double>(1ull << 53);
}

inline double VoxelTexture(const Eigen::Vector3d& point, uint64_t seed) {
  double value = 0.0;
  const double sizes[] = {0.31, 0.13};
  for (int level = 0; level < 2; ++level) {
    const Eigen::Vector3d cell = (point / sizes[level]).array().floor();
    value += 0.5 * HashToUnit(static_cast<int64_t>(cell.x()), static_cast<int64_t>(cell.y()),
                              static_cast<int64_t>(cell.z()), seed + level);
  }
  return 25.0 + 205.0 * value;
}

// Renders with 2x2 supersampling; `surface` maps (origin, unit direction) in
// the world to the surface point hit.
template <typename Surface>
cv::Mat RenderView(const PinholeCamera& camera, const SE3d& world_from_cam, uint64_t seed,
                   const Surface& surface) {
  cv::Mat image(camera.height(), camera.width(), CV_8UC1);
  const Eigen::Matrix3d rotation = world_from_cam.rotation().matrix();
  const Eigen::Vector3d origin = world_from_cam.translation();
  for (int v = 0; v < camera.height(); ++v) {
    uint8_t* row = image.ptr<uint8_t>(v);
    for (int u = 0; u < camera.width(); ++u) {
      double sum = 0.0;
      for (int s = 0; s < 4; ++s) {
        const double su = u - 0.25 + 0.5 * (s % 2);
        const double sv = v - 0.25 + 0.5 * (s / 2);
        const Eigen::Vector3d ray((su - camera.cx()) / camera.fx(),
                                  (sv - camera.cy()) / camera.fy(), 1.0);
        sum += VoxelTexture(surface(origin, (rotation * ray).normalized()), seed);
      }
      row[u] = static_cast<uint8_t>(std::clamp(std::lround(0.25 * sum), 0l, 255l));
    }
  }
  return image;
}

inline cv::Mat RenderSky(const PinholeCamera& camera, const SO3d& world_from_cam,
                         uint64_t seed = 1) {
  return RenderView(camera, SE3d(world_from_cam, Eigen::Vector3d::Zero()), seed,
                    [](const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
                      return Eigen::Vector3d(origin + 6.0 * direction);
                    });
}

// Box walls at x = +-3, y = -1.2 and 0.8, z = +-3 (camera y down).
inline cv::Mat RenderRoom(const PinholeCamera& camera, const SE3d& world_from_cam,
                          uint64_t seed = 1) {
  return RenderView(camera, world_from_cam, seed,
                    [](const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
                      const double low[3] = {-3.0, -1.2, -3.0};
                      const double high[3] = {3.0, 0.8, 3.0};
                      double nearest = std::numeric_limits<double>::infinity();
                      for (int axis = 0; axis < 3; ++axis) {
                        if (std::abs(direction[axis]) < 1e-12) continue;
                        const double wall = direction[axis] > 0.0 ? high[axis] : low[axis];
                        nearest = std::min(nearest, (wall - origin[axis]) / direction[axis]);
                      }
                      return Eigen::Vector3d(origin + nearest * direction);
                    });
}

}  // namespace ego::testing_internal
