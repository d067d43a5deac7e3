#pragma once

#include "core/base/status.h"
#include "core/vo/manhattan.h"

namespace ego {

// Rotation from the straight edges of a Manhattan world (core/vo/manhattan.h):
// each new keyframe's edges give the three directions the scene is built
// along, as seen from the camera; against the frame of the first reference
// keyframes they measure the keyframe's world rotation, heading included,
// with no drift, and the keyframe (and the frames since the last one, by a
// growing part) turns towards it beyond the deadband. Keyframes without edges
// of two directions are left alone.
struct EdgeRotationOptions {
  // Default on; off for scenes that are not built (forests, open fields).
  bool enabled = true;
  ManhattanOptions lines;                 // Line detection and the frame's fit.
  ManhattanCorrectionOptions correction;  // The reference and the gate.

  Status Validate() const;
};

}  // namespace ego
