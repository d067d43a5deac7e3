#include "core/vo/rotation_aligner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace ego {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

PinholeCamera TestCamera() { return PinholeCamera(kWidth, kHeight, 320.0, 320.0, 319.5, 239.5); }

// A sky of blobs: the intensity depends on the viewing direction only, so
// two views differ by exactly a rotation.
class DirectionTexture {
 public:
  explicit DirectionTexture(uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
    for (double k : {4.0, 7.0, 11.0, 17.0, 26.0}) {
      for (int copy = 0; copy < 3; ++copy) {
        const Eigen::Vector3d direction(normal(rng), normal(rng), normal(rng));
        waves_.push_back({k * direction.normalized(), phase(rng)});
      }
    }
  }
  double operator()(const Eigen::Vector3d& direction) const {
    double s = 0.0;
    for (const Wave& wave : waves_) s += std::sin(wave.frequency.dot(direction) + wave.phase);
    return 120.0 + 80.0 * std::tanh(0.6 * s);
  }

 private:
  struct Wave {
    Eigen::Vector3d frequency;
    double phase;
  };
  std::vector<Wave> waves_;
};

cv::Mat Render(const DirectionTexture& texture, const SO3d& world_from_cam, double offset = 0.0) {
  const PinholeCamera camera = TestCamera();
  cv::Mat image(kHeight, kWidth, CV_32F);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const Eigen::Vector3d ray((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy(),
                                1.0);
      image.at<float>(v, u) =
          static_cast<float>(std::round(texture(world_from_cam * ray.normalized()) + offset));
    }
  }
  return image;
}

double AngleDeg(const SO3d& a, const SO3d& b) {
  return (a.inverse() * b).Log().norm() * 180.0 / M_PI;
}

TEST(RotationAlignerTest, JacobianMatchesNumericDifferences) {
  // On an intensity ramp, bilinear interpolation and central differences are
  // exact, so the analytic Jacobian must match the numeric one to rounding:
  // what is checked is the chain through the rotation and the projection.
  cv::Mat ramp(kHeight, kWidth, CV_32F);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) ramp.at<float>(v, u) = 20.0f + 0.25f * u + 0.15f * v;
  }
  const ImagePyramid current(ramp, TestCamera());
  for (int l : {0, 2}) {
    const ImageLevel& level = current.level(l);
    const SO3d rotation = SO3d::Exp(Eigen::Vector3d(0.02, -0.05, 0.01));
    const double offset = 3.0;
    int checked = 0;
    for (double x = -0.6; x <= 0.6; x += 0.3) {
      for (double y = -0.45; y <= 0.45; y += 0.3) {
        const Eigen::Vector3d ray(x, y, 1.0);
        double r = 0.0;
        Eigen::Matrix<double, 1, 4> analytic;
        if (!RotationWarpResidual(level, ray, 100.0, rotation, offset, &r, &analytic)) continue;
        const double h = 1e-3;  // The image is float: steps well above its rounding.
        Eigen::Matrix<double, 1, 4> numeric;
        for (int k = 0; k < 4; ++k) {
          Eigen::Vector4d delta = Eigen::Vector4d::Zero();
          delta(k) = h;
          double plus = 0.0;
          double minus = 0.0;
          ASSERT_TRUE(RotationWarpResidual(level, ray, 100.0, SO3d::Exp(delta.head<3>()) * rotation,
                                           offset + delta(3), &plus, nullptr));
          ASSERT_TRUE(RotationWarpResidual(level, ray, 100.0,
                                           SO3d::Exp(-delta.head<3>()) * rotation,
                                           offset - delta(3), &minus, nullptr));
          numeric(k) = (plus - minus) / (2.0 * h);
        }
        EXPECT_LT((analytic - numeric).norm(), 1e-3 * analytic.norm())
            << "level " << l << " ray " << ray.transpose() << "\nanalytic " << analytic
            << "\nnumeric  " << numeric;
        ++checked;
      }
    }
    EXPECT_GT(checked, 15) << "level " << l;
  }
}

TEST(RotationAlignerTest, RecoversAFastHeadTurnFromNoGuess) {
  const DirectionTexture texture(5);
  const SO3d world_from_previous = SO3d::Exp(Eigen::Vector3d(0.1, 0.3, -0.05));
  // 8 degrees of yaw and 2 of pitch in 1/30 s: a quick glance at 240 deg/s.
  const SO3d previous_from_current = SO3d::Exp(Eigen::Vector3d(2.0, 8.0, 0.5) * M_PI / 180.0);
  const SO3d world_from_current = world_from_previous * previous_from_current;
  const ImagePyramid previous(Render(texture, world_from_previous), TestCamera());
  const ImagePyramid current(Render(texture, world_from_current, 6.0), TestCamera());
  const RotationAlignment alignment = AlignRotation(previous, current, SO3d());
  ASSERT_TRUE(alignment.ok) << alignment.message;
  EXPECT_LT(AngleDeg(alignment.current_from_previous, previous_from_current.inverse()), 0.05);
  EXPECT_NEAR(alignment.brightness_offset, 6.0, 1.0);
  EXPECT_LT(alignment.residual_rms, 3.0);
}

TEST(RotationAlignerTest, FailsOnAFlatImage) {
  const cv::Mat flat(kHeight, kWidth, CV_32F, cv::Scalar(128.0f));
  const ImagePyramid previous(flat, TestCamera());
  const ImagePyramid current(flat, TestCamera());
  const RotationAlignment alignment = AlignRotation(previous, current, SO3d());
  EXPECT_FALSE(alignment.ok);
  EXPECT_NE(alignment.message.find("texture"), std::string::npos) << alignment.message;
}

TEST(RotationAlignerOptionsTest, ValidateNamesTheBadField) {
  EXPECT_TRUE(RotationAlignerOptions().Validate().ok());
  RotationAlignerOptions options;
  options.min_points = 5;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("min_points"), std::string::npos);
  options = RotationAlignerOptions();
  options.finest_level = options.coarsest_level + 1;
  EXPECT_NE(options.Validate().message().find("coarsest_level"), std::string::npos);
}

}  // namespace
}  // namespace ego
