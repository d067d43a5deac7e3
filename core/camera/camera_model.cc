#include "core/camera/camera_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace ego {
namespace {

// How many distortion coefficients a model takes: [min, max].
struct DistortionCount {
  size_t min, max;
};

DistortionCount DistortionCountOf(CameraModelType type) {
  switch (type) {
    case CameraModelType::kPinhole:
      return {0, 0};
    case CameraModelType::kRadTan:
      return {4, 5};
    case CameraModelType::kEquidistant:
      return {4, 4};
  }
  return {0, 0};
}

const char* DistortionLayout(CameraModelType type) {
  switch (type) {
    case CameraModelType::kPinhole:
      return "none";
    case CameraModelType::kRadTan:
      return "k1 k2 p1 p2 [k3]";
    case CameraModelType::kEquidistant:
      return "k1 k2 k3 k4";
  }
  return "";
}

std::string Lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string FormatNumber(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

}  // namespace

const char* CameraModelTypeName(CameraModelType type) {
  switch (type) {
    case CameraModelType::kPinhole:
      return PinholeCamera::kName;
    case CameraModelType::kRadTan:
      return RadTanCamera::kName;
    case CameraModelType::kEquidistant:
      return EquidistantCamera::kName;
  }
  return "unknown";
}

std::optional<CameraModelType> ParseCameraModelType(std::string_view name) {
  const std::string lower = Lowercase(name);
  if (lower == "pinhole") return CameraModelType::kPinhole;
  if (lower == "radtan" || lower == "opencv" || lower == "plumb_bob" ||
      lower == "radial-tangential" || lower == "radial_tangential") {
    return CameraModelType::kRadTan;
  }
  if (lower == "equidistant" || lower == "fisheye" || lower == "kannala_brandt" ||
      lower == "kannala-brandt" || lower == "kb4") {
    return CameraModelType::kEquidistant;
  }
  return std::nullopt;
}

Status CameraCalibration::Validate() const {
  const std::optional<CameraModelType> type = ParseCameraModelType(model);
  if (!type) {
    return InvalidArgumentError(
        "unknown camera model '" + model +
        "' (expected pinhole, radtan/opencv/plumb_bob or equidistant/fisheye)");
  }
  if (width <= 0 || height <= 0) {
    return InvalidArgumentError("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not positive");
  }
  if (!std::isfinite(fx)) return InvalidArgumentError("fx is not a finite number");
  if (!std::isfinite(fy)) return InvalidArgumentError("fy is not a finite number");
  if (!(fx > 0.0)) return InvalidArgumentError("fx = " + FormatNumber(fx) + " is not > 0");
  if (!(fy > 0.0)) return InvalidArgumentError("fy = " + FormatNumber(fy) + " is not > 0");
  // The image spans [-0.5, width - 0.5]; a principal point outside it is
  // always a mistake (a calibration for another resolution, swapped fields).
  if (!std::isfinite(cx) || !std::isfinite(cy))
    return InvalidArgumentError("the principal point is not finite");
  if (cx < -0.5 || cx > width - 0.5) {
    return InvalidArgumentError("cx = " + FormatNumber(cx) + " is outside the image width " +
                                std::to_string(width));
  }
  if (cy < -0.5 || cy > height - 0.5) {
    return InvalidArgumentError("cy = " + FormatNumber(cy) + " is outside the image height " +
                                std::to_string(height));
  }
  const DistortionCount count = DistortionCountOf(*type);
  if (distortion.size() < count.min || distortion.size() > count.max) {
    const std::string expected =
        count.min == count.max ? std::to_string(count.min)
                               : std::to_string(count.min) + " or " + std::to_string(count.max);
    return InvalidArgumentError(std::string("model ") + CameraModelTypeName(*type) + " takes " +
                                expected + " distortion coefficients (" + DistortionLayout(*type) +
                                "), got " + std::to_string(distortion.size()));
  }
  for (size_t i = 0; i < distortion.size(); ++i) {
    if (!std::isfinite(distortion[i])) {
      return InvalidArgumentError("distortion coefficient " + std::to_string(i) +
                                  " is not a finite number");
    }
  }
  return Status::Ok();
}

bool CameraModel::Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel,
                          Eigen::Matrix<double, 2, 3>* d_pixel_d_point) const {
  return std::visit(
      [&](const auto& camera) { return camera.Project(point_in_cam, pixel, d_pixel_d_point); },
      model_);
}

bool CameraModel::Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam,
                            Eigen::Matrix<double, 3, 2>* d_ray_d_pixel) const {
  return std::visit(
      [&](const auto& camera) { return camera.Unproject(pixel, ray_in_cam, d_ray_d_pixel); },
      model_);
}

int CameraModel::width() const {
  return std::visit([](const auto& camera) { return camera.width(); }, model_);
}

int CameraModel::height() const {
  return std::visit([](const auto& camera) { return camera.height(); }, model_);
}

CameraModelType CameraModel::type() const {
  switch (model_.index()) {
    case 0:
      return CameraModelType::kPinhole;
    case 1:
      return CameraModelType::kRadTan;
    default:
      return CameraModelType::kEquidistant;
  }
}

Eigen::VectorXd CameraModel::params() const {
  return std::visit([](const auto& camera) { return Eigen::VectorXd(camera.params()); }, model_);
}

StatusOr<CameraModel> CameraModel::ScaledTo(int new_width, int new_height) const {
  if (new_width <= 0 || new_height <= 0) {
    return InvalidArgumentError("cannot scale a camera to " + std::to_string(new_width) + "x" +
                                std::to_string(new_height));
  }
  if (!SameAspectRatio(width(), height(), new_width, new_height)) {
    return InvalidArgumentError("camera is " + DescribeImageSize(width(), height()) +
                                " but the image is " + DescribeImageSize(new_width, new_height));
  }
  return std::visit(
      [&](const auto& camera) { return CameraModel(camera.ScaledTo(new_width, new_height)); },
      model_);
}

CameraCalibration CameraModel::ToCalibration() const {
  const Eigen::VectorXd p = params();
  CameraCalibration calibration;
  calibration.model = name();
  calibration.width = width();
  calibration.height = height();
  calibration.fx = p[0];
  calibration.fy = p[1];
  calibration.cx = p[2];
  calibration.cy = p[3];
  calibration.distortion.assign(p.data() + 4, p.data() + p.size());
  return calibration;
}

StatusOr<CameraModel> MakeCameraModel(const CameraCalibration& calibration) {
  if (const Status invalid = calibration.Validate(); !invalid.ok()) {
    return InvalidArgumentError("bad calibration: " + invalid.message());
  }
  const CameraCalibration& c = calibration;
  const std::vector<double>& d = c.distortion;
  switch (*ParseCameraModelType(c.model)) {
    case CameraModelType::kPinhole:
      return CameraModel(PinholeCamera(c.width, c.height, c.fx, c.fy, c.cx, c.cy));
    case CameraModelType::kRadTan: {
      RadTanCamera::Params params;
      params << c.fx, c.fy, c.cx, c.cy, d[0], d[1], d[2], d[3], d.size() > 4 ? d[4] : 0.0;
      return CameraModel(RadTanCamera(c.width, c.height, params));
    }
    case CameraModelType::kEquidistant: {
      EquidistantCamera::Params params;
      params << c.fx, c.fy, c.cx, c.cy, d[0], d[1], d[2], d[3];
      return CameraModel(EquidistantCamera(c.width, c.height, params));
    }
  }
  return InternalError("unhandled camera model");
}

bool SameAspectRatio(int w1, int h1, int w2, int h2, double tolerance) {
  if (w1 <= 0 || h1 <= 0 || w2 <= 0 || h2 <= 0) return false;
  const double aspect1 = static_cast<double>(w1) / h1;
  const double aspect2 = static_cast<double>(w2) / h2;
  return std::abs(aspect1 / aspect2 - 1.0) <= tolerance;
}

std::string DescribeImageSize(int width, int height) {
  std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) return size;
  const int divisor = std::gcd(width, height);
  const int aw = width / divisor, ah = height / divisor;
  if (aw <= 32 && ah <= 32)
    return size + " (" + std::to_string(aw) + ":" + std::to_string(ah) + ")";
  char ratio[32];
  std::snprintf(ratio, sizeof(ratio), " (%.2f:1)", static_cast<double>(width) / height);
  return size + ratio;
}

StatusOr<CameraCalibration> ScaleCalibrationToVideo(const CameraCalibration& calibration,
                                                    int video_width, int video_height) {
  if (const Status invalid = calibration.Validate(); !invalid.ok()) {
    return InvalidArgumentError("bad calibration: " + invalid.message());
  }
  if (video_width <= 0 || video_height <= 0) {
    return InvalidArgumentError("video size " + std::to_string(video_width) + "x" +
                                std::to_string(video_height) + " is not positive");
  }
  if (calibration.width == video_width && calibration.height == video_height) return calibration;
  if (!SameAspectRatio(calibration.width, calibration.height, video_width, video_height)) {
    return InvalidArgumentError(
        "calibration is " + DescribeImageSize(calibration.width, calibration.height) +
        " but the video is " + DescribeImageSize(video_width, video_height) +
        "; a different aspect ratio is a different crop of the sensor, so give a calibration "
        "made for this video mode");
  }
  const double sx = static_cast<double>(video_width) / calibration.width;
  const double sy = static_cast<double>(video_height) / calibration.height;
  CameraCalibration scaled = calibration;
  scaled.width = video_width;
  scaled.height = video_height;
  scaled.fx *= sx;
  scaled.fy *= sy;
  scaled.cx = sx * (calibration.cx + 0.5) - 0.5;
  scaled.cy = sy * (calibration.cy + 0.5) - 0.5;
  return scaled;
}

Status CheckCalibrationMatchesVideo(const CameraCalibration& calibration, int video_width,
                                    int video_height) {
  return ScaleCalibrationToVideo(calibration, video_width, video_height).status();
}

}  // namespace ego
