#include "core/loop/keyframe_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "core/base/math.h"
#include "core/geometry/geometry_testing.h"

namespace ego {
namespace {

using testing_internal::RandomRotationVector;
using testing_internal::RandomVector;

constexpr double kDegree = DegToRad(1.0);

// A walk of keyframes, each tracked from the one before: its true poses, and
// the poses an odometry puts them at whose relative rotations drift by a
// small error each (the displacements in the parent's camera are exact).
struct Walk {
  std::map<int, int> parent_of;
  std::map<int, Sim3d> truth;
  std::map<int, Sim3d> drifted;
};

Walk MakeWalk(int keyframes, double scale) {
  Walk walk;
  Sim3d truth(scale, SO3d(), Eigen::Vector3d::Zero());
  Sim3d drifted = truth;
  walk.truth[0] = truth;
  walk.drifted[0] = drifted;
  for (int id = 1; id < keyframes; ++id) {
    const Sim3d parent_from_child(1.0,
                                  SO3d::Exp(RandomRotationVector(5.0 * kDegree, 20.0 * kDegree)),
                                  Eigen::Vector3d(0.1, 0.0, 0.3) + RandomVector(0.1));
    const SO3d error = SO3d::Exp(RandomRotationVector(0.5 * kDegree, 1.0 * kDegree));
    truth = truth * parent_from_child;
    drifted =
        drifted * Sim3d(1.0, parent_from_child.rotation() * error, parent_from_child.translation());
    walk.parent_of[id] = id - 1;
    walk.truth[id] = truth;
    walk.drifted[id] = drifted;
  }
  return walk;
}

double PositionError(const Sim3d& a, const Sim3d& b) {
  return (a.translation() - b.translation()).norm();
}

TEST(KeyframePathTest, TrueRotationsGiveTheTruePath) {
  const Walk walk = MakeWalk(12, 2.0);
  // Keyframes 3-11 corrected to their true rotations (3 holds the gauge
  // of a window that starts there: 0-2 were right all along after it).
  std::map<int, Sim3d> poses = walk.drifted;
  std::map<int, SO3d> corrected;
  for (int id = 4; id < 12; ++id) corrected[id] = walk.truth.at(id).rotation();
  // Before: 0-3 drifted as the truth up to there.
  for (int id = 0; id < 4; ++id) poses[id] = walk.truth.at(id);
  for (int id = 4; id < 12; ++id) {
    const int parent = id - 1;
    const Sim3d tracked = walk.drifted.at(parent).inverse() * walk.drifted.at(id);
    poses[id] = poses.at(parent) * tracked;
  }
  ASSERT_GT(PositionError(poses.at(11), walk.truth.at(11)), 0.05);

  const std::vector<int> moved = TurnKeyframePath(walk.parent_of, corrected, &poses);

  EXPECT_EQ(moved, (std::vector<int>{4, 5, 6, 7, 8, 9, 10, 11}));
  for (int id = 0; id < 12; ++id) {
    EXPECT_LT(PositionError(poses.at(id), walk.truth.at(id)), 1e-9) << "keyframe " << id;
    EXPECT_LT(AngularDistance(poses.at(id).rotation(), walk.truth.at(id).rotation()), 1e-9);
    EXPECT_DOUBLE_EQ(poses.at(id).scale(), walk.truth.at(id).scale());
  }
}

TEST(KeyframePathTest, KeyframesBeforeTheFirstCorrectionAndOtherBranchesStay) {
  const Walk walk = MakeWalk(8, 1.0);
  std::map<int, int> parent_of = walk.parent_of;
  std::map<int, Sim3d> poses = walk.drifted;
  // Keyframe 8 was made from keyframe 2 (a relocalisation went back to it),
  // keyframe 9 starts a new segment: no parent.
  poses[8] = poses.at(2) * Sim3d(1.0, SO3d(), Eigen::Vector3d(0.0, 0.0, 1.0));
  parent_of[8] = 2;
  poses[9] = Sim3d(1.0, SO3d(), Eigen::Vector3d(5.0, 0.0, 0.0));
  const std::map<int, Sim3d> before = poses;

  const std::map<int, SO3d> corrected{{5, before.at(5).rotation() * SO3d::Exp({0.0, 0.02, 0.0})}};
  const std::vector<int> moved = TurnKeyframePath(parent_of, corrected, &poses);

  EXPECT_EQ(moved, (std::vector<int>{5, 6, 7}));
  for (int id : {0, 1, 2, 3, 4, 8, 9}) {
    EXPECT_EQ(poses.at(id).translation(), before.at(id).translation()) << "keyframe " << id;
  }
  // Keyframe 5 keeps its position and turns; 6 swings about it, and 7 moves
  // with 6 (whose rotation, and so the direction to 7, did not change).
  EXPECT_EQ(poses.at(5).translation(), before.at(5).translation());
  const Eigen::Vector3d old_offset = before.at(6).translation() - before.at(5).translation();
  const Eigen::Vector3d new_offset = poses.at(6).translation() - poses.at(5).translation();
  EXPECT_NEAR(new_offset.norm(), old_offset.norm(), 1e-12);
  EXPECT_GT((new_offset - old_offset).norm(), 1e-3);
  EXPECT_LT(((poses.at(7).translation() - poses.at(6).translation()) -
             (before.at(7).translation() - before.at(6).translation()))
                .norm(),
            1e-12);
  for (int id : {6, 7}) {
    // The displacement from the parent, in the parent's camera, as tracked.
    const Eigen::Vector3d tracked_before =
        (before.at(id - 1).inverse() * before.at(id)).translation();
    const Eigen::Vector3d tracked_after = (poses.at(id - 1).inverse() * poses.at(id)).translation();
    EXPECT_LT((tracked_after - tracked_before).norm(), 1e-12) << "keyframe " << id;
  }
}

TEST(KeyframePathTest, NoCorrectionMovesNothing) {
  const Walk walk = MakeWalk(5, 1.0);
  std::map<int, Sim3d> poses = walk.drifted;
  EXPECT_TRUE(TurnKeyframePath(walk.parent_of, {}, &poses).empty());
  // A "correction" to the same rotation moves nothing either.
  const std::map<int, SO3d> same{{2, poses.at(2).rotation()}};
  EXPECT_TRUE(TurnKeyframePath(walk.parent_of, same, &poses).empty());
  for (int id = 0; id < 5; ++id) {
    EXPECT_EQ(poses.at(id).translation(), walk.drifted.at(id).translation());
  }
}

}  // namespace
}  // namespace ego
