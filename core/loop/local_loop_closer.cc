#include "core/loop/local_loop_closer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/base/logging.h"
#include "core/base/math.h"
#include "core/base/timing.h"

namespace ego {
namespace {

constexpr double kDegree = DegToRad(1.0);

// Angle between the optical axes of two cameras [deg].
double ViewAngleDeg(const SO3d& world_from_a, const SO3d& world_from_b) {
  const Eigen::Vector3d a = world_from_a * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d b = world_from_b * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) / kDegree;
}

double InverseVariance(double sigma_deg) { return 1.0 / (sigma_deg * sigma_deg); }

}  // namespace

Status LoopClosureOptions::Validate() const {
  const auto fail = [](const char* message) {
    return InvalidArgumentError(std::string("loop closure: ") + message);
  };
  if (!(window_s > 0.0)) return fail("window_s must be > 0");
  if (!(min_loop_gap_s >= 0.0)) return fail("min_loop_gap_s must be >= 0");
  if (min_loop_gap_s >= window_s) return fail("min_loop_gap_s must be below window_s");
  if (!(averaging_window_s >= window_s)) return fail("averaging_window_s must be >= window_s");
  if (!(max_view_angle_deg > 0.0)) return fail("max_view_angle_deg must be > 0");
  if (!(max_histogram_kl > 0.0)) return fail("max_histogram_kl must be > 0");
  if (max_loop_candidates < 0) return fail("max_loop_candidates must be >= 0");
  if (!(max_disagreement_deg > 0.0)) return fail("max_disagreement_deg must be > 0");
  if (!(odometry_sigma_deg >= 0.0)) return fail("odometry_sigma_deg must be >= 0");
  if (!(odometry_sigma_per_deg >= 0.0)) return fail("odometry_sigma_per_deg must be >= 0");
  if (!(fast_turn_sigma_per_deg >= 0.0)) return fail("fast_turn_sigma_per_deg must be >= 0");
  if (!(fast_turn_deg_per_s > 0.0)) return fail("fast_turn_deg_per_s must be > 0");
  if (!(min_2d_sigma_deg > 0.0)) return fail("min_2d_sigma_deg must be > 0");
  if (!(direct_loop_sigma_deg > 0.0)) return fail("direct_loop_sigma_deg must be > 0");
  if (!(direct_loop_sigma_per_deg >= 0.0)) return fail("direct_loop_sigma_per_deg must be >= 0");
  if (!(max_loop_sigmas > 0.0)) return fail("max_loop_sigmas must be > 0");
  if (!(min_chain_to_loop_variance >= 0.0)) return fail("min_chain_to_loop_variance must be >= 0");
  if (!(floor_prior_sigma_deg > 0.0)) return fail("floor_prior_sigma_deg must be > 0");
  if (!(edges_prior_sigma_deg > 0.0)) return fail("edges_prior_sigma_deg must be > 0");
  if (!(prior_offset_sigma_deg > 0.0)) return fail("prior_offset_sigma_deg must be > 0");
  if (!(gauge_sigma_deg >= 0.0)) return fail("gauge_sigma_deg must be >= 0");
  EGO_RETURN_IF_ERROR(pairwise.Validate());
  return averaging.Validate();
}

LocalLoopCloser::LocalLoopCloser(const LoopClosureOptions& options, const PinholeCamera& camera)
    : options_(options), camera_(camera) {}

void LocalLoopCloser::Reset() {
  nodes_.clear();
  edges_.clear();
}

double LocalLoopCloser::ChainVariance(int old_id, double new_chain_variance) const {
  const Node* old = Find(old_id);
  return old == nullptr ? new_chain_variance : new_chain_variance - old->chain_variance;
}

bool LocalLoopCloser::ChainHasAbsoluteCorrection(int old_id) const {
  bool after = false;
  for (const Node& node : nodes_) {
    if (after && node.absolutely_corrected) return true;
    if (node.id == old_id) after = true;
  }
  return false;
}

const LocalLoopCloser::Node* LocalLoopCloser::Find(int id) const {
  for (const Node& node : nodes_) {
    if (node.id == id) return &node;
  }
  return nullptr;
}

std::optional<SO3d> LocalLoopCloser::Measure(const Node& from, const Node& to, double* sigma_deg) {
  const StatusOr<PairwiseRotation> measured =
      EstimatePairwiseRotation(from.features, to.features, camera_, options_.pairwise);
  if (!measured.ok()) {
    ++stats_.rejected;
    EGO_LOG(kDebug) << "keyframes " << from.id << " -> " << to.id
                    << ": no 2D rotation: " << measured.status().message();
    return std::nullopt;
  }
  // cam_to_from_cam_from by the odometry, to check the measurement against.
  const SO3d odometry = to.world_from_keyframe.inverse() * from.world_from_keyframe;
  const double disagreement_deg = AngularDistance(measured->b_from_a, odometry) / kDegree;
  EGO_LOG(kDebug) << "keyframes " << from.id << " -> " << to.id << ": 2D rotation "
                  << measured->b_from_a.Log().norm() / kDegree << " deg ["
                  << measured->b_from_a.Log().transpose() << "], " << measured->inliers << "/"
                  << measured->matches << " inliers, sigma " << measured->sigma_deg << " deg, "
                  << PairwiseModelName(measured->model) << ", " << disagreement_deg
                  << " deg from the odometry";
  if (disagreement_deg > options_.max_disagreement_deg) {
    ++stats_.rejected;
    return std::nullopt;
  }
  *sigma_deg = std::max(options_.sigma_2d_factor * measured->sigma_deg, options_.min_2d_sigma_deg);
  return measured->b_from_a;
}

bool LocalLoopCloser::AddAbsoluteReference(int id, const AbsoluteReference& reference) {
  for (Node& node : nodes_) {
    if (node.id == id) {
      node.absolute.push_back(reference);
      return true;
    }
  }
  return false;
}

std::optional<LocalLoopCloser::Correction> LocalLoopCloser::AddKeyframe(
    int id, double timestamp_s, const cv::Mat& image, const IntensityHistogram& histogram,
    const SO3d& world_from_keyframe, std::optional<int> parent_id, const LoopMeasurer& measure_loop,
    bool absolutely_corrected, const std::vector<AbsoluteReference>& references) {
  const auto start = std::chrono::steady_clock::now();
  ++stats_.keyframes;
  if (!parent_id || Find(*parent_id) == nullptr) Reset();
  DropOldKeyframes(timestamp_s);
  // The parent may just have left the window: then the chain restarts here.
  const Node* parent = parent_id ? Find(*parent_id) : nullptr;
  if (parent == nullptr) Reset();

  Node node{id, timestamp_s, {}, histogram, world_from_keyframe};
  node.absolutely_corrected = absolutely_corrected;
  node.absolute = references;
  // Averaging runs when a loop closes: without either, 2D rotations are not needed.
  const bool measure = options_.detect_loops && options_.average_rotations;
  const bool use_2d = measure && (options_.loop_2d || options_.consecutive_edges);
  if (use_2d) node.features = ExtractPairwiseFeatures(image, options_.pairwise);
  if (parent != nullptr) AddOdometryEdges(*parent, use_2d, &node);

  int loops = 0;
  int significant = 0;  // Loops that show drift.
  if (measure && options_.max_loop_candidates > 0) {
    for (const Node* candidate : LoopCandidates(node)) {
      ++stats_.candidates;
      const std::optional<Measurement> measured = MeasureLoop(*candidate, node, measure_loop);
      if (!measured) continue;
      bool shows_drift = false;
      if (!AddLoopEdge(*candidate, node, *measured, &shows_drift)) continue;
      ++loops;
      if (shows_drift) ++significant;
    }
  }
  nodes_.push_back(std::move(node));

  std::optional<Correction> correction;
  if (significant > 0 && options_.average_rotations) correction = Average(loops);
  stats_.time_s += SecondsSince(start);
  return correction;
}

void LocalLoopCloser::DropOldKeyframes(double timestamp_s) {
  // Keyframes older than the averaging window leave it, with their edges;
  // those older than the loop window keep no features.
  while (!nodes_.empty() &&
         nodes_.front().timestamp_s < timestamp_s - options_.averaging_window_s) {
    const int old = nodes_.front().id;
    nodes_.pop_front();
    edges_.erase(std::remove_if(edges_.begin(), edges_.end(),
                                [old](const Edge& e) { return e.from == old || e.to == old; }),
                 edges_.end());
  }
  for (Node& old : nodes_) {
    if (old.timestamp_s >= timestamp_s - options_.window_s) break;
    old.features = PairwiseFeatures{};
  }
}

void LocalLoopCloser::AddOdometryEdges(const Node& parent, bool use_2d, Node* node) {
  // The odometry's relative rotation, always; the 2D one when it agrees.
  const SO3d odometry = node->world_from_keyframe.inverse() * parent.world_from_keyframe;
  const double angle_deg = odometry.Log().norm() / kDegree;
  const double seconds = node->timestamp_s - parent.timestamp_s;
  const bool fast = seconds > 0.0 && angle_deg > options_.fast_turn_deg_per_s * seconds;
  const double turn_sigma_deg =
      (fast ? options_.fast_turn_sigma_per_deg : options_.odometry_sigma_per_deg) * angle_deg;
  const double variance =
      options_.odometry_sigma_deg * options_.odometry_sigma_deg + turn_sigma_deg * turn_sigma_deg;
  node->chain_variance = parent.chain_variance + variance;
  if (options_.odometry_sigma_deg > 0.0) {
    edges_.push_back({parent.id, node->id, odometry, 1.0 / variance});
  }
  double sigma_deg = 0.0;
  if (options_.consecutive_edges && use_2d) {
    if (const std::optional<SO3d> measured = Measure(parent, *node, &sigma_deg)) {
      edges_.push_back({parent.id, node->id, *measured, InverseVariance(sigma_deg)});
      ++stats_.consecutive_edges;
    }
  }
}

std::vector<const LocalLoopCloser::Node*> LocalLoopCloser::LoopCandidates(const Node& node) const {
  struct Candidate {
    double angle_deg;
    const Node* node;
  };
  std::vector<Candidate> candidates;
  const double timestamp_s = node.timestamp_s;
  for (const Node& old : nodes_) {
    if (old.timestamp_s > timestamp_s - options_.min_loop_gap_s ||
        old.timestamp_s < timestamp_s - options_.window_s) {
      continue;
    }
    if (options_.keep_absolute_corrections && !options_.absolute_priors &&
        (node.absolutely_corrected || ChainHasAbsoluteCorrection(old.id))) {
      continue;
    }
    const double angle_deg = ViewAngleDeg(old.world_from_keyframe, node.world_from_keyframe);
    if (angle_deg > options_.max_view_angle_deg) continue;
    if (SymmetricKlDivergence(old.histogram, node.histogram) > options_.max_histogram_kl) {
      continue;
    }
    candidates.push_back({angle_deg, &old});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.angle_deg < b.angle_deg; });
  if (static_cast<int>(candidates.size()) > options_.max_loop_candidates) {
    candidates.resize(static_cast<size_t>(options_.max_loop_candidates));
  }
  std::vector<const Node*> nodes;
  nodes.reserve(candidates.size());
  for (const Candidate& candidate : candidates) nodes.push_back(candidate.node);
  return nodes;
}

std::optional<LocalLoopCloser::Measurement> LocalLoopCloser::MeasureLoop(
    const Node& old, const Node& node, const LoopMeasurer& measure_loop) {
  std::optional<Measurement> measured;
  if (measure_loop) measured = measure_loop(old.id);
  if (measured) {
    const SO3d odometry = node.world_from_keyframe.inverse() * old.world_from_keyframe;
    const double disagreement_deg = AngularDistance(measured->to_from_from, odometry) / kDegree;
    EGO_LOG(kDebug) << "keyframes " << old.id << " -> " << node.id << ": direct loop ["
                    << measured->to_from_from.Log().transpose() << "], " << disagreement_deg
                    << " deg from the odometry";
    if (disagreement_deg > options_.max_disagreement_deg) {
      ++stats_.rejected;
      measured.reset();
    }
  } else if (options_.loop_2d) {
    double sigma_deg = 0.0;
    if (const std::optional<SO3d> rotation = Measure(old, node, &sigma_deg)) {
      measured = Measurement{*rotation, sigma_deg};
    }
  }
  return measured;
}

bool LocalLoopCloser::AddLoopEdge(const Node& old, const Node& node, const Measurement& measured,
                                  bool* shows_drift) {
  const SO3d odometry = node.world_from_keyframe.inverse() * old.world_from_keyframe;
  const double disagreement_deg = AngularDistance(measured.to_from_from, odometry) / kDegree;
  const double chain_variance = ChainVariance(old.id, node.chain_variance);
  const double loop_variance = measured.sigma_deg * measured.sigma_deg;
  const double expected_deg = std::sqrt(chain_variance + loop_variance);
  EGO_LOG(kDebug) << "keyframes " << old.id << " -> " << node.id << ": loop " << disagreement_deg
                  << " deg from the odometry, chain sigma " << std::sqrt(chain_variance)
                  << " deg, loop sigma " << measured.sigma_deg << " deg";
  // A loop that disagrees more than both sigmas explain is a wrong
  // measurement, not drift.
  if (disagreement_deg > options_.max_loop_sigmas * expected_deg) {
    ++stats_.rejected;
    return false;
  }
  edges_.push_back({old.id, node.id, measured.to_from_from, 1.0 / loop_variance});
  ++stats_.loops;
  *shows_drift = chain_variance >= options_.min_chain_to_loop_variance * loop_variance;
  return true;
}

std::optional<LocalLoopCloser::Correction> LocalLoopCloser::Average(int loops) {
  // Cameras are the window's keyframes, oldest first (the gauge); the
  // averaging works on cam_from_world. With a soft gauge, camera 0 is a
  // fixed copy of the oldest keyframe, joined to it by an edge of
  // gauge_sigma_deg, and the keyframes follow from camera 1.
  const int first = options_.gauge_sigma_deg > 0.0 ? 1 : 0;
  std::vector<SO3d> initial;
  initial.reserve(nodes_.size() + 1);
  if (first == 1) initial.push_back(nodes_.front().world_from_keyframe.inverse());
  for (const Node& node : nodes_) initial.push_back(node.world_from_keyframe.inverse());
  auto index_of = [this, first](int id) {
    for (size_t k = 0; k < nodes_.size(); ++k) {
      if (nodes_[k].id == id) return static_cast<int>(k) + first;
    }
    return -1;
  };
  std::vector<RelativeRotation> edges;
  edges.reserve(edges_.size() + 1);
  if (first == 1) {
    edges.push_back({0, 1, SO3d(), InverseVariance(options_.gauge_sigma_deg)});
  }
  for (const Edge& e : edges_) {
    const int i = index_of(e.from);
    const int j = index_of(e.to);
    if (i < 0 || j < 0) continue;
    RelativeRotation edge;
    edge.i = i;
    edge.j = j;
    edge.j_from_i = e.to_from_from;
    edge.weight = e.weight;
    edges.push_back(edge);
  }
  std::vector<RotationPrior> priors;
  if (options_.absolute_priors) {
    // A fixed gauge's priors inform only their offsets.
    for (size_t k = options_.prior_offsets || first == 1 ? 0 : 1; k < nodes_.size(); ++k) {
      for (const AbsoluteReference& reference : nodes_[k].absolute) {
        priors.push_back({static_cast<int>(k) + first, reference.world_from_keyframe.inverse(),
                          reference.axes, InverseVariance(reference.sigma_deg),
                          options_.prior_offsets ? reference.group : -1});
      }
    }
  }
  RotationAveragingOptions averaging = options_.averaging;
  averaging.gauge = 0;
  averaging.prior_offset_weight = InverseVariance(options_.prior_offset_sigma_deg);
  const StatusOr<RotationAveragingResult> result =
      AverageRotations(edges, priors, initial, averaging);
  if (!result.ok()) {
    EGO_LOG(kDebug) << "rotation averaging over " << nodes_.size()
                    << " keyframes failed: " << result.status().message();
    return std::nullopt;
  }
  Correction correction;
  correction.loops = loops;
  double largest_deg = 0.0;
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const SO3d world_from_keyframe = result->cam_from_world[k + first].inverse();
    largest_deg = std::max(
        largest_deg, AngularDistance(world_from_keyframe, nodes_[k].world_from_keyframe) / kDegree);
    nodes_[k].world_from_keyframe = world_from_keyframe;
    correction.world_from_keyframe.push_back({nodes_[k].id, world_from_keyframe});
  }
  ++stats_.averagings;
  stats_.edges_used += static_cast<int>(edges.size());
  stats_.max_correction_deg = std::max(stats_.max_correction_deg, largest_deg);
  EGO_LOG(kDebug) << "rotation averaging: " << nodes_.size() << " keyframes, " << edges.size()
                  << " edges (" << loops << " new loops), " << priors.size()
                  << " absolute priors; largest change " << largest_deg << " deg; "
                  << result->summary.BriefReport();
  return correction;
}

}  // namespace ego
