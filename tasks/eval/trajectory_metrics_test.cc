#include "tasks/eval/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ego {
namespace {

// A walking-like ground truth: forward at 1.4 m/s with a head sweep, 30 Hz.
std::vector<TimedPose> WalkingPath(int frames) {
  std::vector<TimedPose> path;
  for (int i = 0; i < frames; ++i) {
    const double t = i / 30.0;
    const double yaw = 0.5 * std::sin(2.0 * M_PI * 0.3 * t);
    const Eigen::Vector3d position(0.3 * std::sin(0.2 * t), 0.03 * std::sin(2 * M_PI * 2.0 * t),
                                   1.4 * t);
    path.push_back({t, SE3d(SO3d::Exp(Eigen::Vector3d(0.0, yaw, 0.05 * std::sin(t))), position)});
  }
  return path;
}

std::vector<TimedPose> Transformed(const std::vector<TimedPose>& path,
                                   const Sim3d& other_from_world) {
  std::vector<TimedPose> out;
  for (const TimedPose& pose : path) {
    const SE3d& world_from_cam = pose.world_from_cam;
    out.push_back({pose.timestamp_s, SE3d(other_from_world.rotation() * world_from_cam.rotation(),
                                          other_from_world * world_from_cam.translation())});
  }
  return out;
}

TEST(TrajectoryMetricsTest, SimilarityMovedCopyHasZeroError) {
  const std::vector<TimedPose> gt = WalkingPath(300);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const Sim3d moved(0.37, SO3d::Exp(Eigen::Vector3d(normal(rng), normal(rng), normal(rng))),
                    Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 5.0);
  auto result = EvaluateTrajectory(gt, Transformed(gt, moved), {});
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_LT(result->ate_rmse_m, 1e-9);
  EXPECT_LT(result->rotation_rmse_deg, 1e-6);
  EXPECT_NEAR(result->gt_from_est.scale(), 1.0 / 0.37, 1e-9);
  EXPECT_DOUBLE_EQ(result->completeness, 1.0);
  EXPECT_EQ(result->breaks, 0);
  ASSERT_EQ(result->rpe.size(), 2u);
  EXPECT_LT(result->rpe[0].translation_rmse_m, 1e-9);
  EXPECT_LT(result->rpe[1].rotation_deg_per_s, 1e-6);
  EXPECT_NEAR(result->path_length_m, 1.4 * 299 / 30.0, 0.3);
}

TEST(TrajectoryMetricsTest, KnownGapCountsOneBreak) {
  const std::vector<TimedPose> gt = WalkingPath(200);
  std::vector<TimedPose> est;
  for (size_t i = 0; i < gt.size(); ++i) {
    if (i >= 100 && i < 110) continue;  // 10 frames missing
    if (i >= 150 && i < 153) continue;  // 3 frames missing: allowed
    est.push_back(gt[i]);
  }
  auto result = EvaluateTrajectory(gt, est, {});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->gaps, 1);
  EXPECT_EQ(result->resets, 0);
  EXPECT_EQ(result->breaks, 1);
  EXPECT_NEAR(result->completeness, 187.0 / 200.0, 1e-12);
}

TEST(TrajectoryMetricsTest, JumpCountsAsReset) {
  const std::vector<TimedPose> gt = WalkingPath(200);
  std::vector<TimedPose> est = gt;
  for (size_t i = 120; i < est.size(); ++i) {
    est[i].world_from_cam.translation() += Eigen::Vector3d(1.0, 0.0, 0.0);
  }
  auto result = EvaluateTrajectory(gt, est, {});
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->resets, 1);
  EXPECT_EQ(result->gaps, 0);
}

TEST(TrajectoryMetricsTest, KnownNoiseGivesExpectedRmse) {
  const std::vector<TimedPose> gt = WalkingPath(3000);
  std::mt19937 rng(3);
  const double sigma = 0.02;
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<TimedPose> est = gt;
  for (TimedPose& pose : est) {
    pose.world_from_cam.translation() += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  TrajectoryEvalOptions options;
  options.align_scale = false;
  auto result = EvaluateTrajectory(gt, est, options);
  ASSERT_TRUE(result.ok());
  // Isotropic noise: the expected 3D error norm RMS is sigma * sqrt(3).
  EXPECT_NEAR(result->ate_rmse_m, sigma * std::sqrt(3.0), 0.05 * sigma * std::sqrt(3.0));
  // Orientations are aligned on their own, so position noise leaves them exact.
  EXPECT_LT(result->rotation_rmse_deg, 1e-6);
}

// gt with a world-frame rotation error on each pose: a steady drift of
// `drift_deg_per_s` about a tilted axis, and independent noise of
// `noise_deg` a frame on each axis.
std::vector<TimedPose> WithRotationError(const std::vector<TimedPose>& gt, double drift_deg_per_s,
                                         double noise_deg, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_deg * M_PI / 180.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1.0, 0.3).normalized();
  std::vector<TimedPose> est = gt;
  for (TimedPose& pose : est) {
    const SO3d error = SO3d::Exp(axis * drift_deg_per_s * M_PI / 180.0 * pose.timestamp_s) *
                       SO3d::Exp(Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    pose.world_from_cam =
        SE3d(error * pose.world_from_cam.rotation(), pose.world_from_cam.translation());
  }
  return est;
}

TEST(TrajectoryMetricsTest, FastRotationDriftLeavesOutTheSlowError) {
  const std::vector<TimedPose> gt = WalkingPath(1800);
  TrajectoryEvalOptions options;
  options.rpe_windows_s = {1.0, 5.0};
  // A steady drift of 0.2 deg/s is all slow: nothing of it is fast, at any
  // window and up to the ends.
  auto drift = EvaluateTrajectory(gt, WithRotationError(gt, 0.2, 0.0, 1), options);
  ASSERT_TRUE(drift.ok());
  for (const RelativePoseError& rpe : drift->rpe) {
    EXPECT_NEAR(rpe.rotation_deg_per_s, 0.2, 1e-3) << rpe.window_s;
    EXPECT_LT(rpe.fast_rotation_deg_per_s, 1e-3) << rpe.window_s;
  }
  // Frame noise is all fast: the plain and the fast drift agree.
  auto noise = EvaluateTrajectory(gt, WithRotationError(gt, 0.0, 0.05, 2), options);
  ASSERT_TRUE(noise.ok());
  for (const RelativePoseError& rpe : noise->rpe) {
    EXPECT_NEAR(rpe.fast_rotation_deg_per_s, rpe.rotation_deg_per_s, 0.05 * rpe.rotation_deg_per_s)
        << rpe.window_s;
  }
  // Both: the fast drift is the noise's, the plain one far above it.
  auto both = EvaluateTrajectory(gt, WithRotationError(gt, 0.2, 0.05, 2), options);
  ASSERT_TRUE(both.ok());
  for (size_t w = 0; w < both->rpe.size(); ++w) {
    EXPECT_NEAR(both->rpe[w].fast_rotation_deg_per_s, noise->rpe[w].fast_rotation_deg_per_s,
                0.05 * noise->rpe[w].fast_rotation_deg_per_s)
        << both->rpe[w].window_s;
    EXPECT_GT(both->rpe[w].rotation_deg_per_s, 1.5 * noise->rpe[w].rotation_deg_per_s);
  }
  options.slow_error_s = 0.0;
  EXPECT_FALSE(EvaluateTrajectory(gt, gt, options).ok());
}

TEST(TrajectoryMetricsTest, StandingCameraAlignsByRotation) {
  std::vector<TimedPose> gt;
  std::vector<TimedPose> est;
  const SO3d offset = SO3d::Exp(Eigen::Vector3d(0.1, -0.4, 0.2));
  for (int i = 0; i < 50; ++i) {
    const SO3d r = SO3d::Exp(Eigen::Vector3d(0.0, 0.01 * i, 0.0));
    gt.push_back({i / 20.0, SE3d(r, Eigen::Vector3d(1, 2, 3))});
    est.push_back({i / 20.0 + 0.001, SE3d(offset * r, Eigen::Vector3d::Zero())});
  }
  auto result = EvaluateTrajectory(gt, est, {});
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_LT(result->ate_rmse_m, 1e-9);
  EXPECT_LT(result->rotation_rmse_deg, 1e-6);
}

TEST(TrajectoryMetricsTest, UnrelatedClocksAreAClearError) {
  const std::vector<TimedPose> gt = WalkingPath(50);
  std::vector<TimedPose> est = gt;
  for (TimedPose& pose : est) pose.timestamp_s += 1000.0;
  auto result = EvaluateTrajectory(gt, est, {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("match in time"), std::string::npos);
}

TEST(TrajectoryEvalOptions, ValidateNamesTheFieldAtFault) {
  EXPECT_TRUE(TrajectoryEvalOptions().Validate().ok());
  TrajectoryEvalOptions options;
  options.reset_rotation_deg = 0.0;
  Status invalid = options.Validate();
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(invalid.message().find("reset_rotation_deg"), std::string::npos) << invalid.message();
  options = TrajectoryEvalOptions();
  options.max_missing_frames = -1;
  invalid = options.Validate();
  EXPECT_NE(invalid.message().find("max_missing_frames"), std::string::npos) << invalid.message();
  options = TrajectoryEvalOptions();
  options.max_missing_frames = 0;  // Every missing frame a gap: allowed.
  EXPECT_TRUE(options.Validate().ok());
}

}  // namespace
}  // namespace ego
