// The same input and options give the same bytes: `egotask egomotion` and
// `egotask report` with --threads 1, run twice, and with --threads 2 against
// --threads 1. Wall-clock timings (timing_s of the summary, the time rows of
// the page) and the output path the summary names are the only parts that
// may differ; they are removed before comparing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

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

// A file's bytes, without the wall-clock timings it may hold.
std::string Comparable(const fs::path& path) {
  const std::string text = ReadText(path);
  if (path.filename().string().find("summary.json") != std::string::npos) {
    nlohmann::json summary = nlohmann::json::parse(text);
    EXPECT_TRUE(summary.contains("timing_s")) << path;
    summary.erase("timing_s");
    summary.erase("trajectory");  // The path it was written to, another folder each run.
    return summary.dump();
  }
  if (path.extension() == ".html") {
    // Rows "time: <stage>" of the summary table.
    return std::regex_replace(text, std::regex("(time: [^<]*</t[dh]>\\s*<td>)[^<]*"), "$1");
  }
  return text;
}

// Every file of `dir` by relative path, in comparable form.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), dir).string()] = Comparable(entry.path());
    }
  }
  return files;
}

void ExpectSameFiles(const fs::path& a, const fs::path& b) {
  const std::map<std::string, std::string> first = Files(a);
  const std::map<std::string, std::string> second = Files(b);
  ASSERT_FALSE(first.empty());
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, _] : first) names_a.push_back(name);
  for (const auto& [name, _] : second) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, bytes] : first) {
    EXPECT_TRUE(bytes == second.at(name)) << name << " differs between " << a << " and " << b;
  }
}

class DeterminismTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TemporaryFolder();
    const auto synth =
        RunSynth("--scenario mixed_day --seed 4 --frames 240 --size 320x240 --no-blur --quiet",
                 *folder_ / "input");
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string Video() { return *folder_ / "input/video.mp4"; }
  static TemporaryFolder* folder_;
};

TemporaryFolder* DeterminismTest::folder_ = nullptr;

TEST_F(DeterminismTest, EgomotionGivesTheSameBytes) {
  std::vector<fs::path> runs;
  for (const char* threads : {"1", "1", "2"}) {
    const fs::path dir = folder_->path() / ("egomotion" + std::to_string(runs.size()));
    fs::create_directories(dir);
    const auto run = RunEgotask("egomotion '" + Video() + "' -o '" + (dir / "traj.txt").string() +
                                "' --threads " + threads + " --no-progress -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    runs.push_back(dir);
  }
  EXPECT_GT(ReadText(runs[0] / "traj.txt").size(), 240u * 40u);
  ExpectSameFiles(runs[0], runs[1]);  // --threads 1 twice.
  ExpectSameFiles(runs[0], runs[2]);  // --threads 1 and 2.
}

TEST_F(DeterminismTest, ReportGivesTheSameBytes) {
  std::vector<fs::path> runs;
  for (const char* threads : {"1", "1"}) {
    const fs::path dir = folder_->path() / ("report" + std::to_string(runs.size()));
    const auto run = RunEgotask("report '" + Video() + "' -o '" + dir.string() + "' --threads " +
                                threads + " --no-progress -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    runs.push_back(dir);
  }
  ExpectSameFiles(runs[0], runs[1]);
}

}  // namespace
}  // namespace ego
