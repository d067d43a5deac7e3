#include "core/loop/keyframe_path.h"

#include "core/base/check.h"

namespace ego {

std::vector<int> TurnKeyframePath(const std::map<int, int>& parent_of,
                                  const std::map<int, SO3d>& new_rotations,
                                  std::map<int, Sim3d>* world_from_keyframe) {
  EGO_CHECK(world_from_keyframe != nullptr);
  std::vector<int> moved;
  if (new_rotations.empty()) return moved;
  // The poses before this correction of every keyframe changed so far.
  std::map<int, Sim3d> before;
  for (auto it = world_from_keyframe->lower_bound(new_rotations.begin()->first);
       it != world_from_keyframe->end(); ++it) {
    const int id = it->first;
    Sim3d& pose = it->second;
    const Sim3d old = pose;
    const auto parent = parent_of.find(id);
    if (parent != parent_of.end()) {
      const auto parent_before = before.find(parent->second);
      const auto parent_now = world_from_keyframe->find(parent->second);
      if (parent_before != before.end() && parent_now != world_from_keyframe->end()) {
        const SO3d turn =
            parent_now->second.rotation() * parent_before->second.rotation().inverse();
        pose.translation() = parent_now->second.translation() +
                             turn * (old.translation() - parent_before->second.translation());
      }
    }
    const auto rotation = new_rotations.find(id);
    if (rotation != new_rotations.end()) pose.rotation() = rotation->second;
    if (pose.translation() != old.translation() ||
        pose.rotation().quaternion().coeffs() != old.rotation().quaternion().coeffs()) {
      before.emplace(id, old);
      moved.push_back(id);
    }
  }
  return moved;
}

}  // namespace ego
