#pragma once

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "core/geometry/sim3.h"

namespace ego {

// A pose with its time, as read from a trajectory file.
struct TimedPose {
  double timestamp_s = 0.0;
  SE3d world_from_cam;
};

struct TrajectoryEvalOptions {
  // Poses of the two trajectories are associated when their timestamps differ
  // by at most this [s] (TUM's associate.py uses 0.02).
  double max_time_difference_s = 0.02;
  // Align with a similarity (monocular: scale is arbitrary) or a rigid motion.
  bool align_scale = true;
  // Windows of the relative pose error [s].
  std::vector<double> rpe_windows_s = {1.0, 5.0};
  // A run of more than this many ground-truth frames without an estimate is a break.
  int max_missing_frames = 3;
  // A step of the aligned estimate that differs from the true step by more
  // than this many median true steps (and at least `min_reset_jump_m`) is a
  // reset, as is a frame-to-frame rotation error above `reset_rotation_deg`.
  double reset_jump_factor = 10.0;
  double min_reset_jump_m = 0.05;
  double reset_rotation_deg = 15.0;
  // The estimate's rotation error slower than this [s] (a local line fitted
  // with Gaussian weights of this sigma in time) is taken out for
  // RelativePoseError::fast_rotation_deg_per_s.
  double slow_error_s = 1.0;

  Status Validate() const;
};

struct RelativePoseError {
  double window_s = 0.0;
  int pairs = 0;
  double translation_rmse_m = 0.0;   // In ground-truth units, after scale alignment.
  double translation_percent = 0.0;  // RMSE over the mean true distance travelled [%].
  double rotation_rmse_deg = 0.0;
  double rotation_deg_per_s = 0.0;  // Mean rotation error over the window / window.
  // The same with the estimate's rotation error slower than slow_error_s
  // taken out: the drift that would remain if every slower error were
  // corrected, a bound on what loop closure or any global correction can
  // do over this window.
  double fast_rotation_deg_per_s = 0.0;
};

struct TrajectoryEvalResult {
  int ground_truth_frames = 0;
  int estimated_frames = 0;
  int matched_frames = 0;
  double completeness = 0.0;   // matched / ground-truth frames.
  double path_length_m = 0.0;  // Ground-truth path over the matched frames.
  Sim3d gt_from_est;           // The alignment used.
  double ate_rmse_m = 0.0;
  double ate_percent = 0.0;  // ATE RMSE over the path length [%].
  double ate_max_m = 0.0;
  double rotation_rmse_deg = 0.0;  // Absolute, after aligning the orientations on their own.
  double rotation_max_deg = 0.0;
  std::vector<RelativePoseError> rpe;
  double slow_error_s = 0.0;  // TrajectoryEvalOptions::slow_error_s, for the report.
  int gaps = 0;               // Runs of missing frames longer than allowed.
  int resets = 0;             // Jumps of the estimate.
  int breaks = 0;             // gaps + resets.
  // Per matched frame, for plots.
  std::vector<double> timestamps_s;
  std::vector<Eigen::Vector3d> gt_positions;
  std::vector<Eigen::Vector3d> aligned_positions;
  std::vector<double> position_errors_m;
  std::vector<double> rotation_errors_deg;

  std::string BriefReport() const;
};

// Compares an estimated trajectory with the ground truth: association by
// time, Umeyama alignment, ATE, RPE, rotation errors, completeness, breaks.
// Both inputs must be sorted by time. Fails when fewer than three poses match
// or the matched positions are degenerate.
StatusOr<TrajectoryEvalResult> EvaluateTrajectory(const std::vector<TimedPose>& ground_truth,
                                                  const std::vector<TimedPose>& estimate,
                                                  const TrajectoryEvalOptions& options);

}  // namespace ego
