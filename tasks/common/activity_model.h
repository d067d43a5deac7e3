#pragma once

// An activity model: what `egotask train` writes and `egotask segment` /
// `egotask stairs` read. It names its task and the features (kind and
// version) it was trained on, holds the feature options, the SVM (scaling
// and libsvm model) and the smoothing. File format: docs/formats.md,
// "Activity model".

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/types/task_results.h"
#include "tasks/common/activity_features.h"
#include "tasks/common/svm_classifier.h"
#include "tasks/common/temporal_smoothing.h"

namespace ego {

struct ActivityModel {
  static constexpr const char* kFormat = "egotask.activity_model/1";

  ActivityTask task = ActivityTask::kSegment;
  FeatureKind feature_kind = FeatureKind::kEgomotion;
  int feature_version = kEgomotionFeatureVersion;
  ActivityFeatureOptions feature_options;
  std::vector<std::string> feature_names;
  TwoStateSmoothingOptions smoothing;
  // After the smoothing: each change of label moved to where the height
  // curve bends (stairs; needs egomotion features).
  BoundaryRefinementOptions refinement;
  SvmClassifier svm;
  // Stairs: a stationary / moving classifier on the same features; a
  // segment of stairs whose frames are on average more likely stationary
  // than moving becomes static, so that a still camera whose drift happens
  // to be vertical is never climbing.
  std::optional<SvmClassifier> motion_svm;
  nlohmann::json training = nlohmann::json::object();  // Provenance and CV figures.
};

// The feature version this build computes for `kind`.
int CurrentFeatureVersion(FeatureKind kind);

// The features of one labelled video: `classes[i]` is 0, 1, or -1 for a
// frame without a label (skipped).
struct LabelledFeatures {
  FeatureMatrix features;
  std::vector<int> classes;
  // For the motion gate: 1 moving (transit or stairs), 0 stationary, -1 no
  // label; one a frame, or empty.
  std::vector<int> moving;
};

struct ActivityTrainOptions {
  SvmTrainOptions svm;
  int sample_stride = 3;  // Train on every n-th frame (windows overlap anyway).
  TwoStateSmoothingOptions smoothing;
  BoundaryRefinementOptions refinement;
  // Stairs: also train the motion gate (ActivityModel::motion_svm) from
  // LabelledFeatures::moving.
  bool motion_gate = false;
  Status Validate() const;
};

// Trains the SVM on the frames of all videos, cross-validating by video.
StatusOr<ActivityModel> TrainActivityModel(ActivityTask task, FeatureKind kind,
                                           const ActivityFeatureOptions& feature_options,
                                           const std::vector<LabelledFeatures>& videos,
                                           const ActivityTrainOptions& options,
                                           SvmTrainSummary* summary = nullptr);

nlohmann::json ActivityModelToJson(const ActivityModel& model);
// `source` names the file in error messages. With `expected_task`, a model
// of the other task is refused.
StatusOr<ActivityModel> ActivityModelFromJson(const nlohmann::json& json, const std::string& source,
                                              std::optional<ActivityTask> expected_task);

Status WriteActivityModel(const std::string& path, const ActivityModel& model);
StatusOr<ActivityModel> ReadActivityModel(const std::string& path,
                                          std::optional<ActivityTask> expected_task);

struct ActivityPrediction {
  std::vector<double> probability_class1;  // Of the SVM, a frame (at most P(moving) where gated).
  std::vector<int> raw;                    // Per-frame argmax.
  std::vector<int> labels;                 // After smoothing and boundary refinement.
};

// Features must have the model's names (the same kind, version and options).
StatusOr<ActivityPrediction> PredictActivity(const ActivityModel& model,
                                             const FeatureMatrix& features);

// The task result of docs/formats.md: one record a frame (index = row) with
// the label's probability, and the runs of one label as segments.
FrameClassification ToFrameClassification(ActivityTask task, const FeatureMatrix& features,
                                          const ActivityPrediction& prediction);

}  // namespace ego

namespace ego {

// Classifies the frames of `features` for `task` with `model`: refuses a
// model of the other task or of other features, then predicts, smooths and
// writes the task result. `prediction` receives the per-frame details.
StatusOr<FrameClassification> ClassifyActivity(ActivityTask task, const ActivityModel& model,
                                               const FeatureMatrix& features,
                                               ActivityPrediction* prediction = nullptr);

// The features `model` was trained on, computed from a trajectory (egomotion
// models) or from displacement curves (flow models); a model of the other
// kind is refused.
StatusOr<FeatureMatrix> ComputeModelFeatures(const ActivityModel& model,
                                             const Trajectory& trajectory);
StatusOr<FeatureMatrix> ComputeModelFeatures(const ActivityModel& model,
                                             const DisplacementCurves& curves, int width,
                                             int height);

}  // namespace ego
