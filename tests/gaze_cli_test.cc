// End-to-end tests of `egotask gaze`: its inputs, errors and output file.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "datasets/task_results.h"
#include "tests/cli_test_util.h"
#include "tests/walk_trajectory_testing.h"

namespace ego {
namespace {

using ego::testing::RunEgotask;
using ego::testing::RunSynth;
using ego::testing::TemporaryFolder;
using ego::testing::WriteWalkWithFixation;

int Lines(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(GazeCliTest, HelpListsTheOptions) {
  const auto result = RunEgotask("gaze --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("--trajectory"), std::string::npos);
  EXPECT_NE(result.out.find("--thumbnails"), std::string::npos);
  EXPECT_NE(result.out.find("--method"), std::string::npos);
}

TEST(GazeCliTest, FindsTheFixationOfATrajectory) {
  TemporaryFolder folder;
  const Eigen::Vector3d target(14.0, 6.0, 0.8);
  WriteWalkWithFixation(folder / "traj.txt", target);
  const auto result = RunEgotask("gaze --trajectory '" + folder / "traj.txt" + "' -o '" +
                                 folder / "fix.json" + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const StatusOr<FixationResult> fixations = ReadFixationJson(folder / "fix.json");
  ASSERT_TRUE(fixations.ok()) << fixations.status().ToString();
  ASSERT_EQ(fixations->fixations.size(), 1u);
  const auto& f = fixations->fixations[0];
  EXPECT_NEAR(f.start_s, 8.0, 0.1);
  EXPECT_NEAR(f.end_s, 11.0, 0.1);
  EXPECT_LT((f.point_in_world - target).norm(), 0.01);
  EXPECT_NEAR(static_cast<double>(f.frames.front()), 240.0, 3.0);

  // Without -o the same document goes to stdout.
  const auto printed = RunEgotask("gaze -q --trajectory '" + folder / "traj.txt" + "'");
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  std::ifstream written(folder / "fix.json");
  const std::string expected((std::istreambuf_iterator<char>(written)),
                             std::istreambuf_iterator<char>());
  EXPECT_EQ(printed.out, expected);
}

TEST(GazeCliTest, NoInputIsAUsageError) {
  const auto result = RunEgotask("gaze");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(Lines(result.err), 1) << result.err;
}

TEST(GazeCliTest, MissingOrCorruptTrajectoryIsBadInputAndWritesNothing) {
  TemporaryFolder folder;
  auto result = RunEgotask("gaze --trajectory '" + folder / "none.txt" + "' -o '" +
                           folder / "fix.json" + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(Lines(result.err), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "fix.json"));

  std::ofstream(folder / "bad.txt") << "0.0 1 2 3 not a pose\n";
  result =
      RunEgotask("gaze --trajectory '" + folder / "bad.txt" + "' -o '" + folder / "fix.json" + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(Lines(result.err), 1) << result.err;
  EXPECT_NE(result.err.find("bad.txt"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(folder / "fix.json"));
}

TEST(GazeCliTest, FlowAndThumbnailsNeedTheVideo) {
  TemporaryFolder folder;
  WriteWalkWithFixation(folder / "traj.txt", Eigen::Vector3d(14.0, 6.0, 0.8));
  auto result = RunEgotask("gaze --method flow --trajectory '" + folder / "traj.txt" + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("VIDEO"), std::string::npos) << result.err;
  result = RunEgotask("gaze --trajectory '" + folder / "traj.txt" + "' --thumbnails '" +
                      folder / "thumbs" + "'");
  EXPECT_EQ(result.exit_code, 2);
}

TEST(GazeCliTest, BadFlagValuesAreUsageErrors) {
  TemporaryFolder folder;
  WriteWalkWithFixation(folder / "traj.txt", Eigen::Vector3d(14.0, 6.0, 0.8));
  const std::string trajectory = " --trajectory '" + folder / "traj.txt" + "'";
  for (const std::string flags : {"--method magic", "--window-step 0", "--max-ray-angle -1",
                                  "--min-duration 9", "--window abc"}) {
    const auto result = RunEgotask("gaze " + flags + trajectory);
    EXPECT_EQ(result.exit_code, 2) << flags;
    EXPECT_EQ(Lines(result.err), 1) << flags << ": " << result.err;
  }
}

TEST(GazeCliTest, MissingVideoIsBadInput) {
  TemporaryFolder folder;
  const auto result =
      RunEgotask("gaze '" + folder / "none.mp4" + "' -o '" + folder / "f.json" + "'");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_EQ(Lines(result.err), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "f.json"));
}

TEST(GazeCliTest, OutputInAMissingFolderFailsBeforeTheWork) {
  TemporaryFolder folder;
  WriteWalkWithFixation(folder / "traj.txt", Eigen::Vector3d(14.0, 6.0, 0.8));
  const auto result = RunEgotask("gaze --trajectory '" + folder / "traj.txt" + "' -o '" +
                                 folder / "no/such/fix.json" + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(Lines(result.err), 1) << result.err;
}

TEST(GazeCliTest, ThumbnailsOfASyntheticFixationMarkTheTarget) {
  // mixed_day seed 1 stands and stares from 6.6 s to 8.4 s; with the ground
  // truth as the trajectory, the thumbnail's marked point is the target,
  // which the fixating head keeps on the optical axis (the image centre).
  TemporaryFolder folder;
  const std::string synth = folder / "synth";
  auto result =
      RunSynth("--scenario mixed_day --seed 1 --frames 330 --size 160x120 --no-blur -q", synth);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = RunEgotask("gaze '" + synth + "/video.mp4' --trajectory '" + synth +
                      "/groundtruth.txt' -o '" + folder / "fix.json" + "' --thumbnails '" +
                      folder / "thumbs" + "' --thumbnail-format png -q");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const StatusOr<FixationResult> fixations = ReadFixationJson(folder / "fix.json");
  ASSERT_TRUE(fixations.ok());
  ASSERT_EQ(fixations->fixations.size(), 1u);
  EXPECT_NEAR(fixations->fixations[0].start_s, 6.57, 0.3);
  EXPECT_NEAR(fixations->fixations[0].end_s, 8.37, 0.3);
  const cv::Mat thumbnail = cv::imread(folder / "thumbs/fixation_000.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(thumbnail.empty());
  // The ring (radius 6 px at this size) is yellow on a gray picture: find it
  // on the horizontal through the image centre, 6 px to the right.
  const auto yellow = [&](int x, int y) {
    const cv::Vec3b bgr = thumbnail.at<cv::Vec3b>(y, x);
    return bgr[0] < 120 && bgr[1] > 170 && bgr[2] > 170;
  };
  int found = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) found += yellow(86 + dx, 60 + dy) ? 1 : 0;
  }
  EXPECT_GT(found, 0);
  EXPECT_FALSE(yellow(20, 20));
  EXPECT_FALSE(std::filesystem::exists(folder / "thumbs/fixation_001.png"));
}

}  // namespace
}  // namespace ego
