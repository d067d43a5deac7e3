#include "datasets/image_sequence.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/base/logging.h"
#include "datasets/frame_source.h"

namespace ego {
namespace {

namespace fs = std::filesystem;

// An image whose every pixel encodes `value`, so a test can tell frames apart.
cv::Mat NumberedImage(int value, int width = 64, int height = 48) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(value, value, value));
  cv::circle(image, {width / 2, height / 2}, 5, cv::Scalar(255, 0, 0), -1);
  return image;
}

std::vector<Frame> ReadAll(FrameSource* source) {
  std::vector<Frame> frames;
  Frame frame;
  while (true) {
    StatusOr<bool> more = source->Next(&frame);
    EXPECT_TRUE(more.ok()) << more.status().message();
    if (!more.ok() || !*more) break;
    frames.push_back(frame);
    frames.back().gray = frame.gray.clone();
  }
  return frames;
}

class ImageSequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("egotask_imgseq_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    SetLogSink({});
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(ImageSequenceTest, FolderInNaturalOrderWithFps) {
  // Written out of order and with names that sort wrongly as plain text.
  for (int i : {10, 2, 1, 0, 3}) {
    cv::imwrite((dir_ / ("frame" + std::to_string(i) + ".png")).string(), NumberedImage(i * 20));
  }
  std::ofstream(dir_ / "notes.txt") << "not an image";
  FrameSourceOptions options;
  options.fps = 10.0;
  auto source = OpenFrameSource(dir_.string(), options);
  ASSERT_TRUE(source.ok()) << source.status().message();
  EXPECT_EQ((*source)->info().kind, "image-folder");
  EXPECT_EQ((*source)->info().frame_count, 5);
  const std::vector<Frame> frames = ReadAll(source->get());
  ASSERT_EQ(frames.size(), 5u);
  const int expected[] = {0, 1, 2, 3, 10};
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].gray.at<uint8_t>(0, 0), expected[i] * 20) << i;
    EXPECT_DOUBLE_EQ(frames[i].timestamp_s, static_cast<double>(i) / 10.0);
    EXPECT_EQ(frames[i].index, static_cast<int64_t>(i));
  }
}

TEST_F(ImageSequenceTest, RangeStrideAndMaxWidth) {
  for (int i = 0; i < 20; ++i) {
    cv::imwrite((dir_ / cv::format("%03d.png", i)).string(), NumberedImage(i, 160, 120));
  }
  FrameSourceOptions options;
  options.fps = 10.0;
  options.start_s = 0.5;  // frames 5..
  options.end_s = 1.5;    // ..14
  options.stride = 3;     // 5, 8, 11, 14
  options.max_width = 80;
  options.color = true;
  auto source = OpenFrameSource(dir_.string(), options);
  ASSERT_TRUE(source.ok()) << source.status().message();
  EXPECT_EQ((*source)->info().width, 80);
  EXPECT_EQ((*source)->info().height, 60);
  const std::vector<Frame> frames = ReadAll(source->get());
  ASSERT_EQ(frames.size(), 4u);
  const int64_t expected[] = {5, 8, 11, 14};
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].index, expected[i]);
    EXPECT_EQ(frames[i].gray.cols, 80);
    EXPECT_EQ(frames[i].color.type(), CV_8UC3);
  }
}

TEST_F(ImageSequenceTest, TumListWithMissingAndUnreadableImages) {
  fs::create_directories(dir_ / "rgb");
  std::ofstream list(dir_ / "rgb.txt");
  list << "# color images\n# file: 'test.bag'\n# timestamp filename\n";
  for (int i = 0; i < 6; ++i) {
    const std::string name = "rgb/" + std::to_string(1305031102.0 + 0.033 * i) + ".png";
    list << cv::format("%.6f", 1305031102.0 + 0.033 * i) << " " << name << "\n";
    if (i == 2) continue;  // missing
    if (i == 4) {
      std::ofstream(dir_ / name) << "garbage, not a png";  // unreadable
      continue;
    }
    cv::imwrite((dir_ / name).string(), NumberedImage(i * 10));
  }
  list.close();
  std::vector<std::string> warnings;
  SetLogSink([&](LogLevel level, const std::string& m) {
    if (level == LogLevel::kWarning) warnings.push_back(m);
  });
  auto source = OpenFrameSource(dir_.string(), {});
  ASSERT_TRUE(source.ok()) << source.status().message();
  EXPECT_EQ((*source)->info().kind, "tum");
  const std::vector<Frame> frames = ReadAll(source->get());
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_NEAR(frames[0].timestamp_s, 1305031102.0, 1e-6);
  EXPECT_NEAR(frames[3].timestamp_s, 1305031102.0 + 0.033 * 5, 1e-6);
  EXPECT_EQ(frames[2].index, 3);
  EXPECT_EQ((*source)->stats().corrupt_frames, 2);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("2 missing, unreadable or differently sized"), std::string::npos)
      << warnings[0];
}

TEST_F(ImageSequenceTest, MalformedTumListNamesTheLine) {
  std::ofstream(dir_ / "rgb.txt") << "# header\n1.0 a.png\nnot-a-number b.png\n";
  auto source = OpenFrameSource(dir_.string(), {});
  ASSERT_FALSE(source.ok());
  EXPECT_NE(source.status().message().find("rgb.txt:3: bad timestamp"), std::string::npos)
      << source.status().message();
}

TEST_F(ImageSequenceTest, EmptyAndMissingFoldersAreClearErrors) {
  auto empty = OpenFrameSource(dir_.string(), {});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(empty.status().message().find("no images"), std::string::npos);
  auto missing = OpenFrameSource((dir_ / "nope").string(), {});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
}

TEST_F(ImageSequenceTest, BadOptionsAreRejected) {
  cv::imwrite((dir_ / "a.png").string(), NumberedImage(1));
  FrameSourceOptions options;
  options.stride = 0;
  auto source = OpenFrameSource(dir_.string(), options);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kInvalidArgument);
}

TEST(EurocSequenceTest, ReadsSharedMicroSequence) {
  const char* shared = std::getenv("EGOTASK_SHARED_DATA");
  ASSERT_NE(shared, nullptr);
  const fs::path root = fs::path(shared) / "euroc_v101_micro";
  ASSERT_TRUE(fs::exists(root)) << root;
  for (const fs::path& path : {root, root / "mav0", root / "mav0" / "cam0"}) {
    auto source = OpenFrameSource(path.string(), {});
    ASSERT_TRUE(source.ok()) << path << ": " << source.status().message();
    EXPECT_EQ((*source)->info().kind, "euroc");
    EXPECT_EQ((*source)->info().width, 752);
    EXPECT_EQ((*source)->info().height, 480);
    EXPECT_EQ((*source)->info().frame_count, 95);
    EXPECT_NEAR((*source)->info().fps, 20.0, 0.05);
  }
  auto source = OpenFrameSource(root.string(), {});
  ASSERT_TRUE(source.ok());
  const std::vector<Frame> frames = ReadAll(source->get());
  ASSERT_EQ(frames.size(), 95u);
  // First and second rows of mav0/cam0/data.csv.
  EXPECT_NEAR(frames[0].timestamp_s, 1403715273.262142976, 1e-6);
  EXPECT_NEAR(frames[1].timestamp_s - frames[0].timestamp_s, 0.050000128, 1e-6);
  EXPECT_EQ(frames[0].gray.type(), CV_8UC1);
}

}  // namespace
}  // namespace ego
