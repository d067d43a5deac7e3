#pragma once

// The flow baseline of gaze fixation (Poleg, Arora, Peleg, "Temporal
// segmentation of egocentric videos", CVPR 2014): on the cumulative
// displacement curves (tasks/common/displacement_curves.h), a frame is
// gazing when, in most blocks, the raw curve and its smoothed version differ
// by less than a threshold in x and in y (the head holds still: no step
// oscillation and no sweep is left after smoothing). The per-frame decision
// is cleaned by a morphological erosion over 10 frames, and runs of gazing
// frames are the fixations.

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "tasks/common/displacement_curves.h"

namespace ego {

struct FlowGazeOptions {
  double smoothing_s = 1.0;  // Width of the centred moving average of the curves [s].
  // Largest |raw - smoothed| displacement of a gazing block, as a fraction of
  // the image width (0.01 = 3.2 px at 320 px) [ratio].
  double max_difference_fraction = 0.01;
  double min_block_fraction = 0.5;  // "Most blocks": more than this fraction of them.
  int erosion_frames = 10;          // A frame stays gazing when all of these around it are.
  double min_duration_s = 1.2;      // Shorter runs are dropped [s].

  Status Validate() const;
};

struct FlowFixation {
  int first = 0;  // Frame positions in the curves, inclusive.
  int last = 0;
  double start_s = 0.0;
  double end_s = 0.0;
};

struct FlowGazeResult {
  std::vector<bool> gazing;  // Per frame, after the erosion.
  std::vector<FlowFixation> fixations;
};

// `image_width` is the width [px] of the frames the curves were measured on.
StatusOr<FlowGazeResult> DetectFlowFixations(const DisplacementCurves& curves, int image_width,
                                             const FlowGazeOptions& options);

}  // namespace ego
