// End-to-end tests of egotask report: every file of the page is written,
// the page refers only to files beside it, and bad input writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "tests/cli_test_util.h"

namespace ego {
namespace {

namespace fs = std::filesystem;
using ego::testing::RunEgotask;
using ego::testing::RunSynth;
using ego::testing::TemporaryFolder;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int Lines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

class ReportCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TemporaryFolder();
    const ego::testing::CommandResult synth = RunSynth(
        "--scenario mixed_day --frames 150 --size 320x240 --no-blur --quiet", *folder_ / "input");
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string Video() { return *folder_ / "input/video.mp4"; }
  static TemporaryFolder* folder_;
};

TemporaryFolder* ReportCliTest::folder_ = nullptr;

TEST_F(ReportCliTest, WritesEveryFileAndAPageOfRelativeLinks) {
  const fs::path out = *folder_ / "report";
  const ego::testing::CommandResult result =
      RunEgotask("report '" + Video() + "' -o '" + out.string() + "' --no-progress");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name :
       {"index.html", "trajectory.txt", "trajectory.summary.json", "segment.json", "stairs.json",
        "gaze.json", "fastforward.json", "fastforward.mp4", "trajectory_top.png",
        "trajectory_side.png", "timeline.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 0u) << name;
  }
  for (const char* name : {"trajectory.summary.json", "segment.json", "stairs.json", "gaze.json",
                           "fastforward.json"}) {
    EXPECT_TRUE(nlohmann::json::accept(ReadText(out / name))) << name;
  }
  const nlohmann::json gaze = nlohmann::json::parse(ReadText(out / "gaze.json"));
  const nlohmann::json fastforward = nlohmann::json::parse(ReadText(out / "fastforward.json"));
  EXPECT_FALSE(fastforward["selected_frames"].empty());

  const std::string html = ReadText(out / "index.html");
  const std::regex link("(src|href)=\"([^\"]*)\"");
  std::set<std::string> targets;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it) {
    targets.insert((*it)[2].str());
  }
  EXPECT_TRUE(targets.count("fastforward.mp4"));
  EXPECT_TRUE(targets.count("trajectory_top.png"));
  EXPECT_TRUE(targets.count("timeline.png"));
  for (const std::string& target : targets) {
    EXPECT_EQ(target.find(':'), std::string::npos) << target << " is not a relative path";
    EXPECT_NE(target.front(), '/') << target;
    EXPECT_TRUE(fs::is_regular_file(out / target)) << target << " is not in the folder";
  }
  // One thumbnail a fixation, each on the page.
  for (size_t k = 0; k < gaze["fixations"].size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof(name), "fixation_%03zu.jpg", k % 1000);
    EXPECT_TRUE(targets.count(name)) << name;
  }
  EXPECT_NE(html.find("<video"), std::string::npos);
  EXPECT_NE(html.find("keyframes"), std::string::npos);
  // "loops closed": the engine's count when its summary has one, else a dash.
  const nlohmann::json trajectory_summary =
      nlohmann::json::parse(ReadText(out / "trajectory.summary.json"));
  const std::string loops_row =
      trajectory_summary.contains("loops")
          ? "<th>loops closed</th><td>" +
                std::to_string(trajectory_summary["loops"]["found"].get<int64_t>()) + " ("
          : std::string("<th>loops closed</th><td>\u2014");
  EXPECT_NE(html.find(loops_row), std::string::npos) << loops_row;
  EXPECT_NE(html.find("time: egomotion"), std::string::npos);
  // No temporary files left behind.
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(ReportCliTest, MissingVideoFailsWithOneLineAndNoFolder) {
  const fs::path out = *folder_ / "missing";
  const ego::testing::CommandResult result =
      RunEgotask("report '" + (*folder_ / "no_such.mp4") + "' -o '" + out.string() + "'");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_EQ(Lines(result.err), 1) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReportCliTest, FolderThatIsAFileIsRefused) {
  const fs::path out = *folder_ / "a_file";
  std::ofstream(out) << "keep";
  const ego::testing::CommandResult result =
      RunEgotask("report '" + Video() + "' -o '" + out.string() + "'");
  EXPECT_TRUE(result.exit_code == 1 || result.exit_code == 2) << result.exit_code;
  EXPECT_EQ(Lines(result.err), 1) << result.err;
  EXPECT_EQ(ReadText(out), "keep");
}

TEST_F(ReportCliTest, MissingOutputIsAUsageError) {
  const ego::testing::CommandResult result = RunEgotask("report '" + Video() + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(Lines(result.err), 1) << result.err;
}

}  // namespace
}  // namespace ego
