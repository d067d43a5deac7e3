#include "core/engine/keyframe_rotation_check.h"

#include <gtest/gtest.h>

#include "core/base/math.h"

namespace ego {
namespace {

// A rotation of `deg` about the unit axis `axis`.
SO3d Turn(double deg, const Eigen::Vector3d& axis) {
  return SO3d::Exp(DegToRad(deg) * axis.normalized());
}

const Eigen::Vector3d kYaw = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kPitch = Eigen::Vector3d::UnitX();

TEST(NotContradictedVetoTest, FiresWhenTheInliersWereCountedAndNoReplacement) {
  RotationCheck check;
  check.measured = true;
  EXPECT_FALSE(NotContradictedVeto(check));  // Not counted: nothing to veto.
  check.checked_inliers = 80;
  EXPECT_TRUE(NotContradictedVeto(check));
  check.replace = true;
  EXPECT_FALSE(NotContradictedVeto(check));
}

TEST(PriorVetoTest, FiresWhenThePriorsAgreeWithTheTrackedRotation) {
  const SO3d tracked = Turn(10.0, kYaw);
  const SO3d two_d = Turn(12.5, kYaw);
  // The priors 0.3 deg from the tracked rotation, 2.2 deg from the 2D one.
  const std::optional<std::string> veto = PriorVeto(Turn(10.3, kYaw), tracked, two_d, 0.5);
  ASSERT_TRUE(veto);
  EXPECT_NE(veto->find("priors"), std::string::npos);
}

TEST(PriorVetoTest, DoesNotFireWhenThePriorsAreFarOrNearerThe2DRotation) {
  const SO3d tracked = Turn(10.0, kYaw);
  const SO3d two_d = Turn(12.5, kYaw);
  EXPECT_FALSE(PriorVeto(Turn(11.0, kYaw), tracked, two_d, 0.5));             // 1 deg off.
  EXPECT_FALSE(PriorVeto(Turn(12.5, kYaw), tracked, Turn(10.2, kYaw), 0.5));  // 2D nearer.
  EXPECT_FALSE(PriorVeto(Turn(10.3, kYaw), tracked, two_d, 0.0));             // Off.
}

TEST(PriorVetoTest, MeasuresTheWholeRotationNotOneAxis) {
  const SO3d tracked = Turn(10.0, kYaw);
  // The priors agree in yaw but are 1 deg off in pitch: beyond 0.5 deg.
  const SO3d priors = Turn(1.0, kPitch) * tracked;
  EXPECT_FALSE(PriorVeto(priors, tracked, Turn(14.0, kYaw), 0.5));
  EXPECT_TRUE(PriorVeto(priors, tracked, Turn(14.0, kYaw), 1.5));
}

TEST(EdgesVetoTest, FiresWhenTheEdgesAgreeWithTheTrackedRotation) {
  ASSERT_TRUE(EdgesVeto(0.4, 3.0, 1.0));
  EXPECT_NE(EdgesVeto(0.4, 3.0, 1.0)->find("edges"), std::string::npos);
}

TEST(EdgesVetoTest, DoesNotFireOtherwise) {
  EXPECT_FALSE(EdgesVeto(1.5, 3.0, 1.0));           // The tracked one too far.
  EXPECT_FALSE(EdgesVeto(0.4, 0.3, 1.0));           // The 2D one nearer.
  EXPECT_FALSE(EdgesVeto(std::nullopt, 3.0, 1.0));  // No reference yet.
  EXPECT_FALSE(EdgesVeto(0.4, std::nullopt, 1.0));
  EXPECT_FALSE(EdgesVeto(0.4, 3.0, 0.0));  // Off.
}

KeyframeRotationCheckOptions TriangleOptions() {
  KeyframeRotationCheckOptions options;
  options.triangle_deg = 1.0;
  options.triangle_max_deg = 5.0;
  return options;
}

TEST(TriangleVetoTest, ClosedTriangleDoesNotFire) {
  const SO3d parent_from_grandparent = Turn(8.0, kYaw);
  const SO3d new_from_parent = Turn(6.0, kPitch);
  const SO3d new_from_grandparent = new_from_parent * parent_from_grandparent;
  double closure = -1.0;
  EXPECT_FALSE(TriangleVeto(new_from_parent, parent_from_grandparent, new_from_grandparent, 0.5,
                            TriangleOptions(), &closure));
  EXPECT_NEAR(closure, 0.0, 1e-9);
}

TEST(TriangleVetoTest, OpenTriangleFiresUnlessTheTrackedChainClosesWorse) {
  const SO3d parent_from_grandparent = Turn(8.0, kYaw);
  const SO3d true_new_from_parent = Turn(6.0, kPitch);
  const SO3d new_from_grandparent = true_new_from_parent * parent_from_grandparent;
  // A wrong 2D rotation from the parent, 3 deg off: the triangle opens by 3.
  const SO3d wrong = Turn(3.0, kYaw) * true_new_from_parent;
  double closure = 0.0;
  const std::optional<std::string> veto = TriangleVeto(
      wrong, parent_from_grandparent, new_from_grandparent, 0.5, TriangleOptions(), &closure);
  ASSERT_TRUE(veto);
  EXPECT_NEAR(closure, 3.0, 1e-9);
  EXPECT_NE(veto->find("triangle"), std::string::npos);
  // A bent world: the tracked rotation from the grandparent is 4 deg off the
  // 2D one, worse than the closure: the 2D rotations are taken.
  EXPECT_FALSE(
      TriangleVeto(wrong, parent_from_grandparent, new_from_grandparent, 4.0, TriangleOptions()));
  // But not beyond triangle_max_deg: then the 2D rotations are no check.
  const SO3d very_wrong = Turn(7.0, kYaw) * true_new_from_parent;
  EXPECT_TRUE(TriangleVeto(very_wrong, parent_from_grandparent, new_from_grandparent, 9.0,
                           TriangleOptions()));
  KeyframeRotationCheckOptions off = TriangleOptions();
  off.triangle_deg = 0.0;
  EXPECT_FALSE(TriangleVeto(wrong, parent_from_grandparent, new_from_grandparent, 0.5, off));
}

TEST(RotationPriorChainTest, ComposesConsecutivePriorsAndBreaksOnAGap) {
  RotationPriorChain chain;
  chain.Restart(10);
  chain.Add(11, Turn(1.0, kYaw));
  chain.Add(12, Turn(2.0, kYaw));
  EXPECT_TRUE(chain.Covers(10, 12));
  EXPECT_NEAR(RadToDeg(chain.to_from_start().Log().norm()), 3.0, 1e-9);
  chain.Add(13, std::nullopt);  // A frame without a prior breaks it.
  EXPECT_FALSE(chain.Covers(10, 13));
  chain.Add(14, Turn(1.0, kYaw));
  EXPECT_FALSE(chain.Covers(10, 14));
  chain.Restart(14);
  chain.Add(15, Turn(1.0, kYaw));
  EXPECT_TRUE(chain.Covers(14, 15));
}

TEST(KeyframeRotationCheckOptionsTest, ValidateNamesTheField) {
  KeyframeRotationCheckOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.edges_veto_deg = -1.0;
  const Status status = options.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("rotation_check.edges_veto_deg"), std::string::npos)
      << status.message();
  options.enabled = false;  // Not checked when off.
  EXPECT_TRUE(options.Validate().ok());
}

}  // namespace
}  // namespace ego
