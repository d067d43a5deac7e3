#include "core/image/image_pyramid.h"

#include <opencv2/imgproc.hpp>

#include "core/base/check.h"

namespace ego {
namespace {

void CentralGradients(const cv::Mat& intensity, cv::Mat* grad_x, cv::Mat* grad_y,
                      cv::Mat* grad_sq) {
  const int rows = intensity.rows;
  const int cols = intensity.cols;
  grad_x->create(rows, cols, CV_32F);
  grad_y->create(rows, cols, CV_32F);
  grad_sq->create(rows, cols, CV_32F);
  grad_x->setTo(0.0f);
  grad_y->setTo(0.0f);
  grad_sq->setTo(0.0f);
  for (int y = 1; y + 1 < rows; ++y) {
    const float* above = intensity.ptr<float>(y - 1);
    const float* here = intensity.ptr<float>(y);
    const float* below = intensity.ptr<float>(y + 1);
    float* gx = grad_x->ptr<float>(y);
    float* gy = grad_y->ptr<float>(y);
    float* g2 = grad_sq->ptr<float>(y);
    for (int x = 1; x + 1 < cols; ++x) {
      gx[x] = 0.5f * (here[x + 1] - here[x - 1]);
      gy[x] = 0.5f * (below[x] - above[x]);
      g2[x] = gx[x] * gx[x] + gy[x] * gy[x];
    }
  }
}

// Averages 2x2 blocks; an odd last row or column averages what there is.
cv::Mat HalfSize(const cv::Mat& image) {
  const int rows = (image.rows + 1) / 2;
  const int cols = (image.cols + 1) / 2;
  cv::Mat half(rows, cols, CV_32F);
  for (int y = 0; y < rows; ++y) {
    const int y0 = 2 * y;
    const int y1 = std::min(2 * y + 1, image.rows - 1);
    const float* r0 = image.ptr<float>(y0);
    const float* r1 = image.ptr<float>(y1);
    float* out = half.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      const int x0 = 2 * x;
      const int x1 = std::min(2 * x + 1, image.cols - 1);
      out[x] = 0.25f * (r0[x0] + r0[x1] + r1[x0] + r1[x1]);
    }
  }
  return half;
}

}  // namespace

Status ImagePyramidOptions::Validate() const {
  if (levels < 1 || levels > 10) return InvalidArgumentError("pyramid levels must be 1 to 10");
  return Status::Ok();
}

PinholeCamera ImagePyramid::CameraAtLevel(const PinholeCamera& camera, int level) {
  double fx = camera.fx();
  double fy = camera.fy();
  double cx = camera.cx();
  double cy = camera.cy();
  int width = camera.width();
  int height = camera.height();
  for (int l = 0; l < level; ++l) {
    fx *= 0.5;
    fy *= 0.5;
    cx = (cx + 0.5) * 0.5 - 0.5;
    cy = (cy + 0.5) * 0.5 - 0.5;
    width = (width + 1) / 2;
    height = (height + 1) / 2;
  }
  return PinholeCamera(width, height, fx, fy, cx, cy);
}

ImagePyramid::ImagePyramid(const cv::Mat& image, const PinholeCamera& camera,
                           const ImagePyramidOptions& options) {
  EGO_CHECK(image.cols == camera.width() && image.rows == camera.height());
  EGO_CHECK(image.type() == CV_8UC1 || image.type() == CV_32FC1);
  cv::Mat intensity;
  if (image.type() == CV_32FC1) {
    intensity = image.clone();
  } else {
    image.convertTo(intensity, CV_32F);
  }
  levels_.reserve(static_cast<size_t>(options.levels));
  for (int l = 0; l < options.levels; ++l) {
    if (l > 0) intensity = HalfSize(levels_.back().intensity);
    ImageLevel level{intensity, {}, {}, {}, CameraAtLevel(camera, l)};
    CentralGradients(level.intensity, &level.grad_x, &level.grad_y, &level.grad_sq);
    levels_.push_back(std::move(level));
  }
}

}  // namespace ego
