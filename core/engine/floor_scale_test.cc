#include "core/engine/floor_scale.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ego {
namespace {

FloorScaleOptions Options() {
  FloorScaleOptions options;
  options.reference_keyframes = 3;
  options.gain = 0.5;
  options.max_log_ratio = 0.3;
  options.confirm_keyframes = 3;
  options.agree_log = 0.15;
  return options;
}

// The reference is the median of the first floors; none of them corrects.
FloorScale WithReference(const FloorScaleOptions& options, double height) {
  FloorScale scale(options);
  for (int k = 0; k < options.reference_keyframes; ++k) EXPECT_FALSE(scale.Update(height));
  EXPECT_TRUE(scale.has_reference());
  return scale;
}

TEST(FloorScaleTest, ReferenceIsTheMedianOfTheFirstFloors) {
  FloorScale scale(Options());
  EXPECT_FALSE(scale.Update(1.0));
  EXPECT_FALSE(scale.Update(3.0));
  EXPECT_FALSE(scale.has_reference());
  EXPECT_FALSE(scale.Update(2.0));
  EXPECT_TRUE(scale.has_reference());
  EXPECT_DOUBLE_EQ(scale.reference_height(), 2.0);
}

TEST(FloorScaleTest, FloorWithinTheGateIsCorrectedByTheGain) {
  FloorScale scale = WithReference(Options(), 1.5);
  const std::optional<double> factor = scale.Update(1.2);
  ASSERT_TRUE(factor);
  EXPECT_NEAR(*factor, std::exp(0.5 * std::log(1.5 / 1.2)), 1e-12);
  EXPECT_EQ(scale.off_run(), 0);
}

TEST(FloorScaleTest, SingleStepIsIgnoredAndTheNextGoodFloorTaken) {
  FloorScale scale = WithReference(Options(), 1.5);
  EXPECT_FALSE(scale.Update(0.8));  // A table taken for the floor: log ratio 0.63.
  EXPECT_EQ(scale.off_run(), 1);
  const std::optional<double> factor = scale.Update(1.5);
  ASSERT_TRUE(factor);
  EXPECT_DOUBLE_EQ(*factor, 1.0);
  EXPECT_EQ(scale.off_run(), 0);
}

TEST(FloorScaleTest, ConfirmedJumpIsCorrectedWhole) {
  FloorScale scale = WithReference(Options(), 1.5);
  // The scale halved: every floor is now at 0.75, agreeing with the last.
  EXPECT_FALSE(scale.Update(0.75));
  EXPECT_FALSE(scale.Update(0.75));
  const std::optional<double> factor = scale.Update(0.75);
  ASSERT_TRUE(factor);
  EXPECT_EQ(scale.off_run(), 3);
  // The whole log ratio (0.69, beyond the 0.3 gate) times the gain.
  EXPECT_NEAR(*factor, std::exp(0.5 * std::log(2.0)), 1e-12);
}

TEST(FloorScaleTest, DisagreeingFloorsBeyondTheGateNeverConfirm) {
  FloorScale scale = WithReference(Options(), 1.5);
  // Each more than agree_log (0.15) from the one before.
  for (double height : {0.75, 0.5, 0.75, 0.5, 0.75}) {
    EXPECT_FALSE(scale.Update(height)) << height;
    EXPECT_EQ(scale.off_run(), 1);
  }
}

TEST(FloorScaleTest, AgreementFollowsTheFactorsApplied) {
  FloorScale scale = WithReference(Options(), 1.5);
  EXPECT_FALSE(scale.Update(0.75));
  EXPECT_FALSE(scale.Update(0.75));
  const std::optional<double> factor = scale.Update(0.75);
  ASSERT_TRUE(factor);
  // The next floor, measured at the corrected scale, agrees with the last
  // one times the factor and stays confirmed.
  const std::optional<double> next = scale.Update(0.75 * *factor);
  ASSERT_TRUE(next);
  EXPECT_EQ(scale.off_run(), 4);
  EXPECT_NEAR(*next, std::exp(0.5 * std::log(1.5 / (0.75 * *factor))), 1e-12);
}

TEST(FloorScaleTest, WithoutAgreementTheConfirmedCorrectionIsClamped) {
  FloorScaleOptions options = Options();
  options.agree_log = 0.0;
  FloorScale scale = WithReference(options, 1.5);
  EXPECT_FALSE(scale.Update(0.75));
  EXPECT_FALSE(scale.Update(0.5));  // Any floor beyond the gate counts.
  const std::optional<double> factor = scale.Update(0.75);
  ASSERT_TRUE(factor);
  EXPECT_NEAR(*factor, std::exp(0.5 * 0.3), 1e-12);
}

TEST(FloorScaleTest, ValidateNamesTheField) {
  FloorScaleOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.gain = 0.0;
  const Status status = options.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("floor.scale.gain"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace ego
