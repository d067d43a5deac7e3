#pragma once

// Static vs stair climbing (paper, section 5.2; the activity task of Poleg
// et al., WACV 2016): an SVM on the windowed inter-frame translations
// (chiefly the paper's X and Y: sideways and vertical; the climb angle of
// the window) of the egomotion, smoothed over time. Model: tasks/common.

#include "core/base/status.h"
#include "core/types/task_results.h"
#include "core/types/trajectory.h"
#include "tasks/common/activity_model.h"

namespace ego {

// Labels every pose of `trajectory` "static" or "stairs" with a stairs
// model trained on egomotion features (`egotask train stairs`).
StatusOr<FrameClassification> StairsFromTrajectory(const Trajectory& trajectory,
                                                   const ActivityModel& model,
                                                   ActivityPrediction* prediction = nullptr);

// The same from the displacement curves of the video (the flow baseline),
// with a stairs model trained on flow features.
StatusOr<FrameClassification> StairsFromFlow(const DisplacementCurves& curves, int width,
                                             int height, const ActivityModel& model,
                                             ActivityPrediction* prediction = nullptr);

}  // namespace ego
