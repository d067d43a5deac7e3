#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "core/base/math.h"
#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/so3.h"
#include "core/vo/confirmation_gate.h"
#include "core/vo/depth_map.h"

namespace ego {

// The floor under a head-mounted camera, fitted to a keyframe's semi-dense
// depth: its distance from the camera is the camera's height in the map's
// units. A person's eye height above the floor they walk on hardly changes,
// so that height measures the scale drift of monocular odometry (the
// estimator keeps it at its first value, GroundScaleOptions).
//
// The points: valid, measured (not prior) hypotheses with a relative depth
// error sqrt(V) / d below max_relative_sigma, back-projected to
// X = z K^-1 (u, v, 1)^T, whose ray points at least min_ray_below_deg below
// the horizon (the plane through the camera normal to `down`, the gravity
// direction in the camera frame). The plane n^T X = h (unit n within
// max_normal_angle_deg of `down`, h > 0) is found by RANSAC over three-point
// samples with inliers |n^T X - h| <= inlier_relative * h, and refined by
// least squares (the smallest eigenvector of the inliers' scatter). Beside
// the floor, walls and objects below the horizon give planes too; the
// normal condition rejects walls, and of planes with a down-pointing normal
// the floor is the farthest below the camera, so a candidate plane with
// points more than inlier_relative * h below it (a table, a step) loses
// against one farther down that has enough inliers: the score is the inlier
// count minus below_penalty times the points below.
struct GroundPlaneOptions {
  double min_ray_below_deg = 12.0;     // [deg]
  double max_relative_sigma = 0.15;    // [1]
  double max_normal_angle_deg = 20.0;  // [deg]
  double inlier_relative = 0.04;       // [1]
  double below_penalty = 2.0;          // [1]
  int ransac_iterations = 150;
  int min_inliers = 300;             // Fewer: no floor.
  double min_inlier_fraction = 0.3;  // Of the candidate points [1].
  int max_points = 4000;             // Candidates subsampled to at most this.

  Status Validate() const;
};

struct GroundPlane {
  Eigen::Vector3d normal_in_cam = Eigen::Vector3d::UnitY();  // Unit, towards the floor.
  double height = 0.0;  // Distance of the camera centre from the plane [map units].
  int inliers = 0;
  int candidates = 0;
};

// The floor of `depth` (in the camera of `camera`, level 0), or nothing when
// too few points support one. `down_in_cam` need not be unit. Deterministic
// in `seed`.
std::optional<GroundPlane> FitGroundPlane(const DepthMap& depth, const PinholeCamera& camera,
                                          const Eigen::Vector3d& down_in_cam,
                                          const GroundPlaneOptions& options, uint64_t seed);

// The tilt correction of a camera from its floor: the world rotation that
// turns `measured_down` (the floor normal in the world, through the
// camera's estimated rotation) `gain` of the way towards `reference_down`
// (the floor normal of the first keyframes), about their common
// perpendicular, for the part of their angle beyond `deadband_rad` (the
// floor normal's own noise): angle -> gain * (angle - deadband). The floor
// fixes the camera's pitch and roll against gravity, not its heading: the
// correction has no component about the reference. Identity when the two
// are within the deadband or more than `max_angle_rad` apart (a ramp, a
// step, a wall taken for the floor). Neither need be unit.
SO3d FloorTiltCorrection(const Eigen::Vector3d& measured_down,
                         const Eigen::Vector3d& reference_down, double gain, double deadband_rad,
                         double max_angle_rad);

struct FloorTiltOptions {
  int reference_floors = 5;   // Their mean normal is the reference [floors].
  double gain = 0.3;          // [1]
  double deadband_deg = 1.5;  // The floor normal's noise [deg].
  double max_deg = 5.0;       // Farther floors wait for confirmation [deg].
  int confirm_floors = 3;     // In a row beyond max_deg, agreeing [floors].
  // Floors beyond the deadband are corrected only from the confirm_small-th
  // in a row beyond it, each within agree_deg of the one before [floors].
  int confirm_small = 2;
  double agree_deg = 2.0;           // Between consecutive ones [deg].
  double confirmed_max_deg = 30.0;  // Largest confirmed angle; 0: none [deg].

  Status Validate() const;
};

// The tilt corrections of a sequence of keyframes from their floors: the
// first `reference_floors` floor normals (in the world) make the reference;
// each later one gives the FloorTiltCorrection for the next keyframe. A
// floor more than max_deg off (a ramp, a step, a wall taken for the floor,
// or a tracked tilt that a fast turn threw off by more) is taken only when
// it is the confirm_floors-th in a row that is, each within agree_deg of
// the one before: a wrong floor does not repeat, a tilted world does; then
// angles up to confirmed_max_deg are corrected, by the same gain.
class FloorTiltTracker {
 public:
  explicit FloorTiltTracker(const FloorTiltOptions& options)
      : options_(options),
        gate_(DegToRad(options.max_deg), options.confirm_floors,
              DegToRad(options.confirmed_max_deg)) {}

  // The world rotation for the next keyframe from the floor normal
  // `floor_down` (in the world, through the keyframe's estimated rotation;
  // need not be unit): identity while the reference forms and when nothing
  // is to be corrected. The caller applies it to the next keyframe, whose
  // floor is then measured in the corrected world.
  SO3d Update(const Eigen::Vector3d& floor_down);

  double last_angle_deg() const { return last_angle_deg_; }  // Of the last floor.
  // The reference's down direction in the world (unit; zero while it forms).
  Eigen::Vector3d reference_down() const {
    return reference_count_ > 0 ? reference_.normalized() : Eigen::Vector3d::Zero();
  }
  // The whole turn (no gain, no deadband, no confirmation of small angles)
  // that the last floor asks of its keyframe's world rotation, when it was
  // within the largest angle taken: a measurement of the keyframe's tilt.
  const std::optional<SO3d>& last_measured_turn() const { return last_measured_turn_; }
  int off_run() const { return gate_.run(); }  // Floors in a row beyond max_deg.

 private:
  FloorTiltOptions options_;
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();
  int reference_count_ = 0;
  ConfirmationGate gate_;
  Eigen::Vector3d last_off_ = Eigen::Vector3d::UnitY();     // The last floor beyond max_deg.
  Eigen::Vector3d last_beyond_ = Eigen::Vector3d::UnitY();  // The last beyond the deadband.
  int beyond_run_ = 0;  // Floors in a row beyond the deadband, agreeing.
  double last_angle_deg_ = 0.0;
  std::optional<SO3d> last_measured_turn_;
};

}  // namespace ego
