// The camera's rotation from the straight edges of a Manhattan world.
//
// Corridors, rooms and streets are built along three orthogonal directions
// (the vertical and two horizontal ones); their edges (door frames, tiles,
// posters, kerbs, windows) are straight lines along those directions. An
// image edge gives the plane through the camera centre that contains it (its
// "interpretation plane"); the edge's 3D direction lies in that plane. So
// the three directions seen from the camera, the Manhattan frame, are known
// from the edges alone, with no depth and no other frame; and as the world
// does not turn, the camera's rotation against the first Manhattan frame it
// saw is absolute: it does not drift. This is the rotation estimate of
// Manhattan-world visual odometry (Kim, Coltin and Kim, BMVC 2017; Zhou et
// al. 2016), used here to correct the keyframes' rotations (heading as well
// as tilt) the way the floor corrects their tilt.
#pragma once

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/math.h"
#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/so3.h"
#include "core/vo/confirmation_gate.h"

namespace ego {

// An image edge as the unit normal, in the camera, of its interpretation
// plane; weighted by its length.
struct LineObservation {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double length_px = 0.0;  // In the working image [px].
};

struct ManhattanOptions {
  // The working image is scaled by it for detection [1]. Default 1: edges
  // found at full size measure the rotation better than at half size, for
  // four times the pixels to search (about 13 ms a keyframe). Lower it when
  // keyframes are too slow. Raising min_length_px keeps fewer, longer
  // edges, which blurred fast turns lack.
  double detect_scale = 1.0;
  double min_length_px = 24.0;     // Shortest edge used, in the working image [px].
  int max_lines = 400;             // The longest ones are kept [lines].
  int ransac_iterations = 300;     // Of the from-scratch fit [samples].
  double ransac_inlier_deg = 2.0;  // An edge fits an axis within this [deg].
  double inlier_deg = 1.0;         // Of the refinement [deg].
  int min_lines_per_axis = 10;     // Two axes need this many edges each [lines].
  double max_sigma_deg = 0.3;      // Largest rotation uncertainty accepted [deg].

  Status Validate() const;
};

// The straight edges of an 8-bit grey image of the working camera (LSD).
std::vector<LineObservation> DetectLines(const cv::Mat& gray, const PinholeCamera& camera,
                                         const ManhattanOptions& options);

// The residual of an edge against a Manhattan axis seen in the camera: the
// sine of the angle between the axis and the edge's interpretation plane,
// `normal . axis`. With the axis turned by a small rotation `delta` on the
// left (axis' = Exp(delta) axis), d residual / d delta = (axis x normal)^T.
double ManhattanResidual(const Eigen::Vector3d& normal, const Eigen::Vector3d& axis,
                         Eigen::RowVector3d* d_residual_d_delta = nullptr);

struct ManhattanFit {
  SO3d cam_from_manhattan;              // Its columns are the axes seen in the camera.
  std::array<int, 3> lines_per_axis{};  // Inlier edges of each axis.
  int lines = 0;                        // Edges detected.
  double sigma_deg = 0.0;               // Largest standard deviation of the rotation [deg].
  double residual_deg = 0.0;            // RMS angle of the inliers [deg].
};

// Refines a Manhattan frame seen in the camera from a guess within a few
// degrees: Gauss-Newton on the rotation, edges assigned to their nearest
// axis within inlier_deg (the first iterations with wider gates). None when
// fewer than two axes have min_lines_per_axis edges or sigma exceeds
// max_sigma_deg.
std::optional<ManhattanFit> RefineManhattanFrame(const std::vector<LineObservation>& lines,
                                                 const SO3d& guess,
                                                 const ManhattanOptions& options);

// The Manhattan frame seen in the camera from the edges alone: RANSAC of
// three edges (two through one vanishing point, one through another), then
// RefineManhattanFrame. Its axes are known up to the 24 rotations that
// permute them (NearestManhattanSymmetry).
std::optional<ManhattanFit> FitManhattanFrame(const std::vector<LineObservation>& lines,
                                              const ManhattanOptions& options, uint64_t seed);

// Of the 24 frames that `cam_from_manhattan` equals up to a relabelling of
// its axes (signed permutations), the one for which world_from_cam *
// frame is closest to `world_from_manhattan`.
SO3d NearestManhattanSymmetry(const SO3d& cam_from_manhattan, const SO3d& world_from_cam,
                              const SO3d& world_from_manhattan);

struct ManhattanCorrectionOptions {
  // A good edges' frame is accurate to a fraction of a degree, so by
  // default (gain 1) the whole error beyond the deadband is corrected at
  // once. The deadband (default 1 deg) keeps out a real scene's edges that
  // are not quite square; lower it for a scene that is.
  // The first keyframes' mean Manhattan frame is the reference
  // [keyframes]. A fit's error repeats while the view does, so the
  // reference should span several views: default 15 (3-4 s of a walk with
  // head turns).
  int reference_keyframes = 15;
  double gain = 1.0;          // [1]
  double deadband_deg = 1.0;  // [deg]
  double max_deg = 5.0;       // Farther ones wait for confirmation [deg].
  int confirm_keyframes = 2;  // In a row beyond max_deg, agreeing [keyframes].
  double agree_deg = 2.0;     // Between consecutive ones [deg].
  // Largest confirmed angle: keyframes in a row may agree on a frame far
  // off, a building at an angle; beyond this they are not taken (default
  // 20) [deg].
  double confirmed_max_deg = 20.0;

  Status Validate() const;
};

// The rotation corrections of a sequence of keyframes from their Manhattan
// frames: the first reference_keyframes make the reference (in the world);
// each later one measures the keyframe's world rotation, and the correction
// turns the estimate `gain` of the way to it, for the part of the angle
// beyond deadband_deg. A measurement more than max_deg off (a scene that is
// not Manhattan, a wrong fit) is taken only when it is the
// confirm_keyframes-th in a row that is, each within agree_deg of the one
// before in the error it shows, then up to confirmed_max_deg (as
// FloorTiltTracker).
class ManhattanTracker {
 public:
  explicit ManhattanTracker(const ManhattanCorrectionOptions& options)
      : options_(options),
        gate_(DegToRad(options.max_deg), options.confirm_keyframes,
              DegToRad(options.confirmed_max_deg)) {}

  // The world rotation (applied on the left) for a keyframe whose estimated
  // rotation is `world_from_cam` and whose edges gave `cam_from_manhattan`:
  // identity while the reference forms and when nothing is to be corrected.
  SO3d Update(const SO3d& world_from_cam, const SO3d& cam_from_manhattan);

  bool has_reference() const { return reference_count_ >= options_.reference_keyframes; }
  // How far [deg] the camera's world rotation the edges `cam_from_manhattan`
  // say is from `world_from_cam`, without updating anything; none while the
  // reference forms.
  std::optional<double> AngleOffDeg(const SO3d& world_from_cam,
                                    const SO3d& cam_from_manhattan) const;
  double last_angle_deg() const { return last_angle_deg_; }  // Of the last measurement.
  // The world rotation of the last keyframe its edges say (no gain, no
  // deadband), when within the largest angle taken: a measurement of it.
  const std::optional<SO3d>& last_measured() const { return last_measured_; }
  int off_run() const { return gate_.run(); }

 private:
  ManhattanCorrectionOptions options_;
  SO3d first_;  // World from the first frame seen.
  Eigen::Matrix3d reference_sum_ = Eigen::Matrix3d::Zero();
  SO3d reference_;  // World from Manhattan.
  int reference_count_ = 0;
  ConfirmationGate gate_;
  SO3d last_off_;  // The estimate's error (world, left) of the last one beyond max_deg.
  double last_angle_deg_ = 0.0;
  std::optional<SO3d> last_measured_;
};

}  // namespace ego
