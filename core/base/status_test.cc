#include "core/base/status.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/base/logging.h"

namespace ego {
namespace {

StatusOr<int> ParsePositive(int x) {
  if (x <= 0) return InvalidArgumentError("must be positive");
  return x;
}

Status Chain(int x) {
  EGO_RETURN_IF_ERROR(ParsePositive(x).status());
  return Status::Ok();
}

TEST(StatusTest, CarriesValueOrError) {
  StatusOr<int> good = ParsePositive(3);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  StatusOr<int> bad = ParsePositive(-1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(bad.status().message(), "must be positive");
}

TEST(StatusTest, ReturnIfErrorPropagates) {
  EXPECT_TRUE(Chain(2).ok());
  EXPECT_EQ(Chain(0).code(), StatusCode::kInvalidArgument);
}

StatusOr<int> Doubled(int x) {
  EGO_ASSIGN_OR_RETURN(const int positive, ParsePositive(x));
  return 2 * positive;
}

TEST(StatusTest, AssignOrReturnAssignsOrPropagates) {
  ASSERT_TRUE(Doubled(4).ok());
  EXPECT_EQ(*Doubled(4), 8);
  const StatusOr<int> bad = Doubled(-4);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "must be positive");
}

TEST(CheckDeathTest, FailedCheckAbortsInEveryBuild) {
  EXPECT_DEATH(EGO_CHECK(1 + 1 == 3), "check failed: 1 \\+ 1 == 3");
  StatusOr<int> bad = ParsePositive(-1);
  EXPECT_DEATH((void)bad.value(), "check failed: ok\\(\\)");
}

TEST(LoggingTest, LevelFiltersAndSinkReceives) {
  std::vector<std::string> lines;
  SetLogSink([&](LogLevel, const std::string& m) { lines.push_back(m); });
  SetLogLevel(LogLevel::kWarning);
  EGO_LOG(kInfo) << "hidden";
  EGO_LOG(kWarning) << "shown " << 42;
  SetLogSink({});
  SetLogLevel(LogLevel::kInfo);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "shown 42");
}

}  // namespace
}  // namespace ego
