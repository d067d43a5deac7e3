#include "tasks/common/temporal_smoothing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace ego {

Status TwoStateSmoothingOptions::Validate() const {
  if (!(switch_probability > 0.0 && switch_probability < 0.5)) {
    return InvalidArgumentError("switch_probability must be in (0, 0.5)");
  }
  if (!(probability_floor > 0.0 && probability_floor < 0.5)) {
    return InvalidArgumentError("probability_floor must be in (0, 0.5)");
  }
  return Status::Ok();
}

Status BoundaryRefinementOptions::Validate() const {
  if (search_frames < 0) return InvalidArgumentError("boundary search_frames must not be negative");
  if (fit_frames < 2) return InvalidArgumentError("boundary fit_frames must be at least 2");
  return Status::Ok();
}

namespace {

constexpr double kSteeper = 1.25;

// Least-squares fit of y = a + s_left * min(t - b, 0) + s_right * max(t - b, 0)
// over frames [first, last]; the sum of squared residuals and the slopes.
struct HingeFit {
  double cost = 0.0;
  double slope_left = 0.0;
  double slope_right = 0.0;
  bool ok = false;
};

HingeFit FitHinge(const std::vector<double>& x, const std::vector<double>& y, int first, int last,
                  int b) {
  // Normal equations of the three unknowns (a, s_left, s_right).
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d aty = Eigen::Vector3d::Zero();
  for (int t = first; t <= last; ++t) {
    const Eigen::Vector3d row(1.0, std::min(x[t] - x[b], 0.0), std::max(x[t] - x[b], 0.0));
    ata += row * row.transpose();
    aty += row * y[t];
  }
  HingeFit fit;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return fit;
  const Eigen::Vector3d p = ldlt.solve(aty);
  for (int t = first; t <= last; ++t) {
    const double r =
        p[0] + p[1] * std::min(x[t] - x[b], 0.0) + p[2] * std::max(x[t] - x[b], 0.0) - y[t];
    fit.cost += r * r;
  }
  fit.slope_left = p[1];
  fit.slope_right = p[2];
  fit.ok = std::isfinite(fit.cost);
  return fit;
}

}  // namespace

std::vector<int> RefineBoundariesAtBends(const std::vector<int>& labels,
                                         const std::vector<double>& curve,
                                         const BoundaryRefinementOptions& options,
                                         const std::vector<double>& abscissa) {
  const int n = static_cast<int>(labels.size());
  if (options.search_frames <= 0 || static_cast<int>(curve.size()) != n || n < 4) return labels;
  std::vector<double> x = abscissa;
  if (static_cast<int>(x.size()) != n) {
    x.resize(n);
    for (int i = 0; i < n; ++i) x[i] = i;
  }
  // Changes of label: labels[c - 1] != labels[c].
  std::vector<int> changes;
  for (int i = 1; i < n; ++i) {
    if (labels[i] != labels[i - 1]) changes.push_back(i);
  }
  std::vector<int> moved = changes;
  for (size_t k = 0; k < changes.size(); ++k) {
    const int c = changes[k];
    // Stay within the neighbouring segments' middles, so that boundaries
    // cannot cross and each fit sees one bend.
    const int low = k > 0 ? (changes[k - 1] + c) / 2 + 1 : 0;
    const int high = k + 1 < changes.size() ? (c + changes[k + 1]) / 2 - 1 : n - 1;
    const int first = std::max(low, c - options.search_frames - options.fit_frames);
    const int last = std::min(high, c + options.search_frames + options.fit_frames);
    const bool class1_right = labels[c] == 1;
    double best = std::numeric_limits<double>::infinity();
    int best_b = c;
    for (int b = std::max(first + 2, c - options.search_frames);
         b <= std::min(last - 2, c + options.search_frames); ++b) {
      const HingeFit fit = FitHinge(x, curve, first, last, b);
      if (!fit.ok) continue;
      const double steep1 = std::abs(class1_right ? fit.slope_right : fit.slope_left);
      const double steep0 = std::abs(class1_right ? fit.slope_left : fit.slope_right);
      // Clearly steeper: a straight curve (no bend anywhere) moves nothing.
      if (!(steep1 > kSteeper * steep0 + 1e-12)) continue;
      // Ties (frames at one distance: standing) go to the frame nearest the
      // smoothed change.
      if (fit.cost < best - 1e-12 ||
          (fit.cost <= best + 1e-12 && std::abs(b - c) < std::abs(best_b - c))) {
        best = std::min(best, fit.cost);
        best_b = b;
      }
    }
    moved[k] = best_b;
  }
  // Relabel: each segment runs from its (moved) start to the next one.
  std::vector<int> refined(n);
  int start = 0;
  for (size_t k = 0; k <= moved.size(); ++k) {
    const int end = k < moved.size() ? moved[k] : n;
    const int label = k == 0 ? labels[0] : labels[changes[k - 1]];
    for (int i = start; i < end; ++i) refined[i] = label;
    start = std::max(start, end);
  }
  return refined;
}

std::vector<int> SmoothTwoStateViterbi(const std::vector<double>& probability_class1,
                                       const TwoStateSmoothingOptions& options) {
  const size_t n = probability_class1.size();
  std::vector<int> labels(n, 0);
  if (n == 0) return labels;
  const double log_stay = std::log1p(-options.switch_probability);
  const double log_switch = std::log(options.switch_probability);
  auto log_emission = [&](size_t i, int state) {
    const double p1 = std::clamp(probability_class1[i], options.probability_floor,
                                 1.0 - options.probability_floor);
    return std::log(state == 1 ? p1 : 1.0 - p1);
  };
  // score[s]: best log-probability of a path ending in state s; from[i][s]
  // the state at i - 1 on that path.
  double score[2] = {log_emission(0, 0), log_emission(0, 1)};
  std::vector<std::array<unsigned char, 2>> from(n, {0, 0});
  for (size_t i = 1; i < n; ++i) {
    double next[2];
    for (int s = 0; s < 2; ++s) {
      const double stay = score[s] + log_stay;
      const double change = score[1 - s] + log_switch;
      from[i][s] = static_cast<unsigned char>(stay >= change ? s : 1 - s);
      next[s] = std::max(stay, change) + log_emission(i, s);
    }
    score[0] = next[0];
    score[1] = next[1];
  }
  int state = score[1] > score[0] ? 1 : 0;
  for (size_t i = n; i-- > 0;) {
    labels[i] = state;
    state = from[i][state];
  }
  return labels;
}

}  // namespace ego
