#pragma once

#include <ceres/solver.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/so3.h"
#include "core/rotavg/rotation_averaging.h"

namespace ego {

// Baselines that AverageRotations is compared against (tests and
// core/rotavg/rotavg_bench.cc), a synthetic view-graph generator and the
// error measure. A library of its own (ego_rotavg_baselines) so that the
// engine, which links ego_rotavg, does not pull in Ceres.

// Chordal L2 (Martinec and Pajdla, CVPR 2007; Hartley et al., IJCV 2013):
// linear least squares on the rotation matrices,
//
//   min_M sum_e w_e || M_j - R_ij M_i ||_F^2,   M_gauge = R_gauge (initial),
//
// which splits into three identical sparse systems, one per column of M
// (normal matrix blocks w I on the diagonal, -w R_ij^T at (i, j)); each M_i
// is then projected to the nearest rotation by an SVD. No start needed
// except the gauge camera's rotation; no robustness to outliers.
StatusOr<std::vector<SO3d>> ChordalL2Rotations(const std::vector<RelativeRotation>& edges,
                                               int num_cameras, int gauge,
                                               const SO3d& gauge_cam_from_world = SO3d());

// A Ceres solve of the robust geodesic cost: residual
// sqrt(w_e) * AngleAxis(R_j R_i^-1 R_ij^-1) (automatic differentiation),
// each rotation a quaternion on Ceres' EigenQuaternionManifold, the gauge
// camera's block held constant, a Cauchy loss of scale loss_scale_deg.
struct CeresRotationAveragingOptions {
  double loss_scale_deg = 5.0;  // Cauchy scale a: rho(s) = a^2 log(1 + s / a^2) [deg].
  int gauge = 0;
  // Sparse normal Cholesky, 100 iterations, one thread (set in the
  // constructor); change any field.
  ceres::Solver::Options solver;
  CeresRotationAveragingOptions();
  Status Validate() const;
};

struct CeresRotationAveragingResult {
  std::vector<SO3d> cam_from_world;
  int iterations = 0;
  bool converged = false;
  double time_s = 0.0;
  std::string brief_report;  // ceres::Solver::Summary::BriefReport().
};

StatusOr<CeresRotationAveragingResult> CeresRobustRotations(
    const std::vector<RelativeRotation>& edges, const std::vector<SO3d>& initial_cam_from_world,
    const CeresRotationAveragingOptions& options);

// A synthetic view graph along a head-motion-like path: the wearer walks
// forward (1.2 m/s) while the head sweeps left and right (yaw +-50 deg,
// period 4 s, on a slowly turning heading), nods (pitch) and rolls a little;
// ten cameras a second. Every camera is joined to the next one and to its
// k nearest cameras (k uniform in [min_neighbours, max_neighbours]) among
// those within `window` cameras, "near" meaning the angle between optical
// axes plus 3 deg per metre apart: the short loops of head sweeps. Each
// relative rotation gets noise Exp(n), n ~ N(0, (noise_deg / sqrt(3))^2 I),
// so that the RMS noise angle is noise_deg; then a fraction of the edges is
// replaced by uniformly random rotations (outliers).
struct SyntheticViewGraphOptions {
  int num_cameras = 100;
  int min_neighbours = 5;
  int max_neighbours = 10;
  int window = 200;               // Cameras either side considered as neighbours.
  double noise_deg = 2.0;         // RMS angle of the edge noise [deg].
  double outlier_fraction = 0.0;  // Edges replaced by random rotations, in [0, 1].
  uint32_t seed = 1;
  Status Validate() const;
};

struct SyntheticViewGraph {
  std::vector<SO3d> cam_from_world;  // The truth.
  std::vector<RelativeRotation> edges;
  std::vector<bool> is_outlier;  // One per edge.
};

StatusOr<SyntheticViewGraph> MakeSyntheticViewGraph(const SyntheticViewGraphOptions& options);

// Absolute rotation errors of `estimate` against `truth` after the best
// global rotation G (estimate_i ~ truth_i G: the gauge): G starts from the
// chordal mean of truth_i^-1 estimate_i and is refined as their geodesic
// median (Weiszfeld), so that a few badly wrong cameras do not tilt it.
struct RotationErrorStats {
  double median_deg = 0.0;
  double mean_deg = 0.0;
  double max_deg = 0.0;
  std::vector<double> errors_deg;  // One per camera.
};

RotationErrorStats AlignedRotationErrors(const std::vector<SO3d>& estimate,
                                         const std::vector<SO3d>& truth);

}  // namespace ego
