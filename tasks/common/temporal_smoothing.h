#pragma once

// Temporal smoothing of per-frame two-class probabilities: the most likely
// label sequence of a two-state hidden Markov model (Viterbi), whose
// emissions are the classifier's posteriors and whose state changes with
// `switch_probability` a frame. Activities last seconds, so one noisy window
// does not cut a segment in two.

#include <string>
#include <vector>

#include "core/base/status.h"

namespace ego {

struct TwoStateSmoothingOptions {
  // Probability of a change of state from one frame to the next; the
  // default 0.002 expects a change every ~17 s at 30 fps. Raise it for
  // activities that change more often (or a lower frame rate), lower it to
  // suppress short segments.
  double switch_probability = 0.002;
  // Posteriors are clamped to [floor, 1 - floor] before taking logs.
  double probability_floor = 1e-3;
  Status Validate() const;
};

// The label (0 or 1) of each frame, from P(class 1) of each frame.
std::vector<int> SmoothTwoStateViterbi(const std::vector<double>& probability_class1,
                                       const TwoStateSmoothingOptions& options);

// Boundary refinement for a class that shows as a change of slope of a
// curve (stairs: the cumulative height climbs on a flight and is flat, up
// to the tilt of the gravity estimate, off it). A classifier on centred
// windows blurs such a change over a window; the curve bends at the frame
// itself. Each change of label is moved to the frame, within
// `search_frames`, that best splits the curve into two straight pieces
// joined there (least squares over +-`fit_frames` around the change, never
// past the neighbouring changes), provided the class-1 piece is clearly
// (1.25 times) the steeper.
struct BoundaryRefinementOptions {
  // Frames either side searched; 0 (the default): no refinement. Set it
  // (e.g. to the feature window) when the labels should change where the
  // curve bends rather than where the classifier switched.
  int search_frames = 0;
  int fit_frames = 30;  // Frames either side fitted; fewer follow short flights more closely.
  Status Validate() const;
};

// `abscissa` (one a frame, non-decreasing) is what the curve is a function
// of; empty: the frame index. Stairs use the distance walked: the height of
// a flight is linear in it whatever the pace, where in time a person
// slowing down before the steps bends the curve early.
std::vector<int> RefineBoundariesAtBends(const std::vector<int>& labels,
                                         const std::vector<double>& curve,
                                         const BoundaryRefinementOptions& options,
                                         const std::vector<double>& abscissa = {});

}  // namespace ego
