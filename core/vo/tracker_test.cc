#include "core/vo/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "core/base/math.h"
#include "core/vo/tracker_testing.h"

namespace ego {
namespace {

using namespace tracker_testing;  // NOLINT(google-build-using-namespace)

// ---------------------------------------------------------------------------
// (1) Jacobians of the point residual against central differences.

// Checks d_residual_d_xi and d_residual_d_inverse_depth at one point; the
// tolerance is relative to the norm of the analytic derivative.
// Points whose warped gradient is below `min_gradient` are skipped.
void CheckPointJacobians(const ImageLevel& frame_level, const Eigen::Vector2d& pixel,
                         double inverse_depth, const SE3d& frame_from_keyframe, double tolerance,
                         double min_gradient, int* num_checked) {
  const AffineBrightness brightness{1.1, -5.0};
  const double keyframe_intensity = 100.0;
  double residual = 0.0;
  Eigen::Matrix<double, 1, 6> d_residual_d_xi;
  double d_residual_d_inverse_depth = 0.0;
  if (!ComputePhotometricResidual(frame_level, pixel, inverse_depth, keyframe_intensity,
                                  frame_from_keyframe, brightness, &residual, &d_residual_d_xi,
                                  &d_residual_d_inverse_depth)) {
    return;
  }
  const PinholeCamera& camera = frame_level.camera;
  const Eigen::Vector3d point_in_keyframe((pixel.x() - camera.cx()) / camera.fx(),
                                          (pixel.y() - camera.cy()) / camera.fy(), 1.0);
  Eigen::Vector2d warped;
  ASSERT_TRUE(camera.Project(frame_from_keyframe * (point_in_keyframe / inverse_depth), &warped));
  const float u = static_cast<float>(warped.x()), v = static_cast<float>(warped.y());
  const float gx = InterpolateBilinear(frame_level.grad_x, u, v);
  const float gy = InterpolateBilinear(frame_level.grad_y, u, v);
  if (std::hypot(gx, gy) < min_gradient) return;
  constexpr double kStep = 1e-4;
  Eigen::Matrix<double, 1, 6> numeric;
  for (int k = 0; k < 6; ++k) {
    SE3d::Tangent delta = SE3d::Tangent::Zero();
    delta[k] = kStep;
    double plus = 0.0, minus = 0.0;
    ASSERT_TRUE(ComputePhotometricResidual(frame_level, pixel, inverse_depth, keyframe_intensity,
                                           SE3d::Exp(delta) * frame_from_keyframe, brightness,
                                           &plus));
    ASSERT_TRUE(ComputePhotometricResidual(frame_level, pixel, inverse_depth, keyframe_intensity,
                                           SE3d::Exp(-delta) * frame_from_keyframe, brightness,
                                           &minus));
    numeric[k] = (plus - minus) / (2.0 * kStep);
  }
  EXPECT_LE((numeric - d_residual_d_xi).norm(), tolerance * d_residual_d_xi.norm() + 1e-6)
      << "pixel " << pixel.transpose() << "\nanalytic " << d_residual_d_xi << "\nnumeric  "
      << numeric;

  const double depth_step = 1e-2 * inverse_depth;  // Large enough for the float pixel.
  double plus = 0.0, minus = 0.0;
  ASSERT_TRUE(ComputePhotometricResidual(frame_level, pixel, inverse_depth + depth_step,
                                         keyframe_intensity, frame_from_keyframe, brightness,
                                         &plus));
  ASSERT_TRUE(ComputePhotometricResidual(frame_level, pixel, inverse_depth - depth_step,
                                         keyframe_intensity, frame_from_keyframe, brightness,
                                         &minus));
  const double numeric_depth = (plus - minus) / (2.0 * depth_step);
  // Relative to |g| |d pixel / d d|: the derivative itself vanishes where the
  // gradient is perpendicular to the epipolar line.
  Eigen::Vector2d warped_plus, warped_minus;
  ASSERT_TRUE(camera.Project(
      frame_from_keyframe * (point_in_keyframe / (inverse_depth + depth_step)), &warped_plus));
  ASSERT_TRUE(camera.Project(
      frame_from_keyframe * (point_in_keyframe / (inverse_depth - depth_step)), &warped_minus));
  const double depth_scale =
      std::hypot(gx, gy) * (warped_plus - warped_minus).norm() / (2.0 * depth_step);
  EXPECT_NEAR(numeric_depth, d_residual_d_inverse_depth, tolerance * depth_scale + 1e-6)
      << "pixel " << pixel.transpose();
  ++*num_checked;
}

void CheckJacobiansOnImage(const cv::Mat& image, const std::vector<int>& levels, double tolerance,
                           double min_gradient_fraction) {
  const ImagePyramid pyramid(image, TestCamera());
  const std::vector<SE3d> poses = {SE3d(),
                                   Motion({0.05, -0.02, 0.03}, {0.2, 1.0, -0.3}, 3.0).inverse(),
                                   Motion({-0.1, 0.04, 0.1}, {1.0, -0.5, 0.4}, 6.0).inverse()};
  std::mt19937 rng(7);
  for (int level : levels) {
    const ImageLevel& frame_level = pyramid.level(level);
    double max_gradient_sq = 0.0;
    cv::minMaxLoc(frame_level.grad_sq, nullptr, &max_gradient_sq);
    const double min_gradient = min_gradient_fraction * std::sqrt(max_gradient_sq);
    std::uniform_real_distribution<double> u(20.0, frame_level.camera.width() - 20.0);
    std::uniform_real_distribution<double> v(20.0, frame_level.camera.height() - 20.0);
    std::uniform_real_distribution<double> inverse_depth(0.2, 1.0);
    int num_checked = 0;
    for (const SE3d& pose : poses) {
      for (int i = 0; i < 20; ++i) {
        CheckPointJacobians(frame_level, {u(rng), v(rng)}, inverse_depth(rng), pose, tolerance,
                            min_gradient, &num_checked);
      }
    }
    EXPECT_GE(num_checked, 25) << "level " << level;
  }
}

TEST(PhotometricResidual, JacobiansExactOnLinearImage) {
  // On a linear intensity ramp bilinear interpolation and central-difference
  // gradients are both exact, so the analytic Jacobian must match tightly.
  cv::Mat image(kHeight, kWidth, CV_32F);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) image.at<float>(v, u) = 20.0f + 0.25f * u + 0.15f * v;
  }
  CheckJacobiansOnImage(image, {0, 2}, 2e-3, 0.0);
}

TEST(PhotometricResidual, JacobiansOnSmoothImage) {
  // A curved image. The slope of a bilinear interpolant is constant over a
  // pixel cell, so it differs from the interpolated central differences by
  // up to |I''| / 2: relative to the gradient about k / 2 (k the wavenumber
  // in rad/pixel, <= 0.03 at level 1), more where the gradient vanishes, so
  // points with less than 40% of the largest gradient are left out.
  cv::Mat image(kHeight, kWidth, CV_32F);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      image.at<float>(v, u) = static_cast<float>(128.0 + 60.0 * std::sin(0.012 * u + 0.009 * v) +
                                                 40.0 * std::cos(0.006 * u - 0.01 * v));
    }
  }
  CheckJacobiansOnImage(image, {0, 1}, 4e-2, 0.4);
}

TEST(PhotometricResidual, ResidualIsWarpedMinusAffineKeyframe) {
  cv::Mat image(kHeight, kWidth, CV_32F, cv::Scalar(0.0f));
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) image.at<float>(v, u) = static_cast<float>(u);
  }
  const ImagePyramid pyramid(image, TestCamera());
  // Identity pose: the point lands on its own pixel, where I = u = 100.
  double residual = 0.0;
  ASSERT_TRUE(ComputePhotometricResidual(pyramid.level(0), {100.0, 50.0}, 0.5, 40.0, SE3d(),
                                         {2.0, 3.0}, &residual));
  EXPECT_NEAR(residual, 100.0 - (2.0 * 40.0 + 3.0), 1e-4);
  // A point behind the frame has no residual.
  const SE3d behind(SO3d(), Eigen::Vector3d(0.0, 0.0, -5.0));
  EXPECT_FALSE(ComputePhotometricResidual(pyramid.level(0), {100.0, 50.0}, 0.5, 40.0, behind, {},
                                          &residual));
}

// ---------------------------------------------------------------------------
// (2)-(5) Tracking rendered views of a textured box.

class TrackerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    texture_ = new SolidTexture(1);
    keyframe_render_ = new Render(RenderBox(*texture_, SE3d()));
  }
  static void TearDownTestSuite() {
    delete keyframe_render_;
    delete texture_;
  }

  static SolidTexture* texture_;
  static Render* keyframe_render_;
};

SolidTexture* TrackerTest::texture_ = nullptr;
Render* TrackerTest::keyframe_render_ = nullptr;

TEST_F(TrackerTest, OptionsCheck) {
  EXPECT_TRUE(TrackerOptions().Validate().ok()) << TrackerOptions().Validate().message();
  TrackerOptions options;
  options.finest_level = 2;
  options.coarsest_level = 1;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(options.Validate().message().empty());
  options = TrackerOptions();
  options.huber_threshold = 0.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  options = TrackerOptions();
  options.min_good_fraction = 1.5;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("min_good_fraction"), std::string::npos);
}

TEST_F(TrackerTest, RecoversKnownMotion) {
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  DirectTracker tracker{TrackerOptions()};
  for (const SE3d& world_from_frame : TestMotions()) {
    const Render frame_render = RenderBox(*texture_, world_from_frame);
    const ImagePyramid frame(frame_render.intensity, TestCamera());
    const TrackingResult result = tracker.Track(keyframe, frame, SE3d());
    const SE3d truth = world_from_frame.inverse();
    const PoseError error = ErrorOf(result.frame_from_keyframe, truth);
    std::printf("known motion: %.3f mm %.4f deg | %s\n", 1e3 * error.translation_m,
                error.rotation_deg, result.BriefReport().c_str());
    EXPECT_TRUE(result.ok) << result.BriefReport();
    EXPECT_LT(error.translation_m, 1e-3);
    EXPECT_LT(error.rotation_deg, 0.05);
    EXPECT_NEAR(result.brightness_a, 1.0, 0.01);
    EXPECT_NEAR(result.brightness_b, 0.0, 1.0);
    EXPECT_GT(result.good_fraction, 0.9);
    EXPECT_EQ(result.levels.size(), 5u);
  }
}

TEST(CenterPrior, JacobianMatchesNumericDifferences) {
  CenterPrior prior;
  prior.centre = Eigen::Vector3d(0.1, -0.2, 0.3);
  prior.sigma = 0.05;
  const SE3d poses[] = {
      SE3d(), SE3d(SO3d::Exp(Eigen::Vector3d(0.1, -0.3, 0.2)), Eigen::Vector3d(0.4, 0.1, -0.2)),
      SE3d(SO3d::Exp(Eigen::Vector3d(-1.2, 0.5, 0.7)), Eigen::Vector3d(-0.3, 0.8, 1.5))};
  for (const SE3d& pose : poses) {
    Eigen::Matrix<double, 3, 6> analytic;
    const Eigen::Vector3d residual = CenterPriorResidual(prior, pose, &analytic);
    const Eigen::Vector3d centre = -(pose.rotation().inverse() * pose.translation());
    EXPECT_LE((residual - (centre - prior.centre) / prior.sigma).norm(), 1e-12);
    constexpr double kStep = 1e-6;
    Eigen::Matrix<double, 3, 6> numeric;
    for (int k = 0; k < 6; ++k) {
      SE3d::Tangent delta = SE3d::Tangent::Zero();
      delta[k] = kStep;
      numeric.col(k) = (CenterPriorResidual(prior, SE3d::Exp(delta) * pose) -
                        CenterPriorResidual(prior, SE3d::Exp(-delta) * pose)) /
                       (2.0 * kStep);
    }
    EXPECT_LE((numeric - analytic).norm(), 1e-6 * analytic.norm()) << "analytic\n"
                                                                   << analytic << "\nnumeric\n"
                                                                   << numeric;
  }
}

// A prior at the true camera centre leaves the known motion as accurate as
// without it; a strong one far off pulls the centre towards itself.
TEST_F(TrackerTest, MotionPriorWeighsAgainstThePhotometricCost) {
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  DirectTracker tracker{TrackerOptions()};
  const SE3d world_from_frame = TestMotions().back();
  const Render frame_render = RenderBox(*texture_, world_from_frame);
  const ImagePyramid frame(frame_render.intensity, TestCamera());
  const SE3d truth = world_from_frame.inverse();
  const Eigen::Vector3d true_centre = world_from_frame.translation();

  CenterPrior at_truth;
  at_truth.centre = true_centre;
  at_truth.sigma = 0.01;
  at_truth.weight = 4.0;
  const TrackingResult held = tracker.Track(keyframe, frame, SE3d(), {}, false, at_truth);
  ASSERT_TRUE(held.ok) << held.BriefReport();
  const PoseError error = ErrorOf(held.frame_from_keyframe, truth);
  EXPECT_LT(error.translation_m, 1e-3);
  EXPECT_LT(error.rotation_deg, 0.05);

  CenterPrior off = at_truth;
  off.centre = true_centre + Eigen::Vector3d(0.05, 0.0, 0.0);
  off.weight = 1e4;
  const TrackingResult pulled = tracker.Track(keyframe, frame, SE3d(), {}, false, off);
  const Eigen::Vector3d centre = pulled.frame_from_keyframe.inverse().translation();
  EXPECT_LT((centre - off.centre).norm(), 0.01) << centre.transpose();
  const TrackingResult free_result = tracker.Track(keyframe, frame, SE3d());
  EXPECT_LT((free_result.frame_from_keyframe.inverse().translation() - true_centre).norm(), 1e-3);
}

TEST_F(TrackerTest, RefineTranslationKeepsRotationAndReducesTranslationError) {
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  DirectTracker tracker{TrackerOptions()};
  for (const SE3d& world_from_frame : TestMotions()) {
    const Render frame_render = RenderBox(*texture_, world_from_frame);
    const ImagePyramid frame(frame_render.intensity, TestCamera());
    const SE3d truth = world_from_frame.inverse();
    // The true rotation, the translation 1 cm off: as after rotation averaging.
    const SE3d start(truth.rotation(), truth.translation() + Eigen::Vector3d(0.008, -0.004, 0.004));
    const TrackingResult result = tracker.RefineTranslation(keyframe, frame, start);
    ASSERT_TRUE(result.ok) << result.message;
    const PoseError before = ErrorOf(start, truth);
    const PoseError after = ErrorOf(result.frame_from_keyframe, truth);
    std::printf("refine translation: %.2f -> %.2f mm\n", 1e3 * before.translation_m,
                1e3 * after.translation_m);
    EXPECT_LT(after.translation_m, 0.5 * before.translation_m);
    EXPECT_LT(AngularDistance(result.frame_from_keyframe.rotation(), truth.rotation()), 1e-12);
    EXPECT_EQ(result.iterations, 1);
  }
  // At the true pose there is nothing to gain: no step is taken.
  const TrackingResult at_keyframe = tracker.RefineTranslation(keyframe, *keyframe.pyramid, SE3d());
  EXPECT_LT(at_keyframe.frame_from_keyframe.translation().norm(), 1e-4);
  EXPECT_FALSE(tracker.RefineTranslation(keyframe, *keyframe.pyramid, SE3d(), {}, 9).ok);
}

TEST_F(TrackerTest, TrackingTheKeyframeImageIsExact) {
  // At the true pose every point lands on a pixel centre, so interpolation
  // cannot blur the frame: pose and brightness come back without bias (the
  // small gain deficit of the other tests is bilinear interpolation between
  // pixel centres lowering the contrast, not the estimator).
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  DirectTracker tracker{TrackerOptions()};
  const ImagePyramid frame(keyframe_render_->intensity, TestCamera());
  const SE3d guess = Motion({0.01, -0.01, 0.02}, {1.0, 1.0, 0.0}, 1.0);
  const TrackingResult result = tracker.Track(keyframe, frame, guess);
  const PoseError error = ErrorOf(result.frame_from_keyframe, SE3d());
  std::printf("keyframe image itself: %.4f mm %.5f deg | %s\n", 1e3 * error.translation_m,
              error.rotation_deg, result.BriefReport().c_str());
  EXPECT_TRUE(result.ok) << result.BriefReport();
  EXPECT_LT(error.translation_m, 1e-4);
  EXPECT_LT(error.rotation_deg, 0.005);
  EXPECT_NEAR(result.brightness_a, 1.0, 2e-3);
  EXPECT_NEAR(result.brightness_b, 0.0, 0.3);
  EXPECT_LT(result.residual_rms, 0.1);
}

TEST_F(TrackerTest, RecoversAffineBrightness) {
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  DirectTracker tracker{TrackerOptions()};
  const SE3d world_from_frame = TestMotions()[1];
  Render frame_render = RenderBox(*texture_, world_from_frame);
  frame_render.intensity = frame_render.intensity * 1.2 + 10.0;
  const ImagePyramid frame(frame_render.intensity, TestCamera());
  const TrackingResult result = tracker.Track(keyframe, frame, SE3d());
  const PoseError error = ErrorOf(result.frame_from_keyframe, world_from_frame.inverse());
  std::printf("brightness x1.2+10: %.3f mm %.4f deg | %s\n", 1e3 * error.translation_m,
              error.rotation_deg, result.BriefReport().c_str());
  EXPECT_TRUE(result.ok) << result.BriefReport();
  EXPECT_LT(error.translation_m, 1e-3);
  EXPECT_LT(error.rotation_deg, 0.05);
  EXPECT_NEAR(result.brightness_a, 1.2, 0.01);
  EXPECT_NEAR(result.brightness_b, 10.0, 1.5);

  // Without brightness estimation the same pair is tracked worse or fails:
  // the model term is what makes the difference.
  TrackerOptions fixed_options;
  fixed_options.estimate_affine_brightness = false;
  DirectTracker fixed_tracker(fixed_options);
  const TrackingResult fixed = fixed_tracker.Track(keyframe, frame, SE3d());
  const PoseError fixed_error = ErrorOf(fixed.frame_from_keyframe, world_from_frame.inverse());
  EXPECT_TRUE(!fixed.ok || fixed_error.translation_m > error.translation_m) << fixed.BriefReport();
  EXPECT_DOUBLE_EQ(fixed.brightness_a, 1.0);
}

TEST_F(TrackerTest, FailsOnUnrelatedImage) {
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  DirectTracker tracker{TrackerOptions()};
  const SolidTexture other_texture(99);
  const Render other = RenderBox(other_texture, TestMotions()[0]);
  const ImagePyramid frame(other.intensity, TestCamera());
  const TrackingResult result = tracker.Track(keyframe, frame, SE3d());
  std::printf("unrelated image: %s\n", result.BriefReport().c_str());
  EXPECT_FALSE(result.ok);
  EXPECT_FALSE(result.message.empty());
  EXPECT_TRUE(result.frame_from_keyframe.translation().allFinite());

  // A keyframe without depth cannot be tracked against, and says so.
  Keyframe empty = keyframe;
  empty.id = 1;
  empty.depth = DepthMap(kWidth, kHeight);
  const TrackingResult no_depth = tracker.Track(empty, frame, SE3d());
  EXPECT_FALSE(no_depth.ok);
  EXPECT_FALSE(no_depth.message.empty());
}

TEST_F(TrackerTest, AccurateWithImageNoise) {
  Render noisy_keyframe_render = *keyframe_render_;
  noisy_keyframe_render.intensity = keyframe_render_->intensity.clone();
  AddNoise(3.0, 11, &noisy_keyframe_render.intensity);
  // The semi-dense set is chosen on the clean image so that noise does not
  // decide which pixels have depth; the tracker sees only noisy intensities.
  Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0);
  keyframe.pyramid = std::make_shared<ImagePyramid>(noisy_keyframe_render.intensity, TestCamera());
  DirectTracker tracker{TrackerOptions()};
  uint32_t seed = 12;
  for (const SE3d& world_from_frame : TestMotions()) {
    Render frame_render = RenderBox(*texture_, world_from_frame);
    AddNoise(3.0, seed++, &frame_render.intensity);
    const ImagePyramid frame(frame_render.intensity, TestCamera());
    const TrackingResult result = tracker.Track(keyframe, frame, SE3d());
    const PoseError error = ErrorOf(result.frame_from_keyframe, world_from_frame.inverse());
    std::printf("noise sigma 3: %.3f mm %.4f deg | %s\n", 1e3 * error.translation_m,
                error.rotation_deg, result.BriefReport().c_str());
    EXPECT_TRUE(result.ok) << result.BriefReport();
    EXPECT_LT(error.translation_m, 3e-3);
    EXPECT_LT(error.rotation_deg, 0.1);
  }
}

TEST_F(TrackerTest, CachesPointsPerKeyframeAndSubsamples) {
  Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0, 5);
  TrackerOptions options;
  options.max_points_per_level = 3000;
  DirectTracker tracker(options);
  tracker.SetKeyframe(keyframe);
  const int level0 = tracker.NumPoints(0);
  // The hash subsampling keeps the cap up to a few percent.
  EXPECT_GT(level0, 2700);
  EXPECT_LT(level0, 3300);
  for (int l = 1; l <= 4; ++l) EXPECT_GT(tracker.NumPoints(l), 50) << "level " << l;
  EXPECT_LT(tracker.NumPoints(4), tracker.NumPoints(2));

  // Changing the depth of the same keyframe id needs SetKeyframe; a new id rebuilds by itself.
  keyframe.depth = DepthMap(kWidth, kHeight);
  const ImagePyramid frame(keyframe_render_->intensity, TestCamera());
  EXPECT_TRUE(tracker.Track(keyframe, frame, SE3d()).ok);
  tracker.SetKeyframe(keyframe);
  EXPECT_EQ(tracker.NumPoints(0), 0);
  EXPECT_FALSE(tracker.Track(keyframe, frame, SE3d()).ok);
}

// The depth mapper's thread builds the points (BuildPoints) and the tracker
// swaps them in: the same points as SetKeyframe's, so tracking gives exactly
// the same pose.
TEST_F(TrackerTest, PointsBuiltElsewhereTrackExactlyAsSetKeyframe) {
  const Keyframe keyframe = MakeKeyframe(*keyframe_render_, 6.0, 4);
  const Keyframe other = MakeKeyframe(*keyframe_render_, 11.0, 7);
  TrackerOptions options;
  options.max_points_per_level = 3000;  // Subsampled at the finer levels.
  DirectTracker reference(options);
  reference.SetKeyframe(keyframe);
  DirectTracker tracker(options);
  DirectTracker::PointScratch scratch;
  DirectTracker::KeyframePoints points;
  // Another keyframe first, into the same memory: nothing of it may stay.
  tracker.BuildPoints(other, &scratch, &points);
  tracker.BuildPoints(keyframe, &scratch, &points);
  EXPECT_EQ(points.keyframe_id, keyframe.id);
  tracker.SwapKeyframePoints(&points);
  EXPECT_TRUE(points.levels.empty()) << "the tracker's previous (empty) points come back";
  for (int l = 0; l <= 4; ++l) EXPECT_EQ(tracker.NumPoints(l), reference.NumPoints(l)) << l;
  const SE3d world_from_frame = Motion({0.02, -0.01, 0.03}, {0.2, 1.0, 0.1}, 2.0);
  const Render frame_render = RenderBox(*texture_, world_from_frame);
  const ImagePyramid frame(frame_render.intensity, TestCamera());
  const TrackingResult a = reference.Track(keyframe, frame, SE3d());
  const TrackingResult b = tracker.Track(keyframe, frame, SE3d());
  ASSERT_TRUE(a.ok) << a.BriefReport();
  EXPECT_EQ(a.residual_rms, b.residual_rms);
  EXPECT_EQ(a.frame_from_keyframe.translation(), b.frame_from_keyframe.translation());
  EXPECT_EQ(a.frame_from_keyframe.rotation().quaternion().coeffs(),
            b.frame_from_keyframe.rotation().quaternion().coeffs());
}

// The loop window keeps keyframes' maps compacted (CompactDepthMap): the
// mapper's bookkeeping goes, invalid pixels go, and tracking against the
// expanded map must give exactly what tracking against the full one gives.
TEST_F(TrackerTest, CompactDepthMapTracksExactlyAsTheFullMap) {
  Keyframe full = MakeKeyframe(*keyframe_render_, 6.0, 3);
  // Bookkeeping the compact map drops, and invalid pixels with stale values.
  int valid = 0;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      DepthHypothesis& h = full.depth.at(u, v);
      h.blacklist = static_cast<int8_t>(-(u % 3));
      h.skip_updates = static_cast<uint8_t>(v % 2);
      if (h.valid && (u + v) % 7 == 0) h.variance_smoothed = 0.0f;  // Falls back to variance.
      if (h.valid && (u + 2 * v) % 11 == 0) {
        h.valid = false;  // Removed by the mapper: its numbers stay.
        h.validity = -3;
      }
      valid += h.valid ? 1 : 0;
    }
  }
  const CompactDepthMap compact(full.depth);
  EXPECT_EQ(static_cast<int>(compact.size()), valid);
  EXPECT_EQ(compact.width(), kWidth);
  EXPECT_EQ(compact.height(), kHeight);
  Keyframe expanded = full;
  expanded.depth = compact.Expand();
  EXPECT_EQ(expanded.depth.CountValid(), valid);
  EXPECT_EQ(expanded.depth.MeanInverseDepth(), full.depth.MeanInverseDepth());
  EXPECT_EQ(expanded.depth.at(1, 0).blacklist, 0);

  const SE3d world_from_frame = Motion({0.02, -0.01, 0.03}, {0.2, 1.0, 0.1}, 2.0);
  const Render frame_render = RenderBox(*texture_, world_from_frame);
  const ImagePyramid frame(frame_render.intensity, TestCamera());
  DirectTracker tracker{TrackerOptions()};
  const TrackingResult a = tracker.Track(full, frame, SE3d());
  DirectTracker other{TrackerOptions()};
  const TrackingResult b = other.Track(expanded, frame, SE3d());
  ASSERT_TRUE(a.ok) << a.BriefReport();
  ASSERT_TRUE(b.ok) << b.BriefReport();
  EXPECT_EQ(a.residual_rms, b.residual_rms);
  EXPECT_EQ(a.frame_from_keyframe.rotation().quaternion().coeffs(),
            b.frame_from_keyframe.rotation().quaternion().coeffs());
  EXPECT_EQ(a.frame_from_keyframe.translation(), b.frame_from_keyframe.translation());
}

}  // namespace
}  // namespace ego
