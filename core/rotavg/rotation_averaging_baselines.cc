#include "core/rotavg/rotation_averaging_baselines.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/SVD>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <utility>

#include "core/base/check.h"
#include "core/base/math.h"
#include "core/base/timing.h"

namespace ego {
namespace {

constexpr double kDegPerRad = RadToDeg(1.0);

// The rotation nearest to `matrix` in the Frobenius norm, for any matrix
// (a least-squares solution may have a negative determinant).
SO3d NearestRotation(const Eigen::Matrix3d& matrix) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return SO3d(Eigen::Quaterniond(svd.matrixU() * fix * svd.matrixV().transpose()));
}

// sqrt(w) * AngleAxis(R_j R_i^-1 R_ij^-1) on quaternions stored (x, y, z, w)
// as Eigen does.
struct GeodesicCost {
  GeodesicCost(const Eigen::Quaterniond& i_from_j, double sqrt_weight)
      : i_from_j_(i_from_j), sqrt_weight_(sqrt_weight) {}

  template <typename T>
  bool operator()(const T* cam_i_from_world, const T* cam_j_from_world, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_i(cam_i_from_world);
    const Eigen::Map<const Eigen::Quaternion<T>> q_j(cam_j_from_world);
    const Eigen::Quaternion<T> error = q_j * q_i.conjugate() * i_from_j_.cast<T>();
    const T wxyz[4] = {error.w(), error.x(), error.y(), error.z()};
    ceres::QuaternionToAngleAxis(wxyz, residual);
    for (int k = 0; k < 3; ++k) residual[k] *= T(sqrt_weight_);
    return true;
  }

  Eigen::Quaterniond i_from_j_;
  double sqrt_weight_;
};

}  // namespace

StatusOr<std::vector<SO3d>> ChordalL2Rotations(const std::vector<RelativeRotation>& edges,
                                               int num_cameras, int gauge,
                                               const SO3d& gauge_cam_from_world) {
  EGO_RETURN_IF_ERROR(CheckViewGraph(edges, num_cameras, gauge));
  std::vector<SO3d> cam_from_world(num_cameras, gauge_cam_from_world);
  if (num_cameras == 1) return cam_from_world;
  std::vector<int> index(num_cameras, -1);
  for (int c = 0, next = 0; c < num_cameras; ++c) {
    if (c != gauge) index[c] = next++;
  }
  const int size = 3 * (num_cameras - 1);
  const Eigen::Matrix3d gauge_matrix = gauge_cam_from_world.matrix();
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(size, 3);
  auto add_block = [&triplets](int row, int col, const Eigen::Matrix3d& block) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) triplets.emplace_back(3 * row + r, 3 * col + c, block(r, c));
    }
  };
  for (const RelativeRotation& edge : edges) {
    const double w = edge.weight;
    const Eigen::Matrix3d j_from_i = edge.j_from_i.matrix();
    const int a = index[edge.i];
    const int b = index[edge.j];
    // Residual M_j - R_ij M_i.
    if (a >= 0) add_block(a, a, w * Eigen::Matrix3d::Identity());
    if (b >= 0) add_block(b, b, w * Eigen::Matrix3d::Identity());
    if (a >= 0 && b >= 0) {
      add_block(a, b, -w * j_from_i.transpose());
      add_block(b, a, -w * j_from_i);
    } else if (a < 0) {  // i is the gauge: w (M_j - R_ij M_g).
      rhs.middleRows<3>(3 * b) += w * j_from_i * gauge_matrix;
    } else {  // j is the gauge: w (M_g - R_ij M_i).
      rhs.middleRows<3>(3 * a) += w * j_from_i.transpose() * gauge_matrix;
    }
  }
  Eigen::SparseMatrix<double> normal(size, size);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  if (ldlt.info() != Eigen::Success) return InternalError("chordal L2: factorisation failed");
  const Eigen::MatrixXd solution = ldlt.solve(rhs);
  for (int c = 0; c < num_cameras; ++c) {
    if (c != gauge) cam_from_world[c] = NearestRotation(solution.middleRows<3>(3 * index[c]));
  }
  return cam_from_world;
}

CeresRotationAveragingOptions::CeresRotationAveragingOptions() {
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = 100;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
}

Status CeresRotationAveragingOptions::Validate() const {
  if (!(loss_scale_deg > 0.0) || !std::isfinite(loss_scale_deg)) {
    return InvalidArgumentError("loss_scale_deg must be positive");
  }
  if (gauge < 0) return InvalidArgumentError("gauge must be >= 0");
  std::string why;
  if (!solver.IsValid(&why)) return InvalidArgumentError("solver: " + why);
  return Status::Ok();
}

StatusOr<CeresRotationAveragingResult> CeresRobustRotations(
    const std::vector<RelativeRotation>& edges, const std::vector<SO3d>& initial_cam_from_world,
    const CeresRotationAveragingOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  if (const Status invalid = options.Validate(); !invalid.ok()) {
    return InvalidArgumentError("ceres rotation averaging: " + invalid.message());
  }
  const int num_cameras = static_cast<int>(initial_cam_from_world.size());
  EGO_RETURN_IF_ERROR(CheckViewGraph(edges, num_cameras, options.gauge));

  std::vector<Eigen::Quaterniond> quaternions(num_cameras);
  for (int c = 0; c < num_cameras; ++c) quaternions[c] = initial_cam_from_world[c].quaternion();
  ceres::Problem problem;
  const double scale = options.loss_scale_deg / kDegPerRad;
  for (const RelativeRotation& edge : edges) {
    auto* cost = new ceres::AutoDiffCostFunction<GeodesicCost, 3, 4, 4>(
        new GeodesicCost(edge.j_from_i.inverse().quaternion(), std::sqrt(edge.weight)));
    problem.AddResidualBlock(cost, new ceres::CauchyLoss(scale),
                             quaternions[edge.i].coeffs().data(),
                             quaternions[edge.j].coeffs().data());
  }
  for (int c = 0; c < num_cameras; ++c) {
    problem.SetManifold(quaternions[c].coeffs().data(), new ceres::EigenQuaternionManifold);
  }
  problem.SetParameterBlockConstant(quaternions[options.gauge].coeffs().data());
  ceres::Solver::Summary summary;
  ceres::Solve(options.solver, &problem, &summary);

  CeresRotationAveragingResult result;
  result.cam_from_world.resize(num_cameras);
  for (int c = 0; c < num_cameras; ++c) result.cam_from_world[c] = SO3d(quaternions[c]);
  result.iterations = static_cast<int>(summary.iterations.size());
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.brief_report = summary.BriefReport();
  result.time_s = SecondsSince(start_time);
  return result;
}

Status SyntheticViewGraphOptions::Validate() const {
  if (num_cameras < 2) return InvalidArgumentError("num_cameras must be >= 2");
  if (min_neighbours < 0) return InvalidArgumentError("min_neighbours must be >= 0");
  if (max_neighbours < min_neighbours) {
    return InvalidArgumentError("max_neighbours must be >= min_neighbours");
  }
  if (window < 1) return InvalidArgumentError("window must be >= 1");
  if (!(noise_deg >= 0.0)) return InvalidArgumentError("noise_deg must be >= 0");
  if (!(outlier_fraction >= 0.0 && outlier_fraction <= 1.0)) {
    return InvalidArgumentError("outlier_fraction must be in [0, 1]");
  }
  return Status::Ok();
}

StatusOr<SyntheticViewGraph> MakeSyntheticViewGraph(const SyntheticViewGraphOptions& options) {
  if (const Status invalid = options.Validate(); !invalid.ok()) {
    return InvalidArgumentError("synthetic view graph: " + invalid.message());
  }
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = options.num_cameras;
  const double deg = 1.0 / kDegPerRad;

  // The path: world x forward, y down, z left-right (the camera frame of a
  // wearer looking ahead at the start, rotated about y for the heading).
  SyntheticViewGraph graph;
  graph.cam_from_world.resize(n);
  std::vector<Eigen::Vector3d> positions(n), axes(n);
  const double phase_pitch = 2.0 * M_PI * uniform(rng);
  const double phase_roll = 2.0 * M_PI * uniform(rng);
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const double t = 0.1 * k;  // [s], ten cameras a second.
    const double heading = 40.0 * deg * std::sin(2.0 * M_PI * t / 60.0) + 0.02 * t;
    const double yaw =
        heading + 50.0 * deg * std::sin(2.0 * M_PI * t / 4.0) + 3.0 * deg * normal(rng);
    const double pitch =
        -10.0 * deg + 15.0 * deg * std::sin(2.0 * M_PI * t / 2.7 + phase_pitch) + deg * normal(rng);
    const double roll = 5.0 * deg * std::sin(2.0 * M_PI * t / 3.3 + phase_roll);
    const Eigen::Matrix3d world_from_cam = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
                                               .toRotationMatrix();
    graph.cam_from_world[k] = SO3d(Eigen::Quaterniond(world_from_cam.transpose()));
    axes[k] = world_from_cam.col(2);
    position += 0.12 * Eigen::Vector3d(std::sin(heading), 0.0, std::cos(heading));
    positions[k] = position;
  }

  // Edges: consecutive cameras and the k nearest in view.
  std::set<std::pair<int, int>> pairs;
  std::uniform_int_distribution<int> neighbours(options.min_neighbours, options.max_neighbours);
  std::vector<std::pair<double, int>> candidates;
  for (int i = 0; i < n; ++i) {
    if (i + 1 < n) pairs.emplace(i, i + 1);
    candidates.clear();
    for (int j = std::max(0, i - options.window); j <= std::min(n - 1, i + options.window); ++j) {
      if (j == i) continue;
      const double angle = std::acos(std::clamp(axes[i].dot(axes[j]), -1.0, 1.0)) * kDegPerRad;
      candidates.emplace_back(angle + 3.0 * (positions[i] - positions[j]).norm(), j);
    }
    const int k = std::min<int>(neighbours(rng), static_cast<int>(candidates.size()));
    std::partial_sort(candidates.begin(), candidates.begin() + k, candidates.end());
    for (int m = 0; m < k; ++m) {
      pairs.emplace(std::min(i, candidates[m].second), std::max(i, candidates[m].second));
    }
  }
  const double noise_sigma = options.noise_deg * deg / std::sqrt(3.0);
  for (const auto& [i, j] : pairs) {
    RelativeRotation edge;
    edge.i = i;
    edge.j = j;
    const Eigen::Vector3d noise(normal(rng), normal(rng), normal(rng));
    edge.j_from_i = SO3d::Exp(noise_sigma * noise) * graph.cam_from_world[j] *
                    graph.cam_from_world[i].inverse();
    graph.edges.push_back(edge);
  }
  // Outliers on a random subset of the edges.
  std::vector<int> order(graph.edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const size_t num_outliers = static_cast<size_t>(
      std::lround(options.outlier_fraction * static_cast<double>(order.size())));
  graph.is_outlier.assign(graph.edges.size(), false);
  for (size_t k = 0; k < num_outliers; ++k) {
    graph.is_outlier[order[k]] = true;
    graph.edges[order[k]].j_from_i =
        SO3d(Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)));
  }
  return graph;
}

RotationErrorStats AlignedRotationErrors(const std::vector<SO3d>& estimate,
                                         const std::vector<SO3d>& truth) {
  EGO_CHECK(estimate.size() == truth.size() && !truth.empty());
  const size_t n = truth.size();
  std::vector<SO3d> offsets(n);
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < n; ++k) {
    offsets[k] = truth[k].inverse() * estimate[k];
    sum += offsets[k].matrix();
  }
  SO3d global = NearestRotation(sum);
  // Weiszfeld steps for the geodesic median, in the tangent space at G.
  for (int it = 0; it < 20; ++it) {
    Eigen::Vector3d numerator = Eigen::Vector3d::Zero();
    double denominator = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d v = (global.inverse() * offsets[k]).Log();
      const double w = 1.0 / std::max(v.norm(), 1e-6);
      numerator += w * v;
      denominator += w;
    }
    const Eigen::Vector3d step = numerator / denominator;
    global = global * SO3d::Exp(step);
    if (step.norm() < 1e-9) break;
  }
  RotationErrorStats stats;
  stats.errors_deg.resize(n);
  for (size_t k = 0; k < n; ++k) {
    stats.errors_deg[k] = kDegPerRad * AngularDistance(truth[k] * global, estimate[k]);
  }
  std::vector<double> sorted = stats.errors_deg;
  std::sort(sorted.begin(), sorted.end());
  stats.median_deg = sorted[n / 2];
  stats.mean_deg = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(n);
  stats.max_deg = sorted.back();
  return stats;
}

}  // namespace ego
