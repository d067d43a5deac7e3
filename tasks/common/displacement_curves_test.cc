#include "tasks/common/displacement_curves.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace ego {
namespace {

// A textured image shifted by (sx, sy) px a frame: every block's curve grows
// by that much a frame.
cv::Mat Shifted(const cv::Mat& texture, double sx, double sy) {
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, sx, 0, 1, sy);
  cv::Mat out;
  cv::warpAffine(texture, out, shift, cv::Size(320, 240), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

TEST(DisplacementCurvesTest, UniformShiftGivesStraightCurves) {
  cv::Mat texture(240, 320, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(texture, texture, cv::Size(0, 0), 2.0);
  DisplacementCurveBuilder builder;
  for (int f = 0; f < 6; ++f) {
    ASSERT_TRUE(builder.Add(Shifted(texture, 2.0 * f, -1.0 * f), f / 30.0).ok());
  }
  const DisplacementCurves& curves = builder.curves();
  ASSERT_EQ(curves.num_frames(), 6);
  ASSERT_EQ(curves.num_blocks(), 50);
  for (int b = 0; b < curves.num_blocks(); ++b) {
    EXPECT_NEAR(curves.x[5][b], 10.0, 0.5) << "block " << b;
    EXPECT_NEAR(curves.y[5][b], -5.0, 0.5) << "block " << b;
  }
  EXPECT_DOUBLE_EQ(curves.timestamps_s[5], 5 / 30.0);
}

TEST(DisplacementCurvesTest, RefusesFramesOfAnotherSize) {
  DisplacementCurveBuilder builder;
  ASSERT_TRUE(builder.Add(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), 0.0).ok());
  const Status status = builder.Add(cv::Mat(120, 160, CV_8UC1, cv::Scalar(0)), 0.1);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(builder.Add(cv::Mat(240, 320, CV_32FC1), 0.1).code(), StatusCode::kInvalidArgument);
}

TEST(DisplacementCurveOptions, ValidateNamesTheFieldAtFault) {
  EXPECT_TRUE(DisplacementCurveOptions().Validate().ok());
  DisplacementCurveOptions options;
  options.max_step_fraction = 0.0;
  const Status invalid = options.Validate();
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(invalid.message().find("max_step_fraction"), std::string::npos) << invalid.message();
  options = DisplacementCurveOptions();
  options.pyramid_levels = 0;
  EXPECT_NE(options.Validate().message().find("pyramid_levels"), std::string::npos);
}

}  // namespace
}  // namespace ego
