#include "core/loop/pairwise_rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/base/math.h"
#include "core/geometry/geometry_testing.h"
#include "core/loop/synthetic_views_testing.h"

namespace ego {
namespace {

using testing_internal::NumericJacobian;
using testing_internal::RenderRoom;
using testing_internal::RenderSky;

constexpr double kDeg = DegToRad(1.0);

PinholeCamera TestCamera() { return PinholeCamera(640, 480, 480.0, 480.0, 319.5, 239.5); }

SO3d AxisAngle(double angle_deg, const Eigen::Vector3d& axis) {
  return SO3d::Exp(angle_deg * kDeg * axis.normalized());
}

// b_from_a for cameras given as world_from_cam.
SO3d BFromA(const SO3d& world_from_a, const SO3d& world_from_b) {
  return world_from_b.inverse() * world_from_a;
}

PairwiseRotation Estimate(const cv::Mat& a, const cv::Mat& b) {
  StatusOr<PairwiseRotation> result =
      EstimatePairwiseRotation(a, b, TestCamera(), PairwiseRotationOptions());
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return result.ok() ? *result : PairwiseRotation();
}

TEST(PairwiseRotation, PureRotationsOfTenToTwentyDegrees) {
  const PinholeCamera camera = TestCamera();
  const SO3d world_from_a = AxisAngle(30.0, {0.1, 1.0, 0.2});
  const cv::Mat image_a = RenderSky(camera, world_from_a);
  const struct {
    double angle_deg;
    Eigen::Vector3d axis;
  } cases[] = {{10.0, {0.0, 1.0, 0.0}}, {15.0, {0.4, 1.0, 0.3}}, {20.0, {1.0, 0.3, 0.5}}};
  for (const auto& test : cases) {
    const SO3d world_from_b = world_from_a * AxisAngle(test.angle_deg, test.axis);
    const PairwiseRotation result = Estimate(image_a, RenderSky(camera, world_from_b));
    const double error_deg =
        AngularDistance(result.b_from_a, BFromA(world_from_a, world_from_b)) / kDeg;
    SCOPED_TRACE(test.angle_deg);
    EXPECT_LT(error_deg, 0.3);
    EXPECT_EQ(result.model, PairwiseRotation::Model::kHomography);
    EXPECT_GE(result.inliers, 60);
    EXPECT_LE(result.inliers, result.matches);
    EXPECT_GT(result.sigma_deg, 0.0);
    EXPECT_LT(result.sigma_deg, 0.3);
    EXPECT_GE(result.rotation_inliers, 0.9 * result.essential_inliers);
    EXPECT_EQ(result.translation_direction, Eigen::Vector3d::Zero());
  }
}

TEST(PairwiseRotation, RotationWithTranslationUsesTheEssentialModel) {
  const PinholeCamera camera = TestCamera();
  const SE3d world_from_a(AxisAngle(20.0, {0.0, 1.0, 0.1}), Eigen::Vector3d(0.2, 0.0, -0.5));
  const SE3d world_from_b(world_from_a.rotation() * AxisAngle(12.0, {0.2, 1.0, 0.0}),
                          world_from_a.translation() + Eigen::Vector3d(0.35, 0.05, 0.2));
  const PairwiseRotation result =
      Estimate(RenderRoom(camera, world_from_a), RenderRoom(camera, world_from_b));
  const SO3d truth = BFromA(world_from_a.rotation(), world_from_b.rotation());
  EXPECT_LT(AngularDistance(result.b_from_a, truth) / kDeg, 0.5);
  EXPECT_EQ(result.model, PairwiseRotation::Model::kEssential);
  // The direction of t = b_from_a translation = R_b^-1 (p_a - p_b).
  const Eigen::Vector3d t_truth = (world_from_b.rotation().inverse() *
                                   (world_from_a.translation() - world_from_b.translation()))
                                      .normalized();
  EXPECT_GT(result.translation_direction.dot(t_truth), std::cos(5.0 * kDeg));
  EXPECT_GT(result.sigma_deg, 0.0);
}

TEST(PairwiseRotation, LoopPairWithSmallBaseline) {
  // A view seen again seconds later: 25 deg away, 5 cm off.
  const PinholeCamera camera = TestCamera();
  const SE3d world_from_a(AxisAngle(-10.0, {0.0, 1.0, 0.0}), Eigen::Vector3d::Zero());
  const SE3d world_from_b(world_from_a.rotation() * AxisAngle(25.0, {0.1, 1.0, -0.2}),
                          Eigen::Vector3d(0.05, 0.0, 0.02));
  const PairwiseRotation result =
      Estimate(RenderRoom(camera, world_from_a), RenderRoom(camera, world_from_b));
  EXPECT_LT(
      AngularDistance(result.b_from_a, BFromA(world_from_a.rotation(), world_from_b.rotation())) /
          kDeg,
      0.5);
}

TEST(PairwiseRotation, FeaturesComputedOnceGiveTheSameAnswer) {
  const PinholeCamera camera = TestCamera();
  const cv::Mat a = RenderSky(camera, SO3d());
  const cv::Mat b = RenderSky(camera, AxisAngle(12.0, {0.0, 1.0, 0.0}));
  const PairwiseRotationOptions options;
  const PairwiseFeatures features_a = ExtractPairwiseFeatures(a, options);
  EXPECT_GT(features_a.keypoints.size(), 200u);
  StatusOr<PairwiseRotation> from_features =
      EstimatePairwiseRotation(features_a, ExtractPairwiseFeatures(b, options), camera, options);
  ASSERT_TRUE(from_features.ok());
  const PairwiseRotation from_images = Estimate(a, b);
  EXPECT_EQ(from_features->b_from_a.quaternion().coeffs(),
            from_images.b_from_a.quaternion().coeffs());
  EXPECT_EQ(from_features->inliers, from_images.inliers);
}

TEST(PairwiseRotation, ErrorsInsteadOfGarbage) {
  const PinholeCamera camera = TestCamera();
  const cv::Mat textured = RenderSky(camera, SO3d());
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  StatusOr<PairwiseRotation> result =
      EstimatePairwiseRotation(blank, textured, camera, PairwiseRotationOptions());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(result.status().message().find("0 matches"), std::string::npos)
      << result.status().message();

  // Two unrelated views (different textures): no consistent model.
  result = EstimatePairwiseRotation(textured, RenderSky(camera, SO3d(), 99), camera,
                                    PairwiseRotationOptions());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kFailedPrecondition);

  result = EstimatePairwiseRotation(textured, cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), camera,
                                    PairwiseRotationOptions());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  cv::Mat color;
  cv::merge(std::vector<cv::Mat>{textured, textured, textured}, color);
  EXPECT_FALSE(EstimatePairwiseRotation(color, textured, camera, PairwiseRotationOptions()).ok());

  PairwiseRotationOptions options;
  options.ransac_threshold_px = 0.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("ransac_threshold_px"), std::string::npos);
  result = EstimatePairwiseRotation(textured, textured, camera, options);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
}

TEST(PairwiseRotationJacobians, RotationReprojectionResidual) {
  const PinholeCamera camera = TestCamera();
  const SO3d b_from_a = AxisAngle(14.0, {0.3, 1.0, -0.2});
  const Eigen::Vector3d ray_a = Eigen::Vector3d(0.2, -0.15, 1.0).normalized();
  const Eigen::Vector2d pixel_b(300.0, 200.0);
  Eigen::Vector2d residual;
  Eigen::Matrix<double, 2, 3> analytic;
  ASSERT_TRUE(internal::RotationReprojectionResidual(camera, ray_a, pixel_b, b_from_a, &residual,
                                                     &analytic));
  const std::function<Eigen::Vector2d(const Eigen::Vector3d&)> f =
      [&](const Eigen::Vector3d& delta) {
        Eigen::Vector2d r;
        internal::RotationReprojectionResidual(camera, ray_a, pixel_b, SO3d::Exp(delta) * b_from_a,
                                               &r, nullptr);
        return r;
      };
  const Eigen::Matrix<double, 2, 3> numeric = NumericJacobian<2, 3>(f, Eigen::Vector3d::Zero());
  EXPECT_LT((analytic - numeric).norm(), 1e-5 * analytic.norm());
}

TEST(PairwiseRotationJacobians, SampsonResidual) {
  const SO3d b_from_a = AxisAngle(17.0, {0.3, 1.0, -0.2});
  const Eigen::Vector3d t = Eigen::Vector3d(0.6, -0.1, 0.3).normalized();
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = t.cross(Eigen::Vector3d::UnitY()).normalized();
  basis.col(1) = t.cross(basis.col(0));
  for (const Eigen::Vector3d& x_a :
       {Eigen::Vector3d(0.1, 0.2, 1.0), Eigen::Vector3d(-0.4, 0.05, 1.0)}) {
    const Eigen::Vector3d x_b(0.25, 0.18, 1.0);
    Eigen::Matrix<double, 1, 5> analytic;
    const double r = internal::SampsonResidual(x_a, x_b, b_from_a, t, basis, &analytic);
    EXPECT_NE(r, 0.0);
    const std::function<Eigen::Matrix<double, 1, 1>(const Eigen::Matrix<double, 5, 1>&)> f =
        [&](const Eigen::Matrix<double, 5, 1>& params) {
          Eigen::Matrix<double, 1, 1> value;
          value(0) = internal::SampsonResidual(x_a, x_b, SO3d::Exp(params.head<3>()) * b_from_a,
                                               t + basis * params.tail<2>(), basis, nullptr);
          return value;
        };
    const Eigen::Matrix<double, 1, 5> numeric =
        NumericJacobian<1, 5>(f, Eigen::Matrix<double, 5, 1>::Zero());
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * std::max(1.0, analytic.norm()))
        << analytic << "\n"
        << numeric;
  }
  // Zero on a consistent match: x_b ~ R x_a + t / depth.
  const Eigen::Vector3d p_a(0.3, -0.2, 2.5);
  const Eigen::Vector3d p_b = b_from_a * p_a + 0.4 * t;
  EXPECT_NEAR(internal::SampsonResidual(p_a / p_a.z(), p_b / p_b.z(), b_from_a, t, basis, nullptr),
              0.0, 1e-12);
}

TEST(CheckRotation, ReplacesATrackedRotationThatTurnedAway) {
  // A step through the room with a turn: the 2D rotation is within 0.5 deg.
  const PinholeCamera camera = TestCamera();
  const SE3d world_from_a(AxisAngle(-20.0, {0.0, 1.0, 0.0}), Eigen::Vector3d(0.2, 0.0, -0.5));
  const SE3d world_from_b(world_from_a.rotation() * AxisAngle(12.0, {0.2, 1.0, 0.0}),
                          world_from_a.translation() + Eigen::Vector3d(0.35, 0.05, 0.2));
  const RotationCheckOptions options;
  ASSERT_TRUE(options.Validate().ok()) << options.Validate().message();
  const PairwiseFeatures a = ExtractPairwiseFeatures(RenderRoom(camera, world_from_a), {});
  const PairwiseFeatures b = ExtractPairwiseFeatures(RenderRoom(camera, world_from_b), {});
  const SO3d truth = BFromA(world_from_a.rotation(), world_from_b.rotation());

  // Tracked 5 deg off in pitch (a bent world): replaced by the 2D rotation.
  const RotationCheck bent =
      CheckRotation(a, b, camera, AxisAngle(5.0, {1.0, 0.0, 0.0}) * truth, options);
  ASSERT_TRUE(bent.measured);
  EXPECT_TRUE(bent.replace) << bent.rotation.inliers << " inliers, sigma "
                            << bent.rotation.sigma_deg;
  EXPECT_NEAR(bent.disagreement_deg, 5.0, 0.5);
  EXPECT_LT(AngularDistance(bent.rotation.b_from_a, truth) / kDeg, 0.5);

  // Tracked right: kept.
  const RotationCheck right = CheckRotation(a, b, camera, truth, options);
  ASSERT_TRUE(right.measured);
  EXPECT_FALSE(right.replace);
  EXPECT_LT(right.disagreement_deg, 0.5);

  // The bent rotation, with its best translation, explains far fewer of the
  // matches than the 2D model: the matches contradict it.
  EXPECT_GE(bent.checked_inliers, 0);
  EXPECT_LT(bent.checked_inliers, options.max_checked_inlier_ratio * bent.rotation.inliers);

  // A checked rotation the matches do not contradict is kept, however far
  // it is from the 2D one: here the truth, with a disagreement threshold
  // below the 2D estimate's own error so that only the inlier test decides.
  ASSERT_EQ(right.rotation.model, PairwiseRotation::Model::kEssential);
  RotationCheckOptions eager = options;
  eager.max_disagreement_deg = 0.5 * std::max(right.disagreement_deg, 1e-3);
  eager.min_disagreement_sigmas = 0.0;
  const RotationCheck kept = CheckRotation(a, b, camera, truth, eager);
  EXPECT_FALSE(kept.replace);
  EXPECT_GE(kept.checked_inliers, eager.max_checked_inlier_ratio * kept.rotation.inliers);
  eager.max_checked_inlier_ratio = 0.0;  // The test off: the 2D rotation wins.
  EXPECT_TRUE(CheckRotation(a, b, camera, truth, eager).replace);

  // With the checked pose's own translation the pose as a whole must explain
  // the matches: the right rotation with the true translation is kept, the
  // same rotation with a translation at right angles to it (a tracker that
  // traded a rotation for a step) is not, where the free translation keeps it.
  // (The room gives fewer matches than min_posed_inliers asks.)
  eager.max_checked_inlier_ratio = options.max_checked_inlier_ratio;
  eager.min_posed_inliers = 10;
  const Eigen::Vector3d true_translation = (world_from_b.inverse() * world_from_a).translation();
  const RotationCheck posed = CheckRotation(a, b, camera, truth, eager, &true_translation);
  EXPECT_FALSE(posed.replace);
  EXPECT_GE(posed.posed_inliers, eager.max_posed_inlier_ratio * posed.rotation.inliers);
  EXPECT_GE(posed.checked_inliers, 0);  // Then the free test, which keeps it too.
  const Eigen::Vector3d stepped =
      true_translation.cross(Eigen::Vector3d::UnitZ()).normalized() * true_translation.norm();
  const RotationCheck traded = CheckRotation(a, b, camera, truth, eager, &stepped);
  EXPECT_TRUE(traded.replace) << traded.posed_inliers << " of " << traded.rotation.inliers;
  EXPECT_LT(traded.posed_inliers, eager.max_posed_inlier_ratio * traded.rotation.inliers);
  EXPECT_EQ(traded.checked_inliers, -1);                            // The free test not made.
  EXPECT_FALSE(CheckRotation(a, b, camera, truth, eager).replace);  // No hint: the free test.
  RotationCheckOptions few = eager;  // A 2D model of too few inliers to judge the pose by.
  few.min_posed_inliers = traded.rotation.inliers + 1;
  EXPECT_FALSE(CheckRotation(a, b, camera, truth, few, &stepped).replace);
  eager.max_posed_inlier_ratio = 0.0;  // The posed test off: the free one decides.
  EXPECT_FALSE(CheckRotation(a, b, camera, truth, eager, &stepped).replace);

  // A 2D estimate that is not well determined never replaces.
  RotationCheckOptions strict = options;
  strict.min_inliers = bent.rotation.inliers + 1;
  EXPECT_FALSE(
      CheckRotation(a, b, camera, AxisAngle(5.0, {1.0, 0.0, 0.0}) * truth, strict).replace);
  strict = options;
  strict.max_sigma_deg = 0.5 * bent.rotation.sigma_deg;
  EXPECT_FALSE(
      CheckRotation(a, b, camera, AxisAngle(5.0, {1.0, 0.0, 0.0}) * truth, strict).replace);
  // Nor one whose disagreement is within a few of its own sigmas.
  strict = options;
  strict.min_disagreement_sigmas = 1.1 * bent.disagreement_deg / bent.rotation.sigma_deg;
  EXPECT_FALSE(
      CheckRotation(a, b, camera, AxisAngle(5.0, {1.0, 0.0, 0.0}) * truth, strict).replace);

  // Nothing to match (a blank image): no measurement, nothing replaced.
  const PairwiseFeatures blank = ExtractPairwiseFeatures(
      cv::Mat(camera.height(), camera.width(), CV_8UC1, cv::Scalar(128)), {});
  const RotationCheck none = CheckRotation(a, blank, camera, truth, options);
  EXPECT_FALSE(none.measured);
  EXPECT_FALSE(none.replace);

  RotationCheckOptions invalid = options;
  invalid.min_inliers = 0;
  EXPECT_EQ(invalid.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(invalid.Validate().message().find("rotation check"), std::string::npos);
  invalid = options;
  invalid.min_disagreement_sigmas = -1.0;
  EXPECT_EQ(invalid.Validate().code(), StatusCode::kInvalidArgument);
  invalid = options;
  invalid.max_posed_inlier_ratio = -0.5;
  EXPECT_EQ(invalid.Validate().code(), StatusCode::kInvalidArgument);
  invalid = options;
  invalid.min_posed_inliers = -1;
  EXPECT_EQ(invalid.Validate().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ego
