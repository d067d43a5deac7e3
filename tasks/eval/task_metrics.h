#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "core/types/labels.h"
#include "core/types/task_results.h"

namespace ego {

struct ClassScore {
  int support = 0;  // True frames of the class.
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
};

struct ClassificationEvalResult {
  std::string task;       // "segment" or "stairs".
  int frames = 0;         // Ground-truth frames.
  int predicted = 0;      // Of them, with a prediction.
  double accuracy = 0.0;  // Correct / ground-truth frames (a missing prediction is wrong).
  double macro_f1 = 0.0;
  std::map<std::string, ClassScore> classes;
  // confusion[truth][predicted] in frames.
  std::map<std::string, std::map<std::string, int>> confusion;
};

// The true class of a frame for a task: segment maps stairs to "transit"
// (the wearer moves), stairs maps transit and stationary to "static".
std::string TrueClassFor(const std::string& task, Activity activity);

// Scores per-frame labels (matched by frame index) against the ground truth.
StatusOr<ClassificationEvalResult> EvaluateClassification(const Labels& truth,
                                                          const FrameClassification& prediction);

struct GazeEvalResult {
  int true_fixations = 0;
  int detections = 0;
  int true_positives = 0;  // Detections matched to a true fixation.
  int false_positives = 0;
  int false_negatives = 0;  // True fixations no detection matched.
  double recall = 0.0;
  double precision = 0.0;
  double mean_iou = 0.0;  // Of the matched pairs.
};

// Temporal IoU of [a0, a1] and [b0, b1] in seconds.
double TemporalIou(double a0, double a1, double b0, double b1);

// A detection counts when its temporal IoU with a true fixation is at least
// `min_iou`; each true fixation matches one detection at most (greedy by IoU).
GazeEvalResult EvaluateFixations(const Labels& truth, const FixationResult& detections,
                                 double min_iou = 0.3);

struct ShakinessStats {
  double rotation_mean_deg = 0.0;  // Angle of the true relative rotation between
  double rotation_p95_deg = 0.0;   // consecutive selected frames.
  double axis_mean_deg = 0.0;      // Change of the optical axis between them.
  double axis_p95_deg = 0.0;
};

struct FastForwardEvalResult {
  int source_frames = 0;
  int selected_frames = 0;
  double requested_speedup = 0.0;
  double achieved_speedup = 0.0;   // Span of the selection / (selected - 1).
  double speedup_deviation = 0.0;  // |achieved - requested| / requested.
  double step_stddev = 0.0;        // Of the frame steps.
  int max_step = 0;
  ShakinessStats selected;
  ShakinessStats uniform;  // Every round(achieved)-th frame, for comparison.
};

// `world_from_cam` holds the true pose of every source frame, by index.
StatusOr<FastForwardEvalResult> EvaluateFastForward(const std::vector<SE3d>& world_from_cam,
                                                    const FastForwardResult& result);

}  // namespace ego
