#include <gtest/gtest.h>

#include "core/types/labels.h"
#include "core/types/task_results.h"
#include "core/types/trajectory.h"

namespace ego {
namespace {

TrajectoryPose PoseAt(double t, double x, PoseStatus status, int keyframe) {
  TrajectoryPose pose;
  pose.timestamp_s = t;
  pose.world_from_cam = SE3d(SO3d(), Eigen::Vector3d(x, 0.0, 0.0));
  pose.status = status;
  pose.keyframe_id = keyframe;
  return pose;
}

TEST(TrajectoryTypesTest, SummaryCountsStatusesKeyframesAndSkipsLostPosesInThePath) {
  Trajectory trajectory;
  trajectory.poses = {
      PoseAt(1.0, 0.0, PoseStatus::kTracked, 0), PoseAt(1.5, 1.0, PoseStatus::kInterpolated, 0),
      PoseAt(2.0, 50.0, PoseStatus::kLost, -1), PoseAt(3.0, 3.0, PoseStatus::kTracked, 4)};
  const TrajectorySummary summary = SummarizeTrajectory(trajectory);
  EXPECT_EQ(summary.frames, 4);
  EXPECT_EQ(summary.tracked, 2);
  EXPECT_EQ(summary.interpolated, 1);
  EXPECT_EQ(summary.lost, 1);
  EXPECT_EQ(summary.keyframes, 2);
  EXPECT_DOUBLE_EQ(summary.duration_s, 2.0);
  EXPECT_DOUBLE_EQ(summary.path_length, 3.0);  // 0 -> 1 -> 3; the lost pose is skipped
  ASSERT_EQ(summary.per_frame.size(), 4u);
  EXPECT_EQ(summary.per_frame[2].status, PoseStatus::kLost);
}

TEST(TrajectoryTypesTest, MergeFrameRecordsNeedsMatchingTimestamps) {
  Trajectory trajectory;
  trajectory.poses = {PoseAt(1.0, 0.0, PoseStatus::kTracked, -1),
                      PoseAt(2.0, 1.0, PoseStatus::kTracked, -1)};
  TrajectorySummary summary;
  summary.per_frame = {{1.0, PoseStatus::kTracked, 3, 0.9}, {2.0, PoseStatus::kLost, -1, {}}};
  Trajectory merged = trajectory;
  ASSERT_TRUE(MergeFrameRecords(summary, &merged).ok());
  EXPECT_EQ(merged.poses[0].keyframe_id, 3);
  EXPECT_EQ(merged.poses[1].status, PoseStatus::kLost);

  summary.per_frame[1].timestamp_s = 2.001;
  Trajectory untouched = trajectory;
  EXPECT_EQ(MergeFrameRecords(summary, &untouched).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(untouched.poses[0].keyframe_id, -1);
}

TEST(TrajectoryTypesTest, PoseStatusNamesRoundTrip) {
  for (PoseStatus status : {PoseStatus::kTracked, PoseStatus::kInterpolated, PoseStatus::kLost}) {
    EXPECT_EQ(ParsePoseStatus(PoseStatusName(status)), status);
  }
  EXPECT_FALSE(ParsePoseStatus("walking").has_value());
}

TEST(LabelTypesTest, ActivityNamesRoundTripAndUnknownNamesFail) {
  for (Activity activity : {Activity::kTransit, Activity::kStationary, Activity::kStairs}) {
    Activity parsed = Activity::kTransit;
    ASSERT_TRUE(ParseActivity(ActivityName(activity), &parsed));
    EXPECT_EQ(parsed, activity);
  }
  Activity parsed = Activity::kStairs;
  EXPECT_FALSE(ParseActivity("running", &parsed));
}

TEST(LabelTypesTest, ValidateLabelsRejectsAFixationNamingNoFrame) {
  Labels labels;
  labels.fps = 30.0;
  for (int64_t i = 0; i < 4; ++i) labels.frames.push_back({i, i / 30.0, Activity::kTransit, -1});
  EXPECT_TRUE(ValidateLabels(labels).ok());
  labels.frames[2].fixation_id = 7;  // no fixation 7
  EXPECT_FALSE(ValidateLabels(labels).ok());
}

}  // namespace
}  // namespace ego
