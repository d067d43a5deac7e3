#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/so3.h"

namespace ego {

// Robust rotation averaging: the absolute rotations of a set of cameras from
// noisy relative rotations, some of them outliers (wrong loop closures,
// failed pairwise estimates). Chatterjee and Govindu, "Efficient and Robust
// Large-Scale Rotation Averaging", ICCV 2013: an L1 start, then iteratively
// reweighted least squares (IRLS) with the Geman-McClure loss, in the Lie
// algebra.
//
// Conventions. Absolute rotations are R_i = cam_i_from_world. An edge (i, j)
// measures R_ij = cam_j_from_cam_i, which is R_j R_i^-1 when consistent. The
// cost is
//
//   E(R) = sum_e w_e rho(d(R_j R_i^-1, R_ij)),   d = the rotation angle,
//
// with camera `gauge` held at its initial value (the global rotation is not
// observable).
//
// The math, written once. Perturb every camera in the world frame,
// R_i <- R_i Exp(x_i) (a right perturbation of cam_from_world). Then the edge
// error, expressed in the world frame,
//
//   dR_ij = R_j^-1 R_ij R_i    (the identity when consistent)
//
// becomes Exp(-x_j) dR_ij Exp(x_i), and to first order (BCH) the edge asks for
//
//   x_j - x_i = Log(dR_ij) =: b_ij.
//
// Stacking the edges gives A x = b with A = kron(D, I3), D the n_edges x n
// incidence matrix (-1 at i, +1 at j): a fixed matrix, only b changes between
// iterations. A weighted least-squares step with per-edge weights W solves
//
//   (A^T W A) x = A^T W b,   A^T W A = kron(L_W, I3),
//
// L_W the weighted graph Laplacian, so each step is one sparse n x n
// Cholesky factorisation (the gauge row and column removed, which makes L_W
// positive definite on a connected graph) with three right-hand sides.
//
// * L1 start (Chatterjee-Govindu's L1RA): minimise sum_e w_e |r_e| by IRLS,
//   weights w_e / sqrt(r_e^2 + eps^2), eps = max(l1_epsilon, median_e r_e),
//   relinearising b after every step. Each wrong edge pulls with a bounded
//   force instead of one growing with its residual (least squares), which
//   puts the start in the basin of the robust loss below; eps at the median
//   keeps the edges a spanning-tree start fits exactly (r = 0, outliers
//   among them) from locking the solution.
// * IRLS (Chatterjee-Govindu's IRLS-GM): rho(r) = sigma^2 r^2 / (sigma^2 + r^2)
//   (Geman-McClure), weights w_e * (sigma^2 / (sigma^2 + r_e^2))^2, again
//   relinearising after every step; or plain least squares (kL2).
//
// Both phases stop when the largest update max_i |x_i| falls below
// tolerance_deg.
struct RelativeRotation {
  int i = 0;
  int j = 0;
  SO3d j_from_i;        // R_ij = cam_j_from_cam_i.
  double weight = 1.0;  // Confidence (> 0), e.g. an inverse variance; scales the robust weight.
};

// An absolute measurement of camera `camera`'s rotation (a floor's tilt, a
// Manhattan frame), on the world-frame axes `axes` projects onto: the cost
// gets w rho(|axes Log(R_i^-1 R_prior)|), the prior's error in the
// perturbation x_i of the header, as if it were an edge from a fixed world
// camera. A floor fixes the two axes across gravity (axes = I - g g^T), a
// Manhattan frame all three (axes = I).
//
// Priors with the same `offset` (0, 1, ...) share an unknown world rotation
// O of their measurements, a common bias estimated with the cameras: their
// error becomes axes Log(R_i^-1 R_prior O^-1), and O is held near the
// identity by a prior of weight `prior_offset_weight` (options). Then a bias
// that all of them share moves no camera; only their differences along the
// cameras do (a floor measured 0.6 deg off in every keyframe of a window
// says nothing about drift within it). -1: no offset.
struct RotationPrior {
  int camera = 0;
  SO3d cam_from_world;                                 // The measured rotation.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // Symmetric projection (world frame).
  double weight = 1.0;                                 // As RelativeRotation::weight.
  int offset = -1;
};

enum class RotationLoss {
  kL2,            // Least squares on the Lie-algebra residuals.
  kGemanMcClure,  // rho(r) = sigma^2 r^2 / (sigma^2 + r^2).
};

struct RotationAveragingOptions {
  // The Chatterjee-Govindu L1 start before the IRLS; off, the IRLS starts
  // from the initial rotations directly.
  bool l1_start = true;
  int max_l1_iterations = 30;    // Reweighted steps of the L1 start at most.
  int max_irls_iterations = 50;  // Reweighted steps of the robust phase at most.
  RotationLoss loss = RotationLoss::kGemanMcClure;
  double robust_sigma_deg = 5.0;  // Geman-McClure sigma [deg].
  // Smallest eps of the L1 weights 1 / sqrt(r^2 + eps^2) [deg].
  double l1_epsilon_deg = 0.05;
  // A phase stops when no camera moves by more than this in a step [deg].
  double tolerance_deg = 1e-3;
  // After the IRLS, cameras most of whose edges are outliers are re-seated
  // at the rotation most of their edges agree on, and the IRLS runs again,
  // up to this many rounds (0: off; only with kGemanMcClure). Not in
  // Chatterjee-Govindu: it rescues a camera whose start came through a wrong
  // edge, which the robust loss alone cannot move (its weights vanish far
  // from the start).
  int max_reseat_rounds = 2;
  // The camera held fixed (the oldest of a window).
  int gauge = 0;
  // Of the prior holding each prior offset near the identity, in the units
  // of RotationPrior::weight (> 0).
  double prior_offset_weight = 1.0;

  Status Validate() const;
};

// An edge counts as an outlier when its final residual exceeds
// robust_sigma_deg, i.e. its Geman-McClure weight is below 1/4 of that of an
// edge that fits exactly.
struct RotationAveragingSummary {
  int num_cameras = 0;
  int num_edges = 0;
  int l1_iterations = 0;
  int irls_iterations = 0;                   // All IRLS steps, those after re-seating included.
  int reseated_cameras = 0;                  // Over all re-seating rounds.
  double initial_median_residual_deg = 0.0;  // Median edge residual d(R_j R_i^-1, R_ij) [deg].
  double final_median_residual_deg = 0.0;
  int outlier_edges = 0;
  bool converged = false;  // The last phase stopped on tolerance_deg.
  double time_s = 0.0;     // Wall time of AverageRotations.

  // "rotavg: 500 cams 3600 edges, L1 12 + IRLS 9 it, 2 re-seated, median
  // residual 35.1 -> 1.9 deg, 1080 outliers, converged, 0.021 s".
  std::string BriefReport() const;
};

struct RotationAveragingResult {
  std::vector<SO3d> cam_from_world;  // One per camera; cam_from_world[gauge] is the initial one.
  std::vector<double> edge_weights;  // The final robust weight of each edge in (0, 1] (no w_e).
  std::vector<double> edge_residuals_deg;   // The final d(R_j R_i^-1, R_ij) of each edge [deg].
  std::vector<double> prior_residuals_deg;  // The final |axes Log(R_i^-1 R_prior O^-1)| [deg].
  std::vector<SO3d> prior_offsets;          // O of each offset index (RotationPrior).
  RotationAveragingSummary summary;
};

// Averages `edges` starting from `initial_cam_from_world` (one rotation per
// camera). An empty `initial_cam_from_world` means "no guess": the cameras
// are 0 .. max index of the edges and start from SpanningTreeRotations.
// Errors (kInvalidArgument): options invalid, an edge index out of range or
// i == j, a non-positive weight, cameras in no edge or not connected to the
// gauge camera (the message names them); kInternal when a reweighted
// system cannot be factorised (weights underflowing on a degenerate graph).
StatusOr<RotationAveragingResult> AverageRotations(const std::vector<RelativeRotation>& edges,
                                                   const std::vector<SO3d>& initial_cam_from_world,
                                                   const RotationAveragingOptions& options);

// The same with absolute priors on some cameras, weighted and robustified
// like the edges in every phase (the re-seating looks at edges only). The
// gauge camera stays fixed, so its priors only inform their offset. Each
// step then solves a 3(n + k) system (k offsets): a prior couples the three
// axes of its camera and of its offset. Errors as above, and
// kInvalidArgument for a prior on no camera, with a non-positive weight, a
// non-finite rotation or axes, or an offset below -1.
StatusOr<RotationAveragingResult> AverageRotations(const std::vector<RelativeRotation>& edges,
                                                   const std::vector<RotationPrior>& priors,
                                                   const std::vector<SO3d>& initial_cam_from_world,
                                                   const RotationAveragingOptions& options);

// Absolute rotations by chaining the edges of a spanning tree from `gauge`
// (cam_from_world[gauge] = identity): the start when there is no better
// guess. Prim's algorithm takes the edges that close the most triangles
// (i, j, k) within triangle_threshold_deg first (random outliers close
// almost none; Zach et al., CVPR 2010, use loop consistency the same way),
// then those of highest weight. The same errors as AverageRotations for bad
// input.
StatusOr<std::vector<SO3d>> SpanningTreeRotations(const std::vector<RelativeRotation>& edges,
                                                  int num_cameras, int gauge,
                                                  double triangle_threshold_deg = 10.0);

// For each edge, the number of triangles (i, j, k) of the graph whose
// rotations compose to within threshold_deg of the edge's.
std::vector<int> TriangleSupport(const std::vector<RelativeRotation>& edges, int num_cameras,
                                 double threshold_deg);

// d(R_j R_i^-1, R_ij) of every edge [deg]; edges must be valid for
// cam_from_world.
std::vector<double> RelativeRotationResidualsDeg(const std::vector<RelativeRotation>& edges,
                                                 const std::vector<SO3d>& cam_from_world);

// The same checks AverageRotations makes on its input (indices, weights,
// connectivity to the gauge camera).
Status CheckViewGraph(const std::vector<RelativeRotation>& edges, int num_cameras, int gauge);

}  // namespace ego
