#include "core/engine/keyframe_graph.h"

#include <gtest/gtest.h>

#include "core/base/math.h"

namespace ego {
namespace {

SO3d Yaw(double deg) { return SO3d::Exp(Eigen::Vector3d(0.0, DegToRad(deg), 0.0)); }

FrameEstimate Estimate(int64_t index, FrameStatus status, int keyframe_id, int segment = 0) {
  FrameEstimate e;
  e.index = index;
  e.timestamp_s = 0.1 * static_cast<double>(index);
  e.status = status;
  e.keyframe_id = keyframe_id;
  e.segment = segment;
  return e;
}

TEST(KeyframeGraphTest, ComposePoseScalesTheTranslationOnly) {
  const Sim3d world_from_keyframe(2.0, Yaw(90.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  const SE3d pose = ComposePose(world_from_keyframe, SE3d(SO3d(), Eigen::Vector3d(0.0, 0.0, 1.0)));
  EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(3.0, 0.0, 0.0), 1e-12));
  EXPECT_NEAR(AngularDistance(pose.rotation(), Yaw(90.0)), 0.0, 1e-12);
}

TEST(KeyframeGraphTest, ApplyRotationsWithoutTurningPositionsKeepsThem) {
  KeyframeGraph graph;
  graph.SetPose(0, Sim3d());
  graph.SetPose(1, Sim3d(1.0, SO3d(), Eigen::Vector3d(0.0, 0.0, 1.0)));
  graph.AddChild(0, 0, 1, 10, SO3d());
  const std::vector<int> changed = graph.ApplyRotations({{1, Yaw(5.0)}, {7, Yaw(1.0)}}, false);
  ASSERT_EQ(changed, std::vector<int>{1});  // Unknown ids are skipped.
  EXPECT_TRUE(graph.any_corrected());
  EXPECT_NEAR(AngularDistance(graph.poses().at(1).rotation(), Yaw(5.0)), 0.0, 1e-12);
  EXPECT_TRUE(graph.poses().at(1).translation().isApprox(Eigen::Vector3d(0.0, 0.0, 1.0)));
}

TEST(KeyframeGraphTest, RecomposeSpreadsTheChildsChangeOverTheParentsFrames) {
  KeyframeGraph graph;
  graph.SetPose(0, Sim3d());
  graph.SetPose(1, Sim3d());
  graph.AddChild(0, 0, 1, 10, SO3d());
  // Keyframe 0 is corrected by 0 (identity) and its child by 4 deg.
  graph.ApplyRotations({{0, SO3d()}, {1, Yaw(4.0)}}, false);
  std::vector<FrameEstimate> estimates;
  for (int64_t k = 0; k < 10; ++k) estimates.push_back(Estimate(k, FrameStatus::kTracked, 0));
  graph.Recompose(&estimates);
  // Frame 5 of keyframe 0 is half way to its child: turned by 2 deg.
  EXPECT_NEAR(RadToDeg(estimates[5].world_from_cam.rotation().Log().norm()), 2.0, 1e-9);
  EXPECT_NEAR(RadToDeg(estimates[0].world_from_cam.rotation().Log().norm()), 0.0, 1e-9);
}

TEST(KeyframeGraphTest, SpreadCorrectionTurnsTheFramesBetweenByAGrowingPart) {
  std::vector<FrameEstimate> estimates;
  for (int64_t k = 0; k <= 4; ++k) estimates.push_back(Estimate(k, FrameStatus::kTracked, 0));
  SpreadCorrection(0, 4, Yaw(8.0), &estimates);
  EXPECT_NEAR(RadToDeg(estimates[0].world_from_cam.rotation().Log().norm()), 0.0, 1e-9);
  EXPECT_NEAR(RadToDeg(estimates[1].world_from_cam.rotation().Log().norm()), 2.0, 1e-9);
  EXPECT_NEAR(RadToDeg(estimates[3].world_from_cam.rotation().Log().norm()), 6.0, 1e-9);
  EXPECT_NEAR(RadToDeg(estimates[4].world_from_cam.rotation().Log().norm()), 0.0, 1e-9);
}

TEST(KeyframeGraphTest, LostRunsAreInterpolatedWithinASegmentOnly) {
  std::vector<FrameEstimate> estimates = {
      Estimate(0, FrameStatus::kTracked, 0), Estimate(1, FrameStatus::kLost, 0),
      Estimate(2, FrameStatus::kTracked, 0), Estimate(3, FrameStatus::kLost, 0),
      Estimate(4, FrameStatus::kTracked, 1, /*segment=*/1)};
  estimates[2].world_from_cam = SE3d(SO3d(), Eigen::Vector3d(2.0, 0.0, 0.0));
  InterpolateLostRuns(&estimates);
  EXPECT_EQ(estimates[1].status, FrameStatus::kInterpolated);
  EXPECT_TRUE(estimates[1].world_from_cam.translation().isApprox(Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_EQ(estimates[3].status, FrameStatus::kLost);  // The next one starts a new segment.
}

}  // namespace
}  // namespace ego
