// egotask eval: metrics of results against ground truth.

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/egotask/cli_common.h"
#include "apps/egotask/commands.h"
#include "datasets/atomic_file.h"
#include "datasets/labels.h"
#include "datasets/task_results.h"
#include "datasets/trajectory.h"
#include "tasks/eval/task_metrics.h"
#include "tasks/eval/trajectory_metrics.h"
#include "tasks/eval/trajectory_plot.h"

namespace ego::cli {
namespace {

std::vector<TimedPose> ToTimedPoses(const Trajectory& trajectory) {
  std::vector<TimedPose> poses;
  poses.reserve(trajectory.poses.size());
  for (const TrajectoryPose& pose : trajectory.poses) {
    // Lost frames repeat an old pose: they are not estimates.
    if (pose.status == PoseStatus::kLost) continue;
    poses.push_back({pose.timestamp_s, pose.world_from_cam});
  }
  return poses;
}

nlohmann::json ToJson(const TrajectoryEvalResult& r, const std::string& gt,
                      const std::string& est) {
  nlohmann::json rpe = nlohmann::json::array();
  for (const RelativePoseError& e : r.rpe) {
    rpe.push_back({{"window_s", e.window_s},
                   {"pairs", e.pairs},
                   {"translation_rmse", e.translation_rmse_m},
                   {"translation_percent", e.translation_percent},
                   {"rotation_rmse_deg", e.rotation_rmse_deg},
                   {"rotation_deg_per_s", e.rotation_deg_per_s},
                   {"fast_rotation_deg_per_s", e.fast_rotation_deg_per_s}});
  }
  const Eigen::Quaterniond& q = r.gt_from_est.rotation().quaternion();
  const Eigen::Vector3d& t = r.gt_from_est.translation();
  return {{"format", "egotask.eval_traj/1"},
          {"ground_truth", gt},
          {"estimate", est},
          {"ground_truth_frames", r.ground_truth_frames},
          {"estimated_frames", r.estimated_frames},
          {"matched_frames", r.matched_frames},
          {"completeness", r.completeness},
          {"path_length", r.path_length_m},
          {"alignment",
           {{"scale", r.gt_from_est.scale()},
            {"rotation_xyzw", {q.x(), q.y(), q.z(), q.w()}},
            {"translation", {t.x(), t.y(), t.z()}}}},
          {"ate_rmse", r.ate_rmse_m},
          {"ate_percent", r.ate_percent},
          {"ate_max", r.ate_max_m},
          {"rotation_rmse_deg", r.rotation_rmse_deg},
          {"rotation_max_deg", r.rotation_max_deg},
          {"rpe", rpe},
          {"slow_error_s", r.slow_error_s},
          {"gaps", r.gaps},
          {"resets", r.resets},
          {"breaks", r.breaks}};
}

void PrintText(const TrajectoryEvalResult& r) {
  std::printf("matched frames      %d of %d ground truth (%.1f%%), %d estimated\n",
              r.matched_frames, r.ground_truth_frames, 100.0 * r.completeness, r.estimated_frames);
  std::printf("path length         %.3f (ground-truth units)\n", r.path_length_m);
  std::printf("alignment scale     %.6g\n", r.gt_from_est.scale());
  std::printf("ATE RMSE            %.4f (%.3f%% of path), max %.4f\n", r.ate_rmse_m, r.ate_percent,
              r.ate_max_m);
  std::printf("rotation error      %.3f deg RMS, max %.3f deg\n", r.rotation_rmse_deg,
              r.rotation_max_deg);
  for (const RelativePoseError& e : r.rpe) {
    std::printf(
        "RPE %5.1f s         translation %.4f RMS (%.3f%%), rotation %.3f deg RMS, "
        "%.4f deg/s (%d pairs); without the error slower than %g s %.4f deg/s\n",
        e.window_s, e.translation_rmse_m, e.translation_percent, e.rotation_rmse_deg,
        e.rotation_deg_per_s, e.pairs, r.slow_error_s, e.fast_rotation_deg_per_s);
  }
  std::printf("breaks              %d (%d gaps, %d resets)\n", r.breaks, r.gaps, r.resets);
}

int RunEvalTrajectory(const std::string& gt_path, const std::string& est_path,
                      const TrajectoryEvalOptions& options, bool json, const std::string& output,
                      const std::string& plot) {
  const char* kCommand = "eval traj";
  StatusOr<Trajectory> gt = ReadTrajectoryAnyFormat(gt_path);
  if (!gt.ok()) return Fail(kCommand, gt.status());
  StatusOr<Trajectory> est = ReadTrajectoryWithSummary(est_path);
  if (!est.ok()) return Fail(kCommand, est.status());
  StatusOr<TrajectoryEvalResult> result =
      EvaluateTrajectory(ToTimedPoses(*gt), ToTimedPoses(*est), options);
  if (!result.ok()) return Fail(kCommand, result.status());

  if (!plot.empty()) {
    std::vector<uchar> png;
    if (!cv::imencode(".png", PlotTrajectoryEvaluation(*result), png)) {
      return Fail(kCommand, InternalError("cannot encode the plot"));
    }
    const Status written = WriteFileAtomically(plot, std::string(png.begin(), png.end()));
    if (!written.ok()) return Fail(kCommand, written);
  }
  const std::string text = ToJson(*result, gt_path, est_path).dump(2) + "\n";
  if (!output.empty()) {
    const Status written = WriteFileAtomically(output, text);
    if (!written.ok()) return Fail(kCommand, written);
  }
  if (json) {
    std::cout << text;
  } else if (output.empty() || !plot.empty()) {
    PrintText(*result);
  }
  return kExitOk;
}

// Prints `document` (or a text form) and writes it to `output` when given.
int Emit(const char* command, const nlohmann::json& document, bool json, const std::string& output,
         const std::string& text) {
  const std::string dumped = document.dump(2) + "\n";
  if (!output.empty()) {
    const Status written = WriteFileAtomically(output, dumped);
    if (!written.ok()) return Fail(command, written);
  }
  std::cout << (json ? dumped : text);
  return kExitOk;
}

int RunEvalClassification(const std::string& labels_path, const std::string& result_path, bool json,
                          const std::string& output) {
  const char* kCommand = "eval segment";
  StatusOr<Labels> labels = ReadLabelsJson(labels_path);
  if (!labels.ok()) return Fail(kCommand, labels.status());
  StatusOr<FrameClassification> prediction = ReadFrameClassificationJson(result_path);
  if (!prediction.ok()) return Fail(kCommand, prediction.status());
  StatusOr<ClassificationEvalResult> r = EvaluateClassification(*labels, *prediction);
  if (!r.ok())
    return Fail(kCommand, Status(r.status().code(), result_path + ": " + r.status().message()));
  nlohmann::json classes = nlohmann::json::object();
  std::string text = "task        " + r->task + "\n";
  char line[200];
  std::snprintf(line, sizeof(line),
                "accuracy    %.4f over %d frames (%d predicted), macro F1 %.4f\n", r->accuracy,
                r->frames, r->predicted, r->macro_f1);
  text += line;
  for (const auto& [name, score] : r->classes) {
    classes[name] = {{"support", score.support},
                     {"precision", score.precision},
                     {"recall", score.recall},
                     {"f1", score.f1}};
    std::snprintf(line, sizeof(line), "%-11s precision %.4f recall %.4f F1 %.4f (%d frames)\n",
                  name.c_str(), score.precision, score.recall, score.f1, score.support);
    text += line;
  }
  const nlohmann::json document = {{"format", "egotask.eval_classification/1"},
                                   {"task", r->task},
                                   {"frames", r->frames},
                                   {"predicted", r->predicted},
                                   {"accuracy", r->accuracy},
                                   {"macro_f1", r->macro_f1},
                                   {"classes", classes},
                                   {"confusion", r->confusion}};
  return Emit(kCommand, document, json, output, text);
}

int RunEvalGaze(const std::string& labels_path, const std::string& result_path, double min_iou,
                bool json, const std::string& output) {
  const char* kCommand = "eval gaze";
  StatusOr<Labels> labels = ReadLabelsJson(labels_path);
  if (!labels.ok()) return Fail(kCommand, labels.status());
  StatusOr<FixationResult> detections = ReadFixationJson(result_path);
  if (!detections.ok()) return Fail(kCommand, detections.status());
  const GazeEvalResult r = EvaluateFixations(*labels, *detections, min_iou);
  char text[300];
  std::snprintf(text, sizeof(text),
                "fixations   %d true, %d detected\n"
                "matched     %d true positives, %d false positives, %d missed (IoU >= %.2f)\n"
                "recall      %.4f\nprecision   %.4f\nmean IoU    %.4f\n",
                r.true_fixations, r.detections, r.true_positives, r.false_positives,
                r.false_negatives, min_iou, r.recall, r.precision, r.mean_iou);
  const nlohmann::json document = {{"format", "egotask.eval_gaze/1"},
                                   {"min_iou", min_iou},
                                   {"true_fixations", r.true_fixations},
                                   {"detections", r.detections},
                                   {"true_positives", r.true_positives},
                                   {"false_positives", r.false_positives},
                                   {"false_negatives", r.false_negatives},
                                   {"recall", r.recall},
                                   {"precision", r.precision},
                                   {"mean_iou", r.mean_iou}};
  return Emit(kCommand, document, json, output, text);
}

nlohmann::json ToJson(const ShakinessStats& s) {
  return {{"rotation_mean_deg", s.rotation_mean_deg},
          {"rotation_p95_deg", s.rotation_p95_deg},
          {"axis_mean_deg", s.axis_mean_deg},
          {"axis_p95_deg", s.axis_p95_deg}};
}

int RunEvalFastForward(const std::string& gt_path, const std::string& result_path, bool json,
                       const std::string& output) {
  const char* kCommand = "eval fastforward";
  StatusOr<Trajectory> gt = ReadTrajectoryAnyFormat(gt_path);
  if (!gt.ok()) return Fail(kCommand, gt.status());
  StatusOr<FastForwardResult> selection = ReadFastForwardJson(result_path);
  if (!selection.ok()) return Fail(kCommand, selection.status());
  std::vector<SE3d> poses;
  for (const TrajectoryPose& pose : gt->poses) poses.push_back(pose.world_from_cam);
  StatusOr<FastForwardEvalResult> r = EvaluateFastForward(poses, *selection);
  if (!r.ok())
    return Fail(kCommand, Status(r.status().code(), result_path + ": " + r.status().message()));
  char text[600];
  std::snprintf(
      text, sizeof(text),
      "frames      %d selected of %d\n"
      "speed-up    %.3f achieved, %.3f requested (deviation %.2f%%), step sd %.3f, max %d\n"
      "shakiness   selected: rotation %.3f deg mean, %.3f p95; axis %.3f mean, %.3f p95\n"
      "            uniform:  rotation %.3f deg mean, %.3f p95; axis %.3f mean, %.3f p95\n",
      r->selected_frames, r->source_frames, r->achieved_speedup, r->requested_speedup,
      100.0 * r->speedup_deviation, r->step_stddev, r->max_step, r->selected.rotation_mean_deg,
      r->selected.rotation_p95_deg, r->selected.axis_mean_deg, r->selected.axis_p95_deg,
      r->uniform.rotation_mean_deg, r->uniform.rotation_p95_deg, r->uniform.axis_mean_deg,
      r->uniform.axis_p95_deg);
  const nlohmann::json document = {
      {"format", "egotask.eval_fastforward/1"},  {"source_frames", r->source_frames},
      {"selected_frames", r->selected_frames},   {"requested_speedup", r->requested_speedup},
      {"achieved_speedup", r->achieved_speedup}, {"speedup_deviation", r->speedup_deviation},
      {"step_stddev", r->step_stddev},           {"max_step", r->max_step},
      {"selected", ToJson(r->selected)},         {"uniform", ToJson(r->uniform)}};
  return Emit(kCommand, document, json, output, text);
}

}  // namespace

int RunEval(int argc, char** argv) {
  CLI::App app("Scores results against ground truth", "egotask eval");
  AddCommonOptions(app);
  app.require_subcommand(1);

  CLI::App* traj = app.add_subcommand(
      "traj",
      "Trajectory accuracy: association by time, Umeyama Sim(3) alignment, ATE, RPE, rotation "
      "error, completeness and breaks");
  std::string gt_path;
  std::string est_path;
  std::string output;
  std::string plot;
  bool json = false;
  bool no_scale = false;
  TrajectoryEvalOptions options;
  traj->add_option("--gt", gt_path, "Ground-truth trajectory (TUM, KITTI or EuRoC csv)")
      ->required();
  traj->add_option("--est", est_path, "Estimated trajectory (TUM)")->required();
  traj->add_flag("--json", json, "Print the metrics as JSON");
  traj->add_option("-o,--output", output, "Also write the JSON metrics to this file");
  traj->add_option("--plot", plot,
                   "Write a PNG: paths from above, position and rotation error over time");
  traj->add_option("--max-dt", options.max_time_difference_s,
                   "Largest time difference of associated poses [s]")
      ->capture_default_str();
  traj->add_flag("--no-scale", no_scale, "Align with SE(3) instead of Sim(3) (metric estimates)");
  traj->add_option("--rpe-windows", options.rpe_windows_s,
                   "Windows of the relative pose error, comma-separated [s]")
      ->delimiter(',')
      ->capture_default_str();
  traj->add_option("--slow-error", options.slow_error_s,
                   "For the RPE's fast part: the estimate's rotation error slower than this is "
                   "taken out (the drift an ideal loop closure would leave) [s]")
      ->capture_default_str();
  traj->add_option("--max-missing", options.max_missing_frames,
                   "Frames without an estimate that make a break when exceeded")
      ->capture_default_str();

  std::string labels_path;
  std::string result_path;
  CLI::App* segment = app.add_subcommand(
      "segment", "Per-frame activity labels (segment or stairs JSON): accuracy and per-class F1");
  segment->add_option("--labels", labels_path, "Ground-truth labels.json")->required();
  segment->add_option("--result", result_path, "segment or stairs JSON to score")->required();
  segment->add_flag("--json", json, "Print the metrics as JSON");
  segment->add_option("-o,--output", output, "Also write the JSON metrics to this file");

  double min_iou = 0.3;
  CLI::App* gaze = app.add_subcommand(
      "gaze", "Fixations: true/false positives, recall and precision by temporal IoU");
  gaze->add_option("--labels", labels_path, "Ground-truth labels.json")->required();
  gaze->add_option("--result", result_path, "fixations JSON to score")->required();
  gaze->add_option("--min-iou", min_iou, "Temporal IoU for a detection to count")
      ->capture_default_str();
  gaze->add_flag("--json", json, "Print the metrics as JSON");
  gaze->add_option("-o,--output", output, "Also write the JSON metrics to this file");

  CLI::App* fastforward = app.add_subcommand(
      "fastforward", "Selected frames: achieved speed-up, and shakiness against uniform sampling");
  fastforward->add_option("--gt", gt_path, "Ground-truth trajectory, one pose a frame")->required();
  fastforward->add_option("--result", result_path, "fastforward JSON to score")->required();
  fastforward->add_flag("--json", json, "Print the metrics as JSON");
  fastforward->add_option("-o,--output", output, "Also write the JSON metrics to this file");

  if (const int code = Parse(app, argc, argv); code >= 0) return code;
  if (segment->parsed()) return RunEvalClassification(labels_path, result_path, json, output);
  if (gaze->parsed()) return RunEvalGaze(labels_path, result_path, min_iou, json, output);
  if (fastforward->parsed()) return RunEvalFastForward(gt_path, result_path, json, output);
  options.align_scale = !no_scale;
  if (traj->parsed()) return RunEvalTrajectory(gt_path, est_path, options, json, output, plot);
  return kExitUsage;
}

}  // namespace ego::cli
