#include "tasks/gaze/gaze_fixations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/camera/pinhole_camera.h"

namespace ego {
namespace {

constexpr double kFps = 30.0;
constexpr double kDeg = M_PI / 180.0;

// The pose of a camera at `centre` looking along `direction` (world z up;
// camera x right, y down, z forward).
SE3d LookAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = direction.normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d rotation;
  rotation << x, y, z;
  return SE3d(Eigen::Quaterniond(rotation), centre);
}

Eigen::Vector3d YawPitch(double yaw_rad, double pitch_down_rad) {
  return {std::cos(yaw_rad) * std::cos(pitch_down_rad),
          std::sin(yaw_rad) * std::cos(pitch_down_rad), -std::sin(pitch_down_rad)};
}

// Frames at kFps over [0, seconds): centre(t) and direction(t).
std::vector<GazeFrame> MakeFrames(
    double seconds, const std::function<Eigen::Vector3d(double)>& centre,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&, double)>& direction) {
  std::vector<GazeFrame> frames;
  for (int i = 0; i < static_cast<int>(seconds * kFps); ++i) {
    const double t = i / kFps;
    GazeFrame frame;
    frame.index = i;
    frame.timestamp_s = t;
    const Eigen::Vector3d c = centre(t);
    frame.world_from_cam = LookAlong(c, direction(c, t));
    frames.push_back(frame);
  }
  return frames;
}

// Walking along +x at 1.4 m/s, eyes at 1.6 m, with a small step bob.
Eigen::Vector3d Walk(double t) {
  return {1.4 * t, 0.01 * std::sin(2.0 * M_PI * 0.95 * t), 1.6 + 0.015 * std::sin(4 * M_PI * t)};
}

// The head sweeping left and right around the walking direction, with some
// pitch wander.
Eigen::Vector3d Sweep(double t) {
  return YawPitch(18.0 * kDeg * std::sin(2.0 * M_PI * 0.35 * t),
                  (5.0 + 2.0 * std::sin(2.0 * M_PI * 0.13 * t)) * kDeg);
}

TEST(FitRaysTest, RaysThroughOnePointMeetThere) {
  const Eigen::Vector3d target(4.0, -2.0, 7.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  std::vector<GazeFrame> frames;
  for (int i = 0; i < 40; ++i) {
    GazeFrame frame;
    frame.index = i;
    frame.timestamp_s = i / kFps;
    const Eigen::Vector3d centre(uniform(rng), uniform(rng), uniform(rng));
    frame.world_from_cam = LookAlong(centre, target - centre);
    frames.push_back(frame);
  }
  const RayFit fit = FitRays(frames, 0, 39);
  EXPECT_EQ(fit.rays, 40);
  EXPECT_LT((fit.point_in_world - target).norm(), 1e-9);
  EXPECT_TRUE(fit.in_front);
  EXPECT_LT(fit.point_max_deg, 1e-6);
  EXPECT_GT(fit.convergence_deg, 5.0);

  // Looking away from the point: the same lines, the point behind.
  for (GazeFrame& frame : frames) {
    const Eigen::Vector3d c = frame.world_from_cam.translation();
    frame.world_from_cam = LookAlong(c, c - target);
  }
  const RayFit behind = FitRays(frames, 0, 39);
  EXPECT_LT((behind.point_in_world - target).norm(), 1e-9);
  EXPECT_FALSE(behind.in_front);
}

TEST(FitRaysTest, ParallelRaysAreIllConditioned) {
  std::vector<GazeFrame> frames =
      MakeFrames(2.0, Walk, [](const Eigen::Vector3d&, double) { return YawPitch(0.3, 0.1); });
  const RayFit fit = FitRays(frames, 0, static_cast<int>(frames.size()) - 1);
  EXPECT_LT(fit.convergence_deg, 1e-3);
  EXPECT_LT(fit.direction_max_deg, 1e-6);
  EXPECT_GT(fit.centre_spread, 1.0);
}

TEST(GazeFixationsTest, ConvergingRaysWhileWalkingAreFoundWithTheirPoint) {
  const Eigen::Vector3d target(14.0, 6.0, 0.8);
  const double start = 8.0, end = 11.0;
  const std::vector<GazeFrame> frames =
      MakeFrames(20.0, Walk, [&](const Eigen::Vector3d& c, double t) {
        return (t >= start && t <= end) ? Eigen::Vector3d(target - c) : Sweep(t);
      });
  const PinholeCamera pinhole(640, 480, 400.0, 400.0, 319.5, 239.5);
  const CameraModel camera(pinhole);
  const StatusOr<GazeResult> result = DetectFixations(frames, GazeOptions(), &camera);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(result->fixations.size(), 1u) << result->summary.BriefReport();
  const GazeFixation& fixation = result->fixations[0];
  EXPECT_EQ(fixation.kind, FixationKind::kConverging);
  EXPECT_LT((fixation.point_in_world - target).norm(), 1e-3);
  EXPECT_NEAR(fixation.start_s, start, 0.1);
  EXPECT_NEAR(fixation.end_s, end, 0.1);
  ASSERT_EQ(fixation.pixels.size(), fixation.frames.size());
  for (const Eigen::Vector2d& pixel : fixation.pixels) {
    EXPECT_LT((pixel - Eigen::Vector2d(319.5, 239.5)).norm(), 1.0);
  }
}

TEST(GazeFixationsTest, TheFoundPointDoesNotDependOnTheTrajectoryScale) {
  const Eigen::Vector3d target(14.0, 6.0, 0.8);
  const auto direction = [&](const Eigen::Vector3d& c, double t) {
    return (t >= 8.0 && t <= 11.0) ? Eigen::Vector3d(target - c) : Sweep(t);
  };
  std::vector<GazeFrame> frames = MakeFrames(20.0, Walk, direction);
  const StatusOr<GazeResult> unit = DetectFixations(frames, GazeOptions());
  for (GazeFrame& frame : frames) {
    frame.world_from_cam =
        SE3d(frame.world_from_cam.rotation(), 37.0 * frame.world_from_cam.translation());
  }
  const StatusOr<GazeResult> scaled = DetectFixations(frames, GazeOptions());
  ASSERT_TRUE(unit.ok() && scaled.ok());
  ASSERT_EQ(unit->fixations.size(), 1u);
  ASSERT_EQ(scaled->fixations.size(), 1u);
  EXPECT_EQ(unit->fixations[0].frames, scaled->fixations[0].frames);
  EXPECT_LT((scaled->fixations[0].point_in_world - 37.0 * target).norm(), 37e-3);
}

TEST(GazeFixationsTest, StraightWalkWithHeadSweepsHasNoFixation) {
  for (const double frequency : {0.15, 0.3, 0.6}) {
    for (const double span_deg : {15.0, 30.0, 50.0}) {
      const std::vector<GazeFrame> frames =
          MakeFrames(40.0, Walk, [&](const Eigen::Vector3d&, double t) {
            return YawPitch(0.5 * span_deg * kDeg * std::sin(2.0 * M_PI * frequency * t),
                            (5.0 + 2.0 * std::sin(2.0 * M_PI * 0.13 * t)) * kDeg);
          });
      const StatusOr<GazeResult> result = DetectFixations(frames, GazeOptions());
      ASSERT_TRUE(result.ok());
      EXPECT_TRUE(result->fixations.empty())
          << "sweep " << span_deg << " deg at " << frequency << " Hz: " << result->fixations.size()
          << " fixations, the first at " << result->fixations[0].start_s << " s";
    }
  }
}

TEST(GazeFixationsTest, StareWhileStandingIsFound) {
  // Walk 10 s, stand 15 s looking around with a 3 s stare in the middle,
  // walk on: the walking gives the speed that standing is measured against.
  const auto centre = [](double t) -> Eigen::Vector3d {
    const bool standing = t >= 10.0 && t <= 25.0;
    const double x = 1.4 * std::min(t, 10.0) + 1.4 * std::max(0.0, t - 25.0);
    const double bob = standing ? 0.0 : 0.015 * std::sin(4.0 * M_PI * t);
    return {x, 0.01 * std::sin(2.0 * M_PI * 0.5 * t), 1.6 + bob};
  };
  const double start = 15.0, end = 18.0;
  const Eigen::Vector3d stare = YawPitch(0.6, 0.15);
  const std::vector<GazeFrame> frames =
      MakeFrames(35.0, centre, [&](const Eigen::Vector3d&, double t) {
        if (t >= start && t <= end) {
          // Tremor of 0.1 degrees.
          return Eigen::Vector3d(
              stare + 0.1 * kDeg * Eigen::Vector3d(std::sin(19.0 * t), std::cos(13.0 * t), 0.0));
        }
        return Sweep(t);
      });
  const PinholeCamera pinhole(640, 480, 400.0, 400.0, 319.5, 239.5);
  const CameraModel camera(pinhole);
  const StatusOr<GazeResult> result = DetectFixations(frames, GazeOptions(), &camera);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->fixations.size(), 1u) << result->summary.BriefReport();
  const GazeFixation& fixation = result->fixations[0];
  EXPECT_EQ(fixation.kind, FixationKind::kStare);
  EXPECT_NEAR(fixation.start_s, start, 0.15);
  EXPECT_NEAR(fixation.end_s, end, 0.15);
  EXPECT_LT(fixation.fit.mean_direction.normalized().dot(stare.normalized()), 1.0 + 1e-12);
  EXPECT_GT(fixation.fit.mean_direction.normalized().dot(stare.normalized()), std::cos(0.2 * kDeg));
  // The stare's direction projects near the principal point.
  for (const Eigen::Vector2d& pixel : fixation.pixels) {
    EXPECT_LT((pixel - Eigen::Vector2d(319.5, 239.5)).norm(), 3.0);
  }
}

TEST(GazeFixationsTest, ACameraThatNeverTurnsNeverFixates) {
  // A tripod: the direction is constant throughout, so it is not an anomaly
  // of head motion.
  // Its centre does not move at all (so it counts as standing) and the
  // direction jitters by a few hundredths of a degree.
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.03 * kDeg);
  const std::vector<GazeFrame> frames = MakeFrames(
      30.0, [](double) { return Eigen::Vector3d(1.0, 2.0, 1.5); },
      [&](const Eigen::Vector3d&, double) {
        return YawPitch(0.2 + noise(rng), 0.05 + noise(rng));
      });
  const StatusOr<GazeResult> result = DetectFixations(frames, GazeOptions());
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->fixations.empty());
  EXPECT_GT(result->summary.rejected_no_context, 0);
}

TEST(GazeFixationsTest, LostFramesDoNotMakeAStare) {
  // A lost stretch repeats the last pose: constant, but not an estimate.
  std::vector<GazeFrame> frames =
      MakeFrames(20.0, Walk, [](const Eigen::Vector3d&, double t) { return Sweep(t); });
  for (int i = 240; i < 360; ++i) {
    frames[i].world_from_cam = frames[239].world_from_cam;
    frames[i].valid = false;
  }
  const StatusOr<GazeResult> result = DetectFixations(frames, GazeOptions());
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->fixations.empty());
}

TEST(GazeFixationsTest, RejectsBadOptionsAndUnorderedFrames) {
  GazeOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.window_step_s = 0.0;
  const Status invalid = options.Validate();
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(invalid.message().find("window_step_s"), std::string::npos) << invalid.message();
  options = GazeOptions();
  options.min_context_rotation_deg = -1.0;
  EXPECT_NE(options.Validate().message().find("min_context_rotation_deg"), std::string::npos);
  EXPECT_FALSE(DetectFixations({}, options).ok());
  std::vector<GazeFrame> frames(3);
  frames[0].timestamp_s = 0.0;
  frames[1].timestamp_s = 0.1;
  frames[2].timestamp_s = 0.05;
  EXPECT_FALSE(DetectFixations(frames, GazeOptions()).ok());
}

}  // namespace
}  // namespace ego
