#include "core/rotavg/rotation_averaging.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/base/math.h"
#include "core/rotavg/rotation_averaging_baselines.h"

namespace ego {
namespace {

constexpr double kDeg = DegToRad(1.0);

SyntheticViewGraph MakeGraph(int num_cameras, double noise_deg, double outlier_fraction,
                             uint32_t seed = 7) {
  SyntheticViewGraphOptions options;
  options.num_cameras = num_cameras;
  options.noise_deg = noise_deg;
  options.outlier_fraction = outlier_fraction;
  options.seed = seed;
  StatusOr<SyntheticViewGraph> graph = MakeSyntheticViewGraph(options);
  EXPECT_TRUE(graph.ok()) << graph.status().ToString();
  return std::move(graph).value();
}

// The truth with every camera but `gauge` turned by a random rotation of
// angle `angle_deg`.
std::vector<SO3d> Perturbed(const std::vector<SO3d>& truth, double angle_deg, int gauge,
                            uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<SO3d> result = truth;
  for (size_t c = 0; c < truth.size(); ++c) {
    if (static_cast<int>(c) == gauge) continue;
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    result[c] = truth[c] * SO3d::Exp(angle_deg * kDeg * axis);
  }
  return result;
}

RotationAveragingResult Average(const std::vector<RelativeRotation>& edges,
                                const std::vector<SO3d>& initial,
                                const RotationAveragingOptions& options = {}) {
  StatusOr<RotationAveragingResult> result = AverageRotations(edges, initial, options);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return std::move(result).value();
}

TEST(SyntheticViewGraph, HasTheRequestedShape) {
  const SyntheticViewGraph graph = MakeGraph(300, 2.0, 0.3);
  ASSERT_EQ(graph.cam_from_world.size(), 300u);
  // At least the chain and five neighbours a camera, counted once an edge.
  EXPECT_GE(graph.edges.size(), 300u * 5 / 2);
  EXPECT_LE(graph.edges.size(), 300u * 11);
  int outliers = 0;
  for (bool outlier : graph.is_outlier) outliers += outlier ? 1 : 0;
  EXPECT_NEAR(outliers, 0.3 * static_cast<double>(graph.edges.size()), 1.0);
  // Inlier noise: RMS angle of 2 deg.
  double sum_sq = 0.0;
  int inliers = 0;
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    if (graph.is_outlier[e]) continue;
    const RelativeRotation& edge = graph.edges[e];
    const double angle = AngularDistance(
        graph.cam_from_world[edge.j] * graph.cam_from_world[edge.i].inverse(), edge.j_from_i);
    sum_sq += angle * angle;
    ++inliers;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / inliers) / kDeg, 2.0, 0.1);
}

TEST(AverageRotations, RecoversNoiseFreeRotationsExactly) {
  const SyntheticViewGraph graph = MakeGraph(200, 0.0, 0.0);
  const std::vector<SO3d> initial = Perturbed(graph.cam_from_world, 20.0, 0, 3);
  const RotationAveragingResult result = Average(graph.edges, initial);
  const RotationErrorStats errors =
      AlignedRotationErrors(result.cam_from_world, graph.cam_from_world);
  EXPECT_LT(errors.max_deg, 1e-3);
  EXPECT_TRUE(result.summary.converged);
  EXPECT_EQ(result.summary.outlier_edges, 0);
  EXPECT_GT(result.summary.initial_median_residual_deg, 10.0);
  EXPECT_LT(result.summary.final_median_residual_deg, 1e-3);
  EXPECT_FALSE(result.summary.BriefReport().empty());
}

TEST(AverageRotations, ReachesTheNoiseFloor) {
  const SyntheticViewGraph graph = MakeGraph(200, 2.0, 0.0);
  const RotationAveragingResult result = Average(graph.edges, {});
  const RotationErrorStats ours =
      AlignedRotationErrors(result.cam_from_world, graph.cam_from_world);
  // The least-squares optimum on this outlier-free graph is the floor.
  RotationAveragingOptions l2;
  l2.loss = RotationLoss::kL2;
  l2.l1_start = false;
  const RotationErrorStats floor =
      AlignedRotationErrors(Average(graph.edges, {}, l2).cam_from_world, graph.cam_from_world);
  StatusOr<std::vector<SO3d>> chordal = ChordalL2Rotations(graph.edges, 200, 0);
  ASSERT_TRUE(chordal.ok());
  const RotationErrorStats chordal_errors = AlignedRotationErrors(*chordal, graph.cam_from_world);
  EXPECT_LT(ours.median_deg, 1.15 * floor.median_deg);
  EXPECT_LT(ours.median_deg, 1.15 * chordal_errors.median_deg);
  // Several edges a camera average the 2 deg edge noise down.
  EXPECT_LT(ours.median_deg, 1.5);
  EXPECT_TRUE(result.summary.converged);
}

TEST(AverageRotations, IsRobustToThirtyPercentOutliers) {
  const SyntheticViewGraph clean = MakeGraph(200, 2.0, 0.0, 11);
  const SyntheticViewGraph noisy = MakeGraph(200, 2.0, 0.3, 11);
  ASSERT_EQ(clean.edges.size(), noisy.edges.size());
  const RotationErrorStats clean_errors =
      AlignedRotationErrors(Average(clean.edges, {}).cam_from_world, clean.cam_from_world);
  const RotationAveragingResult result = Average(noisy.edges, {});
  const RotationErrorStats ours =
      AlignedRotationErrors(result.cam_from_world, noisy.cam_from_world);
  EXPECT_LE(ours.median_deg, 2.0 * clean_errors.median_deg);

  // Chordal L2 on the same edges is pulled far off by the outliers.
  StatusOr<std::vector<SO3d>> chordal = ChordalL2Rotations(noisy.edges, 200, 0);
  ASSERT_TRUE(chordal.ok());
  const RotationErrorStats chordal_errors = AlignedRotationErrors(*chordal, noisy.cam_from_world);
  EXPECT_GT(chordal_errors.median_deg, 3.0 * ours.median_deg);

  // The edges flagged as outliers are (nearly all) the replaced ones.
  int flagged = 0, flagged_true = 0, true_outliers = 0;
  for (size_t e = 0; e < noisy.edges.size(); ++e) {
    const bool is_flagged = result.edge_residuals_deg[e] > 5.0;
    flagged += is_flagged;
    flagged_true += is_flagged && noisy.is_outlier[e];
    true_outliers += noisy.is_outlier[e];
    if (is_flagged) {
      EXPECT_LT(result.edge_weights[e], 0.25);
    }
  }
  EXPECT_EQ(result.summary.outlier_edges, flagged);
  EXPECT_GE(flagged_true, 0.97 * true_outliers);
  EXPECT_LE(flagged, true_outliers + 0.02 * static_cast<double>(noisy.edges.size()));
}

TEST(AverageRotations, KeepsTheGaugeCamera) {
  const SyntheticViewGraph graph = MakeGraph(80, 2.0, 0.1);
  RotationAveragingOptions options;
  options.gauge = 17;
  const std::vector<SO3d> initial = Perturbed(graph.cam_from_world, 10.0, -1, 5);
  const RotationAveragingResult result = Average(graph.edges, initial, options);
  EXPECT_EQ(result.cam_from_world[17].quaternion().coeffs(), initial[17].quaternion().coeffs());
  // ... while the others moved towards the truth, in the gauge of camera 17.
  const SO3d world_from_true_world = initial[17].inverse() * graph.cam_from_world[17];
  double moved = 0.0;
  for (size_t c = 0; c < initial.size(); ++c) {
    moved = std::max(moved, AngularDistance(initial[c], result.cam_from_world[c]));
    EXPECT_LT(
        AngularDistance(result.cam_from_world[c] * world_from_true_world, graph.cam_from_world[c]) /
            kDeg,
        5.0)
        << c;
  }
  EXPECT_GT(moved / kDeg, 5.0);
}

TEST(AverageRotations, ReseatsACameraStartedThroughAWrongEdge) {
  SyntheticViewGraph graph = MakeGraph(100, 0.0, 0.0);
  // Camera 50 starts where a wrong edge puts it: that edge fits exactly,
  // the others are 120 deg off and their Geman-McClure weights vanish.
  int wrong = -1;
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    if (graph.edges[e].j == 50) {
      wrong = static_cast<int>(e);
      break;
    }
  }
  ASSERT_GE(wrong, 0);
  RelativeRotation& edge = graph.edges[wrong];
  edge.j_from_i = SO3d::Exp(Eigen::Vector3d(0.0, 120.0 * kDeg, 0.0)) * edge.j_from_i;
  std::vector<SO3d> initial = graph.cam_from_world;
  initial[50] = edge.j_from_i * initial[edge.i];
  RotationAveragingOptions options;
  options.l1_start = false;
  options.max_reseat_rounds = 0;
  const RotationAveragingResult stuck = Average(graph.edges, initial, options);
  EXPECT_GT(AngularDistance(stuck.cam_from_world[50], graph.cam_from_world[50]) / kDeg, 60.0);
  options.max_reseat_rounds = 2;
  const RotationAveragingResult result = Average(graph.edges, initial, options);
  EXPECT_EQ(result.summary.reseated_cameras, 1);
  EXPECT_LT(AngularDistance(result.cam_from_world[50], graph.cam_from_world[50]) / kDeg, 1e-3);
  EXPECT_EQ(result.summary.outlier_edges, 1);
  EXPECT_GT(result.edge_residuals_deg[wrong], 100.0);
}

TEST(AverageRotations, PlainLeastSquaresWithoutL1Start) {
  const SyntheticViewGraph graph = MakeGraph(100, 0.0, 0.0);
  RotationAveragingOptions options;
  options.l1_start = false;
  options.loss = RotationLoss::kL2;
  const RotationAveragingResult result =
      Average(graph.edges, Perturbed(graph.cam_from_world, 15.0, 0, 9), options);
  EXPECT_EQ(result.summary.l1_iterations, 0);
  EXPECT_GT(result.summary.irls_iterations, 0);
  EXPECT_LT(AlignedRotationErrors(result.cam_from_world, graph.cam_from_world).max_deg, 1e-3);
  for (double w : result.edge_weights) EXPECT_EQ(w, 1.0);
}

TEST(AverageRotations, SingleCameraAndTwoCameras) {
  StatusOr<RotationAveragingResult> one = AverageRotations({}, {SO3d()}, {});
  ASSERT_TRUE(one.ok()) << one.status().ToString();
  EXPECT_EQ(one->cam_from_world.size(), 1u);
  RelativeRotation edge;
  edge.i = 1;
  edge.j = 0;
  edge.j_from_i = SO3d::Exp(Eigen::Vector3d(0.3, -0.2, 0.1));
  const RotationAveragingResult two = Average({edge}, {});
  EXPECT_LT(AngularDistance(two.cam_from_world[0] * two.cam_from_world[1].inverse(), edge.j_from_i),
            1e-9);
}

std::string ErrorOf(const std::vector<RelativeRotation>& edges, const std::vector<SO3d>& initial,
                    const RotationAveragingOptions& options = {}) {
  StatusOr<RotationAveragingResult> result = AverageRotations(edges, initial, options);
  EXPECT_FALSE(result.ok());
  if (result.ok()) return "";
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  return result.status().message();
}

// A chain 0 - 1 - 2 measured exactly, and camera 2's prior off the truth
// by (2, 3, 5) deg on the world axes; the prior fixes the axes across
// gravity (world y) only.
struct PriorChain {
  std::vector<SO3d> truth;
  std::vector<RelativeRotation> edges;
  RotationPrior prior;
  Eigen::Vector3d offset = Eigen::Vector3d(2.0, 3.0, 5.0) * kDeg;
};

PriorChain MakePriorChain(double prior_weight) {
  PriorChain chain;
  chain.truth = {SO3d(), SO3d::Exp(Eigen::Vector3d(0.1, 0.4, -0.2)),
                 SO3d::Exp(Eigen::Vector3d(-0.3, 0.9, 0.1))};
  for (int c = 0; c + 1 < 3; ++c) {
    chain.edges.push_back({c, c + 1, chain.truth[c + 1] * chain.truth[c].inverse(), 1.0});
  }
  chain.prior.camera = 2;
  chain.prior.cam_from_world = chain.truth[2] * SO3d::Exp(chain.offset);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  chain.prior.axes = Eigen::Matrix3d::Identity() - up * up.transpose();
  chain.prior.weight = prior_weight;
  return chain;
}

// The L2 cost of the header with the priors (the linearised problem's
// objective), to check the solution against numerically.
double L2Cost(const std::vector<RelativeRotation>& edges, const std::vector<RotationPrior>& priors,
              const std::vector<SO3d>& cam_from_world) {
  double cost = 0.0;
  for (const RelativeRotation& e : edges) {
    cost += e.weight *
            (cam_from_world[e.j].inverse() * e.j_from_i * cam_from_world[e.i]).Log().squaredNorm();
  }
  for (const RotationPrior& p : priors) {
    cost += p.weight *
            (p.axes * (cam_from_world[p.camera].inverse() * p.cam_from_world).Log()).squaredNorm();
  }
  return cost;
}

// The same with prior offsets O (RotationPrior::offset) and their prior of
// weight `offset_weight`.
double L2CostWithOffsets(const std::vector<RelativeRotation>& edges,
                         const std::vector<RotationPrior>& priors,
                         const std::vector<SO3d>& cam_from_world, const std::vector<SO3d>& offsets,
                         double offset_weight) {
  std::vector<RotationPrior> corrected = priors;
  for (RotationPrior& p : corrected) {
    if (p.offset >= 0) p.cam_from_world = p.cam_from_world * offsets[p.offset].inverse();
  }
  double cost = L2Cost(edges, corrected, cam_from_world);
  for (const SO3d& offset : offsets) cost += offset_weight * offset.Log().squaredNorm();
  return cost;
}

// Priors on every camera of `chain`, all off the truth by the same world
// rotation `bias`, sharing offset 0.
std::vector<RotationPrior> BiasedPriors(const PriorChain& chain, const Eigen::Vector3d& bias) {
  std::vector<RotationPrior> priors;
  for (int c = 0; c < 3; ++c) {
    priors.push_back({c, chain.truth[static_cast<size_t>(c)] * SO3d::Exp(bias),
                      Eigen::Matrix3d::Identity(), 1.0, 0});
  }
  return priors;
}

TEST(AverageRotations, PriorPullsOnlyAlongItsAxes) {
  const PriorChain chain = MakePriorChain(1e6);
  RotationAveragingOptions options;
  options.loss = RotationLoss::kL2;
  StatusOr<RotationAveragingResult> result =
      AverageRotations(chain.edges, {chain.prior}, chain.truth, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  // A strong prior moves camera 2 to it across gravity; about gravity the
  // chain alone decides, so the truth stays.
  // (To first order: the prior's offset across gravity, none about it; the
  // 5.4 deg offset mixes the axes by about 0.1 deg.)
  const Eigen::Vector3d moved = (chain.truth[2].inverse() * result->cam_from_world[2]).Log();
  EXPECT_NEAR(moved.x(), chain.offset.x(), 0.2 * kDeg);
  EXPECT_NEAR(moved.z(), chain.offset.z(), 0.2 * kDeg);
  EXPECT_NEAR(moved.y(), 0.0, 0.2 * kDeg);  // A prior on all axes: 3 deg.
  ASSERT_EQ(result->prior_residuals_deg.size(), 1u);
  EXPECT_LT(result->prior_residuals_deg[0], 0.01);
  // The same prior on all three axes takes the turn about gravity too.
  PriorChain full = chain;
  full.prior.axes.setIdentity();
  result = AverageRotations(full.edges, {full.prior}, full.truth, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_NEAR((full.truth[2].inverse() * result->cam_from_world[2]).Log().y(), full.offset.y(),
              0.01 * kDeg);
  // The gauge stays.
  EXPECT_LT(AngularDistance(result->cam_from_world[0], chain.truth[0]), 1e-12);
}

TEST(AverageRotations, PriorSolutionIsAStationaryPointOfTheCost) {
  // Equal weights: the solution lies between chain and prior, where no
  // small turn of a camera lowers the cost (a numeric check of the step's
  // linearisation).
  const PriorChain chain = MakePriorChain(1.0);
  RotationAveragingOptions options;
  options.loss = RotationLoss::kL2;
  options.tolerance_deg = 1e-7;
  StatusOr<RotationAveragingResult> result =
      AverageRotations(chain.edges, {chain.prior}, chain.truth, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  const std::vector<SO3d>& solution = result->cam_from_world;
  const Eigen::Vector3d moved = (chain.truth[2].inverse() * solution[2]).Log();
  EXPECT_GT(moved.x(), 0.1 * chain.offset.x());
  EXPECT_LT(moved.x(), 0.9 * chain.offset.x());
  const double cost = L2Cost(chain.edges, {chain.prior}, solution);
  const double h = 1e-4;
  for (int c = 1; c < 3; ++c) {
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        std::vector<SO3d> turned = solution;
        turned[c] = turned[c] * SO3d::Exp(sign * h * Eigen::Vector3d::Unit(axis));
        const double change = L2Cost(chain.edges, {chain.prior}, turned) - cost;
        // Second order only: a gradient g would change it by about g h.
        EXPECT_GT(change, -1e-10) << "camera " << c << " axis " << axis;
        EXPECT_LT(change, 10.0 * h * h) << "camera " << c << " axis " << axis;
      }
    }
  }
}

TEST(AverageRotations, PriorOffsetAbsorbsABiasThePriorsShare) {
  // Exact edges and three priors 1.5 deg off in the same way: with a shared
  // offset nothing moves and the offset is the bias; without, the chain
  // bends towards them (the gauge cannot move).
  const PriorChain chain = MakePriorChain(1.0);
  const Eigen::Vector3d bias = Eigen::Vector3d(0.5, -1.0, 1.0) * kDeg;
  std::vector<RotationPrior> priors = BiasedPriors(chain, bias);
  RotationAveragingOptions options;
  options.loss = RotationLoss::kL2;
  options.tolerance_deg = 1e-7;
  options.prior_offset_weight = 1e-6;
  StatusOr<RotationAveragingResult> result =
      AverageRotations(chain.edges, priors, chain.truth, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(AngularDistance(result->cam_from_world[c], chain.truth[c]) / kDeg, 1e-3) << c;
  }
  ASSERT_EQ(result->prior_offsets.size(), 1u);
  EXPECT_LT(AngularDistance(result->prior_offsets[0], SO3d::Exp(bias)) / kDeg, 1e-3);
  for (double r : result->prior_residuals_deg) EXPECT_LT(r, 1e-3);

  for (RotationPrior& p : priors) p.offset = -1;
  result = AverageRotations(chain.edges, priors, chain.truth, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_GT(AngularDistance(result->cam_from_world[2], chain.truth[2]) / kDeg, 0.5);
  EXPECT_TRUE(result->prior_offsets.empty());
}

TEST(AverageRotations, PriorOffsetKeepsWhatThePriorsDisagreeOn) {
  // The edge 1 -> 2 is 2 deg off and weak (a fast turn): the biased priors
  // still show that camera 2 is off against cameras 0 and 1, and pull it
  // back to the truth while the offset takes their shared bias.
  PriorChain chain = MakePriorChain(1.0);
  chain.edges[1].j_from_i =
      SO3d::Exp(Eigen::Vector3d(0.0, 2.0 * kDeg, 0.0)) * chain.edges[1].j_from_i;
  chain.edges[1].weight = 1e-3;
  const Eigen::Vector3d bias = Eigen::Vector3d(0.5, -1.0, 1.0) * kDeg;
  RotationAveragingOptions options;
  options.loss = RotationLoss::kL2;
  options.tolerance_deg = 1e-7;
  options.prior_offset_weight = 1e-6;
  std::vector<SO3d> initial = chain.truth;
  initial[2] = chain.edges[1].j_from_i * chain.truth[1];
  ASSERT_GT(AngularDistance(initial[2], chain.truth[2]) / kDeg, 1.9);
  const StatusOr<RotationAveragingResult> result =
      AverageRotations(chain.edges, BiasedPriors(chain, bias), initial, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_LT(AngularDistance(result->cam_from_world[2], chain.truth[2]) / kDeg, 0.01);
  EXPECT_LT(AngularDistance(result->cam_from_world[1], chain.truth[1]) / kDeg, 0.01);
  EXPECT_LT(AngularDistance(result->prior_offsets[0], SO3d::Exp(bias)) / kDeg, 0.01);
}

TEST(AverageRotations, PriorOffsetSolutionIsAStationaryPointOfTheCost) {
  // Two projected priors with different biases, one offset held by its own
  // prior: chain, priors and offset settle on a compromise where no small
  // turn of a camera or of the offset lowers the cost (a numeric check of
  // the offset's Jacobian).
  PriorChain chain = MakePriorChain(1.0);
  RotationPrior other = chain.prior;
  other.camera = 1;
  other.cam_from_world = chain.truth[1] * SO3d::Exp(Eigen::Vector3d(-1.0, 2.0, 0.5) * kDeg);
  chain.prior.offset = 0;
  other.offset = 0;
  const std::vector<RotationPrior> priors = {chain.prior, other};
  RotationAveragingOptions options;
  options.loss = RotationLoss::kL2;
  options.tolerance_deg = 1e-8;
  options.prior_offset_weight = 0.5;
  StatusOr<RotationAveragingResult> result =
      AverageRotations(chain.edges, priors, chain.truth, options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  const std::vector<SO3d>& solution = result->cam_from_world;
  const std::vector<SO3d>& offsets = result->prior_offsets;
  ASSERT_EQ(offsets.size(), 1u);
  EXPECT_GT(offsets[0].Log().norm() / kDeg, 0.5);  // The offset took part of the error.
  const double cost = L2CostWithOffsets(chain.edges, priors, solution, offsets, 0.5);
  const double h = 1e-4;
  for (int c = 1; c < 4; ++c) {  // Cameras 1, 2, then the offset.
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        std::vector<SO3d> turned = solution;
        std::vector<SO3d> turned_offsets = offsets;
        const SO3d turn = SO3d::Exp(sign * h * Eigen::Vector3d::Unit(axis));
        if (c < 3) {
          turned[c] = turned[c] * turn;
        } else {
          turned_offsets[0] = turn * turned_offsets[0];
        }
        const double change =
            L2CostWithOffsets(chain.edges, priors, turned, turned_offsets, 0.5) - cost;
        EXPECT_GT(change, -1e-10) << "variable " << c << " axis " << axis;
        EXPECT_LT(change, 10.0 * h * h) << "variable " << c << " axis " << axis;
      }
    }
  }
}

TEST(AverageRotations, PriorsWithTheRobustLossIgnoreAWrongPrior) {
  // A prior 40 deg off against a chain of exact edges is an outlier for
  // Geman-McClure (sigma 5 deg): the chain stays.
  PriorChain chain = MakePriorChain(1.0);
  chain.prior.cam_from_world = chain.truth[2] * SO3d::Exp(Eigen::Vector3d(40.0 * kDeg, 0, 0));
  chain.prior.axes.setIdentity();
  chain.edges.push_back({0, 2, chain.truth[2] * chain.truth[0].inverse(), 1.0});
  StatusOr<RotationAveragingResult> result =
      AverageRotations(chain.edges, {chain.prior}, chain.truth, {});
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_LT(AngularDistance(result->cam_from_world[2], chain.truth[2]) / kDeg, 1.0);
  EXPECT_GT(result->prior_residuals_deg[0], 39.0);
}

TEST(AverageRotations, RejectsBadPriors) {
  const PriorChain chain = MakePriorChain(1.0);
  RotationPrior bad = chain.prior;
  bad.camera = 3;
  StatusOr<RotationAveragingResult> result = AverageRotations(chain.edges, {bad}, chain.truth, {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("prior 0: camera 3 out of range"), std::string::npos)
      << result.status().message();
  bad = chain.prior;
  bad.weight = 0.0;
  result = AverageRotations(chain.edges, {bad}, chain.truth, {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("weight"), std::string::npos);
  bad = chain.prior;
  bad.offset = -2;
  result = AverageRotations(chain.edges, {bad}, chain.truth, {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("prior 0: offset must be >= -1"), std::string::npos)
      << result.status().message();
}

TEST(AverageRotations, RejectsBadInput) {
  auto make_edge = [](int i, int j) {
    RelativeRotation edge;
    edge.i = i;
    edge.j = j;
    return edge;
  };
  const std::vector<SO3d> four(4);
  const std::vector<RelativeRotation> chain = {make_edge(0, 1), make_edge(1, 2), make_edge(2, 3)};

  std::vector<RelativeRotation> edges = chain;
  edges.push_back(make_edge(2, 4));
  EXPECT_NE(ErrorOf(edges, four).find("edge 3 (2, 4): camera index out of range"),
            std::string::npos);
  edges = chain;
  edges.push_back(make_edge(-1, 2));
  EXPECT_NE(ErrorOf(edges, four).find("out of range"), std::string::npos);
  edges = chain;
  edges.push_back(make_edge(2, 2));
  EXPECT_NE(ErrorOf(edges, four).find("itself"), std::string::npos);
  edges = chain;
  edges[1].weight = 0.0;
  EXPECT_NE(ErrorOf(edges, four).find("edge 1 (1, 2): weight"), std::string::npos);

  // Camera 3 in no edge.
  EXPECT_NE(
      ErrorOf({make_edge(0, 1), make_edge(1, 2)}, four).find("cameras in no edge: 3 (1 in all)"),
      std::string::npos);
  // Two components: {0, 1} and {2, 3}.
  EXPECT_NE(
      ErrorOf({make_edge(0, 1), make_edge(2, 3)}, four)
          .find("disconnected: cameras 2, 3 (2 in all) are not connected to the gauge camera 0"),
      std::string::npos);

  RotationAveragingOptions options;
  options.gauge = 4;
  EXPECT_NE(ErrorOf(chain, four, options).find("gauge camera 4 is out of range"),
            std::string::npos);
  options = {};
  options.robust_sigma_deg = 0.0;
  EXPECT_NE(ErrorOf(chain, four, options).find("options: robust_sigma_deg"), std::string::npos);
  options = {};
  options.max_irls_iterations = -1;
  EXPECT_NE(ErrorOf(chain, four, options).find("max_irls_iterations"), std::string::npos);
  options = {};
  options.max_reseat_rounds = -1;
  EXPECT_NE(ErrorOf(chain, four, options).find("max_reseat_rounds"), std::string::npos);
  options = {};
  options.prior_offset_weight = 0.0;
  EXPECT_NE(ErrorOf(chain, four, options).find("prior_offset_weight must be positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf({}, {}).find("no edges"), std::string::npos);
}

TEST(Baselines, ExactOnNoiseFreeGraphs) {
  const SyntheticViewGraph graph = MakeGraph(100, 0.0, 0.0);
  StatusOr<std::vector<SO3d>> tree = SpanningTreeRotations(graph.edges, 100, 0);
  ASSERT_TRUE(tree.ok());
  EXPECT_LT(AlignedRotationErrors(*tree, graph.cam_from_world).max_deg, 1e-6);
  StatusOr<std::vector<SO3d>> chordal = ChordalL2Rotations(graph.edges, 100, 0);
  ASSERT_TRUE(chordal.ok());
  EXPECT_LT(AlignedRotationErrors(*chordal, graph.cam_from_world).max_deg, 1e-6);
  StatusOr<CeresRotationAveragingResult> ceres =
      CeresRobustRotations(graph.edges, Perturbed(graph.cam_from_world, 10.0, 0, 4), {});
  ASSERT_TRUE(ceres.ok()) << ceres.status().ToString();
  EXPECT_LT(AlignedRotationErrors(ceres->cam_from_world, graph.cam_from_world).max_deg, 1e-4);
  // The residuals of the truth are zero.
  for (double r : RelativeRotationResidualsDeg(graph.edges, graph.cam_from_world)) {
    EXPECT_LT(r, 1e-6);
  }
}

TEST(Baselines, CeresMatchesOursWithoutOutliers) {
  const SyntheticViewGraph graph = MakeGraph(150, 2.0, 0.0, 21);
  const RotationErrorStats ours =
      AlignedRotationErrors(Average(graph.edges, {}).cam_from_world, graph.cam_from_world);
  StatusOr<std::vector<SO3d>> start = SpanningTreeRotations(graph.edges, 150, 0);
  ASSERT_TRUE(start.ok());
  StatusOr<CeresRotationAveragingResult> ceres = CeresRobustRotations(graph.edges, *start, {});
  ASSERT_TRUE(ceres.ok());
  const RotationErrorStats theirs =
      AlignedRotationErrors(ceres->cam_from_world, graph.cam_from_world);
  EXPECT_NEAR(theirs.median_deg, ours.median_deg, 0.2 * ours.median_deg);
  EXPECT_FALSE(CeresRobustRotations({}, {SO3d(), SO3d()}, {}).ok());
}

}  // namespace
}  // namespace ego
