#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/camera/camera_model.h"
#include "core/camera/undistorter.h"
#include "core/geometry/se3.h"
#include "core/loop/local_loop_closer.h"
#include "core/vo/depth_mapper.h"
#include "core/vo/ground_plane.h"
#include "core/vo/manhattan.h"
#include "core/vo/rotation_aligner.h"
#include "core/vo/tracker.h"

namespace ego {

// The engine: direct semi-dense monocular odometry (Patra et al. 2017, section
// 3; LSD-SLAM, Engel et al. 2014) over the frames of one video.
//
// Per frame: undistort to the pinhole working camera, build a pyramid, track
// against the current keyframe (DirectTracker, constant-velocity prediction,
// then a few rotation hypotheses), refine the keyframe's inverse depth with
// the tracked frame (DepthMapper). Every `keyframe_interval` frames, or
// earlier when the camera has moved far relative to the scene depth or the
// keyframe's points leave the view, the current frame becomes a keyframe that
// inherits the propagated depth. Each keyframe's depth is normalised to a
// mean inverse depth of 1; the change of scale goes into the keyframe's
// Sim(3) pose in the world, so the trajectory keeps one scale.
//
// Start: a depth-free two-view initialisation (KLT-tracked corners, an
// essential matrix, triangulated points spread over the reference's
// gradients) once the image has moved enough; when the camera only rotates
// for `max_init_frames`, the paper's random depth map instead.
//
// Failure: a frame that no hypothesis tracks is marked lost and the next
// frames are tried against the recent keyframes; after `max_lost_frames` the
// engine restarts from the last good pose, a new segment, and counts a break.
// Lost frames between two tracked ones of the same segment are interpolated.

enum class FrameStatus { kTracked, kInterpolated, kLost, kInitializing };
const char* FrameStatusName(FrameStatus status);

struct EgomotionOptions {
  UndistortOptions undistort;  // Working camera (default 640 wide, <= 100 deg across).
  int pyramid_levels = 5;
  TrackerOptions tracker;
  DepthMapperOptions mapper;
  // Predict each frame's rotation by aligning it to the previous frame
  // (depth-free, RotationAligner) instead of assuming constant velocity:
  // quick head turns start and stop within a frame or two.
  bool use_rotation_prior = true;
  RotationAlignerOptions rotation_prior;
  double rotation_prior_check_deg = 2.0;  // Track from the prior too above this disagreement.
  // A result still this far from the prior after that, when tracking from
  // the prior failed, is not taken: the frame is lost (and interpolated).
  // In the fastest blurred turns (5 deg a frame) the tracker can settle
  // 10-15 deg off for a frame and throw the trajectory sideways; 0: off [deg].
  double rotation_prior_reject_deg = 8.0;
  // Motion prior (CenterPrior): each frame's camera centre is expected where
  // the walk so far leads, the velocity constant in the keyframe's frame (not
  // the camera's: a head turn does not change where the body walks), with
  // sigma = fraction * |velocity| + minimum. Used only after two tracked
  // frames in a row, and only while the last step is at least
  // motion_prior_min_angle_deg from the optical axis (the head turned away
  // from the walking direction, where a yaw and the sideways step explain
  // each other). Off by default (weight 0; `--motion-prior 4` turns it on):
  // it helps some videos and hurts others (docs/egomotion.md, "Motion prior").
  double motion_prior_weight = 0.0;          // [grey levels^2] per sigma^2.
  double motion_prior_min_angle_deg = 45.0;  // [deg]
  double motion_prior_sigma_fraction = 0.5;  // [1]
  double motion_prior_sigma_min = 0.01;      // [keyframe units]

  // Rotation check of each new keyframe (CheckRotation): the depth-free 2D
  // rotation from its parent replaces the tracked one when they disagree and
  // the 2D estimate is well determined. On corridor_walk seed 1 such 2D
  // rotations are within 0.3 deg of the truth where the tracked ones are 2-5
  // deg off. The keyframe's world rotation is corrected, its depth map (in
  // its own frame) kept.
  bool check_keyframe_rotations = true;
  RotationCheckOptions rotation_check;
  // Checked against the keyframe this many back (the parent: 1) [keyframes].
  // 4 catches drift that stays under the threshold per keyframe but makes
  // the corrections jumps of up to 20 deg; 1 was better on our benchmark.
  int rotation_check_span = 1;
  // No replacement when the rotation priors (RotationAligner, frame to
  // frame) composed over the keyframe's frames are within this of the
  // tracked rotation and farther from the 2D one: on sharp_turns seed 1 an
  // essential matrix with 193 inliers and a sigma of 0.05 deg was 2.3 deg
  // off where the tracked rotation and the priors were within 0.2 deg of the
  // truth; in the drift that the check is for (corridor_walk seed 1) the
  // priors are 1.5-3 deg from the tracked rotation. 0 turns the veto off [deg].
  double rotation_check_prior_veto_deg = 0.5;
  // Nor when the new keyframe's straight edges (its Manhattan frame, with
  // `manhattan` on) put its tracked world rotation within this of theirs and
  // the 2D one farther: over a minute of mixed_day seed 2 an essential
  // matrix with 85 inliers was 8.3 deg off where the tracked rotation was
  // within 0.02 deg of the truth and explained 0.87 of them, and the edges
  // took the error out only a keyframe later, less their 1 deg deadband.
  // 0 turns the veto off [deg].
  double rotation_check_edges_veto_deg = 1.0;
  // And none when the 2D rotations parent -> new, grandparent -> parent and
  // grandparent -> new (all well determined) do not compose to within this
  // (a wrong essential matrix is rarely wrong the same way twice); 0 turns
  // it off [deg]. Unless the tracked rotation grandparent -> new is further
  // from the 2D one than the triangle's closure (a bent world: the tracked
  // chain is what does not close; blurred sharp_turns seed 2 after its fast
  // turn, 2D closures of 1.7 and 3.7 deg, the tracked 4.2 and 7.3) and the
  // closure is within rotation_check_triangle_max_deg: beyond that the 2D
  // rotations are no check at all (the same video, 21.8 deg).
  double rotation_check_triangle_deg = 1.0;
  double rotation_check_triangle_max_deg = 5.0;  // [deg]
  // The 2D rotation grandparent -> new of the triangle needs this many
  // inliers (over two keyframes the overlap is smaller).
  int rotation_check_triangle_min_inliers = 50;

  // Scale from the floor: a head-mounted camera stays at one height above
  // the floor it walks on, so the height of the floor fitted to each
  // keyframe's depth (FitGroundPlane, gravity from the mean of the keyframes'
  // down axes) measures the scale drift. Its median over the first
  // ground_reference_keyframes floors is the reference; then each floor
  // pulls the next keyframe's scale towards it by ground_scale_gain (in
  // log). A floor more than ground_max_log_ratio off (a step, a table
  // mistaken for the floor) is ignored unless ground_confirm_keyframes in a
  // row are: then the scale has jumped (a restart of the depth in a turn),
  // and it is pulled back by at most ground_max_log_ratio a keyframe.
  bool ground_scale = true;
  GroundPlaneOptions ground;
  double ground_scale_gain = 0.5;      // [1]
  int ground_reference_keyframes = 5;  // [keyframes]
  double ground_max_log_ratio = 0.3;   // [1]
  int ground_confirm_keyframes = 3;    // [keyframes]
  // Confirmed only when each is within this of the one before, as the
  // factors applied since moved it; then the whole log ratio is corrected
  // by ground_scale_gain (a fast turn in corridor_walk seed 1 shrank the
  // scale tenfold, and clamped it took 25 keyframes to come back). 0: the
  // clamped correction, without the agreement [1, log].
  double ground_scale_agree_log = 0.15;
  // Tilt from the floor: the same floor's normal fixes the camera's pitch
  // and roll against gravity. The mean of the first
  // ground_reference_keyframes floor normals (in the world) is the
  // reference; each later floor turns the next keyframe (and the frames
  // since the floor's keyframe, by a growing part) ground_tilt_gain of the
  // way from its normal to the reference for the part of their angle beyond
  // ground_tilt_deadband_deg (FloorTiltCorrection), unless the two are more
  // than ground_tilt_max_deg apart. On the 1,800-frame blurred walks the
  // floor normal is within 0.5 deg of the true down (median; corridor_walk
  // seed 2), the tracked tilt drifts by 2-10 deg in fast head turns. The
  // deadband keeps the floor's noise out of the rotation: without it the
  // GoPro clip's rotation error went 0.13 -> 0.49 deg and the synthetic
  // walks' 1 s rotation drift doubled.
  bool ground_tilt = true;
  double ground_tilt_gain = 0.3;          // [1]
  double ground_tilt_deadband_deg = 1.5;  // [deg]
  double ground_tilt_max_deg = 5.0;       // [deg]
  // A floor beyond ground_tilt_max_deg is taken when ground_confirm_keyframes
  // in a row are, each within ground_tilt_agree_deg of the one before: then
  // the tracked tilt, not the floor, is off (a fast head turn with blur threw
  // it 20 deg in sharp_turns seed 2), and angles up to
  // ground_tilt_confirmed_max_deg are corrected by the same gain
  // (FloorTiltTracker). 0 leaves them alone.
  double ground_tilt_agree_deg = 2.0;           // [deg]
  double ground_tilt_confirmed_max_deg = 30.0;  // [deg]
  // Any floor beyond the deadband is taken only from the
  // ground_tilt_confirm_small-th in a row that is, agreeing the same way: a
  // single wrong fit among good ones does not tilt the world (mixed_day seed
  // 5: one floor 3.2 deg off, its correction doubled the rotation error).
  int ground_tilt_confirm_small = 2;  // [keyframes]
  // Rotation from the straight edges of a Manhattan world (core/vo/
  // manhattan.h): each new keyframe's edges give the three directions the
  // scene is built along, as seen from the camera; against the frame of the
  // first manhattan.reference_keyframes keyframes they measure the
  // keyframe's world rotation, heading included, with no drift, and the
  // keyframe (and the frames since the last one, by a growing part) turns
  // manhattan.gain of the way to it beyond manhattan.deadband_deg. Keyframes
  // without edges of two directions are left alone.
  bool manhattan = true;
  ManhattanOptions manhattan_lines;
  ManhattanCorrectionOptions manhattan_correction;
  // Keyframes.
  int keyframe_interval = 10;       // Frames between keyframes, at most [frames].
  double keyframe_distance = 0.12;  // Or when |t| * mean inverse depth exceeds this [1].
  double keyframe_min_usage = 0.6;  // Or when fewer of the keyframe's points stay in view [1].
  // A new keyframe whose propagated depth covers less than this fraction of
  // its gradient pixels gets the rest at its mean inverse depth with a large
  // variance (DepthMapper::FillUnknown); 0 turns it off [1].
  double fill_below_coverage = 0.15;
  // Two-view start.
  int init_corners = 600;              // Corners tracked for the two-view start.
  double init_min_parallax_px = 18.0;  // Median corner motion before trying [px].
  int max_init_frames = 45;            // Then fall back to a random depth map [frames].
  // Failure handling.
  int max_lost_frames = 10;                   // Restart (a break) after this many lost frames.
  double max_rotation_hypothesis_deg = 12.0;  // Largest extra rotation tried on failure.
  // Relocalisation of a lost frame against the recent keyframes whose view
  // direction is within relocalise_max_angle_deg of the predicted one.
  int recent_keyframes = 6;                // Kept for it [keyframes]; 0 turns it off.
  double relocalise_max_angle_deg = 40.0;  // [deg]
  int relocalise_max_tries = 2;            // Keyframes tried per lost frame, nearest first.
  // A frame after lost ones is taken as tracked only with a residual below
  // this times the running mean of the tracked frames' residuals [1].
  double reacquire_residual_factor = 2.0;
  // Short local loop closures and rotation averaging over the keyframes of
  // the last few seconds (LocalLoopCloser); after a correction, the new
  // keyframe's translation is re-estimated by one Gauss-Newton step of the
  // direct alignment at the finest level with the averaged rotation held
  // (`reinitialize`, the paper's re-initialisation).
  LoopClosureOptions loop;
  int loop_keyframes = 32;   // Keyframes kept with their depth for loops, at most.
  bool reinitialize = true;  // Off: --no-reinit.
  // The keyframes after a corrected one move with it: each keeps the
  // displacement from its parent that tracking measured, turned by the
  // parent's correction (TurnKeyframePath). Off, positions stay where the
  // uncorrected rotations put them. Off: --no-turn-positions.
  bool turn_positions = true;
  uint64_t seed = 1;  // For the random depth start.
  // Refine the depth map in a worker thread while the next frame is tracked.
  // Either way frame k is tracked against the depth as refined by frames up
  // to k-2, so the results are the same with and without the thread.
  bool threaded_mapping = true;

  bool Check(std::string* why) const;
  // The ground_tilt_* and ground_reference/confirm_keyframes fields as one.
  FloorTiltOptions FloorTilt() const;
};

// The estimate for one frame, as known when Process returns.
struct FrameEstimate {
  int64_t index = 0;
  double timestamp_s = 0.0;
  SE3d world_from_cam;
  FrameStatus status = FrameStatus::kInitializing;
  int keyframe_id = -1;
  int segment = 0;             // Increases at each restart.
  double residual_rms = 0.0;   // Of the tracker [grey levels].
  double good_fraction = 0.0;  // Of the tracker [0, 1].
  // The pose in its keyframe: Finish() composes it with the keyframe's final
  // pose, which loop closures may have corrected since Process returned.
  SE3d keyframe_from_cam;
};

struct EgomotionSummary {
  int64_t frames = 0;
  int64_t tracked = 0;
  int64_t interpolated = 0;
  int64_t lost = 0;
  int keyframes = 0;
  int breaks = 0;                        // Restarts after tracking was lost.
  int relocalisations = 0;               // Lost frames found again against a recent keyframe.
  int loops = 0;                         // Loop edges accepted (LoopClosureStats::loops).
  int loop_edges = 0;                    // Edges over all rotation averaging runs.
  int rotation_corrections = 0;          // Rotation averaging results applied.
  int reinitializations = 0;             // Translations re-estimated after a correction.
  int rotation_checks_applied = 0;       // Keyframe rotations replaced by the 2D rotation.
  int rotation_checks_vetoed = 0;        // Replacements vetoed (matches, priors, triangle).
  int ground_scale_updates = 0;          // Keyframe scales pulled towards the floor height.
  int ground_tilt_updates = 0;           // Keyframe rotations tilted towards the floor's.
  int manhattan_frames = 0;              // Keyframes whose edges gave a Manhattan frame.
  int manhattan_updates = 0;             // Keyframe rotations turned towards it.
  double max_correction_deg = 0.0;       // Largest rotation change of a keyframe [deg].
  std::string initialization;            // "two-view" or "random" (of the first segment).
  std::map<std::string, double> time_s;  // Wall time per stage.
  std::string BriefReport() const;
};

class EgomotionEstimator {
 public:
  // `source_camera` is the model of the frames Process receives.
  static StatusOr<std::unique_ptr<EgomotionEstimator>> Create(const CameraModel& source_camera,
                                                              const EgomotionOptions& options);
  ~EgomotionEstimator();
  EgomotionEstimator(const EgomotionEstimator&) = delete;
  EgomotionEstimator& operator=(const EgomotionEstimator&) = delete;

  // Processes the next frame (CV_8UC1 of the source camera's size, frames in
  // time order). Frames buffered for the two-view start come back with status
  // kInitializing; their final poses are in Finish().
  FrameEstimate Process(const cv::Mat& gray, double timestamp_s, int64_t index);

  // Resolves buffered and lost frames and returns one estimate per frame processed.
  std::vector<FrameEstimate> Finish();

  EgomotionSummary summary() const;
  const PinholeCamera& working_camera() const;

 private:
  class Impl;
  explicit EgomotionEstimator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ego
