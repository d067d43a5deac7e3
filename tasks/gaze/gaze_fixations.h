#pragma once

// Gaze fixations from view vectors (Patra et al., WACV 2017, section 5.4;
// the method and its defaults are in docs/gaze.md).
//
// Each frame gives a view ray: the camera centre c_i and the optical axis
// v_i = R_world_from_cam * (0, 0, 1). The point that minimises the squared
// distances to the rays of a set of frames solves
//
//   A p = b,   A = sum_i (I - v_i v_i^T),   b = sum_i (I - v_i v_i^T) c_i.
//
// A depends on the directions only; its smallest eigenvalue over the ray
// count is the mean squared sine of the rays' angles to their principal
// direction, so sqrt of it (in degrees) measures how much the rays converge
// (the conditioning of p) with no reference to the trajectory's scale. The
// spread of the rays about p is the angle between v_i and p - c_i, also
// scale-free; p is in front when (p - c_i) . v_i > 0 for every ray.
//
// Over a moving window (5 s, stepped) the longest run of consecutive frames
// whose rays agree (all within max_ray_angle_deg of one point in front of
// them, or of one direction) is the window's candidate. It is a fixation of
// one of two kinds:
//   * converging: the rays converge (convergence >= min_convergence_deg) on
//     a point in front while the wearer may move;
//   * stare: the wearer stands (camera centres spread less than
//     max_standing_speed_ratio of the trajectory's walking speed) and the
//     direction hardly changes; the point is then ill-conditioned, so the
//     direction constancy is what is tested.
// Candidates that overlap in time and still agree together are merged into
// fixation intervals; intervals shorter than min_duration_s, or without any
// head rotation around them (a camera that never moves is not fixating), are
// dropped.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/camera/camera_model.h"
#include "core/geometry/se3.h"

namespace ego {

// One frame of the trajectory, as the gaze detector sees it.
struct GazeFrame {
  int64_t index = 0;  // Frame index in the video.
  double timestamp_s = 0.0;
  SE3d world_from_cam;
  bool valid = true;  // False for lost frames (their pose repeats an old one).
};

struct GazeOptions {
  double window_s = 5.0;       // Length of the moving window [s].
  double window_step_s = 0.2;  // Step between window starts [s].
  // A ray agrees with a point (or a direction) when its angle to it is at
  // most this [deg]. Above the engine's rotation noise, below the slowest
  // head sweep over a second.
  double max_ray_angle_deg = 1.2;
  // Converging kind: RMS angle of the rays about their principal direction
  // at least this [deg], and at least min_convergence_to_spread times the
  // RMS angle of the rays to the point: below either the meeting point is
  // ill-conditioned (parallel rays with noise converge by their noise).
  double min_convergence_deg = 0.3;
  double min_convergence_to_spread = 2.0;  // [ratio]
  // Stare kind: the spread of the camera centres over the run divided by its
  // duration, relative to the walking speed of the trajectory (its
  // walking_speed_percentile of 1 s displacements), at most this [ratio].
  double max_standing_speed_ratio = 0.25;
  double walking_speed_percentile = 0.8;  // In (0, 1].
  double min_duration_s = 1.2;            // Shorter fixations are dropped [s].
  // A fixation needs the view direction to turn by at least
  // min_context_rotation_deg within context_s before its start or after its
  // end: gaze fixation is when the natural head rotation ceases, and a camera
  // that never turns (on a tripod) never fixates.
  double context_s = 5.0;                 // [s]
  double min_context_rotation_deg = 6.0;  // [deg]

  Status Validate() const;
};

enum class FixationKind { kConverging, kStare };
const char* FixationKindName(FixationKind kind);  // "converging", "stare"

// The least-squares meeting point of a set of rays and how good it is.
struct RayFit {
  int rays = 0;
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_direction = Eigen::Vector3d::UnitZ();  // Unit, in the world.
  double convergence_deg = 0.0;    // sqrt(smallest eigenvalue of A / rays), in degrees.
  double point_rms_deg = 0.0;      // RMS angle between v_i and p - c_i.
  double point_max_deg = 0.0;      // Largest of those angles.
  double direction_max_deg = 0.0;  // Largest angle between v_i and mean_direction.
  bool in_front = false;           // (p - c_i) . v_i > 0 for every ray.
  double centre_spread = 0.0;      // Largest distance of a camera centre from their mean
                                   // [trajectory units].
};

// Fits the rays of frames[first .. last] (inclusive, all of them). Needs at
// least two rays.
RayFit FitRays(const std::vector<GazeFrame>& frames, int first, int last);

// What one window found.
struct GazeWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  int first = 0;  // Frames of the window, positions in the input vector.
  int last = -1;
  RayFit all;         // All rays of the window.
  int run_first = 0;  // The longest agreeing run (run_last < run_first: none).
  int run_last = -1;
  RayFit run;
  bool fixation = false;  // The run is a fixation candidate of `kind`.
  FixationKind kind = FixationKind::kConverging;
};

struct GazeFixation {
  int first = 0;  // Positions in the input vector, inclusive.
  int last = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  FixationKind kind = FixationKind::kConverging;
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();
  RayFit fit;
  std::vector<int64_t> frames;  // Frame indices of the valid frames inside.
  // Pixel of the point in each of `frames` (camera given to DetectFixations;
  // NaN where it does not project).
  std::vector<Eigen::Vector2d> pixels;
};

struct GazeSummary {
  int frames = 0;
  int valid_frames = 0;
  int windows = 0;
  int candidate_windows = 0;  // Windows whose run is a fixation candidate.
  int rejected_short = 0;     // Merged intervals shorter than min_duration_s.
  int rejected_no_context = 0;
  double walking_speed = 0.0;  // Trajectory units per second.
  std::string BriefReport() const;
};

struct GazeResult {
  std::vector<GazeFixation> fixations;
  std::vector<GazeWindow> windows;
  GazeSummary summary;
};

// Frames sorted by time. `camera` (optional) gives the pixel positions of the
// fixated points; without it `pixels` stays empty.
StatusOr<GazeResult> DetectFixations(const std::vector<GazeFrame>& frames,
                                     const GazeOptions& options,
                                     const CameraModel* camera = nullptr);

}  // namespace ego
