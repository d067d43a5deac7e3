#include "tasks/common/activity_features.h"

#include <gtest/gtest.h>

#include <random>

#include "tasks/common/activity_testing.h"
#include "tasks/common/temporal_smoothing.h"

namespace ego {
namespace {

int Column(const FeatureMatrix& features, const std::string& name) {
  for (size_t k = 0; k < features.names.size(); ++k) {
    if (features.names[k] == name) return static_cast<int>(k);
  }
  ADD_FAILURE() << "no feature " << name;
  return 0;
}

// Mean of a feature over the frames of one activity (away from transitions).
double MeanOver(const FeatureMatrix& f, const testing::ActivityTrajectory& t, Activity a, int k) {
  double sum = 0.0;
  int count = 0;
  for (int i = 30; i + 30 < f.num_frames(); ++i) {
    if (t.activities[i] != a || t.activities[i - 30] != a || t.activities[i + 30] != a) continue;
    sum += f.rows[i][k];
    ++count;
  }
  EXPECT_GT(count, 0);
  return sum / std::max(count, 1);
}

TEST(ActivityFeatures, SeparateWalkingStandingAndClimbing) {
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), 1);
  StatusOr<FeatureMatrix> f = ComputeEgomotionFeatures(t.trajectory, {});
  ASSERT_TRUE(f.ok()) << f.status().ToString();
  ASSERT_EQ(f->num_frames(), static_cast<int>(t.trajectory.poses.size()));
  ASSERT_EQ(f->names.size(), f->rows[0].size());
  const int forward = Column(*f, "forward");
  const int climb = Column(*f, "climb_angle");
  // Walking moves forward (in units of the video's scale) far more than standing.
  EXPECT_GT(MeanOver(*f, t, Activity::kTransit, forward), 0.8);
  EXPECT_LT(MeanOver(*f, t, Activity::kStationary, forward), 0.25);
  // Stairs climb at atan(0.33 / 0.5) = 33 degrees; flat walking barely at all.
  EXPECT_NEAR(MeanOver(*f, t, Activity::kStairs, climb), std::atan(0.33 / 0.5), 0.15);
  // Not 0: the mean camera axis tilts the estimated gravity by the mean head pitch (8 deg).
  EXPECT_LT(MeanOver(*f, t, Activity::kTransit, climb), 0.2);
}

TEST(ActivityFeatures, DoNotDependOnTheMonocularScaleOrTheWorldFrame) {
  const std::vector<testing::ActivityEpisode> plan = testing::WalkStopClimbPlan();
  const testing::ActivityTrajectory metres = testing::MakeActivityTrajectory(plan, 2, 1.0);
  const testing::ActivityTrajectory scaled = testing::MakeActivityTrajectory(plan, 2, 0.037);
  // The same motion in a rotated world frame (as an estimate starting at the first camera is).
  testing::ActivityTrajectory rotated = metres;
  const SE3d turn(SO3d::Exp(Eigen::Vector3d(0.3, -1.1, 0.7)), Eigen::Vector3d(5.0, -2.0, 1.0));
  for (TrajectoryPose& pose : rotated.trajectory.poses)
    pose.world_from_cam = turn * pose.world_from_cam;
  StatusOr<FeatureMatrix> a = ComputeEgomotionFeatures(metres.trajectory, {});
  StatusOr<FeatureMatrix> b = ComputeEgomotionFeatures(scaled.trajectory, {});
  StatusOr<FeatureMatrix> c = ComputeEgomotionFeatures(rotated.trajectory, {});
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_NEAR(b->scale / a->scale, 0.037, 1e-9);
  for (int i = 0; i < a->num_frames(); i += 17) {
    for (size_t k = 0; k < a->names.size(); ++k) {
      EXPECT_NEAR(a->rows[i][k], b->rows[i][k], 1e-6) << a->names[k] << " at " << i;
      EXPECT_NEAR(a->rows[i][k], c->rows[i][k], 1e-6) << a->names[k] << " at " << i;
    }
  }
}

TEST(ActivityFeatures, RotationFeaturesAreOptionalAndOptionsChecked) {
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory({{Activity::kTransit, 2.0}}, 3);
  ActivityFeatureOptions options;
  options.rotation_features = false;
  options.context_frames = 0;
  StatusOr<FeatureMatrix> f = ComputeEgomotionFeatures(t.trajectory, options);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->names.size(), 7u);
  options.window_frames = 1;
  EXPECT_FALSE(ComputeEgomotionFeatures(t.trajectory, options).ok());
  Trajectory one;
  one.poses.resize(1);
  EXPECT_FALSE(ComputeEgomotionFeatures(one, {}).ok());
}

TEST(ActivityFeatures, StillTrajectoryGivesZeroMotion) {
  Trajectory still;
  for (int i = 0; i < 60; ++i) {
    TrajectoryPose pose;
    pose.timestamp_s = i / 30.0;
    still.poses.push_back(pose);
  }
  ActivityFeatureOptions no_floor;
  no_floor.min_scale = 0.0;
  StatusOr<FeatureMatrix> f = ComputeEgomotionFeatures(still, no_floor);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->scale, 1.0);
  for (const auto& row : f->rows) {
    for (double v : row) EXPECT_TRUE(std::isfinite(v));
    EXPECT_EQ(row[0], 0.0);
  }
}

TEST(ActivityFeatures, AStillCameraKeepsItsNoiseSmall) {
  // Millimetres of jitter (a tripod, or EuRoC standing): the scale's floor
  // keeps it far below walking instead of normalising it up to 1.
  Trajectory still;
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 5e-5);
  for (int i = 0; i < 300; ++i) {
    TrajectoryPose pose;
    pose.timestamp_s = i / 30.0;
    pose.world_from_cam = SE3d(SO3d(), Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    still.poses.push_back(pose);
  }
  StatusOr<FeatureMatrix> f = ComputeEgomotionFeatures(still, {});
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->scale, ActivityFeatureOptions().min_scale);
  const int path = Column(*f, "horizontal_path");
  for (const auto& row : f->rows) EXPECT_LT(row[path], 0.5);
}

TEST(TemporalSmoothing, ViterbiRemovesShortFlipsButKeepsLongSegments) {
  std::vector<double> p(300, 0.9);
  for (int i = 150; i < 300; ++i) p[i] = 0.1;
  p[40] = p[41] = 0.05;  // A two-frame glitch.
  p[200] = 0.95;
  const std::vector<int> labels = SmoothTwoStateViterbi(p, {});
  for (int i = 0; i < 150; ++i) EXPECT_EQ(labels[i], 1) << i;
  for (int i = 150; i < 300; ++i) EXPECT_EQ(labels[i], 0) << i;
  EXPECT_TRUE(SmoothTwoStateViterbi({}, {}).empty());
  TwoStateSmoothingOptions bad;
  bad.switch_probability = 0.0;
  const Status invalid = bad.Validate();
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(invalid.message().find("switch_probability"), std::string::npos) << invalid.message();
}

TEST(ActivityFeatures, EdgeWindowsSeeWhereAFlightBegins) {
  // 4 s of walking, then stairs: at the first stairs frame the trailing
  // window has not climbed yet and the leading one has.
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory({{Activity::kTransit, 4.0}, {Activity::kStairs, 4.0}}, 5);
  ActivityFeatureOptions options;
  options.edge_windows = true;
  StatusOr<FeatureMatrix> f = ComputeEgomotionFeatures(t.trajectory, options);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->names.size(), 7u + 7u + 6u + 3u);  // Window, context, edges, rotation.
  const int trail = Column(*f, "climb_angle_trail");
  const int lead = Column(*f, "climb_angle_lead");
  const int edge = 120;  // The first stairs frame.
  ASSERT_EQ(t.activities[edge], Activity::kStairs);
  ASSERT_EQ(t.activities[edge - 1], Activity::kTransit);
  EXPECT_LT(f->rows[edge][trail], 0.25);
  EXPECT_GT(f->rows[edge][lead], 0.35);
  // The height curve: flat (up to the gravity tilt) while walking, climbing after.
  ASSERT_EQ(f->height.size(), t.trajectory.poses.size());
  const double walked = f->height[edge] - f->height[edge - 60];
  const double climbed = f->height[edge + 60] - f->height[edge];
  EXPECT_GT(climbed, 1.5 * std::abs(walked));
}

TEST(TemporalSmoothing, BoundariesMoveToWhereTheCurveBends) {
  // A height curve flat (a small slope) until frame 100, climbing to 180,
  // flat after; labels that change 8 frames late and 7 frames early.
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> curve(300);
  std::vector<int> labels(300, 0);
  double y = 0.0;
  for (int i = 0; i < 300; ++i) {
    y += (i >= 100 && i < 180) ? 0.1 : 0.01;
    curve[i] = y + noise(rng) + 0.03 * std::sin(i * 0.8);  // Noise and a head bob.
    labels[i] = (i >= 108 && i < 173) ? 1 : 0;
  }
  BoundaryRefinementOptions options;
  EXPECT_EQ(RefineBoundariesAtBends(labels, curve, options), labels);  // Off by default.
  options.search_frames = 15;
  const std::vector<int> refined = RefineBoundariesAtBends(labels, curve, options);
  int first = -1, last = -1;
  for (int i = 0; i < 300; ++i) {
    if (refined[i] == 1 && first < 0) first = i;
    if (refined[i] == 1) last = i;
  }
  EXPECT_NEAR(first, 100, 2);
  EXPECT_NEAR(last, 179, 2);
  // A class-1 segment on a curve that is no steeper there is left alone.
  std::vector<double> straight(300);
  for (int i = 0; i < 300; ++i) straight[i] = 0.05 * i;
  EXPECT_EQ(RefineBoundariesAtBends(labels, straight, options), labels);
  options.fit_frames = 1;
  const Status invalid = options.Validate();
  EXPECT_FALSE(invalid.ok());
  EXPECT_NE(invalid.message().find("fit_frames"), std::string::npos) << invalid.message();
}

}  // namespace
}  // namespace ego
