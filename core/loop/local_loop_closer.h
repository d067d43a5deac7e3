#pragma once

#include <opencv2/core.hpp>

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/so3.h"
#include "core/image/histogram.h"
#include "core/loop/pairwise_rotation.h"
#include "core/rotavg/rotation_averaging.h"

namespace ego {

// Short local loop closures with rotation averaging (Patra et al. 2017,
// section 4). The head sweeps left and right, so a new keyframe often looks
// the way a keyframe of a few seconds ago did. Such pairs, and every pair of
// consecutive keyframes, get a depth-free relative rotation from image
// correspondences (EstimatePairwiseRotation); together with the odometry's
// own relative rotations they form a view graph over the keyframes of the
// last `averaging_window_s` seconds (loops are searched over the last
// `window_s`), whose absolute rotations are re-estimated by robust rotation
// averaging (AverageRotations) whenever a loop closes. The oldest keyframe
// of the window holds the gauge, so the correction never moves what lies
// before the window.
struct LoopClosureOptions {
  // Search for loops (--no-loop-closure turns it off) and average the
  // window's rotations when one closes (--no-rotation-averaging). Default
  // on: the corrections follow the odometry's own uncertainty. Turn off to
  // see the odometry alone.
  bool detect_loops = true;
  bool average_rotations = true;
  // Loops over a keyframe whose rotation an absolute reference corrected
  // are not used (AddKeyframe), unless absolute_priors is on. Default on.
  bool keep_absolute_corrections = true;
  // The absolute references' measurements of keyframe rotations
  // (AddAbsoluteReference: the floor's tilt, a Manhattan frame, whether or
  // not they led to a correction) enter the averaging as priors
  // (RotationPrior), and loops may cross corrected keyframes. Default on;
  // off leaves the averaging to the edges alone.
  bool absolute_priors = true;
  // The priors' sigmas [deg]: a floor's tilt (noisy, with errors that repeat
  // from keyframe to keyframe: default 3) and a Manhattan frame (default
  // 0.3). Lower a sigma to let that reference pull the window harder.
  double floor_prior_sigma_deg = 3.0;
  double edges_prior_sigma_deg = 0.3;
  // The references of one kind share an unknown bias over a window, which
  // the averaging estimates (RotationPrior::offset) with the sigma
  // prior_offset_sigma_deg [deg]: what they all agree on moves the
  // keyframes only as far as that sigma lets it; how they differ along the
  // window moves them fully. Default off: with the 30 s window the offsets
  // keep out what the edges know absolutely. Turn on when a reference is
  // biased over a whole window.
  bool prior_offsets = false;
  double prior_offset_sigma_deg = 0.5;
  // Depth-free 2D rotations (EstimatePairwiseRotation) for loops that the
  // engine's measurement does not give (loop_2d), and between consecutive
  // keyframes (consecutive_edges). Default off: they are much noisier than
  // the odometry's rotations. Turn on when there is no direct measurement.
  bool loop_2d = false;
  bool consecutive_edges = false;
  double window_s = 10.0;  // Keyframes searched for loops [s].
  // Keyframes whose rotations the averaging re-estimates, with every edge
  // and reference among them [s]; at least window_s. Loops are still only
  // searched within window_s (the engine keeps depth maps for that long),
  // but a longer graph lets a loop's correction and the floors' and edges'
  // priors reach further back. A node costs a pose, its histogram and its
  // edges, not an image. Default 30.
  double averaging_window_s = 30.0;
  double min_loop_gap_s = 1.5;       // A loop joins keyframes at least this far apart [s].
  double max_view_angle_deg = 30.0;  // Between the optical axes of a loop pair [deg].
  double max_histogram_kl = 0.5;     // Symmetric KL of the intensity histograms [nats].
  int max_loop_candidates = 2;       // Verified per new keyframe, most similar view first.
  // A 2D rotation that disagrees with the odometry by more than this is not
  // used (a wrong match, or a repeated texture) [deg].
  double max_disagreement_deg = 3.0;
  // Edges are weighted by their inverse variance [deg^-2]. An odometry edge
  // (the tracked relative rotation of consecutive keyframes) has the sigma
  // sqrt(odometry_sigma_deg^2 + (f * angle)^2), f = odometry_sigma_per_deg,
  // or fast_turn_sigma_per_deg when the head turned faster than
  // fast_turn_deg_per_s between the two: the odometry errs in proportion to
  // how far the head turned, and more in fast turns. So a loop over a sharp
  // turn outweighs its chain and a loop over a slow walk does not. A 2D edge
  // has the larger of its own estimate times sigma_2d_factor and
  // min_2d_sigma_deg (the feature noise model alone is optimistic: matches
  // on a moving walker's view are biased by parallax and blur). A base
  // sigma of 0 leaves odometry edges out.
  double odometry_sigma_deg = 0.02;
  double odometry_sigma_per_deg = 0.005;  // [deg / deg of the edge's rotation]
  double fast_turn_deg_per_s = 120.0;     // [deg / s]
  double fast_turn_sigma_per_deg = 0.02;  // [deg / deg]
  // A loop measured by the engine's tracker (the new keyframe against the
  // old one's depth) has the sigma sqrt(direct_loop_sigma_deg^2 +
  // (direct_loop_sigma_per_deg * the angle between the two views)^2): the
  // less the two views overlap, the worse it is.
  double direct_loop_sigma_deg = 0.4;
  // A direct loop is tracked both ways (new keyframe against the old one's
  // depth and back); it is used only when the two rotations agree to this,
  // and then as their mean [deg]. 0 tracks one way only.
  double max_loop_asymmetry_deg = 0.5;
  double direct_loop_sigma_per_deg = 0.035;  // [deg / deg]
  // A loop is an outlier, and not used, when it disagrees with the odometry
  // chain by more than this many sigmas of the chain and the loop together
  // (a wrong convergence of the loop's tracking).
  double max_loop_sigmas = 3.0;
  // Rotation averaging runs when a loop is accepted whose chain is less
  // certain than the loop by this factor of variance (1: the loop knows
  // better than the odometry). Default 0: at every accepted loop, which
  // brings in the floors' and edges' measurements each time. Raise it to
  // average only when a loop shows drift (e.g. when the tracking is better
  // than the absolute references).
  double min_chain_to_loop_variance = 0.0;
  // The oldest keyframe of the window holds the gauge: exactly (0, the
  // default), or near its rotation before each averaging at this sigma
  // [deg], so that the absolute priors can also turn the window as a whole
  // (the window then follows what the priors agree on, their shared bias
  // included).
  double gauge_sigma_deg = 0.0;
  double min_2d_sigma_deg = 0.5;
  double sigma_2d_factor = 4.0;  // Applied to the 2D estimate's own sigma [1].
  PairwiseRotationOptions pairwise;
  RotationAveragingOptions averaging;

  Status Validate() const;
};

struct LoopClosureStats {
  int keyframes = 0;                // Added.
  int candidates = 0;               // Loop candidates verified.
  int loops = 0;                    // Loop edges accepted.
  int consecutive_edges = 0;        // 2D edges between consecutive keyframes accepted.
  int rejected = 0;                 // 2D estimates that failed or disagreed with the odometry.
  int averagings = 0;               // Rotation averaging runs whose result was applied.
  int edges_used = 0;               // Edges over all those runs.
  double max_correction_deg = 0.0;  // Largest rotation change of a keyframe.
  double time_s = 0.0;
};

class LocalLoopCloser {
 public:
  LocalLoopCloser(const LoopClosureOptions& options, const PinholeCamera& camera);

  // New world rotations of keyframes (by id), after rotation averaging.
  struct Correction {
    std::vector<std::pair<int, SO3d>> world_from_keyframe;
    int loops = 0;  // Loop edges that led to it.
  };

  // Adds keyframe `id` (its CV_8UC1 working image and intensity histogram,
  // the odometry's world rotation) created from keyframe `parent_id` (none
  // at the start of a segment: the graph starts afresh). Returns the new
  // rotations of the window's keyframes when a loop closed and averaging
  // changed them; the caller applies them to its poses.
  //
  // A loop candidate is measured by `measure_loop` when given (the engine
  // tracks the new keyframe against the old one's depth map, as accurate as
  // the odometry itself) and, when that gives nothing, by the depth-free 2D
  // rotation if `loop_2d` is on. The callback gets the old keyframe's id and
  // returns cam_new_from_cam_old with its sigma [deg].
  //
  // `absolutely_corrected`: the new keyframe's rotation was corrected by an
  // absolute reference (the floor's tilt, the edges' heading) after it was
  // tracked. A loop over such a keyframe compares the loop with a chain that
  // is no longer odometry alone; averaging with the odometry alone would
  // undo the absolute correction with the loop. So with
  // `absolute_priors` the references' measurements enter the averaging
  // (`references`, AddAbsoluteReference), and without, such loops are not
  // used while `keep_absolute_corrections` is on.
  struct Measurement {
    SO3d to_from_from;
    double sigma_deg = 0.0;
  };
  // An absolute reference's measurement of a keyframe's world rotation, on
  // the world axes it fixes (a symmetric projection: across gravity for a
  // floor, all three for a Manhattan frame), with its sigma [deg].
  // References of one `group` (the floor's, the edges') share an unknown
  // bias in the averaging when prior_offsets is on; -1: none.
  struct AbsoluteReference {
    SO3d world_from_keyframe;
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    double sigma_deg = 1.0;
    int group = -1;
  };
  using LoopMeasurer = std::function<std::optional<Measurement>(int old_id)>;
  std::optional<Correction> AddKeyframe(int id, double timestamp_s, const cv::Mat& image,
                                        const IntensityHistogram& histogram,
                                        const SO3d& world_from_keyframe,
                                        std::optional<int> parent_id,
                                        const LoopMeasurer& measure_loop = nullptr,
                                        bool absolutely_corrected = false,
                                        const std::vector<AbsoluteReference>& references = {});

  // A measurement of keyframe `id`'s world rotation for the averaging
  // (absolute_priors); false when the keyframe is not in the window.
  bool AddAbsoluteReference(int id, const AbsoluteReference& reference);

  // Forgets every keyframe (a new segment with a map of its own).
  void Reset();

  const LoopClosureStats& stats() const { return stats_; }
  int num_keyframes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    int id = -1;
    double timestamp_s = 0.0;
    PairwiseFeatures features;  // Of its working image, for every pair it is in.
    IntensityHistogram histogram;
    SO3d world_from_keyframe;
    // Of the odometry chain from the first keyframe of the graph [deg^2].
    double chain_variance = 0.0;
    bool absolutely_corrected = false;
    std::vector<AbsoluteReference> absolute{};
  };
  struct Edge {
    int from = -1;  // Node ids; j_from_i maps camera `from` to camera `to`.
    int to = -1;
    SO3d to_from_from;
    double weight = 1.0;
  };

  const Node* Find(int id) const;
  // Whether a keyframe after `old_id` in the window was corrected by an
  // absolute reference.
  bool ChainHasAbsoluteCorrection(int old_id) const;
  // Variance of the odometry chain's rotation from keyframe `old_id` to the
  // one being added [deg^2].
  double ChainVariance(int old_id, double new_chain_variance) const;
  // The 2D rotation to_from_from if it is measured and agrees with the
  // odometry's; counts the outcome.
  // Sets *sigma_deg to the measurement's sigma.
  std::optional<SO3d> Measure(const Node& from, const Node& to, double* sigma_deg);
  // Drops the keyframes older than the averaging window (with their edges)
  // and the features of those older than the loop window.
  void DropOldKeyframes(double timestamp_s);
  // Adds the odometry edge from `parent` to `node` (and the 2D one when
  // consecutive_edges and use_2d), and sets node's chain variance.
  void AddOdometryEdges(const Node& parent, bool use_2d, Node* node);
  // Older keyframes of the loop window looking the same way as `node` with a
  // similar intensity histogram, most similar view first, at most
  // max_loop_candidates.
  std::vector<const Node*> LoopCandidates(const Node& node) const;
  // The loop from `old` to `node`: by `measure_loop` when it gives one that
  // agrees with the odometry, else by the 2D rotation when loop_2d is on.
  std::optional<Measurement> MeasureLoop(const Node& old, const Node& node,
                                         const LoopMeasurer& measure_loop);
  // Adds the loop edge unless its disagreement with the odometry is more
  // than both sigmas explain; *shows_drift: the chain's variance is large
  // enough against the loop's for the loop to show drift.
  bool AddLoopEdge(const Node& old, const Node& node, const Measurement& measured,
                   bool* shows_drift);
  std::optional<Correction> Average(int loops);

  LoopClosureOptions options_;
  PinholeCamera camera_;
  std::deque<Node> nodes_;  // Oldest first.
  std::vector<Edge> edges_;
  LoopClosureStats stats_;
};

}  // namespace ego
