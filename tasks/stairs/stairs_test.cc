#include "tasks/stairs/stairs.h"

#include <gtest/gtest.h>

#include <random>

#include "tasks/common/activity_testing.h"
#include "tasks/eval/task_metrics.h"
#include "tasks/segment/segment.h"

namespace ego {
namespace {

// With `shipped`, the options of the shipped stairs model (egotask train
// stairs): the edge windows and the motion gate; `refine` adds the boundary
// refinement (not shipped).
ActivityModel Train(ActivityTask task, bool shipped = false, bool refine = false) {
  ActivityFeatureOptions features;
  features.edge_windows = shipped;
  std::vector<LabelledFeatures> videos;
  for (unsigned seed : {21u, 22u}) {
    const testing::ActivityTrajectory t =
        testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), seed, seed == 21 ? 1.0 : 3.0);
    LabelledFeatures video;
    video.features = ComputeEgomotionFeatures(t.trajectory, features).value();
    for (Activity a : t.activities) {
      video.classes.push_back(ActivityClassOf(task, a));
      video.moving.push_back(ActivityClassOf(ActivityTask::kSegment, a));
    }
    videos.push_back(std::move(video));
  }
  ActivityTrainOptions options;
  options.svm.c_grid = {4.0, 64.0};
  options.svm.gamma_grid = {0.25, 1.0};
  if (refine) options.refinement.search_frames = 15;
  options.motion_gate = shipped;
  return TrainActivityModel(task, FeatureKind::kEgomotion, features, videos, options).value();
}

// The [first, last] frames of each run of `label`.
std::vector<std::pair<int, int>> Runs(const std::vector<std::string>& labels,
                                      const std::string& label) {
  std::vector<std::pair<int, int>> runs;
  for (int i = 0; i < static_cast<int>(labels.size()); ++i) {
    if (labels[i] != label) continue;
    if (runs.empty() || runs.back().second != i - 1) runs.push_back({i, i});
    runs.back().second = i;
  }
  return runs;
}

TEST(Stairs, FindsTheClimbsOfAWalkStopClimbTrajectory) {
  const ActivityModel model = Train(ActivityTask::kStairs);
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), 9, 0.5);
  StatusOr<FrameClassification> result = StairsFromTrajectory(t.trajectory, model);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->format, FrameClassification::kStairsFormat);
  Labels labels;
  labels.fps = 30.0;
  for (size_t i = 0; i < t.activities.size(); ++i) {
    labels.frames.push_back(
        {static_cast<int64_t>(i), t.trajectory.poses[i].timestamp_s, t.activities[i], -1});
  }
  StatusOr<ClassificationEvalResult> score = EvaluateClassification(labels, *result);
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->task, "stairs");
  EXPECT_GT(score->accuracy, 0.95);
  EXPECT_GT(score->classes["stairs"].f1, 0.9);
  // Two flights of stairs, nothing else climbs.
  int flights = 0;
  for (const FrameClassification::Segment& s : result->segments) flights += s.label == "stairs";
  EXPECT_EQ(flights, 2);
}

TEST(Stairs, FindsTheFlightEdgesWithinAFewFrames) {
  // Walk, stand, climb, ...: each flight starts after standing or walking
  // and ends in walking or standing. The window and context features are
  // centred and blur each edge; the edge windows (one ends at the frame,
  // one starts there) and the levelled gravity keep it within a few frames.
  for (bool refine : {false, true}) {
    const ActivityModel model = Train(ActivityTask::kStairs, /*shipped=*/true, refine);
    ASSERT_TRUE(model.motion_svm.has_value());
    for (unsigned seed : {9u, 10u}) {
      const testing::ActivityTrajectory t =
          testing::MakeActivityTrajectory(testing::WalkStopClimbPlan(), seed, 0.5);
      StatusOr<FrameClassification> result = StairsFromTrajectory(t.trajectory, model);
      ASSERT_TRUE(result.ok()) << result.status().ToString();
      std::vector<std::string> truth, predicted;
      for (Activity a : t.activities) truth.push_back(a == Activity::kStairs ? "stairs" : "static");
      for (const FrameClassification::Frame& f : result->frames) predicted.push_back(f.label);
      const auto true_flights = Runs(truth, "stairs");
      const auto found_flights = Runs(predicted, "stairs");
      ASSERT_EQ(true_flights.size(), 2u);
      ASSERT_EQ(found_flights.size(), 2u) << "seed " << seed;
      for (size_t k = 0; k < 2; ++k) {
        EXPECT_NEAR(found_flights[k].first, true_flights[k].first, 2)
            << "seed " << seed << " refine " << refine;
        EXPECT_NEAR(found_flights[k].second, true_flights[k].second, 2)
            << "seed " << seed << " refine " << refine;
      }
    }
  }
}

TEST(Stairs, TheMotionGateDropsStairsWhereTheCameraIsStill) {
  // Hand-made classifiers on two features: the stairs SVM says "stairs"
  // where feature 0 is positive, the motion SVM "moving" where feature 1 is.
  // A video that climbs (feature 0 > 0) throughout but stands still in its
  // second half (a still camera whose drift looks like a climb, as the
  // EuRoC vehicle's did) is stairs only in the first half.
  std::vector<std::vector<double>> x;
  std::vector<int> climbs, moves;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.2);
  for (int i = 0; i < 200; ++i) {
    const double a = i % 2 == 0 ? 1.0 : -1.0, b = (i / 2) % 2 == 0 ? 1.0 : -1.0;
    x.push_back({a + noise(rng), b + noise(rng)});
    climbs.push_back(a > 0);
    moves.push_back(b > 0);
  }
  SvmTrainOptions svm;
  svm.c_grid = {4.0};
  svm.gamma_grid = {1.0};
  svm.folds = 2;
  ActivityModel model;
  model.task = ActivityTask::kStairs;
  model.feature_names = {"climb", "motion"};
  model.svm = SvmClassifier::Train(x, climbs, {}, svm).value();
  FeatureMatrix features;
  features.names = model.feature_names;
  for (int i = 0; i < 300; ++i) {
    features.rows.push_back({1.0, i < 150 ? 1.0 : -1.0});
    features.timestamps_s.push_back(i / 30.0);
  }
  StatusOr<ActivityPrediction> ungated = PredictActivity(model, features);
  ASSERT_TRUE(ungated.ok());
  for (int i = 0; i < 300; ++i) ASSERT_EQ(ungated->labels[i], 1) << i;
  // The gate works a segment of stairs at a time (those mostly still become
  // static): each half on its own.
  model.motion_svm = SvmClassifier::Train(x, moves, {}, svm).value();
  FeatureMatrix still = features, moving = features;
  still.rows.erase(still.rows.begin(), still.rows.begin() + 150);
  still.timestamps_s.erase(still.timestamps_s.begin(), still.timestamps_s.begin() + 150);
  moving.rows.resize(150);
  moving.timestamps_s.resize(150);
  StatusOr<ActivityPrediction> gated_still = PredictActivity(model, still);
  StatusOr<ActivityPrediction> gated_moving = PredictActivity(model, moving);
  ASSERT_TRUE(gated_still.ok() && gated_moving.ok());
  for (int label : gated_still->labels) EXPECT_EQ(label, 0);
  for (double p : gated_still->probability_class1) EXPECT_LT(p, 0.5);
  for (int label : gated_moving->labels) EXPECT_EQ(label, 1);
}

TEST(Stairs, RefusesASegmentModel) {
  const ActivityModel segment = Train(ActivityTask::kSegment);
  const testing::ActivityTrajectory t =
      testing::MakeActivityTrajectory({{Activity::kStairs, 3.0}}, 3);
  StatusOr<FrameClassification> result = StairsFromTrajectory(t.trajectory, segment);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("'segment'"), std::string::npos);
  const ActivityModel stairs = Train(ActivityTask::kStairs);
  EXPECT_FALSE(SegmentTrajectory(t.trajectory, stairs).ok());
  // A model of flow features cannot take a trajectory.
  ActivityModel flow;
  flow.feature_kind = FeatureKind::kFlow;
  EXPECT_FALSE(ComputeModelFeatures(flow, t.trajectory).ok());
}

}  // namespace
}  // namespace ego
