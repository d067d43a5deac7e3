#include "core/camera/undistorter.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/base/check.h"

namespace ego {
namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// tan of the angle, in the pinhole sense (|x / z| or |y / z|), under which the
// source sees the image edge when walking from the principal point along
// `direction`. Edge pixels that the model cannot unproject (outside its
// valid domain) are skipped inwards, so the result is what the source sees.
double EdgeTangent(const CameraModel& source, const Eigen::Vector2d& principal_point,
                   const Eigen::Vector2d& edge) {
  const Eigen::Vector2d inwards = principal_point - edge;
  const int steps = std::max(1, static_cast<int>(std::ceil(inwards.norm())));
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector2d pixel = edge + inwards * (static_cast<double>(i) / steps);
    Eigen::Vector3d ray;
    if (!source.Unproject(pixel, &ray) || !(ray.z() > 0.0)) continue;
    const double lateral = std::abs(edge.x() != principal_point.x() ? ray.x() : ray.y());
    return lateral / ray.z();
  }
  return 0.0;
}

}  // namespace

Status UndistortOptions::Validate() const {
  if (working_width < 8 || working_width > 16384) {
    return InvalidArgumentError("working_width must be in [8, 16384] pixels");
  }
  if (!(max_horizontal_fov_deg > 1.0 && max_horizontal_fov_deg < 179.0)) {
    return InvalidArgumentError("max_horizontal_fov_deg must be in (1, 179) degrees");
  }
  return Status::Ok();
}

StatusOr<Undistorter> Undistorter::Create(const CameraModel& source,
                                          const UndistortOptions& options) {
  if (const Status invalid = options.Validate(); !invalid.ok()) {
    return InvalidArgumentError("undistortion options: " + invalid.message());
  }

  const int width = std::min(options.working_width, source.width());
  const int height = std::max(1, static_cast<int>(std::lround(static_cast<double>(width) *
                                                              source.height() / source.width())));

  const Eigen::VectorXd params = source.params();
  const Eigen::Vector2d principal(params[2], params[3]);
  const double left = -0.5, right = source.width() - 0.5;
  const double top = -0.5, bottom = source.height() - 0.5;
  const double tan_x = std::min({EdgeTangent(source, principal, {left, principal.y()}),
                                 EdgeTangent(source, principal, {right, principal.y()}),
                                 std::tan(0.5 * Radians(options.max_horizontal_fov_deg))});
  const double tan_y = std::min(EdgeTangent(source, principal, {principal.x(), top}),
                                EdgeTangent(source, principal, {principal.x(), bottom}));
  if (!(tan_x > 0.0) || !(tan_y > 0.0)) {
    return InvalidArgumentError(std::string("the ") + source.name() +
                                " camera sees nothing in front of it at its image edges");
  }
  // The larger focal length satisfies both limits: nothing outside the source.
  const double focal = std::max(0.5 * width / tan_x, 0.5 * height / tan_y);
  const PinholeCamera working(width, height, focal, focal, 0.5 * (width - 1), 0.5 * (height - 1));

  Undistorter undistorter(source, working);
  undistorter.map_x_.create(height, width, CV_32FC1);
  undistorter.map_y_.create(height, width, CV_32FC1);
  for (int v = 0; v < height; ++v) {
    float* row_x = undistorter.map_x_.ptr<float>(v);
    float* row_y = undistorter.map_y_.ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      Eigen::Vector3d ray_in_cam;
      Eigen::Vector2d source_pixel;
      working.Unproject(Eigen::Vector2d(u, v), &ray_in_cam);
      const bool seen = source.Project(ray_in_cam, &source_pixel) && source_pixel.x() >= left &&
                        source_pixel.x() <= right && source_pixel.y() >= top &&
                        source_pixel.y() <= bottom;
      row_x[u] = seen ? static_cast<float>(source_pixel.x()) : -1.0f;
      row_y[u] = seen ? static_cast<float>(source_pixel.y()) : -1.0f;
    }
  }
  // Fixed-point maps: cv::remap's fast path, a fraction of the float maps' memory.
  cv::convertMaps(undistorter.map_x_, undistorter.map_y_, undistorter.map_xy_, undistorter.map_a_,
                  CV_16SC2);
  return undistorter;
}

void Undistorter::Apply(const cv::Mat& src, cv::Mat* dst) const {
  EGO_CHECK(src.cols == source_.width() && src.rows == source_.height());
  cv::remap(src, *dst, map_xy_, map_a_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
}

cv::Point2f Undistorter::SourcePixel(int u, int v) const {
  assert(u >= 0 && u < working_.width() && v >= 0 && v < working_.height());
  return {map_x_.at<float>(v, u), map_y_.at<float>(v, u)};
}

}  // namespace ego
