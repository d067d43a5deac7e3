#include "datasets/labels.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "datasets/task_results.h"

namespace ego {
namespace {

namespace fs = std::filesystem;

class LabelsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("egotask_labels_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

Labels Sample() {
  Labels labels;
  labels.fps = 30.0;
  for (int i = 0; i < 10; ++i) {
    labels.frames.push_back(
        {i, i / 30.0, i < 5 ? Activity::kTransit : Activity::kStairs, (i >= 2 && i <= 4) ? 7 : -1});
  }
  labels.fixations.push_back({7, 2, 4, 2 / 30.0, 4 / 30.0, Eigen::Vector3d(1.5, -0.2, 4.0)});
  return labels;
}

TEST_F(LabelsTest, RoundTrip) {
  ASSERT_TRUE(WriteLabelsJson(Path("labels.json"), Sample()).ok());
  auto read = ReadLabelsJson(Path("labels.json"));
  ASSERT_TRUE(read.ok()) << read.status().message();
  ASSERT_EQ(read->frames.size(), 10u);
  EXPECT_EQ(read->frames[6].activity, Activity::kStairs);
  EXPECT_EQ(read->frames[3].fixation_id, 7);
  ASSERT_EQ(read->fixations.size(), 1u);
  EXPECT_EQ(read->fixations[0].end_frame, 4);
  EXPECT_NEAR(read->fixations[0].target_in_world.z(), 4.0, 1e-12);
}

TEST_F(LabelsTest, OverlappingFixationsAreRejected) {
  Labels labels = Sample();
  labels.fixations.push_back({8, 4, 6, 4 / 30.0, 6 / 30.0, Eigen::Vector3d(0, 0, 1)});
  const Status status = WriteLabelsJson(Path("bad.json"), labels);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("overlap"), std::string::npos);
  EXPECT_FALSE(fs::exists(Path("bad.json")));
}

TEST_F(LabelsTest, WrongFilesAreClearErrors) {
  std::ofstream(Path("other.json")) << R"({"format":"egotask.gaze/1","fixations":[]})";
  auto wrong = ReadLabelsJson(Path("other.json"));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("not a labels file"), std::string::npos);
  // fuzz/labels_fuzzer: a "format" that is not a string threw out of the reader.
  std::ofstream(Path("array_format.json")) << R"({"format":["egotask.labels/1"],"frames":[]})";
  auto array_format = ReadLabelsJson(Path("array_format.json"));
  ASSERT_FALSE(array_format.ok());
  EXPECT_NE(array_format.status().message().find("not a labels file"), std::string::npos);
  std::ofstream(Path("broken.json")) << "{\"format\": ";
  EXPECT_EQ(ReadLabelsJson(Path("broken.json")).status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(ReadLabelsJson(Path("missing.json")).status().code(), StatusCode::kNotFound);
  std::ofstream(Path("activity.json"))
      << R"({"format":"egotask.labels/1","fps":30,"frames":[{"index":0,"t":0,"activity":"running"}],"fixations":[]})";
  auto activity = ReadLabelsJson(Path("activity.json"));
  ASSERT_FALSE(activity.ok());
  EXPECT_NE(activity.status().message().find("unknown activity 'running'"), std::string::npos);
}

TEST_F(LabelsTest, TaskResultsRoundTripAndCheckFormat) {
  FrameClassification segment;
  segment.format = FrameClassification::kSegmentFormat;
  segment.fps = 30.0;
  segment.frames.push_back({0, 0.0, "transit", 0.9});
  segment.segments.push_back({0.0, 0.0, "transit"});
  ASSERT_TRUE(WriteFrameClassificationJson(Path("seg.json"), segment).ok());
  auto seg = ReadFrameClassificationJson(Path("seg.json"));
  ASSERT_TRUE(seg.ok()) << seg.status().message();
  EXPECT_EQ(seg->frames[0].label, "transit");
  EXPECT_NEAR(seg->frames[0].probability, 0.9, 1e-12);

  FastForwardResult ff;
  ff.speedup = 10;
  ff.method = "uniform";
  ff.selected_frames = {0, 10, 20};
  ASSERT_TRUE(WriteFastForwardJson(Path("ff.json"), ff).ok());
  auto ff_read = ReadFastForwardJson(Path("ff.json"));
  ASSERT_TRUE(ff_read.ok());
  EXPECT_EQ(ff_read->selected_frames.size(), 3u);
  EXPECT_FALSE(ReadFixationJson(Path("ff.json")).ok());
  std::ofstream(Path("unsorted.json"))
      << R"({"format":"egotask.fastforward/1","speedup":2,"selected_frames":[0,5,3]})";
  EXPECT_FALSE(ReadFastForwardJson(Path("unsorted.json")).ok());
}

}  // namespace
}  // namespace ego
