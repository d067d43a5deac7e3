#include "core/types/labels.h"

#include <cmath>

namespace ego {

const char* ActivityName(Activity activity) {
  switch (activity) {
    case Activity::kTransit:
      return "transit";
    case Activity::kStationary:
      return "stationary";
    case Activity::kStairs:
      return "stairs";
  }
  return "transit";
}

bool ParseActivity(const std::string& name, Activity* activity) {
  for (Activity a : {Activity::kTransit, Activity::kStationary, Activity::kStairs}) {
    if (name == ActivityName(a)) {
      *activity = a;
      return true;
    }
  }
  return false;
}

Status ValidateLabels(const Labels& labels) {
  if (!(labels.fps > 0.0) || !std::isfinite(labels.fps)) {
    return InvalidArgumentError("fps must be positive");
  }
  for (size_t i = 1; i < labels.frames.size(); ++i) {
    if (labels.frames[i].index <= labels.frames[i - 1].index) {
      return InvalidArgumentError("frame indices must increase (frame " +
                                  std::to_string(labels.frames[i].index) + ")");
    }
  }
  for (size_t k = 0; k < labels.fixations.size(); ++k) {
    const FixationLabel& f = labels.fixations[k];
    if (f.end_frame < f.start_frame || f.end_s < f.start_s) {
      return InvalidArgumentError("fixation " + std::to_string(f.id) + " ends before it starts");
    }
    if (k > 0 && f.start_frame <= labels.fixations[k - 1].end_frame) {
      return InvalidArgumentError("fixations " + std::to_string(labels.fixations[k - 1].id) +
                                  " and " + std::to_string(f.id) + " overlap");
    }
    if (!f.target_in_world.allFinite()) {
      return InvalidArgumentError("fixation " + std::to_string(f.id) + " has a non-finite target");
    }
  }
  for (const FrameLabel& frame : labels.frames) {
    if (frame.fixation_id < 0) continue;
    bool found = false;
    for (const FixationLabel& f : labels.fixations) {
      if (f.id == frame.fixation_id) {
        found = frame.index >= f.start_frame && frame.index <= f.end_frame;
        break;
      }
    }
    if (!found) {
      return InvalidArgumentError("frame " + std::to_string(frame.index) + " names fixation " +
                                  std::to_string(frame.fixation_id) + " that does not cover it");
    }
  }
  return Status::Ok();
}

}  // namespace ego
