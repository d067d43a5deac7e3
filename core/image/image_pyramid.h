#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"

namespace ego {

// One level of a working-image pyramid: intensity and its central-difference
// gradients as CV_32F, and the pinhole camera of that level.
struct ImageLevel {
  cv::Mat intensity;  // CV_32F, grey levels 0..255.
  cv::Mat grad_x;     // d intensity / d u (central differences, 0 at the border).
  cv::Mat grad_y;     // d intensity / d v.
  cv::Mat grad_sq;    // grad_x^2 + grad_y^2, for choosing pixels with texture.
  PinholeCamera camera;
};

struct ImagePyramidOptions {
  int levels = 5;  // Number of levels; level l has size ceil(size / 2^l).
  Status Validate() const;
};

// A coarse-to-fine pyramid of a working image. Level 0 is the image itself;
// each coarser level averages 2x2 blocks (which keeps pixel centres
// consistent: u_{l+1} = (u_l + 0.5) / 2 - 0.5, so the camera of level l+1
// has f/2 and c_{l+1} = (c_l + 0.5) / 2 - 0.5).
class ImagePyramid {
 public:
  // `image` is CV_8UC1 or CV_32FC1 of the camera's size.
  ImagePyramid(const cv::Mat& image, const PinholeCamera& camera,
               const ImagePyramidOptions& options = {});

  int num_levels() const { return static_cast<int>(levels_.size()); }
  const ImageLevel& level(int l) const { return levels_[static_cast<size_t>(l)]; }

  // The camera of a level 2^l times smaller than `camera`, as described above.
  static PinholeCamera CameraAtLevel(const PinholeCamera& camera, int level);

 private:
  std::vector<ImageLevel> levels_;
};

// Bilinear interpolation of a CV_32F image at (u, v), pixel centres at
// integers. The caller keeps (u, v) inside [0, cols-1) x [0, rows-1).
inline float InterpolateBilinear(const cv::Mat& image, float u, float v) {
  const int x = static_cast<int>(u);
  const int y = static_cast<int>(v);
  const float dx = u - static_cast<float>(x);
  const float dy = v - static_cast<float>(y);
  const float* row0 = image.ptr<float>(y) + x;
  const float* row1 = row0 + image.step1();
  return (1.0f - dy) * ((1.0f - dx) * row0[0] + dx * row0[1]) +
         dy * ((1.0f - dx) * row1[0] + dx * row1[1]);
}

// True when (u, v) can be interpolated with a `margin` of pixels to spare.
inline bool InsideImage(const cv::Mat& image, float u, float v, float margin = 1.0f) {
  return u >= margin && v >= margin && u < static_cast<float>(image.cols) - 1.0f - margin &&
         v < static_cast<float>(image.rows) - 1.0f - margin;
}

}  // namespace ego
