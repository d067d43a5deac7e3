// End-to-end tests of `egotask fastforward` on a short rendered walk.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "datasets/frame_source.h"
#include "datasets/task_results.h"
#include "tests/cli_test_util.h"

namespace ego {
namespace {

using testing::RunEgotask;
using testing::TemporaryFolder;

// One rendered walk for all tests of this file (rendering is the slow part).
class FastForwardCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TemporaryFolder();
    const testing::CommandResult synth = testing::RunSynth(
        "--scenario street_walk --seed 2 --frames 150 --size 320x240 --no-blur -q",
        *folder_ / "walk");
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string Walk(const std::string& name) { return *folder_ / ("walk/" + name); }
  static std::string Out(const std::string& name) { return *folder_ / name; }

  static TemporaryFolder* folder_;
};
TemporaryFolder* FastForwardCliTest::folder_ = nullptr;

int64_t CountFrames(const std::string& path, FrameSourceInfo* info) {
  StatusOr<std::unique_ptr<FrameSource>> source = OpenFrameSource(path, FrameSourceOptions());
  EXPECT_TRUE(source.ok()) << source.status().message();
  if (!source.ok()) return -1;
  *info = (*source)->info();
  Frame frame;
  int64_t count = 0;
  while (true) {
    StatusOr<bool> more = (*source)->Next(&frame);
    EXPECT_TRUE(more.ok());
    if (!more.ok() || !*more) break;
    ++count;
  }
  return count;
}

TEST_F(FastForwardCliTest, VideoFrameCountMatchesTheSelection) {
  for (const std::string method : {"egosampling", "hyperlapse", "uniform"}) {
    SCOPED_TRACE(method);
    const std::string video = Out(method + ".mp4");
    const std::string frames = Out(method + ".json");
    const std::string summary = Out(method + ".summary.json");
    const testing::CommandResult r =
        RunEgotask("fastforward '" + Walk("video.mp4") + "' --trajectory '" +
                   Walk("groundtruth.txt") + "' --speedup 5 --method " + method + " -o '" + video +
                   "' --frames '" + frames + "' --summary '" + summary + "' --no-progress");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    StatusOr<FastForwardResult> selection = ReadFastForwardJson(frames);
    ASSERT_TRUE(selection.ok()) << selection.status().message();
    EXPECT_EQ(selection->method, method);
    EXPECT_DOUBLE_EQ(selection->speedup, 5.0);
    ASSERT_GE(selection->selected_frames.size(), 20u);
    ASSERT_LE(selection->selected_frames.size(), 40u);
    FrameSourceInfo info;
    EXPECT_EQ(CountFrames(video, &info), static_cast<int64_t>(selection->selected_frames.size()));
    EXPECT_EQ(info.width, 320);
    EXPECT_EQ(info.height, 240);
    EXPECT_NEAR(info.duration_s, selection->selected_frames.size() / 30.0, 0.1);
    std::ifstream in(summary);
    const nlohmann::json document = nlohmann::json::parse(in);
    EXPECT_EQ(document["frames_written"].get<int64_t>(),
              static_cast<int64_t>(selection->selected_frames.size()));
    EXPECT_GT(document["image_shakiness"]["pairs"].get<int>(), 0);
  }
}

TEST_F(FastForwardCliTest, StabilizedOutputHasTheCropSize) {
  const std::string video = Out("stable.mp4");
  const testing::CommandResult r = RunEgotask(
      "fastforward '" + Walk("video.mp4") + "' --trajectory '" + Walk("groundtruth.txt") +
      "' --speedup 4 --stabilize --crop 0.5 -o '" + video + "' --bitrate 500 --no-progress");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  FrameSourceInfo info;
  EXPECT_GT(CountFrames(video, &info), 30);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
}

TEST_F(FastForwardCliTest, ComputesTheEgomotionWithoutATrajectory) {
  const std::string frames = Out("engine.json");
  const testing::CommandResult r =
      RunEgotask("fastforward '" + Walk("video.mp4") + "' --speedup 5 --frames '" + frames +
                 "' --no-progress -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  StatusOr<FastForwardResult> selection = ReadFastForwardJson(frames);
  ASSERT_TRUE(selection.ok());
  EXPECT_GE(selection->selected_frames.size(), 20u);
}

TEST_F(FastForwardCliTest, BadInputEndsWithOneLineAndNoOutput) {
  const std::string video = Out("bad.mp4");
  const std::string traj = "--trajectory '" + Walk("groundtruth.txt") + "' -o '" + video + "'";
  struct Case {
    std::string arguments;
    int exit_code;
  };
  const Case cases[] = {
      {"'" + Out("missing.mp4") + "' " + traj, 1},
      {"'" + Walk("video.mp4") + "' --trajectory '" + Out("missing.txt") + "' -o '" + video + "'",
       1},
      {"'" + Walk("video.mp4") + "' --method fastest " + traj, 2},
      {"'" + Walk("video.mp4") + "' --speedup 0.5 " + traj, 2},
      {"'" + Walk("video.mp4") + "' --size 321x240 " + traj, 2},
      {"'" + Walk("video.mp4") + "' --trajectory '" + Walk("groundtruth.txt") + "'", 2},
      {"'" + Walk("video.mp4") + "' --trajectory '" + Walk("labels.json") + "' -o '" + video + "'",
       1},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const testing::CommandResult r = RunEgotask("fastforward " + c.arguments + " --no-progress");
    EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(video));
  }
  // A trajectory of another video (its timestamps an hour later) matches no frame.
  const std::string shifted = Out("shifted.txt");
  {
    std::ifstream in(Walk("groundtruth.txt"));
    std::ofstream out(shifted);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      const size_t space = line.find(' ');
      out << std::stod(line.substr(0, space)) + 3600.0 << line.substr(space) << "\n";
    }
  }
  const testing::CommandResult r =
      RunEgotask("fastforward '" + Walk("video.mp4") + "' --trajectory '" + shifted + "' -o '" +
                 video + "' --no-progress");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("timestamp"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(video));
}

TEST_F(FastForwardCliTest, HelpListsTheOptions) {
  const testing::CommandResult r = RunEgotask("fastforward --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--speedup", "--method", "--trajectory", "--stabilize", "--bitrate",
                             "--frames", "--size"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

}  // namespace
}  // namespace ego
