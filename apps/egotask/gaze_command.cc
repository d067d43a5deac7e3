// egotask gaze: gaze fixations from the view vectors of a trajectory
// (tasks/gaze), or by the flow baseline of Poleg et al. 2014.

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/egotask/cli_common.h"
#include "apps/egotask/commands.h"
#include "apps/egotask/task_runs.h"
#include "apps/egotask/trajectory_run.h"
#include "core/base/logging.h"
#include "core/camera/camera_presets.h"
#include "datasets/atomic_file.h"
#include "datasets/calibration_io.h"
#include "datasets/frame_source.h"
#include "datasets/task_results.h"
#include "datasets/trajectory.h"
#include "tasks/common/displacement_curves.h"
#include "tasks/gaze/flow_gaze.h"
#include "tasks/gaze/gaze_fixations.h"

namespace ego::cli {
namespace {

const char* kCommand = "gaze";

// The flow baseline over the frames of `video`.
StatusOr<FixationResult> RunFlowBaseline(const std::string& video,
                                         const TrajectoryRunOptions& run_options, int flow_width,
                                         const FlowGazeOptions& options,
                                         std::vector<double>* middle_timestamps) {
  FrameSourceOptions source_options = run_options.source;
  source_options.max_width = flow_width;
  StatusOr<std::unique_ptr<FrameSource>> source = OpenFrameSource(video, source_options);
  if (!source.ok()) return source.status();
  DisplacementCurveBuilder builder;
  std::vector<int64_t> indices;
  Frame frame;
  int width = 0;
  while (!StopRequested()) {
    StatusOr<bool> more = (*source)->Next(&frame);
    if (!more.ok()) return more.status();
    if (!*more) break;
    const Status added = builder.Add(frame.gray, frame.timestamp_s);
    if (!added.ok()) return added;
    indices.push_back(frame.index);
    width = frame.gray.cols;
  }
  if (StopRequested()) return CancelledError("stopped");
  if (indices.empty()) return DataLossError(video + ": no frames in range");
  const DisplacementCurves& curves = builder.curves();
  StatusOr<FlowGazeResult> flow = DetectFlowFixations(curves, width, options);
  if (!flow.ok()) return flow.status();
  FixationResult result;
  for (const FlowFixation& f : flow->fixations) {
    FixationResult::Fixation fixation;
    fixation.start_s = f.start_s;
    fixation.end_s = f.end_s;
    // The flow rule sees no geometry: the point is unknown, written as 0.
    for (int i = f.first; i <= f.last; ++i) fixation.frames.push_back(indices[i]);
    result.fixations.push_back(std::move(fixation));
    middle_timestamps->push_back(curves.timestamps_s[(f.first + f.last) / 2]);
  }
  return result;
}

}  // namespace

int RunGaze(int argc, char** argv) {
  CLI::App app(
      "Finds gaze fixations: moments when the view vectors of the frames meet at one point "
      "(while walking) or keep one direction (standing), within a moving window",
      "egotask gaze");
  AddCommonOptions(app);
  std::string input;
  std::string trajectory_path;
  std::string output;
  std::string save_trajectory;
  std::string thumbnails;
  std::string method = "geometry";
  int thumbnail_width = 480;
  std::string thumbnail_format = "jpg";
  int flow_width = 320;
  bool no_progress = false;
  GazeOptions options;
  FlowGazeOptions flow_options;
  TrajectoryRunOptions run_options;
  run_options.progress_label = "gaze: egomotion";
  app.add_option("VIDEO", input,
                 "Video file, image folder, TUM or EuRoC sequence (its egomotion is computed "
                 "unless --trajectory is given; with --trajectory it is read for thumbnails)");
  app.add_option("--trajectory", trajectory_path, "Trajectory file (TUM, KITTI or EuRoC)");
  app.add_option("--save-trajectory", save_trajectory,
                 "Also write the computed trajectory (TUM) and its summary JSON beside it");
  app.add_option("-o,--output", output, "Fixations JSON (egotask.gaze/1); stdout when not given");
  app.add_option("--thumbnails", thumbnails,
                 "Folder for one frame of each fixation with the point marked (needs VIDEO)");
  app.add_option("--thumbnail-width", thumbnail_width, "Width of the thumbnails [px]")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  app.add_option("--thumbnail-format", thumbnail_format, "jpg or png")
      ->check(CLI::IsMember({"jpg", "png"}))
      ->capture_default_str();
  app.add_option("--method", method,
                 "geometry: view vectors of the trajectory; flow: Poleg et al. 2014 on the "
                 "cumulative displacement curves (needs VIDEO)")
      ->check(CLI::IsMember({"geometry", "flow"}))
      ->capture_default_str();
  app.add_option("--window", options.window_s, "Moving window [s]")->capture_default_str();
  app.add_option("--window-step", options.window_step_s, "Step between windows [s]")
      ->capture_default_str();
  app.add_option("--max-ray-angle", options.max_ray_angle_deg,
                 "Largest angle of a ray to the fixated point or direction [deg]")
      ->capture_default_str();
  app.add_option("--min-convergence", options.min_convergence_deg,
                 "Smallest RMS angle of converging rays about their mean direction [deg]")
      ->capture_default_str();
  app.add_option("--convergence-to-spread", options.min_convergence_to_spread,
                 "Converging: smallest convergence / RMS angle of the rays to the point [ratio]")
      ->capture_default_str();
  app.add_option("--standing-speed", options.max_standing_speed_ratio,
                 "Stare: largest speed of the camera centres, relative to walking [ratio]")
      ->capture_default_str();
  app.add_option("--min-duration", options.min_duration_s, "Shortest fixation [s]")
      ->capture_default_str();
  app.add_option("--context", options.context_s,
                 "Time before and after a fixation searched for head rotation [s]")
      ->capture_default_str();
  app.add_option("--context-rotation", options.min_context_rotation_deg,
                 "Head rotation needed within --context of a fixation [deg]")
      ->capture_default_str();
  app.add_option("--flow-smoothing", flow_options.smoothing_s,
                 "Flow: moving average of the displacement curves [s]")
      ->capture_default_str();
  app.add_option("--flow-threshold", flow_options.max_difference_fraction,
                 "Flow: largest raw - smoothed displacement, fraction of the width [ratio]")
      ->capture_default_str();
  app.add_option("--flow-blocks", flow_options.min_block_fraction,
                 "Flow: fraction of blocks that must be still [ratio]")
      ->capture_default_str();
  app.add_option("--flow-erosion", flow_options.erosion_frames, "Flow: erosion [frames]")
      ->capture_default_str();
  app.add_option("--flow-width", flow_width, "Flow: width the curves are measured at [px]")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  AddTrajectoryRunOptions(app, &run_options);
  app.add_flag("--no-progress", no_progress, "No progress line on stderr");
  if (const int code = Parse(app, argc, argv); code >= 0) return code;
  run_options.progress = !no_progress;
  flow_options.min_duration_s = options.min_duration_s;

  if (Status valid = options.Validate(); !valid.ok()) return Fail(kCommand, valid);
  if (Status valid = flow_options.Validate(); !valid.ok()) return Fail(kCommand, valid);
  if (input.empty() && trajectory_path.empty()) {
    return Fail(kCommand, InvalidArgumentError("give a VIDEO or --trajectory FILE"));
  }
  if (method == "flow" && input.empty()) {
    return Fail(kCommand, InvalidArgumentError("--method flow needs the VIDEO"));
  }
  if (!save_trajectory.empty() && (input.empty() || !trajectory_path.empty())) {
    return Fail(kCommand,
                InvalidArgumentError("--save-trajectory needs a VIDEO and no --trajectory"));
  }
  if (!thumbnails.empty() && input.empty()) {
    return Fail(kCommand, InvalidArgumentError("--thumbnails needs the VIDEO"));
  }
  // Check the output folders before the long work.
  if (!output.empty()) {
    const std::filesystem::path parent = std::filesystem::path(output).parent_path();
    std::error_code ec;
    // The atomic write renames a temporary file over the output: over a
    // device such as /dev/null that would replace the device.
    if (std::filesystem::exists(output, ec) && !std::filesystem::is_regular_file(output, ec)) {
      return Fail(kCommand, InvalidArgumentError(output + ": not a regular file"));
    }
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
      return Fail(kCommand, NotFoundError(output + ": no such folder"));
    }
  }
  if (!thumbnails.empty()) {
    // Created once the fixations are known: a bad input leaves no folder.
    std::error_code ec;
    if (std::filesystem::exists(thumbnails, ec) && !std::filesystem::is_directory(thumbnails, ec)) {
      return Fail(kCommand, InvalidArgumentError(thumbnails + ": exists and is not a folder"));
    }
  }

  StopSignalScope stop_signals;
  FixationResult result;
  std::vector<ThumbnailRequest> requests;
  const auto thumbnail_path = [&](size_t k) {
    char name[64];
    std::snprintf(name, sizeof(name), "fixation_%03zu.%s", k, thumbnail_format.c_str());
    return (std::filesystem::path(thumbnails) / name).string();
  };

  if (method == "flow") {
    std::vector<double> middles;
    StatusOr<FixationResult> flow =
        RunFlowBaseline(input, run_options, flow_width, flow_options, &middles);
    if (!flow.ok()) return Fail(kCommand, flow.status());
    result = std::move(flow).value();
    for (size_t k = 0; k < result.fixations.size(); ++k) {
      const auto& f = result.fixations[k];
      char caption[96];
      std::snprintf(caption, sizeof(caption), "flow fixation %zu: %.1f-%.1f s", k, f.start_s,
                    f.end_s);
      requests.push_back({middles[k], std::nullopt, caption, thumbnail_path(k)});
    }
  } else {
    // The video's frame rate and size, for frame indices and the camera.
    double fps = 0.0;
    std::optional<CameraModel> camera;
    if (!input.empty()) {
      FrameSourceOptions probe_options = run_options.source;
      probe_options.max_width = thumbnail_width;
      StatusOr<std::unique_ptr<FrameSource>> probe = OpenFrameSource(input, probe_options);
      if (!probe.ok()) return Fail(kCommand, probe.status());
      fps = (*probe)->info().fps;
      StatusOr<CameraModel> model =
          ChooseCamera(run_options, input, (*probe)->info().width, (*probe)->info().height);
      if (!model.ok()) return Fail(kCommand, model.status());
      camera = *model;
    }
    StatusOr<Trajectory> trajectory = InvalidArgumentError("no trajectory");
    if (trajectory_path.empty()) {
      StatusOr<TrajectoryRun> run = ComputeTrajectory(input, run_options);
      if (!run.ok()) return Fail(kCommand, run.status());
      EGO_LOG(kInfo) << "gaze: " << run->engine.BriefReport();
      if (!save_trajectory.empty()) {
        Status written = WriteTumTrajectory(save_trajectory, run->trajectory);
        run->summary.trajectory = save_trajectory;
        if (written.ok()) {
          written =
              WriteTrajectorySummaryJson(TrajectorySummaryPathFor(save_trajectory), run->summary);
        }
        if (!written.ok()) return Fail(kCommand, written);
      }
      trajectory = std::move(run->trajectory);
    } else {
      trajectory = LoadOrComputeTrajectory("", trajectory_path, run_options);
    }
    if (!trajectory.ok()) return Fail(kCommand, trajectory.status());
    if (!trajectory_path.empty()) {
      // Lost frames repeat an old pose: their status is in the summary beside the file.
      const std::string summary_path = TrajectorySummaryPathFor(trajectory_path);
      std::error_code ec;
      if (std::filesystem::is_regular_file(summary_path, ec)) {
        StatusOr<TrajectorySummary> summary = ReadTrajectorySummaryJson(summary_path);
        if (summary.ok() && !summary->per_frame.empty()) {
          (void)MergeFrameRecords(*summary, &*trajectory);
        }
      }
    }
    if (StopRequested()) return Fail(kCommand, CancelledError("stopped"));
    const std::vector<GazeFrame> frames = ToGazeFrames(*trajectory, fps);
    StatusOr<GazeResult> gaze = DetectFixations(frames, options, camera ? &*camera : nullptr);
    if (!gaze.ok()) return Fail(kCommand, gaze.status());
    EGO_LOG(kInfo) << "gaze: " << gaze->summary.BriefReport();
    CollectFixations(*gaze, frames, thumbnail_path, &result, &requests);
  }

  if (!thumbnails.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(thumbnails, ec);
    if (ec || !std::filesystem::is_directory(thumbnails, ec)) {
      return Fail(kCommand, NotFoundError(thumbnails + ": cannot create the folder"));
    }
  }
  if (output.empty()) {
    // Through a temporary file so that stdout gets exactly what -o would.
    const std::string temporary = TemporarySiblingPath(
        (std::filesystem::temp_directory_path() / "egotask_gaze.json").string());
    const Status written = WriteFixationJson(temporary, result);
    if (!written.ok()) return Fail(kCommand, written);
    std::FILE* f = std::fopen(temporary.c_str(), "rb");
    if (f != nullptr) {
      char buffer[4096];
      size_t n = 0;
      while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) std::fwrite(buffer, 1, n, stdout);
      std::fclose(f);
    }
    std::filesystem::remove(temporary);
  } else {
    const Status written = WriteFixationJson(output, result);
    if (!written.ok()) return Fail(kCommand, written);
  }
  if (!thumbnails.empty()) {
    const Status written = WriteThumbnails(input, requests, thumbnail_width);
    if (!written.ok()) return Fail(kCommand, written);
  }
  EGO_LOG(kInfo) << "gaze: " << result.fixations.size() << " fixations (" << method << ")";
  if (StopRequested()) return kExitCancelled;
  return kExitOk;
}

}  // namespace ego::cli
