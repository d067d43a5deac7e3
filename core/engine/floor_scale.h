#pragma once

#include <optional>
#include <vector>

#include "core/base/status.h"
#include "core/vo/confirmation_gate.h"

namespace ego {

// Scale from the floor (FloorScale): a head-mounted camera stays at one
// height above the floor it walks on, so the height of the floor fitted to
// each keyframe's depth measures the scale drift.
struct FloorScaleOptions {
  // The median of the first reference_keyframes floor heights is the
  // reference. Default 5 [keyframes]; at least 1.
  int reference_keyframes = 5;
  // Each later floor pulls the next keyframe's scale this part of the way
  // (in log) to the reference. Default 0.5, in (0, 1]; lower it for noisy
  // floors.
  double gain = 0.5;
  // A floor more than this off (log of the ratio of heights: a step, a table
  // taken for the floor) is ignored until confirmed; a floor within it is
  // corrected clamped to it. Default 0.3 [1].
  double max_log_ratio = 0.3;
  // Floors in a row beyond max_log_ratio that confirm a jump of the scale
  // (a restart of the depth in a turn). Default 3 [keyframes]; at least 1.
  int confirm_keyframes = 3;
  // Consecutive floors beyond max_log_ratio agree when each is within this
  // of the one before (as the factors applied since moved it); a confirmed
  // jump is then corrected whole, by the gain. Default 0.15 [1, log]; 0: no
  // agreement needed, the confirmed correction clamped to max_log_ratio.
  double agree_log = 0.15;

  Status Validate() const;
};

// The scale corrections of a sequence of keyframes from their floor heights.
// The median of the first reference_keyframes heights is the reference; each
// later height gives the factor for the next keyframe's scale, on a
// ConfirmationGate in log ratio: within max_log_ratio the correction is
// clamped to it; beyond it the floor is ignored unless it is the
// confirm_keyframes-th in a row that is, each agreeing with the one before
// (agree_log), and then corrected whole (clamped when agree_log is 0).
class FloorScale {
 public:
  explicit FloorScale(const FloorScaleOptions& options);

  // The factor for the next keyframe's scale from the active keyframe's
  // floor `height` [world units]: none while the reference forms and while a
  // floor beyond the gate waits for confirmation.
  std::optional<double> Update(double height);

  bool has_reference() const {
    return static_cast<int>(reference_heights_.size()) >= options_.reference_keyframes;
  }
  double reference_height() const { return reference_height_; }  // 0 while it forms.
  int off_run() const { return gate_.run(); }  // Floors in a row beyond max_log_ratio.

 private:
  FloorScaleOptions options_;
  std::vector<double> reference_heights_;
  double reference_height_ = 0.0;
  ConfirmationGate gate_;
  // The last floor's height times the factor applied then: where the next
  // floor of an unchanged scale is expected.
  double last_height_ = 1.0;
};

}  // namespace ego
