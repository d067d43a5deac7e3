// egotask report and egotask demo: the egomotion of a video computed once,
// every task run on it, and one HTML page with the pictures (docs/cli.md).

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "apps/egotask/cli_common.h"
#include "apps/egotask/commands.h"
#include "apps/egotask/task_runs.h"
#include "apps/egotask/trajectory_run.h"
#include "core/base/logging.h"
#include "datasets/atomic_file.h"
#include "datasets/frame_source.h"
#include "datasets/task_results.h"
#include "datasets/trajectory.h"
#include "datasets/video_writer.h"
#include "tasks/common/activity_model.h"
#include "tasks/fastforward/frame_selection.h"
#include "tasks/gaze/gaze_fixations.h"
#include "tasks/report/report_html.h"
#include "tasks/report/report_plots.h"
#include "tasks/segment/segment.h"
#include "tasks/stairs/stairs.h"

namespace ego::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kThumbnailWidth = 480;  // [px]

// Wall-clock seconds of the stages of the report, in the order they ran.
class StageTimer {
 public:
  void Start(const std::string& name) {
    name_ = name;
    start_ = std::chrono::steady_clock::now();
    EGO_LOG(kInfo) << "report: " << name << " ...";
  }
  void Stop() {
    stages_.emplace_back(
        name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }

 private:
  std::string name_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::pair<std::string, double>> stages_;
};

Status WriteImage(const fs::path& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(path.extension().string(), image, bytes)) {
    return InternalError("cannot encode " + path.string());
  }
  return WriteFileAtomically(path.string(), std::string(bytes.begin(), bytes.end()));
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

// The class (0 or 1) of each pose, from a classification of the same
// trajectory (matched by timestamp); -1 where none is near.
std::vector<int> ClassesAtPoses(const Trajectory& trajectory, const FrameClassification& result,
                                const std::string& class1) {
  std::vector<int> classes(trajectory.poses.size(), -1);
  size_t f = 0;
  for (size_t i = 0; i < trajectory.poses.size() && !result.frames.empty(); ++i) {
    const double t = trajectory.poses[i].timestamp_s;
    while (f + 1 < result.frames.size() && std::abs(result.frames[f + 1].timestamp_s - t) <=
                                               std::abs(result.frames[f].timestamp_s - t)) {
      ++f;
    }
    if (std::abs(result.frames[f].timestamp_s - t) < 0.02) {
      classes[i] = result.frames[f].label == class1 ? 1 : 0;
    }
  }
  return classes;
}

struct ReportArgs {
  std::string input;
  std::string output;
  double speedup = 10.0;
  TrajectoryRunOptions run;
};

int Report(ReportArgs args) {
  const std::string command = "report";
  // From the start: a Ctrl-C while the models load is a clean stop too.
  StopSignalScope stop_signals;
  const fs::path dir = fs::path(args.output);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    return Fail(command, InvalidArgumentError(dir.string() + ": exists and is not a folder"));
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    return Fail(command, NotFoundError(dir.string() + ": no folder " + parent.string()));
  }
  StatusOr<std::string> segment_model_path = DefaultModelPath(ActivityTask::kSegment);
  if (!segment_model_path.ok()) return Fail(command, segment_model_path.status());
  StatusOr<std::string> stairs_model_path = DefaultModelPath(ActivityTask::kStairs);
  if (!stairs_model_path.ok()) return Fail(command, stairs_model_path.status());
  StatusOr<ActivityModel> segment_model =
      ReadActivityModel(*segment_model_path, ActivityTask::kSegment);
  if (!segment_model.ok()) return Fail(command, segment_model.status());
  StatusOr<ActivityModel> stairs_model =
      ReadActivityModel(*stairs_model_path, ActivityTask::kStairs);
  if (!stairs_model.ok()) return Fail(command, stairs_model.status());
  FastForwardOptions fastforward_options;
  fastforward_options.speedup = args.speedup;
  const Status valid = args.speedup > 1.0 ? fastforward_options.Validate() : Status::Ok();
  if (!(args.speedup > 1.0) || !valid.ok()) {
    return Fail(command, InvalidArgumentError("--speedup must be more than 1" +
                                              (valid.ok() ? "" : ": " + valid.message())));
  }

  const auto stopped = [&]() { return Fail(command, CancelledError("interrupted")); };
  if (StopRequested()) return stopped();
  // The video's size, rate and camera: a bad input fails here, before DIR exists.
  StatusOr<std::unique_ptr<FrameSource>> probe = OpenFrameSource(args.input, FrameSourceOptions());
  if (!probe.ok()) return Fail(command, probe.status());
  const FrameSourceInfo info = (*probe)->info();
  probe->reset();
  StatusOr<CameraModel> camera = ChooseCamera(args.run, args.input, info.width, info.height);
  if (!camera.ok()) return Fail(command, camera.status());
  const double thumbnail_scale =
      info.width > kThumbnailWidth ? static_cast<double>(kThumbnailWidth) / info.width : 1.0;
  StatusOr<CameraModel> thumbnail_camera = ChooseCamera(
      args.run, args.input, static_cast<int>(std::lround(info.width * thumbnail_scale)),
      static_cast<int>(std::lround(info.height * thumbnail_scale)));
  if (!thumbnail_camera.ok()) return Fail(command, thumbnail_camera.status());

  StageTimer timer;
  timer.Start("egomotion");
  args.run.progress_label = "report: egomotion";
  StatusOr<TrajectoryRun> run = ComputeTrajectory(args.input, args.run);
  if (!run.ok()) return Fail(command, run.status());
  if (StopRequested()) return stopped();
  timer.Stop();
  EGO_LOG(kInfo) << "report: " << run->engine.BriefReport();
  const Trajectory& trajectory = run->trajectory;
  if (trajectory.poses.size() < 2) {
    // The tasks need motion: refuse before DIR exists rather than leave a
    // folder with only the trajectory.
    return Fail(command, DataLossError(args.input + ": " + std::to_string(trajectory.poses.size()) +
                                       " frame; a report needs at least 2"));
  }

  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) {
    return Fail(command, NotFoundError(dir.string() + ": cannot create the folder"));
  }
  const auto in_dir = [&](const std::string& name) { return (dir / name).string(); };
  run->summary.trajectory = "trajectory.txt";
  Status written = WriteTumTrajectory(in_dir("trajectory.txt"), trajectory);
  if (written.ok()) {
    written = WriteTrajectorySummaryJson(in_dir("trajectory.summary.json"), run->summary);
  }
  if (!written.ok()) return Fail(command, written);

  timer.Start("segment");
  StatusOr<FrameClassification> segment = SegmentTrajectory(trajectory, *segment_model);
  if (!segment.ok()) return Fail(command, segment.status());
  written = WriteFrameClassificationJson(in_dir("segment.json"), *segment);
  if (!written.ok()) return Fail(command, written);
  timer.Stop();

  timer.Start("stairs");
  StatusOr<FrameClassification> stairs = StairsFromTrajectory(trajectory, *stairs_model);
  if (!stairs.ok()) return Fail(command, stairs.status());
  written = WriteFrameClassificationJson(in_dir("stairs.json"), *stairs);
  if (!written.ok()) return Fail(command, written);
  timer.Stop();
  if (StopRequested()) return stopped();

  timer.Start("gaze");
  const std::vector<GazeFrame> gaze_frames = ToGazeFrames(trajectory, info.fps);
  StatusOr<GazeResult> gaze = DetectFixations(gaze_frames, GazeOptions(), &*thumbnail_camera);
  if (!gaze.ok()) return Fail(command, gaze.status());
  FixationResult fixations;
  std::vector<ThumbnailRequest> requests;
  const auto thumbnail_name = [](size_t k) {
    char name[64];
    std::snprintf(name, sizeof(name), "fixation_%03zu.jpg", k);
    return std::string(name);
  };
  CollectFixations(
      *gaze, gaze_frames, [&](size_t k) { return in_dir(thumbnail_name(k)); }, &fixations,
      &requests);
  written = WriteFixationJson(in_dir("gaze.json"), fixations);
  if (written.ok()) written = WriteThumbnails(args.input, requests, kThumbnailWidth);
  if (!written.ok()) return Fail(command, written);
  timer.Stop();
  if (StopRequested()) return stopped();

  timer.Start("fastforward");
  const bool show_progress = args.run.progress && GetLogLevel() <= LogLevel::kInfo;
  StatusOr<std::vector<DecodedFrameInfo>> scanned = ScanVideo(args.input, true, show_progress);
  if (!scanned.ok()) return Fail(command, scanned.status());
  const double source_fps = info.fps > 0.0 ? info.fps : args.run.source.fps;
  StatusOr<FastForwardInput> graph_input =
      MatchPosesToFrames(trajectory, *scanned, source_fps, true);
  if (!graph_input.ok()) return Fail(command, graph_input.status());
  const Eigen::VectorXd params = camera->params();
  graph_input->geometry = {info.width, info.height, params[0], params[1]};
  FastForwardSummary fastforward_summary;
  StatusOr<std::vector<int64_t>> selected =
      SelectFrames(*graph_input, fastforward_options, &fastforward_summary);
  if (!selected.ok()) return Fail(command, selected.status());
  EGO_LOG(kInfo) << "report: " << fastforward_summary.BriefReport();
  VideoWriterOptions writer_options;
  writer_options.width = info.width - info.width % 2;
  writer_options.height = info.height - info.height % 2;
  writer_options.fps = source_fps > 0.0 ? source_fps : 30.0;
  StatusOr<std::unique_ptr<VideoWriter>> writer =
      VideoWriter::Open(in_dir("fastforward.mp4"), writer_options);
  if (!writer.ok()) return Fail(command, writer.status());
  const auto crop_to_even = [&](size_t, cv::Mat* image) {
    if (image->cols != writer_options.width || image->rows != writer_options.height) {
      *image = (*image)(cv::Rect(0, 0, writer_options.width, writer_options.height)).clone();
    }
    return Status::Ok();
  };
  written = EncodeSelectedFrames(args.input, *selected, crop_to_even, show_progress, writer->get(),
                                 nullptr);
  if (written.ok()) written = (*writer)->Close();
  if (!written.ok()) return Fail(command, written);
  FastForwardResult fastforward;
  fastforward.speedup = args.speedup;
  fastforward.method = FastForwardMethodName(fastforward_options.method);
  fastforward.selected_frames = *selected;
  written = WriteFastForwardJson(in_dir("fastforward.json"), fastforward);
  if (!written.ok()) return Fail(command, written);
  timer.Stop();

  timer.Start("plots");
  const std::vector<int> transit = ClassesAtPoses(trajectory, *segment, "transit");
  const std::vector<int> climbing = ClassesAtPoses(trajectory, *stairs, "stairs");
  std::vector<PoseActivity> activity(trajectory.poses.size(), PoseActivity::kUnknown);
  std::vector<double> timestamps;
  for (size_t i = 0; i < trajectory.poses.size(); ++i) {
    timestamps.push_back(trajectory.poses[i].timestamp_s);
    if (climbing[i] == 1) {
      activity[i] = PoseActivity::kStairs;
    } else if (transit[i] >= 0) {
      activity[i] = transit[i] == 1 ? PoseActivity::kTransit : PoseActivity::kStationary;
    }
  }
  const std::string name = fs::path(args.input).filename().string();
  written = WriteImage(dir / "trajectory_top.png",
                       PlotTrajectoryView(trajectory, activity, TrajectoryView::kTop,
                                          "trajectory from above: " + name));
  if (written.ok()) {
    written = WriteImage(dir / "trajectory_side.png",
                         PlotTrajectoryView(trajectory, activity, TrajectoryView::kSide,
                                            "trajectory from the side: " + name));
  }
  std::vector<std::pair<double, double>> fixation_times;
  for (const auto& f : fixations.fixations) fixation_times.emplace_back(f.start_s, f.end_s);
  const std::vector<TimelineRow> rows = {
      {"segment",
       transit,
       {"stationary", "transit"},
       {PoseActivityColour(PoseActivity::kStationary), PoseActivityColour(PoseActivity::kTransit)}},
      {"stairs",
       climbing,
       {"static", "stairs"},
       {cv::Scalar(200, 200, 200), PoseActivityColour(PoseActivity::kStairs)}},
  };
  if (written.ok()) {
    written = WriteImage(dir / "timeline.png",
                         PlotTimeline(timestamps, rows, fixation_times, "activity: " + name));
  }
  if (!written.ok()) return Fail(command, written);
  timer.Stop();

  ReportPage page;
  page.title = "egotask report: " + name;
  page.subtitle = "Egomotion computed once from " + args.input +
                  "; segment, stairs, gaze and fast-forward (EgoSampling) run on it.";
  const TrajectorySummary& summary = run->summary;
  page.summary = {
      {"duration", Format("%.1f s", summary.duration_s)},
      {"frames", std::to_string(summary.frames) + " (tracked " + std::to_string(summary.tracked) +
                     ", interpolated " + std::to_string(summary.interpolated) + ", lost " +
                     std::to_string(summary.lost) + ")"},
      {"keyframes", std::to_string(summary.keyframes)},
      {"loops closed", summary.loops
                           ? std::to_string(summary.loops->found) + " (" +
                                 std::to_string(summary.loops->edges) + " edges, " +
                                 std::to_string(summary.loops->corrections) + " corrections)"
                           : "\u2014 (not reported by the engine)"},
      {"breaks", std::to_string(summary.breaks)},
      {"segments", std::to_string(segment->segments.size()) + " (segment), " +
                       std::to_string(stairs->segments.size()) + " (stairs)"},
      {"fixations", std::to_string(fixations.fixations.size())},
      {"fast-forward", std::to_string(selected->size()) + " frames, speed-up " +
                           Format("%.1f", fastforward_summary.achieved_speedup)},
  };
  for (const auto& [stage, seconds] : summary.timing_s) {
    page.summary.emplace_back("time: egomotion " + stage, Format("%.2f s", seconds));
  }
  double total_s = 0.0;
  for (const auto& [stage, seconds] : timer.stages()) {
    page.summary.emplace_back("time: " + stage, Format("%.2f s", seconds));
    total_s += seconds;
  }
  page.summary.emplace_back("time: report total", Format("%.2f s", total_s));
  page.images = {{"trajectory_top.png", "Trajectory from above, coloured by activity"},
                 {"trajectory_side.png", "Trajectory from the side, coloured by activity"},
                 {"timeline.png", "Activity timeline: segment, stairs and gaze fixations"}};
  for (size_t k = 0; k < fixations.fixations.size(); ++k) {
    const std::string thumbnail = thumbnail_name(k);
    page.fixations.push_back({fs::exists(dir / thumbnail, ec) ? thumbnail : "",
                              fixations.fixations[k].start_s, fixations.fixations[k].end_s});
  }
  page.video = "fastforward.mp4";
  page.video_caption = "EgoSampling fast-forward: " + std::to_string(selected->size()) + " of " +
                       std::to_string(scanned->size()) + " frames (requested speed-up " +
                       Format("%.1f", args.speedup) + ").";
  page.files = {{"trajectory.txt", "trajectory (TUM: t tx ty tz qx qy qz qw, arbitrary scale)"},
                {"trajectory.summary.json", "trajectory summary (egotask.trajectory_summary/1)"},
                {"segment.json", "stationary / transit a frame (egotask.segment/1)"},
                {"stairs.json", "static / stairs a frame (egotask.stairs/1)"},
                {"gaze.json", "fixations (egotask.gaze/1)"},
                {"fastforward.json", "selected frames (egotask.fastforward/1)"},
                {"fastforward.mp4", "fast-forward video (H.264)"}};
  written = WriteFileAtomically(in_dir("index.html"), RenderReportHtml(page));
  if (!written.ok()) return Fail(command, written);
  EGO_LOG(kInfo) << "report: " << summary.frames << " frames, " << fixations.fixations.size()
                 << " fixations, " << selected->size() << " fast-forward frames in "
                 << Format("%.1f", total_s) << " s; wrote " << in_dir("index.html");
  return kExitOk;
}

// Calls a subcommand's Run function with arguments built here.
int RunWith(int (*run)(int, char**), std::vector<std::string> arguments) {
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  return run(static_cast<int>(arguments.size()), argv.data());
}

}  // namespace

int RunReport(int argc, char** argv) {
  CLI::App app(
      "Computes the egomotion of a video once, runs every task on it (segment, stairs, gaze, "
      "fast-forward) and writes the results with an HTML page of pictures into a folder",
      "egotask report");
  AddCommonOptions(app);
  ReportArgs args;
  bool no_progress = false;
  app.add_option("VIDEO", args.input, "Video file, image folder, TUM or EuRoC sequence")
      ->required();
  app.add_option("-o,--output", args.output, "Output folder (created; existing files replaced)")
      ->required();
  app.add_option("--speedup", args.speedup, "Speed-up of the fast-forward video (> 1)")
      ->capture_default_str();
  AddTrajectoryRunOptions(app, &args.run);
  app.add_flag("--no-progress", no_progress, "No progress lines on stderr");
  if (const int code = Parse(app, argc, argv); code >= 0) return code;
  args.run.progress = !no_progress;
  return Report(args);
}

int RunDemo(int argc, char** argv) {
  CLI::App app(
      "Renders a short synthetic mixed_day video (walking, standing, stairs, fixations) and "
      "runs 'egotask report' on it",
      "egotask demo");
  AddCommonOptions(app);
  std::string output = "egotask-demo";
  int frames = 600;
  app.add_option("-o,--output", output, "Output folder (the video goes to DIR/input)")
      ->capture_default_str();
  app.add_option("--frames", frames, "Frames of the synthetic video (30 a second)")
      ->check(CLI::Range(60, 100000))
      ->capture_default_str();
  if (const int code = Parse(app, argc, argv); code >= 0) return code;
  std::error_code ec;
  if (fs::exists(output, ec) && !fs::is_directory(output, ec)) {
    return Fail("demo", InvalidArgumentError(output + ": exists and is not a folder"));
  }
  fs::create_directories(output, ec);
  if (ec) return Fail("demo", NotFoundError(output + ": cannot create the folder"));
  const std::string input = (fs::path(output) / "input").string();
  const std::vector<std::string> verbosity = GetLogLevel() > LogLevel::kInfo
                                                 ? std::vector<std::string>{"--quiet"}
                                                 : std::vector<std::string>{};
  std::vector<std::string> synth = {
      "synth",  "--scenario", "mixed_day", "--frames", std::to_string(frames),
      "--size", "640x480",    "--no-blur", "--force",  "-o",
      input};
  synth.insert(synth.end(), verbosity.begin(), verbosity.end());
  if (const int code = RunWith(RunSynth, synth); code != kExitOk) return code;
  std::vector<std::string> report = {"report", (fs::path(input) / "video.mp4").string(), "-o",
                                     output};
  report.insert(report.end(), verbosity.begin(), verbosity.end());
  if (const int code = RunWith(RunReport, report); code != kExitOk) return code;
  std::printf("%s\n", (fs::path(output) / "index.html").string().c_str());
  return kExitOk;
}

}  // namespace ego::cli
