#include "core/engine/frame_tracking.h"

#include <algorithm>
#include <cmath>

#include "core/base/logging.h"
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

bool PlausibleAfterLoss(const TrackingResult& result, int lost_run, double typical_residual,
                        double factor) {
  if (lost_run == 0 || typical_residual <= 0.0) return true;
  return result.residual_rms <= factor * typical_residual;
}

namespace {

// The first guess that tracks plausibly; `*used` is its index, or the
// number of guesses when none did.
TrackingResult TrackGuesses(const GuessContext& c, const std::vector<TrackingHypothesis>& guesses,
                            const CenterPrior& centre_prior, double reacquire_factor,
                            size_t* used) {
  TrackingResult result;
  for (size_t hypothesis = 0; hypothesis < guesses.size(); ++hypothesis) {
    const TrackingHypothesis& guess = guesses[hypothesis];
    *used = hypothesis;
    result = c.tracker->Track(*c.keyframe, *c.frame, guess.frame_from_keyframe, c.brightness,
                              guess.skip_sparse_levels, centre_prior);
    if (result.ok &&
        !PlausibleAfterLoss(result, c.lost_run, c.typical_residual, reacquire_factor)) {
      result.ok = false;
      result.message =
          "residual " + std::to_string(result.residual_rms) + " too high to take up tracking again";
    }
    if (result.ok) return result;
    EGO_LOG(kDebug) << "frame " << c.index << ": guess " << hypothesis
                    << (guess.from_prior ? " (prior)" : "") << ": " << result.BriefReport();
    // While lost, only the predictions: that keeps the cost bounded.
    if (c.lost_run > 0 && !guesses[std::min(hypothesis + 1, guesses.size() - 1)].from_prior) {
      break;
    }
  }
  *used = guesses.size();
  return result;
}

// The arbitration of a tracked `result` with the rotation prior; false when
// the kept result is still beyond prior_reject_deg.
bool ArbitrateWithPrior(const GuessContext& c, const std::vector<TrackingHypothesis>& guesses,
                        const CenterPrior& centre_prior, const SE3d& prior_motion,
                        const TrackingOptions& options, TrackingResult* result) {
  const double disagreement_deg =
      StepAngleToPriorDeg(result->frame_from_keyframe, *c.motion, prior_motion);
  if (!(disagreement_deg > options.prior_check_deg)) return true;
  for (const TrackingHypothesis& guess : guesses) {
    if (!guess.from_prior) continue;
    const TrackingResult second =
        c.tracker->Track(*c.keyframe, *c.frame, guess.frame_from_keyframe, c.brightness,
                         guess.skip_sparse_levels, centre_prior);
    EGO_LOG(kDebug) << "frame " << c.index << ": tracked rotation " << disagreement_deg
                    << " deg off the prior; residual " << result->residual_rms << " vs "
                    << second.residual_rms << " from the prior"
                    << (guess.skip_sparse_levels ? " (finer levels)" : "");
    if (second.ok) {
      if (StepAngleToPriorDeg(second.frame_from_keyframe, *c.motion, prior_motion) <
          disagreement_deg) {
        *result = second;
      }
      break;
    }
  }
  const double kept_deg = StepAngleToPriorDeg(result->frame_from_keyframe, *c.motion, prior_motion);
  if (options.prior_reject_deg > 0.0 && kept_deg > options.prior_reject_deg) {
    EGO_LOG(kDebug) << "frame " << c.index << ": tracked " << kept_deg
                    << " deg off the prior, not taken";
    result->ok = false;
    return false;
  }
  return true;
}

}  // namespace

TrackingResult TrackFromGuesses(const GuessContext& context,
                                const std::optional<SE3d>& prior_motion,
                                const TrackingOptions& options, bool* tracked) {
  const std::vector<TrackingHypothesis> guesses =
      TrackingHypotheses(*context.motion, prior_motion, options.max_rotation_hypothesis_deg);
  const CenterPrior centre_prior = MotionCenterPrior(*context.motion, options.motion_prior);
  size_t used = 0;
  TrackingResult result =
      TrackGuesses(context, guesses, centre_prior, options.reacquire_residual_factor, &used);
  *tracked = used < guesses.size();
  if (*tracked && !guesses[used].from_prior && prior_motion) {
    *tracked = ArbitrateWithPrior(context, guesses, centre_prior, *prior_motion, options, &result);
  }
  return result;
}

}  // namespace ego
