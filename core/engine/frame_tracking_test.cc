#include "core/engine/frame_tracking.h"

#include <gtest/gtest.h>

#include "core/base/math.h"

namespace ego {
namespace {

TEST(TrackingHypothesesTest, PredictionsFirstThenThePriorThenRotations) {
  MotionState motion;
  motion.last_motion = SE3d(SO3d(), Eigen::Vector3d(0.0, 0.0, -0.1));
  const SE3d prior(SO3d::Exp(Eigen::Vector3d(0.0, DegToRad(3.0), 0.0)), Eigen::Vector3d::Zero());
  const std::vector<TrackingHypothesis> guesses = TrackingHypotheses(motion, prior, 12.0);
  // Constant velocity, the prior, no motion, the prior on the finer levels,
  // then 8 rotations (+-6 and +-12 deg about y and x).
  ASSERT_EQ(guesses.size(), 12u);
  EXPECT_FALSE(guesses[0].from_prior);
  EXPECT_TRUE(guesses[1].from_prior);
  EXPECT_FALSE(guesses[1].skip_sparse_levels);
  EXPECT_FALSE(guesses[2].from_prior);
  EXPECT_TRUE(guesses[3].from_prior && guesses[3].skip_sparse_levels);
  EXPECT_NEAR(RadToDeg(guesses[4].frame_from_keyframe.rotation().Log().norm()), 6.0, 1e-9);
  EXPECT_NEAR(RadToDeg(guesses[11].frame_from_keyframe.rotation().Log().norm()), 12.0, 1e-9);
  EXPECT_EQ(TrackingHypotheses(motion, std::nullopt, 0.0).size(), 2u);
}

TEST(MotionCenterPriorTest, OnlyWhenOnAfterTwoTrackedFramesAndMovingSideways) {
  MotionPriorOptions options;
  options.weight = 4.0;
  MotionState motion;
  motion.tracked_run = 2;
  // The camera steps sideways (x) by 0.1 a frame: 90 deg from its axis.
  motion.last_motion = SE3d(SO3d(), Eigen::Vector3d(-0.1, 0.0, 0.0));
  motion.last_frame_from_keyframe = SE3d(SO3d(), Eigen::Vector3d(-0.3, 0.0, 0.0));
  const CenterPrior prior = MotionCenterPrior(motion, options);
  EXPECT_EQ(prior.weight, 4.0);
  EXPECT_TRUE(prior.centre.isApprox(Eigen::Vector3d(0.4, 0.0, 0.0), 1e-12));
  EXPECT_NEAR(prior.sigma, 0.5 * 0.1 + 0.01, 1e-12);

  MotionState forward = motion;
  forward.last_motion = SE3d(SO3d(), Eigen::Vector3d(0.0, 0.0, -0.1));
  EXPECT_EQ(MotionCenterPrior(forward, options).weight, 0.0);
  MotionState fresh = motion;
  fresh.tracked_run = 1;
  EXPECT_EQ(MotionCenterPrior(fresh, options).weight, 0.0);
  EXPECT_EQ(MotionCenterPrior(motion, MotionPriorOptions{}).weight, 0.0);  // Off by default.
}

TEST(PlausibleAfterLossTest, NeedsAUsualResidualAfterLostFrames) {
  TrackingResult result;
  result.residual_rms = 9.0;
  EXPECT_TRUE(PlausibleAfterLoss(result, 0, 4.0, 2.0));  // Not lost.
  EXPECT_TRUE(PlausibleAfterLoss(result, 3, 0.0, 2.0));  // No typical residual yet.
  EXPECT_FALSE(PlausibleAfterLoss(result, 3, 4.0, 2.0));
  EXPECT_TRUE(PlausibleAfterLoss(result, 3, 5.0, 2.0));
}

}  // namespace
}  // namespace ego
