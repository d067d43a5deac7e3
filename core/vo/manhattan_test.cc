#include "core/vo/manhattan.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

#include "core/base/math.h"

namespace ego {
namespace {

constexpr double kRad = DegToRad(1.0);

double AngleDeg(const SO3d& a, const SO3d& b) { return (a * b.inverse()).Log().norm() / kRad; }

// Edges along the axes of `cam_from_manhattan`: each through a random point
// in front of the camera, its plane normal perturbed by `noise_deg`; plus
// `outliers` edges of random direction.
std::vector<LineObservation> ManhattanEdges(const SO3d& cam_from_manhattan, int per_axis,
                                            int outliers, double noise_deg, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, noise_deg * kRad);
  std::vector<LineObservation> lines;
  const auto add = [&](const Eigen::Vector3d& direction) {
    const Eigen::Vector3d point(2.0 * uniform(rng), 1.5 * uniform(rng), 3.0 + uniform(rng));
    Eigen::Vector3d n = point.cross(direction).normalized();
    n = SO3d::Exp(Eigen::Vector3d(noise(rng), noise(rng), noise(rng))) * n;
    lines.push_back({n, 40.0 + 20.0 * (1.0 + uniform(rng))});
  };
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < per_axis; ++i) add(cam_from_manhattan.matrix().col(k));
  }
  for (int i = 0; i < outliers; ++i) {
    add(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)).normalized());
  }
  return lines;
}

TEST(Manhattan, ResidualJacobianMatchesNumericDifferences) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d(0.1, 0.2, 0.97).normalized();
  Eigen::RowVector3d analytic;
  ManhattanResidual(normal, axis, &analytic);
  constexpr double kStep = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    delta[i] = kStep;
    const double plus = ManhattanResidual(normal, SO3d::Exp(delta) * axis);
    const double minus = ManhattanResidual(normal, SO3d::Exp(-delta) * axis);
    EXPECT_NEAR(analytic[i], (plus - minus) / (2.0 * kStep), 1e-8) << "component " << i;
  }
}

TEST(Manhattan, FitFindsTheFrameUpToARelabellingOfItsAxes) {
  const SO3d truth = SO3d::Exp(Eigen::Vector3d(0.3, -0.5, 0.2));
  const std::vector<LineObservation> lines = ManhattanEdges(truth, 40, 60, 0.2, 7);
  ManhattanOptions options;
  const std::optional<ManhattanFit> fit = FitManhattanFrame(lines, options, 3);
  ASSERT_TRUE(fit.has_value());
  // Relabelled to the truth's axes, the frame is the truth.
  const SO3d aligned = NearestManhattanSymmetry(fit->cam_from_manhattan, SO3d(), truth);
  EXPECT_LT(AngleDeg(aligned, truth), 0.1);
  EXPECT_LT(fit->sigma_deg, 0.1);
  for (const int n : fit->lines_per_axis) EXPECT_GE(n, 36);
}

TEST(Manhattan, RefineConvergesFromAGuessDegreesOff) {
  const SO3d truth = SO3d::Exp(Eigen::Vector3d(-0.2, 0.9, 0.1));
  const std::vector<LineObservation> lines = ManhattanEdges(truth, 30, 20, 0.1, 11);
  const SO3d guess = SO3d::Exp(Eigen::Vector3d(2.0, -1.5, 1.0) * kRad) * truth;
  const std::optional<ManhattanFit> fit = RefineManhattanFrame(lines, guess, ManhattanOptions());
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(AngleDeg(fit->cam_from_manhattan, truth), 0.1);
}

TEST(Manhattan, OneDirectionAloneGivesNoFrame) {
  // Edges of a single direction (all vertical) leave the rotation about it free.
  std::vector<LineObservation> lines = ManhattanEdges(SO3d(), 40, 0, 0.1, 5);
  lines.resize(40);
  EXPECT_FALSE(FitManhattanFrame(lines, ManhattanOptions(), 1).has_value());
  EXPECT_FALSE(RefineManhattanFrame(lines, SO3d(), ManhattanOptions()).has_value());
}

TEST(Manhattan, DetectsTheEdgesOfAFrontalGrid) {
  // A camera facing a wall of tiles: horizontal and vertical edges, whose
  // directions are the camera's x and y axes.
  const PinholeCamera camera(320, 240, 250.0, 250.0, 159.5, 119.5);
  cv::Mat image(240, 320, CV_8UC1, cv::Scalar(60));
  for (int y = 20; y < 220; y += 50) {
    for (int x = 20; x < 300; x += 70) {
      cv::rectangle(image, cv::Rect(x, y, 50, 30), cv::Scalar(200), cv::FILLED);
    }
  }
  ManhattanOptions options;
  options.min_lines_per_axis = 6;
  const std::vector<LineObservation> lines = DetectLines(image, camera, options);
  ASSERT_GE(lines.size(), 20u);
  const std::optional<ManhattanFit> fit = FitManhattanFrame(lines, options, 2);
  ASSERT_TRUE(fit.has_value());
  const SO3d aligned = NearestManhattanSymmetry(fit->cam_from_manhattan, SO3d(), SO3d());
  // Only the x and y directions are seen; both are within 0.5 deg.
  for (int k = 0; k < 2; ++k) {
    const double cosine = aligned.matrix().col(k).dot(Eigen::Vector3d::Unit(k));
    EXPECT_GT(cosine, std::cos(0.5 * kRad)) << "axis " << k;
  }
}

// A wall of tiles seen by a camera turned by `world_from_cam`: the wall is
// the plane z = 3 of the world, its tile edges along the world's x and y.
cv::Mat TiledWall(const PinholeCamera& camera, const SO3d& world_from_cam) {
  cv::Mat texture(1200, 1200, CV_8UC1, cv::Scalar(60));
  for (int y = 10; y < 1200; y += 90) {
    for (int x = 10; x < 1200; x += 130) {
      cv::rectangle(texture, cv::Rect(x, y, 100, 60), cv::Scalar(190), cv::FILLED);
    }
  }
  // Texture pixel (u, v) is the world point (s (u - 600), s (v - 600), 3).
  const double s = 0.006;
  Eigen::Matrix3d plane;
  plane << s, 0.0, -600.0 * s, 0.0, s, -600.0 * s, 0.0, 0.0, 3.0;
  Eigen::Matrix3d k;
  k << camera.fx(), 0.0, camera.cx(), 0.0, camera.fy(), camera.cy(), 0.0, 0.0, 1.0;
  const Eigen::Matrix3d h = k * world_from_cam.matrix().transpose() * plane;
  cv::Mat h_cv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) h_cv.at<double>(r, c) = h(r, c);
  }
  cv::Mat image;
  cv::warpPerspective(texture, image, h_cv, cv::Size(camera.width(), camera.height()),
                      cv::INTER_AREA, cv::BORDER_CONSTANT, cv::Scalar(60));
  return image;
}

TEST(Manhattan, EdgesAtFullSizeMeasureTheRotationBetterThanAtHalfSize) {
  // The engine's default (docs/egomotion.md, "Edges at full size"): over
  // eight views of a tiled wall, the frames from edges detected at full
  // size are nearer the truth than those from edges at half size.
  const PinholeCamera camera(640, 480, 500.0, 500.0, 319.5, 239.5);
  double error_deg[2] = {0.0, 0.0};
  for (int view = 0; view < 8; ++view) {
    const SO3d world_from_cam = SO3d::Exp(
        Eigen::Vector3d(0.12 * std::sin(view), 0.2 * std::cos(1.3 * view), 0.05 * view - 0.2));
    const cv::Mat image = TiledWall(camera, world_from_cam);
    for (int i = 0; i < 2; ++i) {
      ManhattanOptions options;  // The defaults, then half size.
      if (i == 1) options.detect_scale = 0.5;
      const std::vector<LineObservation> lines = DetectLines(image, camera, options);
      const std::optional<ManhattanFit> fit = FitManhattanFrame(lines, options, 3);
      ASSERT_TRUE(fit.has_value()) << "view " << view << ", scale " << options.detect_scale;
      const SO3d world_from_manhattan;
      const SO3d aligned =
          NearestManhattanSymmetry(fit->cam_from_manhattan, world_from_cam, world_from_manhattan);
      const double e = AngleDeg(world_from_cam * aligned, world_from_manhattan);
      error_deg[i] += e / 8.0;
    }
  }
  // Measured: 0.05 deg at full size, 0.13 at half size.
  EXPECT_LT(error_deg[0], 0.08);
  EXPECT_LT(error_deg[0], 0.6 * error_deg[1]);
}

// A tracker in a world that is the Manhattan frame turned by some yaw, and
// what a camera sees of it.
struct TrackerWorld {
  ManhattanCorrectionOptions options;
  ManhattanTracker tracker{options};
  SO3d world_from_manhattan = SO3d::Exp(Eigen::Vector3d(0.0, 0.0, 0.4));

  SO3d Seen(const SO3d& world_from_cam) const {
    return world_from_cam.inverse() * world_from_manhattan;
  }
  // The reference, from reference_keyframes keyframes of a moving camera;
  // none of them is corrected.
  void FormReference() {
    for (int i = 0; i < options.reference_keyframes; ++i) {
      const SO3d pose = SO3d::Exp(Eigen::Vector3d(0.05 * i, 0.3 * i, 0.0));
      EXPECT_LT(tracker.Update(pose, Seen(pose)).Log().norm(), 1e-12);
    }
    ASSERT_TRUE(tracker.has_reference());
  }
};

TEST(Manhattan, TrackerCorrectsDriftAndWaitsForConfirmationBeyondTheGate) {
  TrackerWorld world;
  world.FormReference();
  const ManhattanCorrectionOptions& options = world.options;
  ManhattanTracker& tracker = world.tracker;
  const auto seen = [&](const SO3d& world_from_cam) { return world.Seen(world_from_cam); };
  // An estimate 3 deg off (in yaw, which the floor cannot see) turns
  // gain * (3 - deadband) towards the truth, about the same axis.
  const SO3d truth = SO3d::Exp(Eigen::Vector3d(0.1, 1.2, -0.2));
  const Eigen::Vector3d drift = Eigen::Vector3d(0.0, 3.0, 0.0) * kRad;
  const SO3d estimate = SO3d::Exp(drift) * truth;
  const SO3d correction = tracker.Update(estimate, seen(truth));
  const double expected = options.gain * (3.0 - options.deadband_deg);
  EXPECT_NEAR(correction.Log().norm() / kRad, expected, 1e-6);
  EXPECT_NEAR(AngleDeg(correction * estimate, truth), 3.0 - expected, 1e-6);
  // The measurement is the rotation the edges say, whatever the gain.
  ASSERT_TRUE(tracker.last_measured().has_value());
  EXPECT_LT(AngleDeg(*tracker.last_measured(), truth), 1e-9);
  // Within the deadband: nothing, though still measured.
  const SO3d close = SO3d::Exp(Eigen::Vector3d(0.2, 0.0, 0.0) * kRad) * truth;
  EXPECT_LT(tracker.Update(close, seen(truth)).Log().norm(), 1e-12);
  ASSERT_TRUE(tracker.last_measured().has_value());
  EXPECT_LT(AngleDeg(*tracker.last_measured(), truth), 1e-9);
  // 12 deg off: taken only from the confirm_keyframes-th agreeing one in a row.
  const SO3d far = SO3d::Exp(Eigen::Vector3d(12.0, 0.0, 0.0) * kRad) * truth;
  ASSERT_GE(options.confirm_keyframes, 2);
  for (int i = 1; i < options.confirm_keyframes; ++i) {
    EXPECT_LT(tracker.Update(far, seen(truth)).Log().norm(), 1e-12);
    EXPECT_FALSE(tracker.last_measured().has_value());  // Not confirmed: no measurement.
  }
  EXPECT_NEAR(tracker.Update(far, seen(truth)).Log().norm() / kRad,
              options.gain * (12.0 - options.deadband_deg), 1e-6);
  EXPECT_EQ(tracker.off_run(), options.confirm_keyframes);
  // An error that changes by more than agree_deg from one keyframe to the
  // next (a wrong fit) starts the count again.
  const SO3d other = SO3d::Exp(Eigen::Vector3d(0.0, 0.0, -15.0) * kRad) * truth;
  EXPECT_LT(tracker.Update(other, seen(truth)).Log().norm(), 1e-12);
  EXPECT_EQ(tracker.off_run(), 1);
  // Beyond confirmed_max_deg nothing is taken, however often it repeats.
  const SO3d too_far = SO3d::Exp(Eigen::Vector3d(0.0, 25.0, 0.0) * kRad) * truth;
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(tracker.Update(too_far, seen(truth)).Log().norm(), 1e-12);
  }
}

TEST(Manhattan, AngleOffSaysHowFarAnEstimateIsFromTheEdgesAndChangesNothing) {
  TrackerWorld world;
  ManhattanTracker& tracker = world.tracker;
  const auto seen = [&](const SO3d& world_from_cam) { return world.Seen(world_from_cam); };
  const SO3d truth = SO3d::Exp(Eigen::Vector3d(0.1, 1.2, -0.2));
  EXPECT_FALSE(tracker.AngleOffDeg(truth, seen(truth)).has_value());  // No reference yet.
  world.FormReference();
  // Two candidates for one keyframe, 0.3 and 7 deg off the truth: the edges
  // rank them, and asking leaves the tracker as it was.
  const SO3d near = SO3d::Exp(Eigen::Vector3d(0.0, 0.3, 0.0) * kRad) * truth;
  const SO3d far = SO3d::Exp(Eigen::Vector3d(0.0, 7.0, 0.0) * kRad) * truth;
  ASSERT_TRUE(tracker.AngleOffDeg(near, seen(truth)).has_value());
  EXPECT_NEAR(*tracker.AngleOffDeg(near, seen(truth)), 0.3, 1e-6);
  EXPECT_NEAR(*tracker.AngleOffDeg(far, seen(truth)), 7.0, 1e-6);
  // Beyond the gate a first time: not taken (far off is not confirmed yet),
  // which it would be had AngleOffDeg counted as a measurement.
  EXPECT_EQ(tracker.off_run(), 0);
  EXPECT_LT(tracker.Update(far, seen(truth)).Log().norm(), 1e-12);
  EXPECT_EQ(tracker.off_run(), 1);
}

TEST(ManhattanOptionsTest, ValidateNamesTheBadField) {
  EXPECT_TRUE(ManhattanOptions().Validate().ok());
  EXPECT_TRUE(ManhattanCorrectionOptions().Validate().ok());
  ManhattanOptions lines;
  lines.min_lines_per_axis = 1;
  EXPECT_EQ(lines.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(lines.Validate().message().find("min_lines_per_axis"), std::string::npos);
  ManhattanCorrectionOptions correction;
  correction.gain = 1.5;
  EXPECT_NE(correction.Validate().message().find("gain"), std::string::npos);
  correction = ManhattanCorrectionOptions();
  correction.confirm_keyframes = 0;
  EXPECT_NE(correction.Validate().message().find("confirm_keyframes"), std::string::npos);
}

}  // namespace
}  // namespace ego
