#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

#include "core/camera/pinhole_camera.h"
#include "core/geometry/so3.h"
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

  bool Check(std::string* why) const;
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

}  // namespace ego
