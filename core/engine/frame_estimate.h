#pragma once

#include <cstdint>

#include "core/geometry/se3.h"

namespace ego {

enum class FrameStatus { kTracked, kInterpolated, kLost, kInitializing };
const char* FrameStatusName(FrameStatus status);

// The estimate for one frame, as known when Process returns.
struct FrameEstimate {
  int64_t index = 0;
  double timestamp_s = 0.0;
  SE3d world_from_cam;
  FrameStatus status = FrameStatus::kInitializing;
  int keyframe_id = -1;
  int segment = 0;             // Increases at each restart.
  double residual_rms = 0.0;   // Of the tracker [grey levels].
  double good_fraction = 0.0;  // Of the tracker [0, 1].
  // The pose in its keyframe: Finish() composes it with the keyframe's final
  // pose, which loop closures may have corrected since Process returned.
  SE3d keyframe_from_cam;
};

}  // namespace ego
