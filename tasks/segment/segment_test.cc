#include "tasks/segment/segment.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tasks/common/activity_testing.h"
#include "tasks/eval/task_metrics.h"
#include "tasks/stairs/stairs.h"

namespace ego {
namespace {

Labels LabelsOf(const testing::ActivityTrajectory& t) {
  Labels labels;
  labels.fps = 30.0;
  for (size_t i = 0; i < t.activities.size(); ++i) {
    labels.frames.push_back(
        {static_cast<int64_t>(i), t.trajectory.poses[i].timestamp_s, t.activities[i], -1});
  }
  return labels;
}

// A model trained on two built trajectories of different seeds and units.
ActivityModel TrainOnBuiltTrajectories(ActivityTask task) {
  std::vector<LabelledFeatures> videos;
  for (unsigned seed : {11u, 12u}) {
    const testing::ActivityTrajectory t =
        testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), seed, seed == 11 ? 1.0 : 0.2);
    LabelledFeatures video;
    StatusOr<FeatureMatrix> features = ComputeEgomotionFeatures(t.trajectory, {});
    EXPECT_TRUE(features.ok());
    video.features = *features;
    for (Activity a : t.activities) video.classes.push_back(ActivityClassOf(task, a));
    videos.push_back(std::move(video));
  }
  ActivityTrainOptions options;
  options.svm.c_grid = {4.0, 64.0};
  options.svm.gamma_grid = {0.25, 1.0};
  StatusOr<ActivityModel> model =
      TrainActivityModel(task, FeatureKind::kEgomotion, {}, videos, options);
  EXPECT_TRUE(model.ok()) << model.status().ToString();
  return std::move(model).value();
}

TEST(Segment, LabelsAWalkStopClimbTrajectory) {
  const ActivityModel model = TrainOnBuiltTrajectories(ActivityTask::kSegment);
  // Another seed, another unit, another world frame.
  testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), 5, 0.031);
  const SE3d turn(SO3d::Exp(Eigen::Vector3d(0.2, 0.9, -0.4)), Eigen::Vector3d(1.0, 2.0, 3.0));
  for (TrajectoryPose& pose : t.trajectory.poses) pose.world_from_cam = turn * pose.world_from_cam;
  StatusOr<FrameClassification> result = SegmentTrajectory(t.trajectory, model);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->format, FrameClassification::kSegmentFormat);
  EXPECT_NEAR(result->fps, 30.0, 1e-6);
  ASSERT_EQ(result->frames.size(), t.trajectory.poses.size());
  StatusOr<ClassificationEvalResult> score = EvaluateClassification(LabelsOf(t), *result);
  ASSERT_TRUE(score.ok()) << score.status().ToString();
  EXPECT_EQ(score->task, "segment");
  EXPECT_GT(score->accuracy, 0.95);
  EXPECT_GT(score->classes["stationary"].f1, 0.9);
  // Eight episodes, of which stairs and walking merge: 6 segments.
  EXPECT_EQ(result->segments.size(), 6u);
  EXPECT_EQ(result->segments.front().label, "transit");
  EXPECT_EQ(result->segments.back().label, "stationary");
  for (const FrameClassification::Frame& frame : result->frames) {
    EXPECT_GE(frame.probability, 0.0);
    EXPECT_LE(frame.probability, 1.0);
  }
}

TEST(Segment, RefusesAStairsModelWithAClearMessage) {
  const ActivityModel stairs = TrainOnBuiltTrajectories(ActivityTask::kStairs);
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory({{Activity::kTransit, 3.0}}, 6);
  StatusOr<FrameClassification> result = SegmentTrajectory(t.trajectory, stairs);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("'stairs'"), std::string::npos)
      << result.status().message();
  // And through the file: the reader names the file and both tasks.
  const std::string path =
      (std::filesystem::temp_directory_path() / "egotask_segment_test_stairs.json").string();
  ASSERT_TRUE(WriteActivityModel(path, stairs).ok());
  StatusOr<ActivityModel> loaded = ReadActivityModel(path, ActivityTask::kSegment);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().message(),
            path + ": this is a 'stairs' model; the segment task needs a 'segment' model");
  EXPECT_TRUE(ReadActivityModel(path, ActivityTask::kStairs).ok());
  std::filesystem::remove(path);
}

TEST(Segment, ModelFileRoundTripsAndChecksItsFeatureVersion) {
  const ActivityModel model = TrainOnBuiltTrajectories(ActivityTask::kSegment);
  const std::string path =
      (std::filesystem::temp_directory_path() / "egotask_segment_test_model.json").string();
  ASSERT_TRUE(WriteActivityModel(path, model).ok());
  StatusOr<ActivityModel> loaded = ReadActivityModel(path, ActivityTask::kSegment);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(ActivityModelToJson(*loaded), ActivityModelToJson(model));
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), 8);
  StatusOr<FrameClassification> a = SegmentTrajectory(t.trajectory, model);
  StatusOr<FrameClassification> b = SegmentTrajectory(t.trajectory, *loaded);
  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t i = 0; i < a->frames.size(); ++i) {
    EXPECT_EQ(a->frames[i].label, b->frames[i].label);
    EXPECT_DOUBLE_EQ(a->frames[i].probability, b->frames[i].probability);
  }
  nlohmann::json json = ActivityModelToJson(model);
  json["feature_version"] = kEgomotionFeatureVersion + 1;
  StatusOr<ActivityModel> future = ActivityModelFromJson(json, "m.json", ActivityTask::kSegment);
  ASSERT_FALSE(future.ok());
  EXPECT_NE(future.status().message().find("version 3, this egotask computes version 2"),
            std::string::npos)
      << future.status().message();
  // A model file of the features before the levelled gravity and the edge
  // windows (version 1) is refused with the same one line.
  json["feature_version"] = 1;
  StatusOr<ActivityModel> old = ActivityModelFromJson(json, "m.json", ActivityTask::kSegment);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.status().message().find("m.json: egomotion features of version 1, this egotask "
                                        "computes version 2; train the model again"),
            std::string::npos)
      << old.status().message();
  json = ActivityModelToJson(model);
  json["format"] = "egotask.segment/1";
  EXPECT_FALSE(ActivityModelFromJson(json, "m.json", std::nullopt).ok());
  json = ActivityModelToJson(model);
  json["feature_names"].erase(0);
  EXPECT_FALSE(ActivityModelFromJson(json, "m.json", std::nullopt).ok());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ego
