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
#include "core/engine/floor_corrector.h"
#include "core/engine/frame_estimate.h"
#include "core/engine/frame_tracking.h"
#include "core/engine/keyframe_decision.h"
#include "core/engine/keyframe_rotation_check.h"
#include "core/engine/loop_options.h"
#include "core/engine/manhattan_edges.h"
#include "core/engine/relocalizer.h"
#include "core/engine/two_view_initializer.h"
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
// the tracked frame (DepthMapper). Every `keyframes.interval` frames, or
// earlier when the camera has moved far relative to the scene depth or the
// keyframe's points leave the view, the current frame becomes a keyframe that
// inherits the propagated depth. Each keyframe's depth is normalised to a
// mean inverse depth of 1; the change of scale goes into the keyframe's
// Sim(3) pose in the world, so the trajectory keeps one scale.
//
// Start: a depth-free two-view initialisation (KLT-tracked corners, an
// essential matrix, triangulated points spread over the reference's
// gradients) once the image has moved enough; when the camera only rotates
// for `init.max_frames`, the paper's random depth map instead.
//
// Failure: a frame that no hypothesis tracks is marked lost and the next
// frames are tried against the recent keyframes; after `tracking.max_lost_frames` the
// engine restarts from the last good pose, a new segment, and counts a break.
// Lost frames between two tracked ones of the same segment are interpolated.

// The engine's options, one struct per part (core/engine/). The defaults
// are the ones the benchmarks were run with; Validate() says which field is
// wrong.
struct EgomotionOptions {
  // The working camera (default 640 wide, at most 100 deg across).
  UndistortOptions undistort;
  // Levels of each frame's pyramid. Default 5; at least the tracker's
  // coarsest level + 1.
  int pyramid_levels = 5;
  TwoViewOptions init;                          // The start of each segment.
  TrackingOptions tracking;                     // Each frame against the active keyframe.
  RelocalizerOptions relocalise;                // Lost frames against recent keyframes.
  KeyframeOptions keyframes;                    // When a frame becomes a keyframe.
  DepthMapperOptions mapper;                    // The keyframe's semi-dense depth.
  KeyframeRotationCheckOptions rotation_check;  // Each new keyframe's rotation, depth-free.
  FloorOptions floor;                           // Scale and tilt from the floor.
  EdgeRotationOptions manhattan;                // Rotation from the straight edges.
  LoopOptions loop;                             // Local loops and rotation averaging.
  // Seeds the random depth start and the RANSAC of the floor and edge fits.
  // Default 1.
  uint64_t seed = 1;
  // Refine the depth map (and fit a new keyframe's edges) in a worker thread
  // while the next frame is tracked. Either way frame k is tracked against
  // the depth as refined by frames up to k-2, so the results are the same
  // with and without the thread. Default on; off for one core.
  bool threaded_mapping = true;

  Status Validate() const;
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
