#include "core/engine/keyframe_graph.h"

#include <algorithm>

#include "core/loop/keyframe_path.h"

namespace ego {

const char* FrameStatusName(FrameStatus status) {
  switch (status) {
    case FrameStatus::kTracked:
      return "tracked";
    case FrameStatus::kInterpolated:
      return "interpolated";
    case FrameStatus::kLost:
      return "lost";
    case FrameStatus::kInitializing:
      return "initializing";
  }
  return "lost";
}

SE3d ComposePose(const Sim3d& world_from_keyframe, const SE3d& keyframe_from_cam) {
  return SE3d(world_from_keyframe.rotation() * keyframe_from_cam.rotation(),
              world_from_keyframe * keyframe_from_cam.translation());
}

SE3d Interpolate(const SE3d& a, const SE3d& b, double alpha) {
  const SE3d a_from_b = a.inverse() * b;
  return a * SE3d::Exp(alpha * a_from_b.Log());
}

void KeyframeGraph::AddChild(int parent, int64_t parent_frame, int child, int64_t child_frame,
                             const SO3d& child_from_parent) {
  parent_of_[child] = parent;
  children_.emplace(parent, ChildKeyframe{parent_frame, child, child_frame, child_from_parent});
}

std::vector<int> KeyframeGraph::ApplyRotations(
    const std::vector<std::pair<int, SO3d>>& world_from_keyframe, bool turn_positions) {
  std::vector<int> changed;
  if (turn_positions) {
    std::map<int, SO3d> rotations;
    for (const auto& [id, rotation] : world_from_keyframe) {
      if (poses_.count(id) > 0) rotations[id] = rotation;
    }
    changed = TurnKeyframePath(parent_of_, rotations, &poses_);
  } else {
    for (const auto& [id, rotation] : world_from_keyframe) {
      const auto found = poses_.find(id);
      if (found == poses_.end()) continue;
      found->second.rotation() = rotation;
      changed.push_back(id);
    }
  }
  corrected_.insert(changed.begin(), changed.end());
  return changed;
}

void KeyframeGraph::Recompose(std::vector<FrameEstimate>* estimates) const {
  for (FrameEstimate& e : *estimates) {
    if (e.status != FrameStatus::kTracked && e.status != FrameStatus::kLost) continue;
    if (corrected_.count(e.keyframe_id) == 0) continue;
    const auto found = poses_.find(e.keyframe_id);
    if (found == poses_.end()) continue;
    e.world_from_cam = ComposePose(found->second, e.keyframe_from_cam);
    const auto child = children_.find(e.keyframe_id);
    if (child == children_.end()) continue;
    const ChildKeyframe& c = child->second;
    if (e.index <= c.parent_frame_index || e.index >= c.frame_index) continue;
    const auto child_pose = poses_.find(c.id);
    if (child_pose == poses_.end()) continue;
    const SO3d mismatch =
        child_pose->second.rotation() * c.child_from_parent * found->second.rotation().inverse();
    const double alpha = static_cast<double>(e.index - c.parent_frame_index) /
                         static_cast<double>(c.frame_index - c.parent_frame_index);
    e.world_from_cam = SE3d(SO3d::Exp(alpha * mismatch.Log()) * e.world_from_cam.rotation(),
                            e.world_from_cam.translation());
  }
}

void SpreadCorrection(int64_t from, int64_t to, const SO3d& correction,
                      std::vector<FrameEstimate>* estimates) {
  if (to <= from) return;
  const Eigen::Vector3d log = correction.Log();
  for (auto it = estimates->rbegin(); it != estimates->rend() && it->index > from; ++it) {
    if (it->index >= to) continue;
    const double alpha = static_cast<double>(it->index - from) / static_cast<double>(to - from);
    it->world_from_cam = SE3d(SO3d::Exp(alpha * log) * it->world_from_cam.rotation(),
                              it->world_from_cam.translation());
  }
}

void InterpolateLostRuns(std::vector<FrameEstimate>* estimates) {
  std::vector<FrameEstimate>& e = *estimates;
  size_t k = 0;
  while (k < e.size()) {
    if (e[k].status != FrameStatus::kLost) {
      ++k;
      continue;
    }
    size_t end = k;
    while (end < e.size() && e[end].status == FrameStatus::kLost) ++end;
    if (k > 0 && end < e.size() && e[k - 1].segment == e[end].segment &&
        e[end].status == FrameStatus::kTracked) {
      const FrameEstimate& before = e[k - 1];
      const FrameEstimate& after = e[end];
      for (size_t m = k; m < end; ++m) {
        const double alpha = (e[m].timestamp_s - before.timestamp_s) /
                             std::max(after.timestamp_s - before.timestamp_s, 1e-9);
        e[m].world_from_cam = Interpolate(before.world_from_cam, after.world_from_cam, alpha);
        e[m].status = FrameStatus::kInterpolated;
      }
    }
    k = end;
  }
}

}  // namespace ego
