// egotask segment, egotask stairs and egotask train: the activity tasks of
// the paper's sections 5.1 and 5.2 (docs/activity.md).

#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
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
#include "tasks/common/activity_labels.h"
#include "tasks/common/activity_model.h"
#include "tasks/common/activity_plot.h"
#include "tasks/common/displacement_curves.h"
#include "tasks/segment/segment.h"
#include "tasks/stairs/stairs.h"

namespace ego::cli {
namespace {

namespace fs = std::filesystem;

struct VideoCurves {
  DisplacementCurves curves;
  int width = 0;
  int height = 0;
};

// The displacement curves (flow baseline) of a video, at most 640 px wide.
StatusOr<VideoCurves> ComputeVideoCurves(const std::string& input,
                                         const FrameSourceOptions& source_options) {
  FrameSourceOptions options = source_options;
  if (options.max_width == 0) options.max_width = 640;
  StatusOr<std::unique_ptr<FrameSource>> source = OpenFrameSource(input, options);
  if (!source.ok()) return source.status();
  DisplacementCurveBuilder builder;
  Frame frame;
  VideoCurves result;
  while (true) {
    if (StopRequested()) return CancelledError("interrupted");
    StatusOr<bool> next = (*source)->Next(&frame);
    if (!next.ok()) return next.status();
    if (!*next) break;
    EGO_RETURN_IF_ERROR(builder.Add(frame.gray, frame.timestamp_s));
    result.width = frame.gray.cols;
    result.height = frame.gray.rows;
  }
  result.curves = builder.TakeCurves();
  if (result.curves.num_frames() < 2) return DataLossError(input + ": fewer than 2 frames");
  return result;
}

// Outputs are renamed into place, which would replace a device such as
// /dev/null with a regular file: refuse anything that exists and is not one.
Status CheckOutputPath(const std::string& flag, const std::string& path) {
  std::error_code ec;
  if (!path.empty() && fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
    return InvalidArgumentError(flag + " " + path + ": exists and is not a regular file");
  }
  return Status::Ok();
}

bool LooksLikeTrajectoryFile(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  std::error_code ec;
  return fs::is_regular_file(path, ec) && (extension == ".txt" || extension == ".csv");
}

Status WritePng(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> png;
  if (!cv::imencode(".png", image, png)) return InternalError("cannot encode the plot");
  return WriteFileAtomically(path, std::string(png.begin(), png.end()));
}

// The result JSON on stdout: written through a temporary file by the same
// writer as -o, so both are byte for byte the same.
Status PrintFrameClassification(const FrameClassification& result) {
  const std::string path =
      (fs::temp_directory_path() / ("egotask_result_" + std::to_string(getpid()) + ".json"))
          .string();
  EGO_RETURN_IF_ERROR(WriteFrameClassificationJson(path, result));
  std::ifstream in(path, std::ios::binary);
  std::cout << std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  return Status::Ok();
}

int RunActivity(ActivityTask task, int argc, char** argv) {
  const std::string command = ActivityTaskName(task);
  const bool segment = task == ActivityTask::kSegment;
  CLI::App app(segment ? "Labels every frame stationary or transit, from the egomotion (paper 5.1)"
                       : "Labels every frame static or stairs (stair climbing), from the egomotion "
                         "(paper 5.2)",
               "egotask " + command);
  AddCommonOptions(app);
  std::string input, trajectory_path, output, model_path, plot_path, labels_path, save_path;
  TrajectoryRunOptions run_options;
  bool no_progress = false;
  CLI::Option* input_option =
      app.add_option("INPUT", input, "Video file, image folder, TUM or EuRoC sequence");
  app.add_option("--trajectory", trajectory_path,
                 "Use this trajectory (TUM, KITTI or EuRoC) instead of computing one")
      ->excludes(input_option);
  app.add_option("-o,--output", output,
                 std::string("Result JSON (egotask.") + command + "/1); stdout when not given");
  app.add_option("--model", model_path,
                 "Model file from 'egotask train " + command + "' (default: models/" + command +
                     ".json of the installation); a flow model takes its features from INPUT");
  app.add_option("--plot", plot_path,
                 std::string("Write a PNG timeline: the ") + (segment ? "X and Z" : "X and Y") +
                     " translation curves coloured by the predicted class");
  app.add_option("--labels", labels_path,
                 "labels.json or CSV (start_s,end_s,label): the true classes under the plot");
  app.add_option("--save-trajectory", save_path,
                 "Also write the computed trajectory (TUM) and its summary");
  AddTrajectoryRunOptions(app, &run_options);
  app.add_flag("--no-progress", no_progress, "No progress line on stderr");
  if (const int code = Parse(app, argc, argv); code >= 0) return code;
  run_options.progress = !no_progress;
  if (input.empty() == trajectory_path.empty()) {
    return Fail(command, InvalidArgumentError("give a video (INPUT) or --trajectory FILE"));
  }
  for (const auto& [flag, path] : {std::pair<std::string, std::string>{"-o", output},
                                   {"--plot", plot_path},
                                   {"--save-trajectory", save_path}}) {
    if (Status ok = CheckOutputPath(flag, path); !ok.ok()) return Fail(command, ok);
  }

  if (model_path.empty()) {
    StatusOr<std::string> found = DefaultModelPath(task);
    if (!found.ok()) return Fail(command, found.status());
    model_path = *found;
  }
  StatusOr<ActivityModel> model = ReadActivityModel(model_path, task);
  if (!model.ok()) return Fail(command, model.status());
  EGO_LOG(kDebug) << "model " << model_path << " (" << FeatureKindName(model->feature_kind)
                  << " features)";

  StopSignalScope stop_signals;
  StatusOr<FeatureMatrix> features = InvalidArgumentError("no features");
  std::vector<TimelineCurve> curves;
  std::optional<Trajectory> save_trajectory;  // For --save-trajectory.
  TrajectorySummary save_summary;
  if (model->feature_kind == FeatureKind::kEgomotion) {
    StatusOr<Trajectory> trajectory = InvalidArgumentError("no trajectory");
    if (!trajectory_path.empty()) {
      trajectory = ReadTrajectoryWithSummary(trajectory_path);
    } else {
      run_options.progress_label = command;
      StatusOr<TrajectoryRun> run = ComputeTrajectory(input, run_options);
      if (!run.ok()) return Fail(command, run.status());
      if (run->summary.partial && StopRequested()) {
        return Fail(command, CancelledError("interrupted; no result written"));
      }
      if (!save_path.empty()) {
        // Written with the result, once it is known: a failing command
        // leaves no file.
        run->summary.trajectory = save_path;
        save_trajectory = run->trajectory;
        save_summary = run->summary;
      }
      trajectory = std::move(run->trajectory);
    }
    if (!trajectory.ok()) return Fail(command, trajectory.status());
    features = ComputeModelFeatures(*model, *trajectory);
    if (!features.ok()) {
      return Fail(command, DataLossError((trajectory_path.empty() ? input : trajectory_path) +
                                         ": " + features.status().message()));
    }
    if (!plot_path.empty()) {
      StatusOr<LocalTranslationCurves> local =
          ComputeLocalTranslationCurves(*trajectory, model->feature_options);
      if (local.ok()) {
        curves.push_back({"X (right), cumulative, in units of the video's scale", local->x});
        if (segment) {
          curves.push_back({"Z (forward), cumulative", local->z});
        } else {
          std::vector<double> up(local->y.size());
          for (size_t i = 0; i < up.size(); ++i) up[i] = -local->y[i];
          curves.push_back({"Y (up), cumulative", up});
        }
      }
    }
  } else {
    if (input.empty()) {
      return Fail(command,
                  InvalidArgumentError(model_path + " is a flow model: it needs the video (INPUT), "
                                                    "not --trajectory"));
    }
    StatusOr<VideoCurves> video = ComputeVideoCurves(input, run_options.source);
    if (!video.ok()) return Fail(command, video.status());
    features = ComputeModelFeatures(*model, video->curves, video->width, video->height);
    if (!features.ok()) return Fail(command, features.status());
    if (!plot_path.empty()) {
      std::vector<double> x, y;
      for (int f = 0; f < video->curves.num_frames(); ++f) {
        std::vector<double> xs = video->curves.x[f], ys = video->curves.y[f];
        std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        x.push_back(xs[xs.size() / 2]);
        y.push_back(-ys[ys.size() / 2]);
      }
      curves.push_back({"median block displacement x, cumulative [px]", x});
      curves.push_back({"median block displacement -y, cumulative [px]", y});
    }
  }

  ActivityPrediction prediction;
  StatusOr<FrameClassification> result = ClassifyActivity(task, *model, *features, &prediction);
  if (!result.ok())
    return Fail(command,
                Status(result.status().code(), model_path + ": " + result.status().message()));

  if (!plot_path.empty()) {
    std::vector<int> truth;
    if (!labels_path.empty()) {
      StatusOr<std::vector<int>> classes =
          ReadClassesAtTimestamps(labels_path, task, features->timestamps_s);
      if (!classes.ok()) return Fail(command, classes.status());
      truth = *classes;
    }
    const std::string title =
        "egotask " + command + ": " +
        fs::path(trajectory_path.empty() ? input : trajectory_path).filename().string() + " (" +
        FeatureKindName(model->feature_kind) + " features)";
    const Status written =
        WritePng(plot_path, PlotActivityTimeline(features->timestamps_s, curves, prediction.labels,
                                                 ActivityClassNames(task), title, truth));
    if (!written.ok()) return Fail(command, written);
  }
  if (save_trajectory.has_value()) {
    Status written = WriteTumTrajectory(save_path, *save_trajectory);
    if (written.ok()) {
      written = WriteTrajectorySummaryJson(TrajectorySummaryPathFor(save_path), save_summary);
    }
    if (!written.ok()) return Fail(command, written);
  }
  if (output.empty()) {
    const Status printed = PrintFrameClassification(*result);
    if (!printed.ok()) return Fail(command, printed);
  } else {
    const Status written = WriteFrameClassificationJson(output, *result);
    if (!written.ok()) return Fail(command, written);
  }
  int class1 = 0;
  for (int label : prediction.labels) class1 += label;
  const std::array<std::string, 2> names = ActivityClassNames(task);
  char line[300];
  std::snprintf(line, sizeof(line), "%d frames, %zu segments: %s %.1f%%, %s %.1f%%",
                features->num_frames(), result->segments.size(), names[0].c_str(),
                100.0 * (features->num_frames() - class1) / std::max(1, features->num_frames()),
                names[1].c_str(), 100.0 * class1 / std::max(1, features->num_frames()));
  EGO_LOG(kInfo) << command << ": " << line;
  return kExitOk;
}

std::string JoinNumbers(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ",") + std::to_string(v);
  return text;
}

}  // namespace

int RunSegment(int argc, char** argv) { return RunActivity(ActivityTask::kSegment, argc, argv); }
int RunStairs(int argc, char** argv) { return RunActivity(ActivityTask::kStairs, argc, argv); }

int RunTrain(int argc, char** argv) {
  const char* kCommand = "train";
  CLI::App app(
      "Trains the SVM of an activity task from labelled trajectories or videos, printing the "
      "cross-validated accuracy",
      "egotask train");
  AddCommonOptions(app);
  std::string task_name, kind_name = "egomotion", output;
  std::vector<std::string> data;
  ActivityFeatureOptions feature_options;
  ActivityTrainOptions train_options;
  TrajectoryRunOptions run_options;
  bool no_rotation = false, no_motion_gate = false;
  app.add_option("TASK", task_name, "segment or stairs")
      ->required()
      ->check(CLI::IsMember({"segment", "stairs"}));
  app.add_option("--data", data,
                 "INPUT LABELS, repeated: INPUT a trajectory (.txt TUM/KITTI, .csv EuRoC) or a "
                 "video (its egomotion is computed; flow features always need the video), "
                 "LABELS a labels.json or a CSV of start_s,end_s,label")
      ->type_size(2)
      ->allow_extra_args(false)
      ->required();
  app.add_option("-o,--output", output, "Model file to write (JSON)")->required();
  app.add_option("--features", kind_name, "egomotion, or flow (the Poleg et al. 2014 baseline)")
      ->check(CLI::IsMember({"egomotion", "flow"}))
      ->capture_default_str();
  app.add_option("--window", feature_options.window_frames, "Accumulation window [frames]")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_option("--context", feature_options.context_frames,
                 "Second, longer window [frames]; 0: none")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  app.add_option("--min-scale", feature_options.min_scale,
                 "Floor of the per-video scale, in trajectory units a window (docs/activity.md)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_flag("--no-rotation", no_rotation,
               "Leave out the rotation-rate statistics (egomotion features)");
  bool edge_windows = false, no_edge_windows = false, no_level_gravity = false;
  app.add_flag("--edge-windows", edge_windows,
               "Add the features of the windows that end and start at each frame (egomotion; "
               "the default for stairs)");
  app.add_flag("--no-edge-windows", no_edge_windows, "Leave them out (stairs)");
  app.add_flag("--no-level-gravity", no_level_gravity,
               "Gravity from the mean camera axis alone, not levelled with the motion (egomotion)");
  app.add_option("--refine-boundaries", train_options.refinement.search_frames,
                 "Stairs: move each change of label up to this many frames, to where the height "
                 "curve bends; 0: off (egomotion features)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--refine-fit", train_options.refinement.fit_frames,
                 "Frames either side of a change fitted by the boundary refinement")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_flag("--no-motion-gate", no_motion_gate,
               "Stairs: no stationary/moving classifier (by default stairs needs motion)");
  app.add_option("--sample-stride", train_options.sample_stride, "Train on every n-th frame")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--folds", train_options.svm.folds, "Cross-validation folds (by video)")
      ->check(CLI::Range(2, 100))
      ->capture_default_str();
  app.add_option("--c-grid", train_options.svm.c_grid, "Values of C to try")
      ->expected(1, 50)
      ->default_str(JoinNumbers(train_options.svm.c_grid));
  app.add_option("--gamma-grid", train_options.svm.gamma_grid,
                 "Values of gamma to try, times 1 / (number of features)")
      ->expected(1, 50)
      ->default_str(JoinNumbers(train_options.svm.gamma_grid));
  app.add_option("--switch-probability", train_options.smoothing.switch_probability,
                 "Smoothing: probability of a change of class from one frame to the next")
      ->check(CLI::Range(1e-9, 0.5))
      ->capture_default_str();
  AddTrajectoryRunOptions(app, &run_options);
  if (const int code = Parse(app, argc, argv); code >= 0) return code;
  run_options.progress = false;
  feature_options.rotation_features = !no_rotation;
  ActivityTask task;
  FeatureKind kind;
  ParseActivityTask(task_name, &task);
  ParseFeatureKind(kind_name, &kind);
  train_options.motion_gate = task == ActivityTask::kStairs && !no_motion_gate;
  feature_options.edge_windows =
      edge_windows || (task == ActivityTask::kStairs && !no_edge_windows);
  feature_options.level_gravity = !no_level_gravity;
  if (kind == FeatureKind::kFlow) {
    // The baseline as published: no gate, no refinement on a height curve it does not have.
    train_options.motion_gate = false;
    train_options.refinement.search_frames = 0;
  }
  if (Status ok = CheckOutputPath("-o", output); !ok.ok()) return Fail(kCommand, ok);
  if (data.size() % 2 != 0) {
    return Fail(kCommand, InvalidArgumentError("--data takes pairs: INPUT LABELS"));
  }
  if (Status valid = feature_options.Validate(); !valid.ok()) return Fail(kCommand, valid);
  if (Status valid = train_options.Validate(); !valid.ok()) return Fail(kCommand, valid);

  StopSignalScope stop_signals;
  std::vector<LabelledFeatures> videos;
  nlohmann::json sources = nlohmann::json::array();
  for (size_t k = 0; k < data.size(); k += 2) {
    const std::string& input = data[k];
    const std::string& labels_path = data[k + 1];
    LabelledFeatures video;
    StatusOr<FeatureMatrix> features = InvalidArgumentError("no features");
    if (kind == FeatureKind::kFlow) {
      StatusOr<VideoCurves> curves = ComputeVideoCurves(input, run_options.source);
      if (!curves.ok()) return Fail(kCommand, curves.status());
      features =
          ComputeFlowFeatures(curves->curves, curves->width, curves->height, feature_options);
    } else {
      StatusOr<Trajectory> trajectory = LooksLikeTrajectoryFile(input)
                                            ? ReadTrajectoryWithSummary(input)
                                            : LoadOrComputeTrajectory(input, "", run_options);
      if (!trajectory.ok()) return Fail(kCommand, trajectory.status());
      features = ComputeEgomotionFeatures(*trajectory, feature_options);
    }
    if (!features.ok()) {
      return Fail(kCommand, DataLossError(input + ": " + features.status().message()));
    }
    StatusOr<std::vector<int>> classes =
        ReadClassesAtTimestamps(labels_path, task, features->timestamps_s);
    if (!classes.ok()) return Fail(kCommand, classes.status());
    int labelled = 0, class1 = 0;
    for (int c : *classes) {
      labelled += c >= 0;
      class1 += c == 1;
    }
    if (labelled == 0) {
      return Fail(kCommand,
                  DataLossError(labels_path + ": no label at any frame time of " + input));
    }
    EGO_LOG(kInfo) << input << ": " << features->num_frames() << " frames, " << labelled
                   << " labelled, " << class1 << " " << ActivityClassNames(task)[1];
    sources.push_back({{"input", fs::path(input).filename().string()},
                       {"labels", fs::path(labels_path).filename().string()},
                       {"frames", labelled}});
    if (train_options.motion_gate) {
      // Moving = the transit class of segment (stairs count as transit).
      StatusOr<std::vector<int>> moving =
          ReadClassesAtTimestamps(labels_path, ActivityTask::kSegment, features->timestamps_s);
      if (moving.ok()) {
        video.moving = std::move(moving).value();
      } else {
        EGO_LOG(kWarning) << labels_path << ": no stationary/moving labels for the motion gate ("
                          << moving.status().message() << ")";
      }
    }
    video.features = std::move(features).value();
    video.classes = std::move(classes).value();
    videos.push_back(std::move(video));
  }
  if (train_options.motion_gate &&
      std::none_of(videos.begin(), videos.end(),
                   [](const LabelledFeatures& v) { return !v.moving.empty(); })) {
    EGO_LOG(kWarning) << "train: no motion gate (no input has stationary/moving labels)";
    train_options.motion_gate = false;
  }

  SvmTrainSummary summary;
  StatusOr<ActivityModel> model =
      TrainActivityModel(task, kind, feature_options, videos, train_options, &summary);
  if (!model.ok()) {
    return Fail(kCommand, Status(StatusCode::kDataLoss, model.status().message()));
  }
  model->training["data"] = sources;
  for (const SvmGridPoint& point : summary.grid) {
    EGO_LOG(kDebug) << "C " << point.c << " gamma " << point.gamma << ": accuracy "
                    << point.accuracy << ", balanced " << point.balanced_accuracy;
  }
  const Status written = WriteActivityModel(output, *model);
  if (!written.ok()) return Fail(kCommand, written);
  std::printf(
      "%s %s model: cross-validated accuracy %.4f (balanced %.4f), %d-fold%s, C %g, gamma %g; "
      "%d samples (%d %s) from %zu inputs; %d support vectors; written to %s\n",
      task_name.c_str(), kind_name.c_str(), summary.best.accuracy, summary.best.balanced_accuracy,
      summary.folds, summary.grouped_folds ? " by video" : " (contiguous blocks)", summary.best.c,
      summary.best.gamma, summary.samples, summary.samples_class1,
      ActivityClassNames(task)[1].c_str(), videos.size(), summary.support_vectors, output.c_str());
  return kExitOk;
}

}  // namespace ego::cli
