#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/engine/frame_estimate.h"
#include "core/geometry/se3.h"
#include "core/geometry/sim3.h"
#include "core/geometry/so3.h"

namespace ego {

// world_from_cam of a camera whose pose in a keyframe is `keyframe_from_cam`,
// the keyframe being at the similarity `world_from_keyframe`.
SE3d ComposePose(const Sim3d& world_from_keyframe, const SE3d& keyframe_from_cam);

// The pose a fraction `alpha` of the way along the geodesic from a to b.
SE3d Interpolate(const SE3d& a, const SE3d& b, double alpha);

// The keyframes' world poses and how they were made from one another: each
// keyframe's parent and, for each parent, the first child tracked from it
// with the rotation tracking measured. Applies rotation averaging's
// corrections and recomposes the frames of the corrected keyframes.
class KeyframeGraph {
 public:
  void SetPose(int id, const Sim3d& world_from_keyframe) { poses_[id] = world_from_keyframe; }
  const std::map<int, Sim3d>& poses() const { return poses_; }  // world_from_keyframe, by id.

  // Keyframe `child` (at frame `child_frame`) made from keyframe `parent`
  // (at frame `parent_frame`), tracking at `child_from_parent`.
  void AddChild(int parent, int64_t parent_frame, int child, int64_t child_frame,
                const SO3d& child_from_parent);

  // New world rotations of keyframes (unknown ids are skipped). With
  // `turn_positions` the keyframes after each move with it (TurnKeyframePath),
  // else only the rotations change. Returns the ids whose poses changed.
  std::vector<int> ApplyRotations(const std::vector<std::pair<int, SO3d>>& world_from_keyframe,
                                  bool turn_positions);

  // The pose of every tracked or lost frame of a corrected keyframe from that
  // keyframe's final pose, turned by a growing part of the rotation between
  // where the keyframe's tracking put its child and where the child is now:
  // what changed the child after it was tracked (the rotation check, the
  // floor, the edges, the averaging's share of a loop's error), spread so
  // that the trajectory does not step at the child. Other frames keep theirs.
  void Recompose(std::vector<FrameEstimate>* estimates) const;

  bool any_corrected() const { return !corrected_.empty(); }

 private:
  struct ChildKeyframe {
    int64_t parent_frame_index = 0;
    int id = -1;
    int64_t frame_index = 0;
    SO3d child_from_parent;  // As tracked, before any correction.
  };
  std::map<int, Sim3d> poses_;
  std::map<int, int> parent_of_;           // By the child's id.
  std::map<int, ChildKeyframe> children_;  // The first child, by the parent's id.
  std::set<int> corrected_;                // By ApplyRotations.
};

// The frames after frame `from` and before frame `to` (a new keyframe) turn by
// a growing part of `correction` (a world-frame rotation, the new keyframe's),
// so that the trajectory does not jump at the keyframe. Walks back from the
// newest estimate.
void SpreadCorrection(int64_t from, int64_t to, const SO3d& correction,
                      std::vector<FrameEstimate>* estimates);

// Lost frames between tracked frames of one segment get poses on the geodesic
// between their neighbours, by time, and become interpolated.
void InterpolateLostRuns(std::vector<FrameEstimate>* estimates);

}  // namespace ego
