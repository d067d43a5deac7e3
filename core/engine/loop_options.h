#pragma once

#include "core/base/status.h"
#include "core/loop/local_loop_closer.h"

namespace ego {

// Short local loop closures and rotation averaging over the keyframes of the
// last few seconds (LocalLoopCloser), and what a correction does to the
// keyframes.
struct LoopOptions {
  LoopClosureOptions closer;
  // Keyframes kept with their depth for loops back to them, at most (within
  // the closer's window). Default 32 [keyframes]; memory grows with it.
  int kept_keyframes = 32;
  // After a correction, re-estimate the new keyframe's translation by one
  // Gauss-Newton step of the direct alignment at the finest level with the
  // averaged rotation held (the paper's re-initialisation). Default on;
  // `--no-reinit` turns it off.
  bool reinitialize = true;
  // The keyframes after a corrected one move with it: each keeps the
  // displacement from its parent that tracking measured, turned by the
  // parent's correction (TurnKeyframePath). Off, positions stay where the
  // uncorrected rotations put them. Default on; `--no-turn-positions`.
  bool turn_positions = true;

  Status Validate() const;
};

}  // namespace ego
