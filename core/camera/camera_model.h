#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/base/status.h"
#include "core/camera/equidistant_camera.h"
#include "core/camera/pinhole_camera.h"
#include "core/camera/radtan_camera.h"

namespace ego {

enum class CameraModelType { kPinhole, kRadTan, kEquidistant };

// The canonical name: "pinhole", "radtan" or "equidistant".
const char* CameraModelTypeName(CameraModelType type);

// Accepts the canonical names and the common aliases: "opencv", "plumb_bob",
// "radial-tangential" for radtan; "fisheye", "kannala_brandt", "kb4" for
// equidistant. Case-insensitive.
std::optional<CameraModelType> ParseCameraModelType(std::string_view name);

// A camera calibration as users write it: intrinsics for one image size.
// `distortion` holds k1 k2 p1 p2 [k3] for radtan (OpenCV's order; k3 may be
// left out), k1 k2 k3 k4 for equidistant, nothing for pinhole.
struct CameraCalibration {
  std::string model = "pinhole";
  int width = 0;              // pixels
  int height = 0;             // pixels
  double fx = 0.0, fy = 0.0;  // focal lengths, pixels
  double cx = 0.0, cy = 0.0;  // principal point, pixels, (0, 0) = centre of the top-left pixel
  std::vector<double> distortion;

  // True when the model is known, the size positive, the focal lengths
  // positive and finite, the principal point inside the image and the
  // distortion the right length and finite. Otherwise `why` says which.
  Status Validate() const;
};

// One camera model of any of the supported kinds, for code that should not
// care which (the undistorter, the CLI). Hot loops that project many points
// can std::visit variant() once and call the concrete model.
class CameraModel {
 public:
  using Variant = std::variant<PinholeCamera, RadTanCamera, EquidistantCamera>;

  CameraModel(PinholeCamera camera) : model_(std::move(camera)) {}      // NOLINT
  CameraModel(RadTanCamera camera) : model_(std::move(camera)) {}       // NOLINT
  CameraModel(EquidistantCamera camera) : model_(std::move(camera)) {}  // NOLINT

  bool Project(const Eigen::Vector3d& point_in_cam, Eigen::Vector2d* pixel,
               Eigen::Matrix<double, 2, 3>* d_pixel_d_point = nullptr) const;
  bool Unproject(const Eigen::Vector2d& pixel, Eigen::Vector3d* ray_in_cam,
                 Eigen::Matrix<double, 3, 2>* d_ray_d_pixel = nullptr) const;

  int width() const;
  int height() const;
  CameraModelType type() const;
  const char* name() const { return CameraModelTypeName(type()); }
  // fx fy cx cy followed by the distortion coefficients of the model.
  Eigen::VectorXd params() const;
  const Variant& variant() const { return model_; }

  // The model of the same lens for the image resized to new_width x
  // new_height. Fails unless the aspect ratio stays within 1%: a different
  // aspect means a different crop of the sensor, which scaling cannot give.
  StatusOr<CameraModel> ScaledTo(int new_width, int new_height) const;

  // Back to the user-facing form (radtan writes all five coefficients).
  CameraCalibration ToCalibration() const;

 private:
  Variant model_;
};

// Checks `calibration` and builds its model.
StatusOr<CameraModel> MakeCameraModel(const CameraCalibration& calibration);

// True when w1:h1 and w2:h2 differ by at most `tolerance` (relative).
bool SameAspectRatio(int w1, int h1, int w2, int h2, double tolerance = 0.01);

// "1920x1080 (16:9)" or "848x480 (1.77:1)" for messages.
std::string DescribeImageSize(int width, int height);

// `calibration` for a video of video_width x video_height: itself when the
// sizes agree, scaled when only the resolution differs (e.g. a 1920x1080
// calibration for a 640x360 video), and an error naming both sizes when the
// aspect ratios differ.
StatusOr<CameraCalibration> ScaleCalibrationToVideo(const CameraCalibration& calibration,
                                                    int video_width, int video_height);

// The check alone: OK when ScaleCalibrationToVideo would succeed.
Status CheckCalibrationMatchesVideo(const CameraCalibration& calibration, int video_width,
                                    int video_height);

}  // namespace ego
