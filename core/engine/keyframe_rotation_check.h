#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/sim3.h"
#include "core/geometry/so3.h"
#include "core/loop/pairwise_rotation.h"
#include "core/vo/manhattan.h"

namespace ego {

// The rotation check of each new keyframe (KeyframeRotationCheck): the
// depth-free 2D rotation from an earlier keyframe replaces the tracked one
// when they disagree and the 2D estimate is well determined, unless a veto
// says the tracked one is right. The keyframe's world rotation is corrected,
// its depth map (in its own frame) kept.
struct KeyframeRotationCheckOptions {
  bool enabled = true;  // Default on.
  // When the 2D rotation replaces the tracked one (CheckRotation).
  RotationCheckOptions two_d;
  // Checked against the keyframe this many back, then the parent. Default 1
  // (the parent); larger spans catch drift below the threshold per keyframe
  // but make the corrections larger jumps [keyframes].
  int span = 1;
  // Prior veto: no replacement when the frame-to-frame rotation priors
  // composed over the keyframe's frames are within this of the tracked
  // rotation and farther from the 2D one. Default 0.5; 0 turns it off [deg].
  double prior_veto_deg = 0.5;
  // Edges veto: nor when the new keyframe's Manhattan frame puts its tracked
  // world rotation within this of theirs and the 2D one farther. Default 1;
  // 0 turns it off [deg].
  double edges_veto_deg = 1.0;
  // Triangle veto: nor when the 2D rotations parent -> new, grandparent ->
  // parent and grandparent -> new do not compose to within this (a wrong
  // essential matrix is rarely wrong the same way twice), unless the tracked
  // rotation grandparent -> new is farther from the 2D one than the
  // triangle's closure (a bent world: the tracked chain is what does not
  // close) and the closure is within triangle_max_deg. Default 1; 0 turns it
  // off [deg].
  double triangle_deg = 1.0;
  // Closures beyond this veto always: the 2D rotations are no check then.
  // Default 5 [deg].
  double triangle_max_deg = 5.0;
  // The 2D rotation grandparent -> new needs this many inliers (over two
  // keyframes the overlap is smaller). Default 50; at least 5.
  int triangle_min_inliers = 50;

  Status Validate() const;
};

// The vetoes, each a predicate that returns its reason when it keeps the
// tracked rotation against a 2D one that would replace it.

// CheckRotation's own: it counted the inliers at the tracked rotation
// (`checked_inliers` >= 0: only for a would-be replacement) and did not
// replace: the matches do not contradict the tracked rotation.
std::optional<std::string> NotContradictedVeto(const RotationCheck& check);

// The frame-to-frame rotation priors composed over the same frames
// (`prior_chain`, new_from_old) are within `veto_deg` of the tracked rotation
// and farther from the 2D one: two independent estimates against one. Off
// for veto_deg 0.
std::optional<std::string> PriorVeto(const SO3d& prior_chain, const SO3d& tracked,
                                     const SO3d& two_d, double veto_deg);

// The new keyframe's edges put its tracked world rotation `to_tracked_deg`
// from theirs, within `veto_deg`, and the 2D one `to_2d_deg`, farther. Off
// for veto_deg 0 or when either angle is unknown.
std::optional<std::string> EdgesVeto(std::optional<double> to_tracked_deg,
                                     std::optional<double> to_2d_deg, double veto_deg);

// The 2D rotations parent -> new (`new_from_parent`), grandparent -> parent
// (`parent_from_grandparent`) and grandparent -> new (`new_from_grandparent`)
// close to more than options.triangle_deg, and the tracked rotation
// grandparent -> new, `tracked_disagreement_deg` from the 2D one, closes
// better or the closure is beyond options.triangle_max_deg. Off for
// triangle_deg 0. `closure_deg` (optional) receives the closure.
std::optional<std::string> TriangleVeto(const SO3d& new_from_parent,
                                        const SO3d& parent_from_grandparent,
                                        const SO3d& new_from_grandparent,
                                        double tracked_disagreement_deg,
                                        const KeyframeRotationCheckOptions& options,
                                        double* closure_deg = nullptr);

// The rotation priors (RotationAligner, frame to frame) composed from the
// last checked keyframe's frame on, for the prior veto; broken by a frame
// without one.
class RotationPriorChain {
 public:
  // Frame `index`'s prior (current_from_previous), none when not measured.
  void Add(int64_t index, const std::optional<SO3d>& prior);
  // Starts again at keyframe frame `index`.
  void Restart(int64_t index);
  // Whether the chain holds every frame from `from` to `to`.
  bool Covers(int64_t from, int64_t to) const { return start_ == from && last_ == to; }
  const SO3d& to_from_start() const { return chain_; }

 private:
  SO3d chain_;
  int64_t start_ = -2;
  int64_t last_ = -2;  // -2: broken.
};

// The rotation check of each new keyframe: against the keyframe
// options.span keyframes back (the parent by default), or the last one when
// that pair has no 2D rotation; CheckRotation decides, the vetoes may keep
// the tracked rotation. Keeps the last span + 1 keyframes' ORB features.
class KeyframeRotationCheck {
 public:
  KeyframeRotationCheck(const KeyframeRotationCheckOptions& options, const PinholeCamera& camera);

  // A new keyframe to check.
  struct Input {
    int id = -1;
    int64_t frame_index = 0;
    cv::Mat working;       // Its working image.
    Sim3d world_from_new;  // As tracked (and corrected so far).
    const std::map<int, Sim3d>* world_from_keyframe = nullptr;  // Of the kept keyframes.
    const std::optional<ManhattanFit>* edges = nullptr;         // Its edges' Manhattan frame.
    const ManhattanTracker* manhattan = nullptr;                // The edges' reference.
  };
  struct Outcome {
    bool vetoed = false;
    // With a replacement: the new keyframe's world rotation from the 2D one,
    // and the frame of the keyframe it was checked against.
    std::optional<SO3d> world_from_new;
    int64_t old_frame_index = -1;
  };

  // Checks the new keyframe and keeps its features for the next ones.
  Outcome Check(const Input& input, const RotationPriorChain& priors);

  // Forgets the kept keyframes (a new segment).
  void Clear() { checked_.clear(); }

 private:
  struct CheckedKeyframe {
    int id;
    int64_t frame_index;
    std::shared_ptr<const PairwiseFeatures> features;
    std::optional<SO3d> two_d_from_previous;  // The 2D rotation from the keyframe before.
  };
  // The triangle veto of `check` (from the parent) for the new keyframe.
  std::optional<std::string> Triangle(const Input& input, const PairwiseFeatures& features,
                                      const RotationCheck& check) const;

  KeyframeRotationCheckOptions options_;
  PinholeCamera camera_;
  std::deque<CheckedKeyframe> checked_;  // Oldest first.
};

}  // namespace ego
