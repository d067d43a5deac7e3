#include "core/base/stats.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/base/math.h"
#include "core/base/random.h"

namespace ego {
namespace {

TEST(StatsTest, MedianIsTheUpperMiddleElement) {
  EXPECT_EQ(Median({}), 0.0);
  EXPECT_EQ(Median({3.0}), 3.0);
  EXPECT_EQ(Median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(Median({4.0, 1.0, 3.0, 2.0}), 3.0);
}

TEST(StatsTest, PercentileInterpolatesBetweenRanksByFraction) {
  const std::vector<double> values = {40.0, 10.0, 30.0, 20.0};
  EXPECT_EQ(Percentile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(Percentile(values, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(Percentile(values, 1.0), 40.0);
  EXPECT_DOUBLE_EQ(Percentile(values, 0.5), 25.0);
  EXPECT_DOUBLE_EQ(Percentile(values, 0.25), 17.5);
  EXPECT_DOUBLE_EQ(Percentile(values, 2.0), 40.0);   // Clamped.
  EXPECT_DOUBLE_EQ(Percentile(values, -1.0), 10.0);  // Clamped.
}

TEST(StatsTest, MeanOfSample) {
  EXPECT_EQ(Mean({}), 0.0);
  EXPECT_DOUBLE_EQ(Mean({1.0, 2.0, 6.0}), 3.0);
}

TEST(MathTest, AngleConversionsRoundTrip) {
  EXPECT_DOUBLE_EQ(RadToDeg(M_PI), 180.0);
  EXPECT_DOUBLE_EQ(DegToRad(90.0), M_PI / 2.0);
  EXPECT_DOUBLE_EQ(RadToDeg(DegToRad(37.5)), 37.5);
  // The same rounding as the expressions written out.
  const double x = 0.123456789;
  EXPECT_EQ(RadToDeg(x), x * 180.0 / M_PI);
  EXPECT_EQ(DegToRad(x), x * M_PI / 180.0);
}

TEST(RandomTest, SplitMix64KnownValues) {
  // The reference output of splitmix64 seeded with 0 is SplitMix64 of the
  // successive states 0, golden, 2 * golden, ... minus the increment.
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafull);
  EXPECT_NE(SplitMix64(1), SplitMix64(2));
}

}  // namespace
}  // namespace ego
