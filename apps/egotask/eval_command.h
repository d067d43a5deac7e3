#pragma once

// egotask eval as a library: the options of its subcommands and the
// pipelines that read a result and its ground truth and score them.
// RunEval (commands.h) parses, runs the subcommand's evaluation and prints
// or writes the metrics.

#include <string>

#include "core/base/status.h"
#include "tasks/eval/task_metrics.h"
#include "tasks/eval/trajectory_metrics.h"

namespace ego::cli {

struct EvalCommandOptions {
  std::string gt_path;      // --gt: ground-truth trajectory (traj, fastforward).
  std::string est_path;     // --est: estimated trajectory (traj).
  std::string labels_path;  // --labels: labels.json (segment, gaze).
  std::string result_path;  // --result: the result file to score (segment, gaze, fastforward).
  std::string output;       // -o: also write the JSON metrics here.
  std::string plot;         // --plot PNG (traj).
  bool json = false;        // Print JSON instead of text.
  double min_iou = 0.3;     // Temporal IoU for a detection to count (gaze).
  TrajectoryEvalOptions trajectory;
};

// eval traj: --est against --gt (lost frames of either left out).
StatusOr<TrajectoryEvalResult> EvaluateTrajectoryFiles(const EvalCommandOptions& options);

// eval segment: --result (segment or stairs JSON) against --labels.
StatusOr<ClassificationEvalResult> EvaluateClassificationFiles(const EvalCommandOptions& options);

// eval gaze: the fixations of --result against those of --labels.
StatusOr<GazeEvalResult> EvaluateGazeFiles(const EvalCommandOptions& options);

// eval fastforward: the frames of --result on the poses of --gt.
StatusOr<FastForwardEvalResult> EvaluateFastForwardFiles(const EvalCommandOptions& options);

}  // namespace ego::cli
