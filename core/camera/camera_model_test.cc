#include "core/camera/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ego {
namespace {

CameraCalibration MaxCalibration() {
  CameraCalibration calibration;
  calibration.model = "equidistant";
  calibration.width = 848;
  calibration.height = 480;
  calibration.fx = 375.0;
  calibration.fy = 375.0;
  calibration.cx = 424.0;
  calibration.cy = 240.0;
  calibration.distortion = {0.070, 0.0, 0.0, 0.0};
  return calibration;
}

CameraCalibration EurocCalibration() {
  CameraCalibration calibration;
  calibration.model = "radtan";
  calibration.width = 752;
  calibration.height = 480;
  calibration.fx = 458.654;
  calibration.fy = 457.296;
  calibration.cx = 367.215;
  calibration.cy = 248.375;
  calibration.distortion = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05};
  return calibration;
}

std::string WhyInvalid(const CameraCalibration& calibration) {
  const Status status = calibration.Validate();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  return status.message();
}

TEST(CameraModelTypeTest, ParsesNamesAndAliases) {
  EXPECT_EQ(ParseCameraModelType("pinhole"), CameraModelType::kPinhole);
  for (const char* name : {"radtan", "opencv", "plumb_bob", "radial-tangential", "RadTan"}) {
    EXPECT_EQ(ParseCameraModelType(name), CameraModelType::kRadTan) << name;
  }
  for (const char* name : {"equidistant", "fisheye", "kannala_brandt", "KB4"}) {
    EXPECT_EQ(ParseCameraModelType(name), CameraModelType::kEquidistant) << name;
  }
  EXPECT_FALSE(ParseCameraModelType("omni").has_value());
  EXPECT_FALSE(ParseCameraModelType("").has_value());
}

TEST(CameraCalibrationTest, AcceptsRealCalibrations) {
  EXPECT_TRUE(MaxCalibration().Validate().ok()) << MaxCalibration().Validate().message();
  EXPECT_TRUE(EurocCalibration().Validate().ok()) << EurocCalibration().Validate().message();
  CameraCalibration five = EurocCalibration();
  five.distortion.push_back(0.001);
  EXPECT_TRUE(five.Validate().ok()) << five.Validate().message();
}

TEST(CameraCalibrationTest, RejectsEachKindOfMistake) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CameraCalibration c = MaxCalibration();
  c.model = "omni";
  EXPECT_NE(WhyInvalid(c).find("unknown camera model 'omni'"), std::string::npos);

  c = MaxCalibration();
  c.height = 0;
  EXPECT_NE(WhyInvalid(c).find("848x0"), std::string::npos);

  c = MaxCalibration();
  c.fx = -375.0;
  EXPECT_NE(WhyInvalid(c).find("fx = -375"), std::string::npos);
  c.fx = nan;
  EXPECT_NE(WhyInvalid(c).find("fx"), std::string::npos);
  c = MaxCalibration();
  c.fy = inf;
  EXPECT_NE(WhyInvalid(c).find("fy"), std::string::npos);

  c = MaxCalibration();
  c.cx = 900.0;
  EXPECT_NE(WhyInvalid(c).find("cx = 900 is outside the image width 848"), std::string::npos);
  c = MaxCalibration();
  c.cy = -3.0;
  EXPECT_NE(WhyInvalid(c).find("cy"), std::string::npos);
  c.cy = nan;
  EXPECT_NE(WhyInvalid(c).find("principal point is not finite"), std::string::npos);

  c = MaxCalibration();
  c.distortion = {0.07};
  EXPECT_NE(WhyInvalid(c).find("equidistant takes 4 distortion coefficients (k1 k2 k3 k4), got 1"),
            std::string::npos);
  c = EurocCalibration();
  c.distortion.assign(8, 0.0);
  EXPECT_NE(WhyInvalid(c).find("radtan takes 4 or 5"), std::string::npos);
  c = EurocCalibration();
  c.model = "pinhole";
  EXPECT_NE(WhyInvalid(c).find("pinhole takes 0"), std::string::npos);
  c = EurocCalibration();
  c.distortion[2] = nan;
  EXPECT_NE(WhyInvalid(c).find("distortion coefficient 2"), std::string::npos);
}

TEST(CameraModelTest, BuildsTheModelOfEachCalibration) {
  StatusOr<CameraModel> fisheye = MakeCameraModel(MaxCalibration());
  ASSERT_TRUE(fisheye.ok()) << fisheye.status().ToString();
  EXPECT_EQ(fisheye->type(), CameraModelType::kEquidistant);
  EXPECT_STREQ(fisheye->name(), "equidistant");
  EXPECT_EQ(fisheye->width(), 848);
  EXPECT_EQ(fisheye->height(), 480);

  StatusOr<CameraModel> radtan = MakeCameraModel(EurocCalibration());
  ASSERT_TRUE(radtan.ok());
  EXPECT_EQ(radtan->type(), CameraModelType::kRadTan);
  // Four coefficients mean k3 = 0.
  EXPECT_EQ(radtan->params().size(), 9);
  EXPECT_EQ(radtan->params()[8], 0.0);

  CameraCalibration pinhole = EurocCalibration();
  pinhole.model = "pinhole";
  pinhole.distortion.clear();
  StatusOr<CameraModel> pinhole_model = MakeCameraModel(pinhole);
  ASSERT_TRUE(pinhole_model.ok());
  EXPECT_EQ(pinhole_model->type(), CameraModelType::kPinhole);

  CameraCalibration bad = MaxCalibration();
  bad.fx = 0.0;
  StatusOr<CameraModel> failed = MakeCameraModel(bad);
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(failed.status().message().find("fx"), std::string::npos);
}

TEST(CameraModelTest, DispatchesToTheConcreteModel) {
  const CameraModel model = *MakeCameraModel(EurocCalibration());
  const RadTanCamera& concrete = std::get<RadTanCamera>(model.variant());
  const Eigen::Vector3d point_in_cam(0.3, -0.2, 1.5);
  Eigen::Vector2d pixel_model, pixel_concrete;
  Eigen::Matrix<double, 2, 3> d_model, d_concrete;
  ASSERT_TRUE(model.Project(point_in_cam, &pixel_model, &d_model));
  ASSERT_TRUE(concrete.Project(point_in_cam, &pixel_concrete, &d_concrete));
  EXPECT_EQ(pixel_model, pixel_concrete);
  EXPECT_EQ(d_model, d_concrete);
  Eigen::Vector3d ray;
  ASSERT_TRUE(model.Unproject(pixel_model, &ray));
  EXPECT_LT((ray - point_in_cam.normalized()).norm(), 1e-9);
}

TEST(CameraModelTest, ToCalibrationRoundTrips) {
  const CameraModel model = *MakeCameraModel(MaxCalibration());
  const CameraCalibration back = model.ToCalibration();
  EXPECT_EQ(back.model, "equidistant");
  EXPECT_EQ(back.width, 848);
  EXPECT_EQ(back.cx, 424.0);
  EXPECT_EQ(back.distortion, MaxCalibration().distortion);
  const CameraCalibration radtan = MakeCameraModel(EurocCalibration())->ToCalibration();
  EXPECT_EQ(radtan.distortion.size(), 5u);
}

TEST(CameraModelTest, ScalesToTheSameAspectAndRefusesAnother) {
  const CameraModel model = *MakeCameraModel(EurocCalibration());
  StatusOr<CameraModel> half = model.ScaledTo(376, 240);
  ASSERT_TRUE(half.ok());
  EXPECT_EQ(half->width(), 376);
  // The image centre of the resized image sees what the centre of the
  // original saw.
  Eigen::Vector3d ray_full, ray_half;
  ASSERT_TRUE(model.Unproject(Eigen::Vector2d(375.5, 239.5), &ray_full));
  ASSERT_TRUE(half->Unproject(Eigen::Vector2d(187.5, 119.5), &ray_half));
  EXPECT_LT((ray_full - ray_half).norm(), 1e-9);

  StatusOr<CameraModel> squashed = model.ScaledTo(640, 480);
  ASSERT_FALSE(squashed.ok());
  EXPECT_EQ(squashed.status().message(),
            "camera is 752x480 (1.57:1) but the image is 640x480 (4:3)");
  EXPECT_FALSE(model.ScaledTo(0, 480).ok());
}

TEST(ImageSizeTest, DescribesAspectRatios) {
  EXPECT_EQ(DescribeImageSize(1920, 1080), "1920x1080 (16:9)");
  EXPECT_EQ(DescribeImageSize(640, 480), "640x480 (4:3)");
  EXPECT_EQ(DescribeImageSize(848, 480), "848x480 (1.77:1)");
  EXPECT_TRUE(SameAspectRatio(1920, 1080, 848, 480));  // 0.6% apart: the same mode
  EXPECT_FALSE(SameAspectRatio(1920, 1080, 1440, 1080));
  EXPECT_FALSE(SameAspectRatio(1920, 1080, 0, 1080));
}

TEST(ScaleCalibrationToVideoTest, KeepsScalesOrRefuses) {
  const CameraCalibration max = MaxCalibration();
  StatusOr<CameraCalibration> same = ScaleCalibrationToVideo(max, 848, 480);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->fx, 375.0);
  EXPECT_EQ(same->cx, 424.0);

  StatusOr<CameraCalibration> doubled = ScaleCalibrationToVideo(max, 1696, 960);
  ASSERT_TRUE(doubled.ok());
  EXPECT_EQ(doubled->width, 1696);
  EXPECT_DOUBLE_EQ(doubled->fx, 750.0);
  EXPECT_DOUBLE_EQ(doubled->cx, 2.0 * (424.0 + 0.5) - 0.5);
  EXPECT_EQ(doubled->distortion, max.distortion);
  EXPECT_TRUE(CheckCalibrationMatchesVideo(max, 1696, 960).ok());

  const Status mismatch = CheckCalibrationMatchesVideo(max, 640, 480);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_EQ(mismatch.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(
      mismatch.message().rfind("calibration is 848x480 (1.77:1) but the video is 640x480 (4:3)", 0),
      0u)
      << mismatch.message();

  CameraCalibration broken = max;
  broken.fx = -1.0;
  EXPECT_FALSE(CheckCalibrationMatchesVideo(broken, 848, 480).ok());
}

}  // namespace
}  // namespace ego
