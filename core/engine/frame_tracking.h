#pragma once

#include <optional>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"
#include "core/vo/rotation_aligner.h"
#include "core/vo/tracker.h"

namespace ego {

// The motion prior on each frame's camera centre (CenterPrior): the centre is
// expected where the walk so far leads, the velocity constant in the
// keyframe's frame (a head turn does not change where the body walks), with
// sigma = sigma_fraction * |velocity| + sigma_min. Used only after two
// tracked frames in a row and while the last step is at least min_angle_deg
// from the optical axis (the head turned away from the walking direction,
// where a yaw and a sideways step explain each other).
struct MotionPriorOptions {
  // Default 0: off. It helps some videos and hurts others; try 4
  // (`--motion-prior 4`) for walks with long sideways glances
  // [grey levels^2 per sigma^2].
  double weight = 0.0;
  double min_angle_deg = 45.0;  // In [0, 180] [deg].
  double sigma_fraction = 0.5;  // [1]
  double sigma_min = 0.01;      // Positive [keyframe units].
};

// Tracking of each frame against the active keyframe: the guesses tried, the
// depth-free rotation prior that arbitrates between them, and when a frame
// counts as lost.
struct TrackingOptions {
  TrackerOptions tracker;
  // Predict each frame's rotation by aligning it to the previous frame
  // (depth-free, RotationAligner) instead of assuming constant velocity.
  // Default on: quick head turns start and stop within a frame or two.
  bool use_rotation_prior = true;
  RotationAlignerOptions rotation_prior;
  // A tracked step this far from the prior's rotation is tracked from the
  // prior too, and the result nearer the prior is kept. Default 2 [deg].
  double prior_check_deg = 2.0;
  // A result still this far from the prior after that is not taken: the
  // frame is lost (and later interpolated). Default 8 deg: catches the
  // tracker settling far off in fast blurred turns; 0 turns it off [deg].
  double prior_reject_deg = 8.0;
  MotionPriorOptions motion_prior;
  // The largest extra rotation (about the camera's y and x axes) tried when
  // the predictions fail. Default 12 [deg]; 0 tries none.
  double max_rotation_hypothesis_deg = 12.0;
  // Lost frames in a row after which the engine restarts, a new segment and
  // a break. Default 10 [frames]; at least 1.
  int max_lost_frames = 10;
  // A frame after lost ones is taken as tracked only with a residual below
  // this times the running mean of the tracked frames' residuals. Default 2
  // [1]; raise it for videos of strongly varying exposure.
  double reacquire_residual_factor = 2.0;

  Status Validate() const;
};

// The motion of the last frames, in the active keyframe's frame and unit.
struct MotionState {
  SE3d last_frame_from_keyframe;
  SE3d last_motion;     // cam_k from cam_k-1.
  int tracked_run = 0;  // Frames tracked in a row (last_motion measured from 2 of them).
};

// A pose to start tracking from.
struct TrackingHypothesis {
  SE3d frame_from_keyframe;
  bool skip_sparse_levels = false;  // See DirectTracker::Track.
  bool from_prior = false;          // Made from the rotation prior.
};

// The guesses tried in turn: constant velocity; the measured rotation prior
// (`prior_motion`, current from previous, when there is one); no motion; the
// prior again from the finer levels only (the head has turned away from the
// keyframe faster than its depth follows); then extra rotations of half and
// all of max_rotation_hypothesis_deg about the camera's y (yaw) and x
// (pitch) axes, for the quick head turns that break the prediction.
std::vector<TrackingHypothesis> TrackingHypotheses(const MotionState& motion,
                                                   const std::optional<SE3d>& prior_motion,
                                                   double max_rotation_hypothesis_deg);

// Where the walk so far puts this frame's camera centre: one more step of the
// last velocity, in the keyframe's frame (MotionPriorOptions). No prior
// (weight 0) when off, before two tracked frames in a row, or while the
// camera moves along its view.
CenterPrior MotionCenterPrior(const MotionState& motion, const MotionPriorOptions& options);

// The angle [deg] between the step from the last frame to a tracked
// `frame_from_keyframe` and the rotation prior's.
double StepAngleToPriorDeg(const SE3d& frame_from_keyframe, const MotionState& motion,
                           const SE3d& prior_motion);

// After lost frames (`lost_run` > 0) the prediction may be far off and the
// tracker can settle on a wrong pose that still passes its own tests: taking
// up tracking again needs a residual of at most `factor` times the usual one
// (`typical_residual`, 0 while unknown).
bool PlausibleAfterLoss(const TrackingResult& result, int lost_run, double typical_residual,
                        double factor);

// What tracking one frame against the active keyframe reads.
struct GuessContext {
  DirectTracker* tracker = nullptr;
  const Keyframe* keyframe = nullptr;
  const ImagePyramid* frame = nullptr;
  const MotionState* motion = nullptr;
  AffineBrightness brightness;
  int lost_run = 0;               // Lost frames just before this one.
  double typical_residual = 0.0;  // Running mean of the tracked frames' residuals.
  int64_t index = 0;              // For the log.
};

// Tracks the frame from the TrackingHypotheses in turn (while lost, only the
// predictions). A result that turned otherwise than the rotation prior by
// more than prior_check_deg is suspect: the prior's guesses are tracked too
// and the result nearer the prior kept (residuals do not decide: a wrong
// pose with fewer points in view can have the lower one); one still beyond
// prior_reject_deg is not taken. `*tracked` says whether one was.
TrackingResult TrackFromGuesses(const GuessContext& context,
                                const std::optional<SE3d>& prior_motion,
                                const TrackingOptions& options, bool* tracked);

}  // namespace ego
