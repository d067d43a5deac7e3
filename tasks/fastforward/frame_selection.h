#pragma once

// Frame selection for a smooth fast-forward of egocentric video, from its
// egomotion.
//
// EgoSampling (Poleg et al., CVPR 2015): a node a frame, an edge i -> j for
// 1 <= j - i <= tau, a source joined to the first frames and a sink to the
// last ones; the output is the cheapest source-to-sink path. Poleg et al. get
// the focus of expansion from optical flow; Patra et al. (WACV 2017, 5.3)
// take it from the egomotion instead, as we do: the epipole of the relative
// pose (i, j) is where the direction of travel cam_i -> cam_j appears in the
// image. The costs of an edge, each scale-free and about 0 to 1:
//
//   F(i, j) = |e(i, j) - c| / (half diagonal), capped at 1   (forward-looking frames)
//             e: the epipole, the mean of its positions in frames i and j; c: the centre.
//             Without translation (standing still) the epipole is undefined and
//             F is the displacement of the image centre under the rotation alone.
//   R(i, j) = angle(R_i^-1 R_j) / atan(half diagonal / f)    (the rotation between them)
//   V(i, j) = ln((j - i) / v)^2                               (speed-up v)
//   A(i, j) = L1 distance of the colour histograms / 2 per channel, in [0, 1]
//   D(h, i, j) = |e_i(h, i) - e_j(i, j)| / (half diagonal), capped at 1
//             e_b(a, b): the epipole of (a, b) in frame b, where the direction of
//             travel appears on the screen of the output frame b. D is the jump
//             of the focus of expansion between consecutive output frames.
//
// First order:  cost(i, j) = λ_s F + λ_r R + λ_v V + λ_a A + μ, a shortest path
//               over the DAG in O(N τ).
// Second order: cost(h, i, j) = λ_s D(h, i, j) + λ_f F + λ_r R + λ_v V + λ_a A + μ,
//               by dynamic programming over the pairs (i, j) in O(N τ²). This
//               is Poleg et al.'s "shakiness" (second order) and "forwardness"
//               (first order) split, with their weights λ_s = 1000, λ_v = 200,
//               λ_a = 3, λ_f = 5. R is ours (λ_r = 10000): the rotation of the
//               egomotion is what shakes the output, and the epipole terms do
//               not see the roll nor the turns of a head sweep while walking.
//
// μ, the same for every edge, holds the speed-up: the number of edges of the
// cheapest path falls as μ rises (μ is the Lagrange multiplier of a bound on
// it), and μ is searched (regula falsi; first order, then second order from
// there) until the achieved speed-up is within 3% of v; a second-order
// search that ends farther off than the first-order path keeps that path.
// V alone cannot hold the speed without pulling every step to v: a path
// that skips a glance or a sweep's turn in one long step and takes shorter
// ones elsewhere is what halves the shakiness. V is symmetric in the ratio
// (a step of v/2 costs as much as one of 2 v), so that a negative μ does not
// make single-frame steps cheap. τ is 4 v by default: longer steps reach
// over the turns of slow sweeps.
//
// Hyperlapse (Joshi et al., SIGGRAPH 2015), by the same pair DP:
//   C(i, j) = C_m(i, j) + λ_s min(((j - i) - v)^2, τ_s),
//   cost(h, i, j) = C(i, j) + λ_a min(((j - i) - (i - h))^2, τ_a),
// with C_m the motion of the image centre under the rotation between the two
// frames, in pixels of the source video, and γ (default λ_s τ_s) when that
// motion leaves the image (no overlap). λ_s 200, λ_a 80, τ_s = τ_a = 200,
// edges up to a window w = 32 frames (at least 2 v).
//
// The trajectory is monocular, so its scale is arbitrary: only the
// directions of the translations enter the costs, and "no translation" is
// judged against the median frame-to-frame step of the trajectory itself.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "core/base/status.h"
#include "core/geometry/se3.h"

namespace ego {

enum class FastForwardMethod { kEgoSampling, kHyperlapse, kUniform };

// "egosampling", "hyperlapse", "uniform".
const char* FastForwardMethodName(FastForwardMethod method);
std::optional<FastForwardMethod> ParseFastForwardMethod(std::string_view name);

// Per-channel colour histograms (one channel for grey images), each channel
// normalised to sum 1.
struct ColorHistogram {
  static constexpr int kBins = 16;
  int channels = 0;
  std::array<float, 3 * kBins> probability{};
};

// Of a CV_8UC3 or CV_8UC1 image, sampling every `step`-th pixel in x and y.
ColorHistogram ComputeColorHistogram(const cv::Mat& image, int step = 4);

// Sum of |p - q| over the bins, / (2 * channels): 0 for equal, 1 for disjoint.
double HistogramDistance(const ColorHistogram& a, const ColorHistogram& b);

// The pinhole intrinsics the epipoles are measured with: those of the video's
// calibration (its fx, fy and size; the lens distortion does not enter).
struct ImageGeometry {
  int width = 0;  // [px]
  int height = 0;
  double fx = 0.0;  // [px]
  double fy = 0.0;

  double half_diagonal() const;
  Status Validate() const;
};

// What the selection sees of a video: one entry a frame that has a pose.
struct FastForwardInput {
  std::vector<int64_t> frame_indices;      // Source frame indices, strictly increasing.
  std::vector<SE3d> world_from_cam;        // One a frame.
  std::vector<bool> pose_valid;            // Empty, or one a frame: false for a lost pose,
                                           // whose geometric costs are neutral (0.5).
  std::vector<ColorHistogram> histograms;  // Empty (no appearance cost), or one a frame.
  ImageGeometry geometry;
};

struct EgoSamplingOptions {
  bool second_order = true;          // Pair DP with the epipole change; else the DAG path.
  double shakiness_weight = 1000.0;  // λ_s: of F (first order) or of D (second order).
  double velocity_weight = 200.0;    // λ_v (Poleg et al.'s 200; docs/fastforward.md)
  double appearance_weight = 3.0;    // λ_a
  double forwardness_weight = 5.0;   // λ_f, second order only.
  // λ_r of R(i, j): the angle of the rotation between frames i and j over
  // the half-diagonal field of view atan(half diagonal / f). Not in Poleg et
  // al. (0 turns it off): with a trajectory the rotation between two frames
  // is known directly, and it is what shakes the output.
  double rotation_weight = 10000.0;
  // Speed control: a cost added to every edge, searched so that the achieved
  // speed-up is within this fraction of the request (0: no control, the
  // velocity term alone holds the speed).
  double speed_tolerance = 0.03;
  int max_second_order_solves = 8;  // Of the speed control's search, second order.
  double max_skip_factor = 4.0;     // τ = ceil(max_skip_factor * speed-up) frames.
  // A step whose translation is shorter than this fraction of the median
  // frame-to-frame step (times its frame count) has no usable epipole.
  double min_translation_fraction = 0.3;
};

struct HyperlapseOptions {
  double velocity_weight = 200.0;     // λ_s
  double acceleration_weight = 80.0;  // λ_a
  double velocity_cap = 200.0;        // τ_s [frames²]
  double acceleration_cap = 200.0;    // τ_a [frames²]
  int window = 32;                    // w: longest step [frames]; at least 2 v is used.
  // γ: the matching cost of two frames that do not overlap [px]; 0 means
  // λ_s τ_s, the worst velocity cost, so that no speed change is too dear to
  // avoid them.
  double no_overlap_cost = 0.0;
};

struct FastForwardOptions {
  FastForwardMethod method = FastForwardMethod::kEgoSampling;
  double speedup = 10.0;  // v: source frames an output frame, > 1.
  // The path may start at any of the first `endpoint_frames` frames and end
  // at any of the last ones (Joshi et al.'s g); 0 means round(v) frames.
  int endpoint_frames = 0;
  EgoSamplingOptions egosampling;
  HyperlapseOptions hyperlapse;

  Status Validate() const;
};

struct FastForwardSummary {
  std::string method;
  int64_t frames = 0;  // Nodes of the graph.
  int64_t edges = 0;
  int max_skip = 0;  // τ [frames].
  int64_t selected = 0;
  double achieved_speedup = 0.0;  // (last - first) / (selected - 1), in source frames.
  double total_cost = 0.0;        // Of the selected path, without the speed offset.
  double speed_offset = 0.0;      // EgoSampling: the cost added to every edge to hold the speed.
  int solves = 0;                 // EgoSampling: shortest-path solves of the speed control.
  double cost_time_s = 0.0;       // Edge costs.
  double solve_time_s = 0.0;

  std::string BriefReport() const;
};

// The selected source frame indices, increasing. Fails on bad options or an
// input of inconsistent sizes; an input of one frame selects it.
StatusOr<std::vector<int64_t>> SelectFrames(const FastForwardInput& input,
                                            const FastForwardOptions& options,
                                            FastForwardSummary* summary = nullptr);

// --- The solvers, on node indices 0..n-1 -----------------------------------

// Edge costs of a graph with edges i -> i + s, 1 <= s <= max_skip:
// cost(i, s) at [i * max_skip + s - 1]; +inf for an edge that is not there.
struct EdgeCostTable {
  int n = 0;
  int max_skip = 0;
  std::vector<double> cost;

  EdgeCostTable(int n_nodes, int skip);
  double& at(int i, int s) { return cost[static_cast<size_t>(i) * max_skip + (s - 1)]; }
  double at(int i, int s) const { return cost[static_cast<size_t>(i) * max_skip + (s - 1)]; }
};

// The cheapest path from a node in [0, start_nodes) to one in
// [n - end_nodes, n), a source and sink joined to them at no cost. O(n τ).
// Returns the node indices; empty when no path exists.
std::vector<int> ShortestPathFirstOrder(const EdgeCostTable& edges, int start_nodes, int end_nodes,
                                        double* total_cost = nullptr);

// The same with a cost on each pair of consecutive edges h -> i -> j:
// pair_cost(h, i, j) is added to the path's cost. O(n τ²). A path of a single
// edge has no pair.
template <typename PairCost>
std::vector<int> ShortestPathSecondOrder(const EdgeCostTable& edges, int start_nodes, int end_nodes,
                                         const PairCost& pair_cost, double* total_cost = nullptr);

}  // namespace ego

#include "tasks/fastforward/frame_selection_inl.h"
