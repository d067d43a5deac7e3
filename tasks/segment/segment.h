#pragma once

// Temporal segmentation into stationary and transit (paper, section 5.1;
// the task of Poleg et al., CVPR 2014): an SVM on the windowed inter-frame
// translations (chiefly the paper's X and Z: sideways and forward) of the
// egomotion, smoothed over time. Features and model: tasks/common.

#include "core/base/status.h"
#include "core/types/task_results.h"
#include "core/types/trajectory.h"
#include "tasks/common/activity_model.h"

namespace ego {

// Labels every pose of `trajectory` "stationary" or "transit" with a segment
// model trained on egomotion features (`egotask train segment`).
StatusOr<FrameClassification> SegmentTrajectory(const Trajectory& trajectory,
                                                const ActivityModel& model,
                                                ActivityPrediction* prediction = nullptr);

// The same from the displacement curves of the video (the flow baseline),
// with a segment model trained on flow features.
StatusOr<FrameClassification> SegmentFlow(const DisplacementCurves& curves, int width, int height,
                                          const ActivityModel& model,
                                          ActivityPrediction* prediction = nullptr);

}  // namespace ego
