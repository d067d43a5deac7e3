#include "core/engine/frame_tracking.h"

#include <algorithm>
#include <cmath>

#include "core/base/math.h"

namespace ego {

std::vector<TrackingHypothesis> TrackingHypotheses(const MotionState& motion,
                                                   const std::optional<SE3d>& prior_motion,
                                                   double max_rotation_hypothesis_deg) {
  const SE3d predicted = motion.last_motion * motion.last_frame_from_keyframe;
  std::vector<TrackingHypothesis> guesses = {{predicted}};
  if (prior_motion) {
    const SE3d from_prior = *prior_motion * motion.last_frame_from_keyframe;
    guesses.push_back({from_prior, false, true});
  }
  guesses.push_back({motion.last_frame_from_keyframe});
  if (prior_motion) {
    guesses.push_back({*prior_motion * motion.last_frame_from_keyframe, true, true});
  }
  const double top = DegToRad(max_rotation_hypothesis_deg);
  if (top > 0.0) {
    for (double fraction : {0.5, 1.0}) {
      for (int axis : {1, 0}) {
        for (double sign : {1.0, -1.0}) {
          Eigen::Vector3d w = Eigen::Vector3d::Zero();
          w[axis] = sign * fraction * top;
          guesses.push_back({SE3d(SO3d::Exp(w), Eigen::Vector3d::Zero()) * predicted});
        }
      }
    }
  }
  return guesses;
}

CenterPrior MotionCenterPrior(const MotionState& motion, const MotionPriorOptions& options) {
  CenterPrior prior;
  if (options.weight <= 0.0 || motion.tracked_run < 2) return prior;
  const SE3d& last = motion.last_frame_from_keyframe;
  const Eigen::Matrix3d keyframe_from_last = last.rotation().matrix().transpose();
  const Eigen::Vector3d last_centre = -keyframe_from_last * last.translation();
  const Eigen::Vector3d velocity = -keyframe_from_last * motion.last_motion.translation();
  // Only while the camera moves sideways to its view (the head turned away
  // from the walking direction), where a yaw and the step explain each
  // other; walking forward, the prior would only hold a drift.
  const Eigen::Vector3d step_in_camera = -motion.last_motion.translation();
  const double forward = step_in_camera.z() / std::max(step_in_camera.norm(), 1e-12);
  if (forward > std::cos(DegToRad(options.min_angle_deg))) return prior;
  prior.centre = last_centre + velocity;
  prior.sigma = options.sigma_fraction * velocity.norm() + options.sigma_min;
  prior.weight = options.weight;
  return prior;
}

double StepAngleToPriorDeg(const SE3d& frame_from_keyframe, const MotionState& motion,
                           const SE3d& prior_motion) {
  const SE3d step = frame_from_keyframe * motion.last_frame_from_keyframe.inverse();
  return RadToDeg(AngularDistance(step.rotation(), prior_motion.rotation()));
}

}  // namespace ego
