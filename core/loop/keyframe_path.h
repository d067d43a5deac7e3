#pragma once

#include <map>
#include <vector>

#include "core/geometry/sim3.h"
#include "core/geometry/so3.h"

namespace ego {

// Rotation averaging corrects the keyframes' rotations only; their positions
// came from tracking each keyframe against its parent, a displacement
// measured in the parent's camera and turned into the world by the parent's
// rotation as it was then. Left alone, a corrected parent would put its
// child where the old rotation did: the frames between them (composed from
// the parent's corrected pose) and the child would no longer meet, and the
// path as a whole would keep the heading drift the averaging removed.
//
// TurnKeyframePath gives the keyframes of `new_rotations` those rotations and
// moves every keyframe after the first of them so that its displacement from
// its parent is the one tracked, turned by the parent's correction:
//
//   p_child' = p_parent' + R_parent' R_parent^-1 (p_child - p_parent),
//
// in the order of the ids (a parent is older than its children). Scales
// stay. `parent_of` maps a keyframe's id to its parent's; a keyframe without
// one (the first of a segment) keeps its position unless it is corrected.
// Returns the ids of the keyframes whose pose changed, in increasing order.
std::vector<int> TurnKeyframePath(const std::map<int, int>& parent_of,
                                  const std::map<int, SO3d>& new_rotations,
                                  std::map<int, Sim3d>* world_from_keyframe);

}  // namespace ego
