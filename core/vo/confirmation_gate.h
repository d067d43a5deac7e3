// The gate of an absolute correction (the floor's tilt, the edges' rotation):
// a measurement within max_angle of the estimate is taken; one beyond it only
// when it is the confirm-th in a row that is, each agreeing with the one
// before (a wrong measurement does not repeat, a drifted estimate does), and
// then up to confirmed_max_angle.
#pragma once

#include <algorithm>

namespace ego {

class ConfirmationGate {
 public:
  ConfirmationGate(double max_angle, int confirm, double confirmed_max_angle)
      : max_angle_(max_angle), confirm_(confirm), confirmed_max_angle_(confirmed_max_angle) {}

  // The largest angle to correct now, for a measurement `angle` off the
  // estimate; `agrees` whether it agrees with the last one beyond the gate
  // (ignored when the last one was within it). Any unit, the same for all.
  double Update(double angle, bool agrees) {
    if (angle <= max_angle_) {
      run_ = 0;
      return max_angle_;
    }
    run_ = run_ > 0 && agrees ? run_ + 1 : 1;
    return run_ >= confirm_ ? std::max(max_angle_, confirmed_max_angle_) : max_angle_;
  }

  int run() const { return run_; }  // Measurements in a row beyond max_angle.
  // Whether the last measurement is to be corrected: within max_angle, or
  // the confirm-th (or later) in a row beyond it.
  bool taken() const { return run_ == 0 || run_ >= confirm_; }

 private:
  double max_angle_;
  int confirm_;
  double confirmed_max_angle_;
  int run_ = 0;
};

}  // namespace ego
