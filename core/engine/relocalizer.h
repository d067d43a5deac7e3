#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "core/geometry/sim3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"
#include "core/vo/tracker.h"

namespace ego {

// Relocalisation of a lost frame against the recent keyframes (Relocalizer).
struct RelocalizerOptions {
  // Keyframes kept for it, newest first. Default 6; 0 turns relocalisation
  // off [keyframes].
  int recent_keyframes = 6;
  // While the prediction is trusted, only keyframes whose view direction is
  // within this of the predicted one are tried. Default 40 [deg].
  double max_angle_deg = 40.0;
  // Keyframes tried per lost frame, best ranked first; consecutive lost
  // frames go on down the list. Default 2; at least 1.
  int max_tries = 2;

  Status Validate() const;
};

// A keyframe with its pose: the depth's unit scaled into the world's.
struct ActiveKeyframe {
  std::unique_ptr<Keyframe> keyframe;
  Sim3d world_from_keyframe;
};

// A recent keyframe to try, best first.
struct RelocalisationCandidate {
  double rank = 0.0;             // The view angle [deg] or the histograms' divergence.
  size_t k = 0;                  // Into the recent keyframes.
  bool from_prediction = false;  // Tracked from the predicted pose, else from its own.
};

// A lost frame found again against a recent keyframe.
struct Relocalisation {
  ActiveKeyframe keyframe;  // Taken out of the recent ones.
  TrackingResult result;    // Relative to it.
  bool from_prediction = false;
  SE3d keyframe_from_cam;  // The guess tracking started from.
};

// Keeps the recent keyframes and tries them for a lost frame: a glance away
// and back returns to the view of a keyframe from before it. While the
// prediction is trusted (the first lost frame), the keyframes whose view is
// near the predicted one, nearest first, from the predicted pose; after
// that, when the prediction itself is doubtful (the rotation prior fails on
// blank or smeared frames), all of them, closest intensity histogram first,
// from their own orientation at the predicted position.
class Relocalizer {
 public:
  explicit Relocalizer(const RelocalizerOptions& options) : options_(options) {}

  // Keeps `keyframe` as the newest; the oldest beyond recent_keyframes go.
  void Archive(ActiveKeyframe keyframe);
  void Clear() { recent_.clear(); }
  bool empty() const { return recent_.empty(); }
  const ActiveKeyframe& newest() const { return recent_.front(); }
  // A keyframe's pose changed (rotation averaging).
  void UpdatePose(int id, const Sim3d& world_from_keyframe);

  // The keyframes to try for the `lost_run`-th lost frame in a row predicted
  // at `world_from_cam` (`pyramid` is the frame's), at most max_tries; the
  // tries rotate through the ranked list over consecutive lost frames.
  std::vector<RelocalisationCandidate> Candidates(const SE3d& world_from_cam,
                                                  const ImagePyramid& pyramid, int lost_run) const;

  // Tries the candidates; the first that tracks and passes `plausible` is
  // taken out of the recent keyframes and returned.
  template <typename Plausible>
  std::optional<Relocalisation> Relocalise(DirectTracker* tracker, const ImagePyramid& pyramid,
                                           const SE3d& world_from_cam, int lost_run,
                                           const AffineBrightness& brightness,
                                           const Plausible& plausible);

 private:
  // The guess for candidate `c` of a frame predicted at `world_from_cam`:
  // the prediction in the keyframe's frame and unit, or, when the prediction
  // is doubtful, the predicted position with the keyframe's orientation (the
  // head turned, the body walked on).
  SE3d KeyframeFromCam(const RelocalisationCandidate& c, const SE3d& world_from_cam) const;
  void LogAttempt(const RelocalisationCandidate& c, const TrackingResult& attempt) const;

  RelocalizerOptions options_;
  std::deque<ActiveKeyframe> recent_;  // Newest first.
};

template <typename Plausible>
std::optional<Relocalisation> Relocalizer::Relocalise(DirectTracker* tracker,
                                                      const ImagePyramid& pyramid,
                                                      const SE3d& world_from_cam, int lost_run,
                                                      const AffineBrightness& brightness,
                                                      const Plausible& plausible) {
  for (const RelocalisationCandidate& c : Candidates(world_from_cam, pyramid, lost_run)) {
    const SE3d keyframe_from_cam = KeyframeFromCam(c, world_from_cam);
    const TrackingResult attempt =
        tracker->Track(*recent_[c.k].keyframe, pyramid, keyframe_from_cam.inverse(), brightness);
    LogAttempt(c, attempt);
    if (!attempt.ok || !plausible(attempt)) continue;
    Relocalisation found{std::move(recent_[c.k]), attempt, c.from_prediction, keyframe_from_cam};
    recent_.erase(recent_.begin() + static_cast<std::ptrdiff_t>(c.k));
    return found;
  }
  return std::nullopt;
}

}  // namespace ego
