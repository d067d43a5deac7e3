// The bad-input corpus of issue 10, built here (ffmpeg CLI and libav): files
// that cameras and tools produce, each run through every subcommand that reads
// it as a subprocess with a time limit. Each run must end with a defined exit
// code (never a crash or a hang) and either one error line and no output file,
// or warnings and a correct (possibly partial) result. docs/reliability.md
// lists the corpus with what each command does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/trajectory.h"
#include "datasets/video_writer.h"
#include "tests/cli_test_util.h"

namespace ego {
namespace {

namespace fs = std::filesystem;
using ego::testing::CommandResult;
using ego::testing::RunEgotask;
using ego::testing::RunSynth;
using ego::testing::TemporaryFolder;

// Seconds a run may take before it counts as a hang (sanitizer builds are
// several times slower than Release).
constexpr int kTimeoutS = 240;
constexpr int kBaseFrames = 90;  // Frames of the synthetic base video.

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

int Ffmpeg(const std::string& arguments) {
  return std::system(("ffmpeg -nostdin -v error -y " + arguments).c_str());
}

// Every file under `dir` (recursively), as paths relative to it.
std::vector<std::string> FilesUnder(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files.push_back(fs::relative(entry.path(), dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A run that must fail: the defined exit code, one error line on stderr
// saying "egotask <command>: error: ..." with `says` in it (after warnings,
// if any, about what was read), and nothing at all written into `out`.
void ExpectCleanFailure(const CommandResult& run, const std::string& command, int exit_code,
                        const std::string& says, const fs::path& out) {
  EXPECT_EQ(run.exit_code, exit_code) << run.err;
  const std::vector<std::string> lines = Lines(run.err);
  ASSERT_FALSE(lines.empty());
  // Warnings of what was read before the failure may come first.
  for (size_t i = 0; i + 1 < lines.size(); ++i) {
    EXPECT_EQ(lines[i].rfind("egotask: warning: ", 0), 0u) << run.err;
  }
  const std::string& error = lines.back();
  EXPECT_EQ(error.rfind("egotask " + command + ": error: ", 0), 0u) << error;
  EXPECT_NE(error.find(says), std::string::npos) << error << " (expected: " << says << ")";
  const std::vector<std::string> written = FilesUnder(out);
  EXPECT_TRUE(written.empty()) << "left behind: " << written.front();
}

// A run that must succeed: exit 0, every stderr line a warning, one of them
// saying `warns` when that is not empty (none at all when it is), and no
// temporary file left in `out`.
void ExpectSuccess(const CommandResult& run, const std::string& warns, const fs::path& out) {
  EXPECT_EQ(run.exit_code, 0) << run.err;
  bool warned = false;
  for (const std::string& line : Lines(run.err)) {
    EXPECT_EQ(line.rfind("egotask: warning: ", 0), 0u) << line;
    warned = warned || (!warns.empty() && line.find(warns) != std::string::npos);
  }
  if (warns.empty()) {
    EXPECT_TRUE(run.err.empty()) << run.err;
  } else {
    EXPECT_TRUE(warned) << "no warning saying '" << warns << "' in:\n" << run.err;
  }
  for (const std::string& file : FilesUnder(out)) {
    EXPECT_EQ(file.find(".tmp"), std::string::npos) << file;
  }
}

nlohmann::json ReadJson(const fs::path& path) {
  const std::string text = ReadText(path);
  EXPECT_TRUE(nlohmann::json::accept(text)) << path;
  return nlohmann::json::accept(text) ? nlohmann::json::parse(text) : nlohmann::json();
}

class BadInputTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TemporaryFolder();
    ASSERT_EQ(std::system("ffmpeg -version >/dev/null 2>&1"), 0) << "ffmpeg is needed";
    const CommandResult synth =
        RunSynth("--scenario mixed_day --seed 2 --frames " + std::to_string(kBaseFrames) +
                     " --size 160x120 --no-blur --quiet",
                 *folder_ / "base", kTimeoutS);
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::string Base(const std::string& name) { return *folder_ / ("base/" + name); }
  static std::string Corpus(const std::string& name) {
    fs::create_directories(folder_->path() / "corpus");
    return *folder_ / ("corpus/" + name);
  }
  // A fresh, not yet existing folder for the outputs of one run.
  static fs::path NewOut() {
    static int counter = 0;
    return folder_->path() / ("out" + std::to_string(counter++));
  }
  static TemporaryFolder* folder_;
};

TemporaryFolder* BadInputTest::folder_ = nullptr;

// --- Video files ----------------------------------------------------------

// The commands that read a video, as argument lists with {IN} for the video
// and {OUT} for an empty output folder (report creates its own inside it).
struct VideoCommand {
  std::string name;
  std::string arguments;
};

const std::vector<VideoCommand>& VideoCommands() {
  static const std::vector<VideoCommand> commands = {
      {"probe", "probe {IN} --json -q"},
      {"egomotion", "egomotion {IN} -o {OUT}/traj.txt {RUN}"},
      {"segment", "segment {IN} -o {OUT}/segment.json --save-trajectory {OUT}/traj.txt {RUN}"},
      {"stairs", "stairs {IN} -o {OUT}/stairs.json {RUN}"},
      {"gaze", "gaze {IN} -o {OUT}/gaze.json --thumbnails {OUT}/thumbs {RUN}"},
      {"fastforward", "fastforward {IN} --speedup 4 -o {OUT}/ff.mp4 --frames {OUT}/ff.json {RUN}"},
      {"report", "report {IN} -o {OUT}/report {RUN}"},
      {"train",
       "train segment --data {IN} {LABELS} --data {IN} {LABELS} --folds 2 -o {OUT}/model.json "
       "-q --camera pinhole-90 --width 160"},
  };
  return commands;
}

std::string Expand(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
      text.replace(at, key.size(), value);
      at += value.size();
    }
  }
  return text;
}

// What the commands must do with one video of the corpus.
struct VideoCase {
  std::string file;
  // Exit code of the commands that decode the video, and a piece of their
  // error line (exit != 0) or of their warning (exit 0; empty: no warning).
  int exit_code = 0;
  std::string says;
  // With exit 0: the frames the trajectory must have (-1: fewer than the
  // base video's, at least one).
  int frames = -1;
  // The same for probe, which only reads the header and demuxes.
  int probe_exit_code = 0;
  std::string probe_says;
  // Exit codes per command where they differ from exit_code (e.g. a task
  // refusing a trajectory too short for it), with a piece of the line.
  std::map<std::string, std::pair<int, std::string>> exceptions;
};

// A file no command can read: exit 1 and `says` from every command.
VideoCase Unreadable(const std::string& file, const std::string& says) {
  VideoCase c;
  c.file = file;
  c.exit_code = 1;
  c.says = says;
  c.probe_exit_code = 1;
  c.probe_says = says;
  return c;
}

// A file whose `frames` (-1: some) decodable frames every command uses,
// warning with `warns` (empty: no warning) when decoding.
VideoCase Readable(const std::string& file, int frames, const std::string& warns) {
  VideoCase c;
  c.file = file;
  c.frames = frames;
  c.says = warns;
  return c;
}

// An image folder or sequence: like a readable video, but probe takes files only.
VideoCase Folder(const std::string& file, int frames, const std::string& warns) {
  VideoCase c = Readable(file, frames, warns);
  c.exceptions["probe"] = {1, "not a video file (a folder)"};
  return c;
}

class BadVideoTest : public BadInputTest {
 protected:
  static void SetUpTestSuite() {
    BadInputTest::SetUpTestSuite();
    if (::testing::Test::HasFatalFailure()) return;
    // Labels for train: standing for the first 3 frames, then walking (both
    // classes even in the shortest videos).
    WriteText(Corpus("labels.csv"), "start_s,end_s,label\n0,0.1,stationary\n0.1,10,transit\n");
  }

  void RunCase(const VideoCase& c) {
    const std::string input = Corpus(c.file);
    ASSERT_TRUE(fs::exists(input)) << input;
    for (const VideoCommand& command : VideoCommands()) {
      SCOPED_TRACE(c.file + " through " + command.name);
      const fs::path out = NewOut();
      fs::create_directories(out);
      const std::string arguments = Expand(
          command.arguments, {{"{IN}", Quote(input)},
                              {"{OUT}", out.string()},
                              {"{LABELS}", Quote(Corpus("labels.csv"))},
                              {"{RUN}", "--camera pinhole-90 --width 160 --no-progress -q"}});
      const CommandResult run = RunEgotask(arguments, kTimeoutS);
      ASSERT_NE(run.exit_code, 124) << "hang: " << arguments;
      int exit_code = command.name == "probe" ? c.probe_exit_code : c.exit_code;
      std::string says = command.name == "probe" ? c.probe_says : c.says;
      if (auto it = c.exceptions.find(command.name); it != c.exceptions.end()) {
        std::tie(exit_code, says) = it->second;
      }
      if (exit_code != 0) {
        ExpectCleanFailure(run, command.name, exit_code, says, out);
        continue;
      }
      // Warnings come from decoding; train and probe (with -q and --json)
      // decode too, so they say the same.
      ExpectSuccess(run, command.name == "probe" ? c.probe_says : says, out);
      CheckOutputs(command.name, run, out, c.frames);
    }
  }

  // The outputs of a successful run: complete files of the right kind, the
  // trajectory with one pose a decodable frame.
  static void CheckOutputs(const std::string& command, const CommandResult& run,
                           const fs::path& out, int frames) {
    const auto check_trajectory = [&](const fs::path& path) {
      StatusOr<Trajectory> trajectory = ReadTumTrajectory(path.string());
      ASSERT_TRUE(trajectory.ok()) << trajectory.status().message();
      const int poses = static_cast<int>(trajectory->poses.size());
      if (frames >= 0) {
        EXPECT_EQ(poses, frames);
      } else {
        EXPECT_GE(poses, 1);
        EXPECT_LT(poses, kBaseFrames);
      }
      const nlohmann::json summary = ReadJson(TrajectorySummaryPathFor(path.string()));
      EXPECT_EQ(summary.value("frames", -1), poses);
      EXPECT_FALSE(summary.value("partial", true));
    };
    if (command == "probe") {
      ASSERT_TRUE(nlohmann::json::accept(run.out)) << run.out;
      const nlohmann::json probe = nlohmann::json::parse(run.out);
      EXPECT_GT(probe["width"].get<int>(), 0);
    } else if (command == "egomotion" || command == "segment") {
      check_trajectory(out / "traj.txt");
      if (command == "segment") {
        EXPECT_FALSE(ReadJson(out / "segment.json")["frames"].empty());
      }
    } else if (command == "stairs") {
      EXPECT_FALSE(ReadJson(out / "stairs.json")["frames"].empty());
    } else if (command == "gaze") {
      EXPECT_TRUE(ReadJson(out / "gaze.json").contains("fixations"));
    } else if (command == "fastforward") {
      EXPECT_FALSE(ReadJson(out / "ff.json")["selected_frames"].empty());
      EXPECT_GT(fs::file_size(out / "ff.mp4"), 0u);
    } else if (command == "report") {
      EXPECT_TRUE(fs::is_regular_file(out / "report/index.html"));
      check_trajectory(out / "report/trajectory.txt");
    } else if (command == "train") {
      EXPECT_EQ(ReadJson(out / "model.json").value("format", ""), "egotask.activity_model/1");
    }
  }
};

TEST_F(BadVideoTest, NotVideoFiles) {
  WriteText(Corpus("empty.mp4"), "");
  {
    std::ofstream random(Corpus("random.mp4"), std::ios::binary);
    std::mt19937 rng(7);
    for (int i = 0; i < 50000; ++i) random.put(static_cast<char>(rng()));
  }
  WriteText(Corpus("text.mp4"), "This is not a video.\nJust some text in a file named .mp4\n");
  ASSERT_EQ(Ffmpeg("-f lavfi -i sine=duration=1 -c:a aac " + Quote(Corpus("audio.mp4"))), 0);
  RunCase(Unreadable("empty.mp4", "empty file"));
  RunCase(Unreadable("random.mp4", "not a video file"));
  RunCase(Unreadable("text.mp4", "not a video file"));
  RunCase(Unreadable("audio.mp4", "no video stream"));
}

TEST_F(BadVideoTest, CutAndCorruptVideos) {
  const std::string video = Base("video.mp4");  // H.264 in MP4, index first (faststart).
  const std::string bytes = ReadText(video);
  for (int percent : {10, 50, 90}) {
    WriteText(Corpus("cut" + std::to_string(percent) + ".mp4"),
              bytes.substr(0, bytes.size() * percent / 100));
  }
  // The same video with its index at the end (ffmpeg's default): a cut file
  // has no index at all.
  ASSERT_EQ(Ffmpeg("-i " + Quote(video) + " -c copy " + Quote(Corpus("moov_last.mp4"))), 0);
  const std::string moov_last = ReadText(Corpus("moov_last.mp4"));
  WriteText(Corpus("cut50_moov_last.mp4"), moov_last.substr(0, moov_last.size() / 2));
  // 4 KB of noise over packets in the middle of the data.
  std::string corrupt = bytes;
  std::mt19937 rng(11);
  for (size_t i = corrupt.size() / 2; i < corrupt.size() / 2 + 4096; ++i) {
    corrupt[i] = static_cast<char>(rng());
  }
  WriteText(Corpus("corrupt.mp4"), corrupt);

  VideoCase cut10 = Readable("cut10.mp4", -1, "truncated");
  RunCase(cut10);
  RunCase(Readable("cut50.mp4", -1, "truncated"));
  RunCase(Readable("cut90.mp4", -1, "truncated"));
  RunCase(Unreadable("cut50_moov_last.mp4", "not a video file"));
  RunCase(Readable("corrupt.mp4", -1, "corrupt"));
  // Two MPEG-TS streams one after the other: the second of another size
  // (frames keep the first size; the switch costs a packet), or with its
  // clock starting again (the frames that go back in time are skipped).
  ASSERT_EQ(Ffmpeg("-i " + Quote(video) + " -frames:v 45 -c:v libx264 -f mpegts " +
                   Quote(Corpus("first.ts"))),
            0);
  ASSERT_EQ(Ffmpeg("-ss 1.5 -i " + Quote(video) +
                   " -vf scale=320:240 -c:v libx264 -output_ts_offset 1.5 -f mpegts " +
                   Quote(Corpus("bigger.ts"))),
            0);
  ASSERT_EQ(
      Ffmpeg("-ss 1.5 -i " + Quote(video) + " -c:v libx264 -f mpegts " + Quote(Corpus("again.ts"))),
      0);
  const std::string first = ReadText(Corpus("first.ts"));
  WriteText(Corpus("size_change.ts"), first + ReadText(Corpus("bigger.ts")));
  // MPEG-TS clocks start at 1.4 s: the labels' first 0.1 s (stationary)
  // label no frame, so train sees one class only and says so.
  VideoCase size_change = Readable("size_change.ts", -1, "corrupt");
  size_change.exceptions["train"] = {1, "only one class"};
  RunCase(size_change);
  WriteText(Corpus("time_back.ts"), first + ReadText(Corpus("again.ts")));
  VideoCase time_back = Readable("time_back.ts", -1, "timestamp goes back in time");
  time_back.exceptions["train"] = {1, "only one class"};
  RunCase(time_back);
}

TEST_F(BadVideoTest, ZeroAndOneFrameVideos) {
  VideoWriterOptions options;
  options.width = 160;
  options.height = 120;
  {
    // A valid MP4 with a video stream and not a single frame.
    StatusOr<std::unique_ptr<VideoWriter>> writer = VideoWriter::Open(Corpus("zero.mp4"), options);
    ASSERT_TRUE(writer.ok()) << writer.status().message();
    ASSERT_TRUE((*writer)->Close().ok());
  }
  ASSERT_EQ(Ffmpeg("-i " + Quote(Base("video.mp4")) + " -frames:v 1 -c:v libx264 " +
                   Quote(Corpus("one.mp4"))),
            0);
  // Zero frames: libav writes no track for a stream that got no frame.
  RunCase(Unreadable("zero.mp4", "no video stream"));
  // One frame: a trajectory of one pose and no fixation; the tasks that need
  // motion refuse it.
  VideoCase one = Readable("one.mp4", 1, "");
  for (const char* task : {"segment", "stairs", "train"}) {
    one.exceptions[task] = {1, "fewer than 2 poses"};
  }
  one.exceptions["fastforward"] = {1, "at least 2 frames"};
  one.exceptions["report"] = {1, "a report needs at least 2"};
  RunCase(one);
}

TEST_F(BadVideoTest, OddSizesRatesAndFormats) {
  const std::string in = "-i " + Quote(Base("video.mp4")) + " ";
  ASSERT_EQ(Ffmpeg(in + "-frames:v 8 -vf scale=3840:2160 -c:v libx264 -preset ultrafast " +
                   Quote(Corpus("4k.mp4"))),
            0);
  ASSERT_EQ(Ffmpeg(in + "-vf scale=64:48 -c:v libx264 " + Quote(Corpus("64x48.mp4"))), 0);
  // Every 3rd and every 5th frame at their original times: steps of 1 to 3
  // frame periods.
  ASSERT_EQ(Ffmpeg(in + "-vf \"select='not(mod(n,3))+not(mod(n,5))'\" -fps_mode vfr -c:v libx264 " +
                   Quote(Corpus("vfr.mp4"))),
            0);
  ASSERT_EQ(Ffmpeg(in + "-pix_fmt yuv420p10le -c:v libx264 " + Quote(Corpus("10bit.mp4"))), 0);
  ASSERT_EQ(Ffmpeg(in + "-pix_fmt yuv444p -c:v libx264 " + Quote(Corpus("yuv444.mp4"))), 0);
  // A phone held upright: stored landscape, with a display matrix.
  ASSERT_EQ(Ffmpeg(in + "-c copy -metadata:s:v:0 rotate=90 " + Quote(Corpus("rotated.mp4"))), 0);

  RunCase(Readable("4k.mp4", 8, ""));
  RunCase(Readable("64x48.mp4", kBaseFrames, ""));
  RunCase(Readable("vfr.mp4", 42, ""));
  RunCase(Readable("10bit.mp4", kBaseFrames, ""));
  RunCase(Readable("yuv444.mp4", kBaseFrames, ""));
  RunCase(Readable("rotated.mp4", kBaseFrames, ""));

  // The variable rate's timestamps are the frames' own.
  const fs::path out = NewOut();
  fs::create_directories(out);
  const CommandResult run =
      RunEgotask("egomotion " + Quote(Corpus("vfr.mp4")) + " -o " + (out / "t.txt").string() +
                     " --camera pinhole-90 --width 160 --no-progress -q",
                 kTimeoutS);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  StatusOr<Trajectory> trajectory = ReadTumTrajectory((out / "t.txt").string());
  ASSERT_TRUE(trajectory.ok());
  std::vector<int> kept;
  for (int n = 0; n < kBaseFrames; ++n) {
    if (n % 3 == 0 || n % 5 == 0) kept.push_back(n);
  }
  ASSERT_EQ(trajectory->poses.size(), kept.size());
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_NEAR(trajectory->poses[i].timestamp_s, kept[i] / 30.0, 1e-3) << i;
  }
  // The rotated video is read upright: 120 wide, 160 high.
  const CommandResult probe = RunEgotask("probe --json " + Quote(Corpus("rotated.mp4")), kTimeoutS);
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  const nlohmann::json rotated = nlohmann::json::parse(probe.out);
  EXPECT_EQ(rotated["rotation_deg"], 270);
  EXPECT_EQ(rotated["display_width"], 120);
  EXPECT_EQ(rotated["display_height"], 160);
}

// --- Image folders --------------------------------------------------------

TEST_F(BadVideoTest, ImageFoldersWithMissingAndUnreadableImages) {
  // A folder of 30 frames, one deleted and one that is text named .png.
  const fs::path images = Corpus("images");
  fs::create_directories(images);
  ASSERT_EQ(Ffmpeg("-i " + Quote(Base("video.mp4")) + " -frames:v 30 " +
                   Quote((images / "%06d.png").string())),
            0);
  fs::remove(images / "000010.png");
  WriteText(images / "000020.png", "not an image\n");
  // A TUM sequence listing 30 images, one of them missing, one unreadable.
  const fs::path tum = Corpus("tum");
  fs::create_directories(tum / "rgb");
  ASSERT_EQ(Ffmpeg("-i " + Quote(Base("video.mp4")) + " -frames:v 30 " +
                   Quote((tum / "rgb/%06d.png").string())),
            0);
  std::string list = "# timestamp filename\n";
  for (int i = 1; i <= 30; ++i) {
    char row[64];
    std::snprintf(row, sizeof(row), "%.6f rgb/%06d.png\n", 100.0 + i / 30.0, i);
    list += row;
  }
  WriteText(tum / "rgb.txt", list);
  fs::remove(tum / "rgb/000006.png");
  WriteText(tum / "rgb/000016.png", "not an image either\n");
  // A folder whose images change size half way.
  const fs::path sizes = Corpus("sizes");
  fs::create_directories(sizes);
  ASSERT_EQ(Ffmpeg("-i " + Quote(Base("video.mp4")) + " -frames:v 20 " +
                   Quote((sizes / "a%06d.png").string())),
            0);
  ASSERT_EQ(Ffmpeg("-i " + Quote(Base("video.mp4")) + " -frames:v 20 -vf scale=80:60 " +
                   Quote((sizes / "b%06d.png").string())),
            0);

  // Commands that take an image folder (probe takes only video files).
  RunCase(Folder("images", 28, "skipped 1 missing, unreadable or differently sized image"));
  // The sequence's clock starts at 100 s: labels of 0-10 s label none of it.
  VideoCase tum_case =
      Folder("tum", 28, "skipped 2 missing, unreadable or differently sized image");
  tum_case.exceptions["train"] = {1, "no label at any frame time"};
  RunCase(tum_case);
  // Frames keep the size of the first: the other size is skipped.
  RunCase(Folder("sizes", 20, "skipped 20 missing, unreadable or differently sized image"));
}

// --- Calibration files ----------------------------------------------------

TEST_F(BadVideoTest, BadCalibrationFiles) {
  const nlohmann::json good = ReadJson(Base("calib.json"));
  ASSERT_EQ(good.value("width", 0), 160);
  struct Case {
    std::string name;
    std::string text;
    std::string says;
  };
  std::vector<Case> cases;
  const auto with = [&](const std::string& field, const nlohmann::json& value) {
    nlohmann::json changed = good;
    changed[field] = value;
    return changed.dump();
  };
  nlohmann::json missing = good;
  missing.erase("fx");
  cases.push_back({"missing_fx.json", missing.dump(), "field 'fx': missing"});
  cases.push_back({"string_fx.json", with("fx", "120"), "field 'fx': expected a number"});
  cases.push_back({"float_width.json", with("width", 160.5), "field 'width'"});
  cases.push_back({"list_distortion.json", with("distortion", "none"), "field 'distortion'"});
  // JSON has no NaN: a file with one is not JSON; 1e999 overflows to infinity.
  std::string nan_text = good.dump();
  nan_text.replace(nan_text.find("\"fx\":") + 5, 1, "NaN,\"x\":");
  cases.push_back({"nan_fx.json", nan_text, "not valid JSON"});
  std::string inf_text = good.dump();
  inf_text.replace(inf_text.find("\"fy\":") + 5, 1, "1e999,\"x\":");
  cases.push_back({"inf_fy.json", inf_text, "fy"});
  cases.push_back({"negative_fx.json", with("fx", -120.0), "fx"});
  cases.push_back({"zero_fy.json", with("fy", 0.0), "fy"});
  // 16:9 for a 4:3 video: another crop of the sensor, not a scaling.
  nlohmann::json wide = good;
  wide["width"] = 320;
  wide["height"] = 180;
  cases.push_back({"other_aspect.json", wide.dump(), "aspect ratio"});
  cases.push_back({"text.json", "fx = 120\n", "not valid JSON"});
  cases.push_back({"empty.json", "", "empty file"});

  const std::string video = Base("video.mp4");
  for (const Case& c : cases) {
    const std::string calib = Corpus(c.name);
    WriteText(calib, c.text);
    for (const VideoCommand& command : VideoCommands()) {
      if (command.name == "probe") continue;  // Reads no calibration.
      SCOPED_TRACE(c.name + " through " + command.name);
      const fs::path out = NewOut();
      fs::create_directories(out);
      std::string arguments =
          Expand(command.arguments,
                 {{"{IN}", Quote(video)},
                  {"{OUT}", out.string()},
                  {"{LABELS}", Quote(Corpus("labels.csv"))},
                  {"{RUN}", "--calib " + Quote(calib) + " --width 160 --no-progress -q"}});
      arguments = Expand(arguments, {{"--camera pinhole-90", "--calib " + Quote(calib)}});
      const CommandResult run = RunEgotask(arguments, kTimeoutS);
      ASSERT_NE(run.exit_code, 124) << "hang: " << arguments;
      ExpectCleanFailure(run, command.name, 1, c.says, out);
      EXPECT_NE(run.err.find(c.name), std::string::npos) << "names the file: " << run.err;
    }
  }
  // The same camera at twice the size is scaled to the video.
  nlohmann::json doubled = good;
  for (const char* field : {"width", "height"}) doubled[field] = 2 * good[field].get<int>();
  for (const char* field : {"fx", "fy"}) doubled[field] = 2 * good[field].get<double>();
  for (const char* field : {"cx", "cy"}) doubled[field] = 2 * good[field].get<double>() + 0.5;
  WriteText(Corpus("doubled.json"), doubled.dump());
  const fs::path out = NewOut();
  fs::create_directories(out);
  const CommandResult run =
      RunEgotask("egomotion " + Quote(video) + " --calib " + Quote(Corpus("doubled.json")) +
                     " -o " + (out / "t.txt").string() + " --no-progress -q",
                 kTimeoutS);
  ExpectSuccess(run, "", out);
  StatusOr<Trajectory> trajectory = ReadTumTrajectory((out / "t.txt").string());
  ASSERT_TRUE(trajectory.ok());
  EXPECT_EQ(trajectory->poses.size(), static_cast<size_t>(kBaseFrames));
}

// --- Trajectories, labels and models --------------------------------------

// Commands that read a trajectory {T}; the others are clean.
const std::vector<VideoCommand>& TrajectoryCommands() {
  static const std::vector<VideoCommand> commands = {
      {"segment", "segment --trajectory {T} -o {OUT}/result.json -q"},
      {"stairs", "stairs --trajectory {T} -o {OUT}/result.json -q"},
      {"gaze", "gaze --trajectory {T} -o {OUT}/result.json -q"},
      {"fastforward",
       "fastforward {VIDEO} --trajectory {T} --speedup 4 --frames {OUT}/result.json -q "
       "--no-progress"},
      {"eval traj", "eval traj --gt {T} --est {CLEAN} --json"},
      {"eval traj", "eval traj --gt {CLEAN} --est {T} --json"},
      {"eval fastforward", "eval fastforward --gt {T} --result {FF} --json"},
      {"train",
       "train segment --data {T} {LABELS} --data {CLEAN} {LABELS} --folds 2 -o {OUT}/model.json "
       "-q"},
  };
  return commands;
}

class BadDataTest : public BadInputTest {
 protected:
  static void SetUpTestSuite() {
    BadInputTest::SetUpTestSuite();
    if (::testing::Test::HasFatalFailure()) return;
    fs::copy_file(Base("groundtruth.txt"), Corpus("clean.txt"));
    WriteText(Corpus("labels.csv"), "start_s,end_s,label\n0,1.5,stationary\n1.5,3,transit\n");
    // Results of the clean trajectory, for eval.
    const CommandResult ff = RunEgotask(
        "fastforward " + Quote(Base("video.mp4")) + " --trajectory " + Quote(Corpus("clean.txt")) +
            " --speedup 4 --frames " + Quote(Corpus("ff.json")) + " -q --no-progress",
        kTimeoutS);
    ASSERT_EQ(ff.exit_code, 0) << ff.err;
    for (const char* task : {"segment", "gaze"}) {
      const CommandResult run =
          RunEgotask(std::string(task) + " --trajectory " + Quote(Corpus("clean.txt")) + " -o " +
                         Quote(Corpus(std::string(task) + ".json")) + " -q",
                     kTimeoutS);
      ASSERT_EQ(run.exit_code, 0) << run.err;
    }
  }

  struct Run {
    CommandResult result;
    fs::path out;
  };
  static Run RunWith(const VideoCommand& command, const std::map<std::string, std::string>& extra) {
    Run run;
    run.out = NewOut();
    fs::create_directories(run.out);
    std::map<std::string, std::string> values = {{"{OUT}", run.out.string()},
                                                 {"{VIDEO}", Quote(Base("video.mp4"))},
                                                 {"{CLEAN}", Quote(Corpus("clean.txt"))},
                                                 {"{LABELS}", Quote(Corpus("labels.csv"))},
                                                 {"{FF}", Quote(Corpus("ff.json"))},
                                                 {"{SEGMENT}", Quote(Corpus("segment.json"))},
                                                 {"{GAZE}", Quote(Corpus("gaze.json"))}};
    for (const auto& [key, value] : extra) values[key] = value;
    const std::string arguments = Expand(command.arguments, values);
    run.result = RunEgotask(arguments, kTimeoutS);
    EXPECT_NE(run.result.exit_code, 124) << "hang: " << arguments;
    return run;
  }

  // What a command wrote: the result file or, for eval, stdout (train's model
  // names its inputs, so only its classifier is compared).
  static std::string Output(const VideoCommand& command, const Run& run,
                            const std::string& file = "clean.txt") {
    if (command.name.rfind("eval", 0) == 0) {
      // eval names its inputs: compare as if they were the clean file.
      return Expand(run.result.out, {{file, "clean.txt"}});
    }
    if (command.name == "train") {
      nlohmann::json model = ReadJson(run.out / "model.json");
      model.erase("training");
      return model.dump();
    }
    return ReadText(run.out / "result.json");
  }
};

TEST_F(BadDataTest, TrajectoriesWithUnsortedDuplicateAndNanRows) {
  const std::vector<std::string> lines = Lines(ReadText(Corpus("clean.txt")));
  std::vector<size_t> rows;  // Lines with a pose.
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!lines[i].empty() && lines[i][0] != '#') rows.push_back(i);
  }
  ASSERT_EQ(rows.size(), static_cast<size_t>(kBaseFrames));
  const auto join = [](const std::vector<std::string>& v) {
    std::string text;
    for (const std::string& line : v) text += line + "\n";
    return text;
  };
  // Poses 30-39 moved to the end of the file.
  std::vector<std::string> unsorted;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i < rows[30] || i > rows[39]) unsorted.push_back(lines[i]);
  }
  for (size_t r = 30; r <= 39; ++r) unsorted.push_back(lines[rows[r]]);
  WriteText(Corpus("unsorted.txt"), join(unsorted));
  // After every 10th pose, another pose of the same timestamp.
  std::vector<std::string> duplicates;
  for (size_t i = 0; i < lines.size(); ++i) {
    duplicates.push_back(lines[i]);
    for (size_t r = 0; r < rows.size(); r += 10) {
      if (rows[r] != i) continue;
      std::istringstream fields(lines[i]);
      std::string t;
      fields >> t;
      duplicates.push_back(t + " 9 9 9 0 0 0 1");
    }
  }
  WriteText(Corpus("duplicates.txt"), join(duplicates));
  // A NaN in the translation of pose 20.
  std::vector<std::string> nan = lines;
  {
    std::istringstream fields(lines[rows[20]]);
    std::string t, x;
    fields >> t >> x;
    nan[rows[20]] = t + " nan" + lines[rows[20]].substr(t.size() + 1 + x.size());
  }
  WriteText(Corpus("nan.txt"), join(nan));
  WriteText(Corpus("no_poses.txt"), "# timestamp tx ty tz qx qy qz qw\n");
  const std::string nan_line = "nan.txt:" + std::to_string(rows[20] + 1) + ":";

  for (const VideoCommand& command : TrajectoryCommands()) {
    SCOPED_TRACE(command.arguments);
    const Run clean = RunWith(command, {{"{T}", Quote(Corpus("clean.txt"))}});
    ASSERT_EQ(clean.result.exit_code, 0) << clean.result.err;
    ExpectSuccess(clean.result, "", clean.out);
    const std::string expected = Output(command, clean);
    ASSERT_FALSE(expected.empty());
    // Sorted, or the first of each timestamp kept, with a warning: the same
    // result as the clean file.
    const Run unsorted_run = RunWith(command, {{"{T}", Quote(Corpus("unsorted.txt"))}});
    ExpectSuccess(unsorted_run.result, "sorted the poses by timestamp", unsorted_run.out);
    EXPECT_EQ(Output(command, unsorted_run, "unsorted.txt"), expected);
    const Run duplicate_run = RunWith(command, {{"{T}", Quote(Corpus("duplicates.txt"))}});
    ExpectSuccess(duplicate_run.result, "9 poses repeat an earlier timestamp", duplicate_run.out);
    EXPECT_EQ(Output(command, duplicate_run, "duplicates.txt"), expected);
    // NaN: refused, naming the file and line.
    const Run nan_run = RunWith(command, {{"{T}", Quote(Corpus("nan.txt"))}});
    ExpectCleanFailure(nan_run.result, command.name, 1, nan_line, nan_run.out);
    const Run empty_run = RunWith(command, {{"{T}", Quote(Corpus("no_poses.txt"))}});
    ExpectCleanFailure(empty_run.result, command.name, 1, "no_poses.txt: contains no poses",
                       empty_run.out);
  }
}

TEST_F(BadDataTest, LabelsWithOverlappingIntervals) {
  nlohmann::json labels = ReadJson(Base("labels.json"));
  ASSERT_EQ(labels["frames"].size(), static_cast<size_t>(kBaseFrames));
  for (nlohmann::json& frame : labels["frames"]) frame["fixation"] = -1;
  labels["fixations"] = nlohmann::json::array({{{"id", 0},
                                                {"start_frame", 10},
                                                {"end_frame", 40},
                                                {"start_s", 10 / 30.0},
                                                {"end_s", 40 / 30.0},
                                                {"target", {0.0, 0.0, 5.0}}},
                                               {{"id", 1},
                                                {"start_frame", 30},
                                                {"end_frame", 60},
                                                {"start_s", 1.0},
                                                {"end_s", 2.0},
                                                {"target", {1.0, 0.0, 5.0}}}});
  WriteText(Corpus("overlap.json"), labels.dump(1));
  WriteText(Corpus("overlap.csv"), "start_s,end_s,label\n0,1.5,stationary\n1.0,3,stairs\n");
  const std::vector<VideoCommand> json_commands = {
      {"eval segment", "eval segment --labels {L} --result {SEGMENT} --json"},
      {"eval gaze", "eval gaze --labels {L} --result {GAZE} --json"},
  };
  const std::vector<VideoCommand> both_commands = {
      {"train",
       "train segment --data {CLEAN} {L} --data {CLEAN} {L} --folds 2 -o {OUT}/model.json -q"},
      {"segment",
       "segment --trajectory {CLEAN} --labels {L} --plot {OUT}/p.png -o {OUT}/r.json -q"},
      {"stairs", "stairs --trajectory {CLEAN} --labels {L} --plot {OUT}/p.png -o {OUT}/r.json -q"},
  };
  for (const std::string& file : {std::string("overlap.json"), std::string("overlap.csv")}) {
    std::vector<VideoCommand> commands = both_commands;
    if (file == "overlap.json") {
      commands.insert(commands.end(), json_commands.begin(), json_commands.end());
    }
    for (const VideoCommand& command : commands) {
      SCOPED_TRACE(file + ": " + command.arguments);
      const Run run = RunWith(command, {{"{L}", Quote(Corpus(file))}});
      ExpectCleanFailure(run.result, command.name, 1, "overlap", run.out);
      EXPECT_NE(run.result.err.find(file), std::string::npos) << run.result.err;
    }
  }
}

TEST_F(BadDataTest, ModelsOfTheWrongTaskOrNoModelAtAll) {
  const std::string models = std::string(EGOTASK_SOURCE_DIR) + "/models/";
  struct Case {
    std::string command;
    std::string model;
    std::string says;
  };
  for (const Case& c :
       std::vector<Case>{{"segment", models + "stairs.json", "this is a 'stairs' model"},
                         {"stairs", models + "segment.json", "this is a 'segment' model"},
                         {"segment", Base("labels.json"), "not an activity model"},
                         {"stairs", Corpus("clean.txt"), "not valid JSON"},
                         {"segment", Corpus("no_such_model.json"), "cannot open the model file"}}) {
    SCOPED_TRACE(c.command + " --model " + c.model);
    const VideoCommand command{c.command, c.command + " --trajectory {CLEAN} --model " +
                                              Quote(c.model) + " -o {OUT}/r.json -q"};
    const Run run = RunWith(command, {});
    ExpectCleanFailure(run.result, c.command, 1, c.says, run.out);
  }
}

}  // namespace
}  // namespace ego
