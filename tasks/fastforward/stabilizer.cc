#include "tasks/fastforward/stabilizer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace ego {

std::vector<SO3d> SmoothRotations(const std::vector<SO3d>& world_from_cam, double sigma) {
  if (!(sigma > 0.0)) return world_from_cam;
  const int n = static_cast<int>(world_from_cam.size());
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<SO3d> smoothed(world_from_cam.size());
  for (int k = 0; k < n; ++k) {
    const SO3d& centre = world_from_cam[static_cast<size_t>(k)];
    const SO3d cam_from_world = centre.inverse();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double weights = 0.0;
    for (int m = std::max(0, k - radius); m <= std::min(n - 1, k + radius); ++m) {
      const double w = std::exp(-0.5 * (m - k) * (m - k) / (sigma * sigma));
      mean += w * (cam_from_world * world_from_cam[static_cast<size_t>(m)]).Log();
      weights += w;
    }
    smoothed[static_cast<size_t>(k)] = centre * SO3d::Exp(mean / weights);
  }
  return smoothed;
}

Status StabilizerOptions::Validate() const {
  if (!(smoothing_sigma >= 0.0) || !std::isfinite(smoothing_sigma)) {
    return InvalidArgumentError("the smoothing sigma must be >= 0");
  }
  if (!(crop > 0.0 && crop <= 1.0)) return InvalidArgumentError("the crop must be in (0, 1]");
  if (output_width < 0 || output_height < 0 || output_width % 2 != 0 || output_height % 2 != 0) {
    return InvalidArgumentError("the output size must be even (or 0 for the default)");
  }
  return Status::Ok();
}

StatusOr<RotationStabilizer> RotationStabilizer::Create(const CameraModel& source_camera,
                                                        const std::vector<SO3d>& world_from_cam,
                                                        const StabilizerOptions& options) {
  EGO_RETURN_IF_ERROR(options.Validate());
  RotationStabilizer stabilizer;
  stabilizer.camera_ = std::make_shared<const CameraModel>(source_camera);
  const int crop_width = 2 * static_cast<int>(0.5 * options.crop * source_camera.width());
  const int crop_height = 2 * static_cast<int>(0.5 * options.crop * source_camera.height());
  stabilizer.width_ = options.output_width > 0 ? options.output_width : crop_width;
  stabilizer.height_ = options.output_height > 0 ? options.output_height : crop_height;
  if (stabilizer.width_ < 2 || stabilizer.height_ < 2) {
    return InvalidArgumentError("the stabilised output would be smaller than 2x2 pixels");
  }
  // The source focal length, scaled when the output size differs from the crop.
  const Eigen::VectorXd params = source_camera.params();
  const double scale = static_cast<double>(stabilizer.width_) / std::max(crop_width, 2);
  const double fx = params[0] * scale;
  const double fy = params[1] * scale;
  const double cx = 0.5 * (stabilizer.width_ - 1);
  const double cy = 0.5 * (stabilizer.height_ - 1);
  stabilizer.rays_in_virtual_.reserve(static_cast<size_t>(stabilizer.width_) * stabilizer.height_);
  for (int v = 0; v < stabilizer.height_; ++v) {
    for (int u = 0; u < stabilizer.width_; ++u) {
      stabilizer.rays_in_virtual_.emplace_back((u - cx) / fx, (v - cy) / fy, 1.0);
    }
  }
  const std::vector<SO3d> world_from_virtual =
      SmoothRotations(world_from_cam, options.smoothing_sigma);
  stabilizer.virtual_from_cam_.reserve(world_from_cam.size());
  for (size_t k = 0; k < world_from_cam.size(); ++k) {
    stabilizer.virtual_from_cam_.push_back(world_from_virtual[k].inverse() * world_from_cam[k]);
  }
  return stabilizer;
}

cv::Mat RotationStabilizer::Warp(size_t k, const cv::Mat& image) const {
  const Eigen::Matrix3d cam_from_virtual = virtual_from_cam_.at(k).inverse().matrix();
  cv::Mat map_x(height_, width_, CV_32FC1);
  cv::Mat map_y(height_, width_, CV_32FC1);
  size_t p = 0;
  for (int v = 0; v < height_; ++v) {
    float* mx = map_x.ptr<float>(v);
    float* my = map_y.ptr<float>(v);
    for (int u = 0; u < width_; ++u, ++p) {
      Eigen::Vector2d pixel;
      if (camera_->Project(cam_from_virtual * rays_in_virtual_[p], &pixel)) {
        mx[u] = static_cast<float>(pixel.x());
        my[u] = static_cast<float>(pixel.y());
      } else {
        mx[u] = -1.0f;
        my[u] = -1.0f;
      }
    }
  }
  cv::Mat warped;
  cv::remap(image, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return warped;
}

}  // namespace ego
