#include "core/rotavg/rotation_averaging.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <queue>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/base/math.h"
#include "core/base/stats.h"
#include "core/base/timing.h"

namespace ego {
namespace {

constexpr double kDegPerRad = RadToDeg(1.0);

// Lists up to ten camera indices: "3, 7, 9 (3 in all)".
std::string ListCameras(const std::vector<int>& cameras) {
  std::ostringstream out;
  const size_t shown = std::min<size_t>(cameras.size(), 10);
  for (size_t k = 0; k < shown; ++k) out << (k ? ", " : "") << cameras[k];
  if (cameras.size() > shown) out << ", ...";
  out << " (" << cameras.size() << " in all)";
  return out.str();
}

// The world-frame edge error Log(R_j^-1 R_ij R_i) (see the header).
Eigen::Vector3d EdgeError(const RelativeRotation& edge, const std::vector<SO3d>& cam_from_world) {
  return (cam_from_world[edge.j].inverse() * edge.j_from_i * cam_from_world[edge.i]).Log();
}

// The reweighted least-squares step of the header: a weighted graph Laplacian
// without the gauge row and column, whose sparsity pattern is fixed, so the
// symbolic analysis is done once and every step only refactorises.
class LaplacianSolver {
 public:
  LaplacianSolver(const std::vector<RelativeRotation>& edges, int num_cameras, int gauge)
      : edges_(edges), num_cameras_(num_cameras), gauge_(gauge) {
    index_.assign(num_cameras, -1);
    int next = 0;
    for (int c = 0; c < num_cameras; ++c) {
      if (c != gauge) index_[c] = next++;
    }
    const int size = num_cameras - 1;
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(edges.size() * 4 + static_cast<size_t>(size));
    for (int c = 0; c < size; ++c) triplets.emplace_back(c, c, 1.0);
    for (const RelativeRotation& edge : edges) {
      const int a = index_[edge.i];
      const int b = index_[edge.j];
      if (a >= 0 && b >= 0) {
        triplets.emplace_back(a, b, 1.0);
        triplets.emplace_back(b, a, 1.0);
      }
    }
    laplacian_.resize(size, size);
    laplacian_.setFromTriplets(triplets.begin(), triplets.end());
    laplacian_.makeCompressed();
    // Where each edge's four entries live in the value array.
    slots_.resize(edges.size());
    const double* values = laplacian_.valuePtr();
    for (size_t e = 0; e < edges.size(); ++e) {
      const int a = index_[edges[e].i];
      const int b = index_[edges[e].j];
      Slots& slot = slots_[e];
      if (a >= 0) slot.aa = &laplacian_.coeffRef(a, a) - values;
      if (b >= 0) slot.bb = &laplacian_.coeffRef(b, b) - values;
      if (a >= 0 && b >= 0) {
        slot.ab = &laplacian_.coeffRef(a, b) - values;
        slot.ba = &laplacian_.coeffRef(b, a) - values;
      }
    }
    ldlt_.analyzePattern(laplacian_);
  }

  // Solves (A^T W A) x = A^T W b; x[gauge] = 0. False when the factorisation
  // fails (weights that underflow to a singular system).
  bool Solve(const std::vector<double>& weights, const std::vector<Eigen::Vector3d>& errors,
             std::vector<Eigen::Vector3d>* steps) {
    const int size = num_cameras_ - 1;
    double* values = laplacian_.valuePtr();
    std::fill(values, values + laplacian_.nonZeros(), 0.0);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(size, 3);
    for (size_t e = 0; e < edges_.size(); ++e) {
      const double w = weights[e];
      const Slots& slot = slots_[e];
      if (slot.aa >= 0) values[slot.aa] += w;
      if (slot.bb >= 0) values[slot.bb] += w;
      if (slot.ab >= 0) {
        values[slot.ab] -= w;
        values[slot.ba] -= w;
      }
      const int a = index_[edges_[e].i];
      const int b = index_[edges_[e].j];
      if (a >= 0) rhs.row(a) -= w * errors[e].transpose();
      if (b >= 0) rhs.row(b) += w * errors[e].transpose();
    }
    ldlt_.factorize(laplacian_);
    if (ldlt_.info() != Eigen::Success) return false;
    const Eigen::MatrixXd solution = ldlt_.solve(rhs);
    if (ldlt_.info() != Eigen::Success || !solution.allFinite()) return false;
    steps->assign(num_cameras_, Eigen::Vector3d::Zero());
    for (int c = 0; c < num_cameras_; ++c) {
      if (c != gauge_) (*steps)[c] = solution.row(index_[c]).transpose();
    }
    return true;
  }

 private:
  struct Slots {
    long aa = -1, bb = -1, ab = -1, ba = -1;
  };
  const std::vector<RelativeRotation>& edges_;
  int num_cameras_;
  int gauge_;
  std::vector<int> index_;  // Camera -> row of the reduced Laplacian (-1 for the gauge).
  Eigen::SparseMatrix<double> laplacian_;
  std::vector<Slots> slots_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

// The step with priors: the same system in 3 x 3 blocks, since a prior's
// axes couple the three coordinates of its camera. A prior's error is
// r_p = P Log(Exp(-x_i) B), B = R_i^-1 R_prior, b_p = Log(B), P its axes;
// to first order r_p = P (b_p - Jl^-1(b_p) x_i) (SO3d's left Jacobian), so
// the Gauss-Newton step adds M^T M to camera i's block and M^T P b_p to its
// right-hand side, M = P Jl^-1(b_p). (For P = I this is x_i = b_p, as for
// an edge: Jl(b) b = b. With a projection the Jacobian matters: without it
// the iteration stops short of the cost's minimum.)
//
// A prior with an offset O (b_p = Log(R_i^-1 R_prior O^-1), O updated to
// Exp(d) O) has r_p = P (b_p - Jl^-1(b_p) x_i - Jr^-1(b_p) d) to first
// order, Jr^-1(b) = Jl^-1(-b): N = P Jr^-1(b_p) couples camera i and the
// offset (M^T N), the offset's block gets N^T N and N^T P b_p, and its own
// prior w_o |Log(O) + d|^2 adds w_o I and -w_o Log(O).
class BlockSolver {
 public:
  BlockSolver(const std::vector<RelativeRotation>& edges, const std::vector<RotationPrior>& priors,
              int num_cameras, int num_offsets, int gauge, double offset_weight)
      : edges_(edges),
        priors_(priors),
        num_cameras_(num_cameras),
        num_offsets_(num_offsets),
        gauge_(gauge),
        offset_weight_(offset_weight) {
    index_.assign(num_cameras, -1);
    int next = 0;
    for (int c = 0; c < num_cameras; ++c) {
      if (c != gauge) index_[c] = next++;
    }
    size_ = 3 * (num_cameras - 1 + num_offsets);
    jacobians_.assign(priors.size(), Eigen::Matrix3d::Identity());
    offset_jacobians_.assign(priors.size(), Eigen::Matrix3d::Identity());
    Fill(std::vector<double>(edges.size(), 0.0), std::vector<double>(priors.size(), 0.0));
    ldlt_.analyzePattern(matrix_);
  }

  // As LaplacianSolver::Solve, with `prior_errors` b_p and `prior_weights`;
  // `offsets` Log(O) of each offset, and their steps in *offset_steps.
  bool Solve(const std::vector<double>& weights, const std::vector<Eigen::Vector3d>& errors,
             const std::vector<double>& prior_weights,
             const std::vector<Eigen::Vector3d>& prior_errors,
             const std::vector<Eigen::Vector3d>& offsets, std::vector<Eigen::Vector3d>* steps,
             std::vector<Eigen::Vector3d>* offset_steps) {
    for (size_t p = 0; p < priors_.size(); ++p) {
      jacobians_[p] = priors_[p].axes * SO3d::LeftJacobianInverse(prior_errors[p]);
      offset_jacobians_[p] = priors_[p].axes * SO3d::LeftJacobianInverse(-prior_errors[p]);
    }
    Fill(weights, prior_weights);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size_);
    for (size_t e = 0; e < edges_.size(); ++e) {
      const int a = index_[edges_[e].i];
      const int b = index_[edges_[e].j];
      if (a >= 0) rhs.segment<3>(3 * a) -= weights[e] * errors[e];
      if (b >= 0) rhs.segment<3>(3 * b) += weights[e] * errors[e];
    }
    for (size_t p = 0; p < priors_.size(); ++p) {
      const Eigen::Vector3d projected = priors_[p].axes * prior_errors[p];
      const int a = index_[priors_[p].camera];
      if (a >= 0) {
        rhs.segment<3>(3 * a) += prior_weights[p] * (jacobians_[p].transpose() * projected);
      }
      if (priors_[p].offset >= 0) {
        rhs.segment<3>(OffsetRow(priors_[p].offset)) +=
            prior_weights[p] * (offset_jacobians_[p].transpose() * projected);
      }
    }
    for (int g = 0; g < num_offsets_; ++g) {
      rhs.segment<3>(OffsetRow(g)) -= offset_weight_ * offsets[static_cast<size_t>(g)];
    }
    ldlt_.factorize(matrix_);
    if (ldlt_.info() != Eigen::Success) return false;
    const Eigen::VectorXd solution = ldlt_.solve(rhs);
    if (ldlt_.info() != Eigen::Success || !solution.allFinite()) return false;
    steps->assign(num_cameras_, Eigen::Vector3d::Zero());
    for (int c = 0; c < num_cameras_; ++c) {
      if (c != gauge_) (*steps)[c] = solution.segment<3>(3 * index_[c]);
    }
    offset_steps->resize(static_cast<size_t>(num_offsets_));
    for (int g = 0; g < num_offsets_; ++g) {
      (*offset_steps)[static_cast<size_t>(g)] = solution.segment<3>(OffsetRow(g));
    }
    return true;
  }

 private:
  // First row of offset g's block.
  int OffsetRow(int g) const { return 3 * (num_cameras_ - 1 + g); }

  // Adds a full 3 x 3 block at block rows (a, b), a != b, and its transpose.
  void AddOffDiagonal(int row, int col, const Eigen::Matrix3d& block) {
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        triplets_.emplace_back(row + r, col + k, block(r, k));
        triplets_.emplace_back(col + k, row + r, block(r, k));
      }
    }
  }

  // The matrix from its triplets; every full 3 x 3 diagonal block and every
  // camera-offset block is listed, zeros included, so the pattern never
  // changes.
  void Fill(const std::vector<double>& weights, const std::vector<double>& prior_weights) {
    triplets_.clear();
    std::vector<Eigen::Matrix3d> diagonal(static_cast<size_t>(num_cameras_ + num_offsets_),
                                          Eigen::Matrix3d::Zero());
    for (int g = 0; g < num_offsets_; ++g) {
      diagonal[static_cast<size_t>(num_cameras_ + g)].diagonal().array() += offset_weight_;
    }
    for (size_t e = 0; e < edges_.size(); ++e) {
      const double w = weights[e];
      const int a = index_[edges_[e].i];
      const int b = index_[edges_[e].j];
      diagonal[edges_[e].i].diagonal().array() += w;
      diagonal[edges_[e].j].diagonal().array() += w;
      if (a >= 0 && b >= 0) {
        for (int k = 0; k < 3; ++k) {
          triplets_.emplace_back(3 * a + k, 3 * b + k, -w);
          triplets_.emplace_back(3 * b + k, 3 * a + k, -w);
        }
      }
    }
    for (size_t p = 0; p < priors_.size(); ++p) {
      const double w = prior_weights[p];
      diagonal[priors_[p].camera] += w * jacobians_[p].transpose() * jacobians_[p];
      const int g = priors_[p].offset;
      if (g < 0) continue;
      diagonal[static_cast<size_t>(num_cameras_ + g)] +=
          w * offset_jacobians_[p].transpose() * offset_jacobians_[p];
      const int a = index_[priors_[p].camera];
      if (a >= 0) {
        AddOffDiagonal(3 * a, OffsetRow(g), w * jacobians_[p].transpose() * offset_jacobians_[p]);
      }
    }
    for (int c = 0; c < num_cameras_ + num_offsets_; ++c) {
      const int row =
          c < num_cameras_ ? (index_[c] < 0 ? -1 : 3 * index_[c]) : OffsetRow(c - num_cameras_);
      if (row < 0) continue;
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) triplets_.emplace_back(row + r, row + k, diagonal[c](r, k));
      }
    }
    matrix_.resize(size_, size_);
    matrix_.setFromTriplets(triplets_.begin(), triplets_.end());
  }

  const std::vector<RelativeRotation>& edges_;
  const std::vector<RotationPrior>& priors_;
  int num_cameras_;
  int num_offsets_;
  int gauge_;
  double offset_weight_;
  int size_ = 0;
  std::vector<int> index_;                         // Camera -> block row (-1 for the gauge).
  std::vector<Eigen::Matrix3d> jacobians_;         // M of each prior, at the current estimate.
  std::vector<Eigen::Matrix3d> offset_jacobians_;  // N of each prior.
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

// Re-seats every camera (but the gauge) most of whose edges have residuals
// above sigma at the rotation R_ij R_i (or R_ij^-1 R_j) its edges agree on
// most, when more edges agree within sigma than fit it now. Such a camera
// sits in a wrong basin the robust loss cannot leave (its weights vanish
// far away); random outliers agree with nothing, so the consensus is its
// inlier edges'. Returns the number moved.
int ReseatCameras(const std::vector<RelativeRotation>& edges, const std::vector<double>& residuals,
                  double sigma, int gauge, std::vector<SO3d>* cam_from_world) {
  const int num_cameras = static_cast<int>(cam_from_world->size());
  std::vector<std::vector<int>> incident(num_cameras);
  for (size_t e = 0; e < edges.size(); ++e) {
    incident[edges[e].i].push_back(static_cast<int>(e));
    incident[edges[e].j].push_back(static_cast<int>(e));
  }
  int moved = 0;
  std::vector<SO3d> candidates;
  for (int c = 0; c < num_cameras; ++c) {
    if (c == gauge) continue;
    int fitting = 0;
    for (int e : incident[c]) fitting += residuals[e] <= sigma ? 1 : 0;
    if (2 * fitting >= static_cast<int>(incident[c].size())) continue;
    candidates.clear();
    for (int e : incident[c]) {
      const RelativeRotation& edge = edges[e];
      candidates.push_back(edge.j == c ? edge.j_from_i * (*cam_from_world)[edge.i]
                                       : edge.j_from_i.inverse() * (*cam_from_world)[edge.j]);
    }
    int best_support = 0;
    size_t best = 0;
    for (size_t a = 0; a < candidates.size(); ++a) {
      int support = 0;
      for (const SO3d& other : candidates) {
        support += AngularDistance(candidates[a], other) <= sigma ? 1 : 0;
      }
      if (support > best_support) {
        best_support = support;
        best = a;
      }
    }
    if (best_support >= 2 && best_support > fitting) {
      (*cam_from_world)[c] = candidates[best];
      ++moved;
    }
  }
  return moved;
}

}  // namespace

Status RotationAveragingOptions::Validate() const {
  if (max_l1_iterations < 0) return InvalidArgumentError("max_l1_iterations must be >= 0");
  if (max_irls_iterations < 0) return InvalidArgumentError("max_irls_iterations must be >= 0");
  if (!(robust_sigma_deg > 0.0) || !std::isfinite(robust_sigma_deg)) {
    return InvalidArgumentError("robust_sigma_deg must be positive");
  }
  if (!(l1_epsilon_deg > 0.0) || !std::isfinite(l1_epsilon_deg)) {
    return InvalidArgumentError("l1_epsilon_deg must be positive");
  }
  if (!(tolerance_deg > 0.0) || !std::isfinite(tolerance_deg)) {
    return InvalidArgumentError("tolerance_deg must be positive");
  }
  if (gauge < 0) return InvalidArgumentError("gauge must be a camera index (>= 0)");
  if (max_reseat_rounds < 0) return InvalidArgumentError("max_reseat_rounds must be >= 0");
  if (!(prior_offset_weight > 0.0) || !std::isfinite(prior_offset_weight)) {
    return InvalidArgumentError("prior_offset_weight must be positive");
  }
  return Status::Ok();
}

std::string RotationAveragingSummary::BriefReport() const {
  char line[256];
  std::snprintf(line, sizeof(line),
                "rotavg: %d cams %d edges, L1 %d + IRLS %d it, %d re-seated, median residual %.3g "
                "-> %.3g deg, %d outliers, %s, %.3f s",
                num_cameras, num_edges, l1_iterations, irls_iterations, reseated_cameras,
                initial_median_residual_deg, final_median_residual_deg, outlier_edges,
                converged ? "converged" : "not converged", time_s);
  return line;
}

Status CheckViewGraph(const std::vector<RelativeRotation>& edges, int num_cameras, int gauge) {
  if (num_cameras < 1) return InvalidArgumentError("rotation averaging needs at least one camera");
  if (gauge < 0 || gauge >= num_cameras) {
    return InvalidArgumentError("gauge camera " + std::to_string(gauge) + " is out of range (" +
                                std::to_string(num_cameras) + " cameras)");
  }
  std::vector<std::vector<int>> neighbours(num_cameras);
  for (size_t e = 0; e < edges.size(); ++e) {
    const RelativeRotation& edge = edges[e];
    const std::string name = "edge " + std::to_string(e) + " (" + std::to_string(edge.i) + ", " +
                             std::to_string(edge.j) + ")";
    if (edge.i < 0 || edge.i >= num_cameras || edge.j < 0 || edge.j >= num_cameras) {
      return InvalidArgumentError(name + ": camera index out of range (" +
                                  std::to_string(num_cameras) + " cameras)");
    }
    if (edge.i == edge.j) return InvalidArgumentError(name + ": joins a camera to itself");
    if (!(edge.weight > 0.0) || !std::isfinite(edge.weight)) {
      return InvalidArgumentError(name + ": weight must be positive and finite");
    }
    if (!edge.j_from_i.quaternion().coeffs().allFinite()) {
      return InvalidArgumentError(name + ": rotation is not finite");
    }
    neighbours[edge.i].push_back(edge.j);
    neighbours[edge.j].push_back(edge.i);
  }
  std::vector<char> reached(num_cameras, 0);
  std::vector<int> stack = {gauge};
  reached[gauge] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int n : neighbours[c]) {
      if (!reached[n]) {
        reached[n] = 1;
        stack.push_back(n);
      }
    }
  }
  std::vector<int> isolated, disconnected;
  for (int c = 0; c < num_cameras; ++c) {
    if (neighbours[c].empty() && num_cameras > 1) {
      isolated.push_back(c);
    } else if (!reached[c]) {
      disconnected.push_back(c);
    }
  }
  if (!isolated.empty()) {
    return InvalidArgumentError("cameras in no edge: " + ListCameras(isolated));
  }
  if (!disconnected.empty()) {
    return InvalidArgumentError("view graph is disconnected: cameras " + ListCameras(disconnected) +
                                " are not connected to the gauge camera " + std::to_string(gauge));
  }
  return Status::Ok();
}

std::vector<int> TriangleSupport(const std::vector<RelativeRotation>& edges, int num_cameras,
                                 double threshold_deg) {
  // Neighbours of each camera, sorted, with the edge that joins them.
  std::vector<std::vector<std::pair<int, int>>> adjacent(num_cameras);
  for (size_t e = 0; e < edges.size(); ++e) {
    adjacent[edges[e].i].emplace_back(edges[e].j, static_cast<int>(e));
    adjacent[edges[e].j].emplace_back(edges[e].i, static_cast<int>(e));
  }
  for (auto& list : adjacent) std::sort(list.begin(), list.end());
  // to_from_from of edge `e` seen from camera `from`.
  auto relative = [&edges](int e, int from) {
    return edges[e].i == from ? edges[e].j_from_i : edges[e].j_from_i.inverse();
  };
  const double threshold = threshold_deg / kDegPerRad;
  std::vector<int> support(edges.size(), 0);
  for (size_t e = 0; e < edges.size(); ++e) {
    const int i = edges[e].i;
    const int j = edges[e].j;
    for (const auto& [k, f] : adjacent[i]) {
      if (k == j) continue;
      const auto found =
          std::lower_bound(adjacent[j].begin(), adjacent[j].end(), std::make_pair(k, -1));
      if (found == adjacent[j].end() || found->first != k) continue;
      // j_from_i against j_from_k * k_from_i.
      const SO3d around = relative(found->second, k) * relative(f, i);
      if (AngularDistance(around, edges[e].j_from_i) < threshold) ++support[e];
    }
  }
  return support;
}

StatusOr<std::vector<SO3d>> SpanningTreeRotations(const std::vector<RelativeRotation>& edges,
                                                  int num_cameras, int gauge,
                                                  double triangle_threshold_deg) {
  EGO_RETURN_IF_ERROR(CheckViewGraph(edges, num_cameras, gauge));
  std::vector<std::vector<int>> incident(num_cameras);
  for (size_t e = 0; e < edges.size(); ++e) {
    incident[edges[e].i].push_back(static_cast<int>(e));
    incident[edges[e].j].push_back(static_cast<int>(e));
  }
  const std::vector<int> support = TriangleSupport(edges, num_cameras, triangle_threshold_deg);
  // Prim's algorithm: most supporting triangles first, then the highest weight.
  std::vector<SO3d> cam_from_world(num_cameras);
  std::vector<char> done(num_cameras, 0);
  using Entry = std::tuple<int, double, int>;  // (support, weight, edge)
  std::priority_queue<Entry> queue;
  auto add = [&](int camera) {
    done[camera] = 1;
    for (int e : incident[camera]) queue.emplace(support[e], edges[e].weight, e);
  };
  add(gauge);
  while (!queue.empty()) {
    const RelativeRotation& edge = edges[std::get<2>(queue.top())];
    queue.pop();
    if (done[edge.i] && !done[edge.j]) {
      cam_from_world[edge.j] = edge.j_from_i * cam_from_world[edge.i];
      add(edge.j);
    } else if (done[edge.j] && !done[edge.i]) {
      cam_from_world[edge.i] = edge.j_from_i.inverse() * cam_from_world[edge.j];
      add(edge.i);
    }
  }
  return cam_from_world;
}

std::vector<double> RelativeRotationResidualsDeg(const std::vector<RelativeRotation>& edges,
                                                 const std::vector<SO3d>& cam_from_world) {
  std::vector<double> residuals(edges.size());
  for (size_t e = 0; e < edges.size(); ++e) {
    residuals[e] = kDegPerRad * AngularDistance(cam_from_world[edges[e].j] *
                                                    cam_from_world[edges[e].i].inverse(),
                                                edges[e].j_from_i);
  }
  return residuals;
}

StatusOr<RotationAveragingResult> AverageRotations(const std::vector<RelativeRotation>& edges,
                                                   const std::vector<SO3d>& initial_cam_from_world,
                                                   const RotationAveragingOptions& options) {
  return AverageRotations(edges, {}, initial_cam_from_world, options);
}

namespace {

// The start: the caller's rotations (their view graph checked), or without
// them a spanning tree of the edges over as many cameras as they name.
StatusOr<std::vector<SO3d>> StartRotations(const std::vector<RelativeRotation>& edges,
                                           const std::vector<SO3d>& initial_cam_from_world,
                                           int gauge) {
  if (!initial_cam_from_world.empty()) {
    EGO_RETURN_IF_ERROR(
        CheckViewGraph(edges, static_cast<int>(initial_cam_from_world.size()), gauge));
    return initial_cam_from_world;
  }
  int num_cameras = 0;
  for (const RelativeRotation& edge : edges) {
    num_cameras = std::max({num_cameras, edge.i + 1, edge.j + 1});
  }
  if (num_cameras == 0) return InvalidArgumentError("rotation averaging: no edges and no cameras");
  return SpanningTreeRotations(edges, num_cameras, gauge);
}

// InvalidArgument naming the first prior whose camera, weight, rotation, axes
// or offset is out of range.
Status CheckPriors(const std::vector<RotationPrior>& priors, int num_cameras) {
  for (size_t p = 0; p < priors.size(); ++p) {
    const RotationPrior& prior = priors[p];
    const std::string name = "prior " + std::to_string(p);
    if (prior.camera < 0 || prior.camera >= num_cameras) {
      return InvalidArgumentError(name + ": camera " + std::to_string(prior.camera) +
                                  " out of range (" + std::to_string(num_cameras) + " cameras)");
    }
    if (!(prior.weight > 0.0) || !std::isfinite(prior.weight)) {
      return InvalidArgumentError(name + ": weight must be positive and finite");
    }
    if (!prior.cam_from_world.quaternion().coeffs().allFinite() || !prior.axes.allFinite()) {
      return InvalidArgumentError(name + ": rotation or axes not finite");
    }
    if (prior.offset < -1) return InvalidArgumentError(name + ": offset must be >= -1");
  }
  return Status::Ok();
}

// The errors of every edge and prior at the current cameras and offsets.
struct Linearisation {
  std::vector<Eigen::Vector3d> errors;
  std::vector<double> residuals;  // [rad]
  std::vector<Eigen::Vector3d> prior_errors;
  std::vector<double> prior_residuals;  // [rad]

  void Update(const std::vector<RelativeRotation>& edges, const std::vector<RotationPrior>& priors,
              const std::vector<SO3d>& cam_from_world, const std::vector<SO3d>& offsets) {
    errors.resize(edges.size());
    residuals.resize(edges.size());
    for (size_t e = 0; e < edges.size(); ++e) {
      errors[e] = EdgeError(edges[e], cam_from_world);
      residuals[e] = errors[e].norm();
    }
    prior_errors.resize(priors.size());
    prior_residuals.resize(priors.size());
    for (size_t p = 0; p < priors.size(); ++p) {
      const SO3d measured =
          priors[p].offset < 0
              ? priors[p].cam_from_world
              : priors[p].cam_from_world * offsets[static_cast<size_t>(priors[p].offset)].inverse();
      prior_errors[p] = (cam_from_world[priors[p].camera].inverse() * measured).Log();
      prior_residuals[p] = (priors[p].axes * prior_errors[p]).norm();
    }
  }
};

// The robust weight of a residual r [rad]: 1 for L2, Geman-McClure with
// scale sigma [rad] otherwise.
double RobustWeight(RotationLoss loss, double sigma, double r) {
  if (loss == RotationLoss::kL2) return 1.0;
  const double ratio = sigma * sigma / (sigma * sigma + r * r);
  return ratio * ratio;
}

// Reweighted least-squares steps over the cameras (and prior offsets) of one
// averaging: the Laplacian solver, or the block solver when there are priors.
class ReweightedSteps {
 public:
  ReweightedSteps(const std::vector<RelativeRotation>& edges,
                  const std::vector<RotationPrior>& priors, int num_cameras, int num_offsets,
                  const RotationAveragingOptions& options)
      : edges_(edges),
        priors_(priors),
        solver_(edges, num_cameras, options.gauge),
        weights_(edges.size()),
        prior_weights_(priors.size()),
        offset_logs_(static_cast<size_t>(num_offsets)) {
    if (!priors.empty()) {
      block_solver_ = std::make_unique<BlockSolver>(edges, priors, num_cameras, num_offsets,
                                                    options.gauge, options.prior_offset_weight);
    }
  }

  // Reweighted steps until one moves no camera by more than `stop` or the
  // iterations run out; counts them in *iterations. True when it stopped
  // before running out.
  StatusOr<bool> Run(int max_iterations, const std::function<double(double)>& weight_of,
                     double stop, int* iterations, std::vector<SO3d>* cam_from_world,
                     std::vector<SO3d>* offsets, Linearisation* linearisation,
                     const std::function<void()>& before_step = nullptr) {
    const int num_cameras = static_cast<int>(cam_from_world->size());
    for (int it = 0; it < max_iterations; ++it) {
      if (before_step) before_step();
      for (size_t e = 0; e < edges_.size(); ++e) {
        weights_[e] = edges_[e].weight * weight_of(linearisation->residuals[e]);
      }
      for (size_t p = 0; p < priors_.size(); ++p) {
        prior_weights_[p] = priors_[p].weight * weight_of(linearisation->prior_residuals[p]);
      }
      for (size_t g = 0; g < offsets->size(); ++g) offset_logs_[g] = (*offsets)[g].Log();
      const bool solved = block_solver_
                              ? block_solver_->Solve(weights_, linearisation->errors,
                                                     prior_weights_, linearisation->prior_errors,
                                                     offset_logs_, &steps_, &offset_steps_)
                              : solver_.Solve(weights_, linearisation->errors, &steps_);
      if (!solved) return InternalError("rotation averaging: the reweighted system is singular");
      double largest = 0.0;
      for (int c = 0; c < num_cameras; ++c) {
        (*cam_from_world)[c] = (*cam_from_world)[c] * SO3d::Exp(steps_[c]);
        largest = std::max(largest, steps_[c].norm());
      }
      for (size_t g = 0; g < offsets->size(); ++g) {
        (*offsets)[g] = SO3d::Exp(offset_steps_[g]) * (*offsets)[g];
        largest = std::max(largest, offset_steps_[g].norm());
      }
      linearisation->Update(edges_, priors_, *cam_from_world, *offsets);
      ++*iterations;
      if (largest < stop) return true;
    }
    return false;
  }

 private:
  const std::vector<RelativeRotation>& edges_;
  const std::vector<RotationPrior>& priors_;
  LaplacianSolver solver_;
  std::unique_ptr<BlockSolver> block_solver_;  // With priors only.
  std::vector<double> weights_;
  std::vector<double> prior_weights_;
  std::vector<Eigen::Vector3d> steps_;
  std::vector<Eigen::Vector3d> offset_logs_;
  std::vector<Eigen::Vector3d> offset_steps_;
};

// The IRLS-L1 start, the robust IRLS and the re-seating rounds (header) on
// more than one camera; moves result's cameras and offsets and counts the
// iterations in its summary.
Status RunPhases(const std::vector<RelativeRotation>& edges,
                 const std::vector<RotationPrior>& priors, const RotationAveragingOptions& options,
                 Linearisation* linearisation, RotationAveragingResult* result) {
  std::vector<SO3d>& cam_from_world = result->cam_from_world;
  std::vector<SO3d>& offsets = result->prior_offsets;
  RotationAveragingSummary& summary = result->summary;
  const double sigma = options.robust_sigma_deg / kDegPerRad;
  const double l1_epsilon = options.l1_epsilon_deg / kDegPerRad;
  const double tolerance = options.tolerance_deg / kDegPerRad;
  const auto robust_weight = [&](double r) { return RobustWeight(options.loss, sigma, r); };
  ReweightedSteps steps(edges, priors, static_cast<int>(cam_from_world.size()),
                        static_cast<int>(offsets.size()), options);
  if (options.l1_start) {
    // w = 1 / sqrt(r^2 + eps^2), eps the current median residual (header).
    double epsilon = l1_epsilon;
    EGO_ASSIGN_OR_RETURN(
        summary.converged,
        steps.Run(
            options.max_l1_iterations,
            [&](double r) { return 1.0 / std::sqrt(r * r + epsilon * epsilon); }, tolerance,
            &summary.l1_iterations, &cam_from_world, &offsets, linearisation,
            [&]() { epsilon = std::max(l1_epsilon, Median(linearisation->residuals)); }));
  }
  if (options.max_irls_iterations <= 0) return Status::Ok();
  EGO_ASSIGN_OR_RETURN(summary.converged, steps.Run(options.max_irls_iterations, robust_weight,
                                                    tolerance, &summary.irls_iterations,
                                                    &cam_from_world, &offsets, linearisation));
  const int reseat_rounds =
      options.loss == RotationLoss::kGemanMcClure ? options.max_reseat_rounds : 0;
  for (int round = 0; round < reseat_rounds; ++round) {
    const int reseated =
        ReseatCameras(edges, linearisation->residuals, sigma, options.gauge, &cam_from_world);
    if (reseated == 0) break;
    summary.reseated_cameras += reseated;
    linearisation->Update(edges, priors, cam_from_world, offsets);
    int more = 0;
    EGO_ASSIGN_OR_RETURN(summary.converged,
                         steps.Run(options.max_irls_iterations, robust_weight, tolerance, &more,
                                   &cam_from_world, &offsets, linearisation));
    summary.irls_iterations += more;
  }
  return Status::Ok();
}

// The final weights, residuals and outlier count of the result.
void ReportResiduals(const Linearisation& linearisation, const RotationAveragingOptions& options,
                     RotationAveragingResult* result) {
  const double sigma = options.robust_sigma_deg / kDegPerRad;
  const size_t num_edges = linearisation.residuals.size();
  result->edge_weights.resize(num_edges);
  result->edge_residuals_deg.resize(num_edges);
  for (size_t e = 0; e < num_edges; ++e) {
    result->edge_weights[e] = RobustWeight(options.loss, sigma, linearisation.residuals[e]);
    result->edge_residuals_deg[e] = kDegPerRad * linearisation.residuals[e];
    if (linearisation.residuals[e] > sigma) ++result->summary.outlier_edges;
  }
  const size_t num_priors = linearisation.prior_residuals.size();
  result->prior_residuals_deg.resize(num_priors);
  for (size_t p = 0; p < num_priors; ++p) {
    result->prior_residuals_deg[p] = kDegPerRad * linearisation.prior_residuals[p];
  }
  result->summary.final_median_residual_deg = kDegPerRad * Median(linearisation.residuals);
}

}  // namespace

StatusOr<RotationAveragingResult> AverageRotations(const std::vector<RelativeRotation>& edges,
                                                   const std::vector<RotationPrior>& priors,
                                                   const std::vector<SO3d>& initial_cam_from_world,
                                                   const RotationAveragingOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  if (const Status invalid = options.Validate(); !invalid.ok()) {
    return InvalidArgumentError("rotation averaging options: " + invalid.message());
  }
  RotationAveragingResult result;
  EGO_ASSIGN_OR_RETURN(result.cam_from_world,
                       StartRotations(edges, initial_cam_from_world, options.gauge));
  const int num_cameras = static_cast<int>(result.cam_from_world.size());
  EGO_RETURN_IF_ERROR(CheckPriors(priors, num_cameras));
  int num_offsets = 0;
  for (const RotationPrior& prior : priors) num_offsets = std::max(num_offsets, prior.offset + 1);
  result.prior_offsets.assign(static_cast<size_t>(num_offsets), SO3d());
  RotationAveragingSummary& summary = result.summary;
  summary.num_cameras = num_cameras;
  summary.num_edges = static_cast<int>(edges.size());

  Linearisation linearisation;
  linearisation.Update(edges, priors, result.cam_from_world, result.prior_offsets);
  summary.initial_median_residual_deg = kDegPerRad * Median(linearisation.residuals);
  if (num_cameras > 1) {
    EGO_RETURN_IF_ERROR(RunPhases(edges, priors, options, &linearisation, &result));
  } else {
    summary.converged = true;
  }
  ReportResiduals(linearisation, options, &result);
  summary.time_s = SecondsSince(start_time);
  return result;
}

}  // namespace ego
