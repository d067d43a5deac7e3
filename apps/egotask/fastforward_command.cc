// egotask fastforward: a smooth fast-forward of a head-camera video, by
// EgoSampling or hyperlapse frame selection on its egomotion, encoded with
// libav.

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/egotask/cli_common.h"
#include "apps/egotask/commands.h"
#include "apps/egotask/progress.h"
#include "apps/egotask/task_runs.h"
#include "apps/egotask/trajectory_run.h"
#include "core/base/logging.h"
#include "core/camera/camera_presets.h"
#include "datasets/atomic_file.h"
#include "datasets/calibration_io.h"
#include "datasets/frame_source.h"
#include "datasets/task_results.h"
#include "datasets/trajectory.h"
#include "datasets/video_writer.h"
#include "tasks/fastforward/frame_selection.h"
#include "tasks/fastforward/image_shakiness.h"
#include "tasks/fastforward/stabilizer.h"

namespace ego::cli {
namespace {

const char* kCommand = "fastforward";
constexpr int kHistogramWidth = 320;  // Decode width of the histogram pass [px].

bool ParseSize(const std::string& text, int* width, int* height) {
  char x = 0;
  char extra = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", width, &x, height, &extra) == 3 && x == 'x' &&
         *width >= 2 && *height >= 2 && *width % 2 == 0 && *height % 2 == 0 && *width <= 8192 &&
         *height <= 8192;
}

nlohmann::json ToJson(const FastForwardSummary& s) {
  return {{"method", s.method},
          {"frames", s.frames},
          {"edges", s.edges},
          {"max_skip", s.max_skip},
          {"selected", s.selected},
          {"achieved_speedup", s.achieved_speedup},
          {"total_cost", s.total_cost},
          {"speed_offset", s.speed_offset},
          {"solves", s.solves},
          {"cost_time_s", s.cost_time_s},
          {"solve_time_s", s.solve_time_s}};
}

}  // namespace

int RunFastForward(int argc, char** argv) {
  CLI::App app(
      "A smooth fast-forward of a head-camera video: frames chosen by EgoSampling (shortest "
      "path over a frame graph with egomotion costs) or hyperlapse, encoded as H.264 MP4",
      "egotask fastforward");
  AddCommonOptions(app);
  std::string input;
  std::string output;
  std::string frames_path;
  std::string trajectory_path;
  std::string summary_path;
  std::string method_name = "egosampling";
  std::string size_text;
  FastForwardOptions options;
  StabilizerOptions stabilizer_options;
  VideoWriterOptions writer_options;
  TrajectoryRunOptions run_options;
  double bitrate_kbps = 0.0;
  double output_fps = 0.0;
  bool stabilize = false;
  bool first_order = false;
  bool no_progress = false;
  app.add_option("INPUT", input, "Video file, image folder, TUM or EuRoC sequence")->required();
  app.add_option("--speedup", options.speedup, "Source frames an output frame (> 1)")
      ->capture_default_str();
  app.add_option("--method", method_name, "egosampling, hyperlapse or uniform")
      ->capture_default_str();
  app.add_option("--trajectory", trajectory_path,
                 "Trajectory of the video (TUM, KITTI, EuRoC); default: computed from the video");
  app.add_option("-o,--output", output, "Output video (.mp4, .mkv, .avi)");
  app.add_option("--frames", frames_path, "Selected frames JSON (egotask.fastforward/1)");
  app.add_option("--summary", summary_path,
                 "Summary JSON: selection, timing, image shakiness of the output");
  app.add_flag("--first-order", first_order,
               "EgoSampling: shortest path without the epipole-change term");
  app.add_option("--shakiness-weight", options.egosampling.shakiness_weight,
                 "EgoSampling λ_s (epipole change; first order: epipole distance)")
      ->capture_default_str();
  app.add_option("--velocity-weight", options.egosampling.velocity_weight,
                 "EgoSampling λ_v (step vs speed-up)")
      ->capture_default_str();
  app.add_option("--appearance-weight", options.egosampling.appearance_weight,
                 "EgoSampling λ_a (colour histogram distance)")
      ->capture_default_str();
  app.add_option("--forwardness-weight", options.egosampling.forwardness_weight,
                 "EgoSampling λ_f (epipole distance from the centre, second order)")
      ->capture_default_str();
  app.add_option(
         "--rotation-weight", options.egosampling.rotation_weight,
         "EgoSampling λ_r (rotation angle between the two frames / half-diagonal field of view)")
      ->capture_default_str();
  app.add_option("--speed-tolerance", options.egosampling.speed_tolerance,
                 "EgoSampling: achieved speed-up within this fraction of the request (a cost "
                 "added to every edge is searched; 0: off)")
      ->capture_default_str();
  app.add_option("--max-skip-factor", options.egosampling.max_skip_factor,
                 "EgoSampling: longest step, in speed-ups (tau = factor x speed-up)")
      ->capture_default_str();
  app.add_option("--window", options.hyperlapse.window,
                 "Hyperlapse: longest step [frames] (at least 2x the speed-up is used)")
      ->capture_default_str();
  app.add_option("--endpoint-frames", options.endpoint_frames,
                 "First/last frames the path may start/end at (0: the speed-up)")
      ->capture_default_str();
  app.add_flag("--stabilize", stabilize,
               "Rotation-only warp into a virtual camera following the smoothed rotation");
  app.add_option("--smooth-sigma", stabilizer_options.smoothing_sigma,
                 "Smoothing of the virtual camera's rotation [output frames]")
      ->capture_default_str();
  app.add_option("--crop", stabilizer_options.crop, "Stabilised field / source field, (0, 1]")
      ->capture_default_str();
  app.add_option("--size", size_text, "Output size WxH, both even (default: source or crop)");
  app.add_option("--bitrate", bitrate_kbps, "Target bit rate [kbit/s]; 0: quality-based (--crf)")
      ->capture_default_str();
  app.add_option("--crf", writer_options.crf, "libx264 constant rate factor, 0-51")
      ->capture_default_str();
  app.add_option("--codec", writer_options.codec, "Encoder (default: libx264, h264, mpeg4)");
  app.add_option("--output-fps", output_fps,
                 "Frame rate of the output [Hz] (default: the source's)");
  AddTrajectoryRunOptions(app, &run_options);
  app.add_flag("--no-progress", no_progress, "No progress lines on stderr");
  if (const int code = Parse(app, argc, argv); code >= 0) return code;

  const auto usage = [](const std::string& message) {
    std::fprintf(stderr, "egotask %s: %s\n", kCommand, message.c_str());
    return kExitUsage;
  };
  const std::optional<FastForwardMethod> method = ParseFastForwardMethod(method_name);
  if (!method)
    return usage("--method must be egosampling, hyperlapse or uniform, not '" + method_name + "'");
  options.method = *method;
  options.egosampling.second_order = !first_order;
  if (!(options.speedup > 1.0)) return usage("--speedup must be more than 1");
  std::string why;
  if (Status valid = options.Validate(); !valid.ok()) return usage(valid.message());
  if (output.empty() && frames_path.empty()) return usage("give -o VIDEO and/or --frames FILE");
  int out_width = 0;
  int out_height = 0;
  if (!size_text.empty() && !ParseSize(size_text, &out_width, &out_height)) {
    return usage("--size must be WxH with even sizes from 2 to 8192, not '" + size_text + "'");
  }
  if (!(bitrate_kbps >= 0.0) || !(output_fps >= 0.0)) {
    return usage("--bitrate and --output-fps must be >= 0");
  }
  if (stabilize) {
    stabilizer_options.output_width = out_width;
    stabilizer_options.output_height = out_height;
    if (Status valid = stabilizer_options.Validate(); !valid.ok()) return usage(valid.message());
  }
  run_options.progress = !no_progress;
  const bool show_progress = !no_progress && GetLogLevel() <= LogLevel::kInfo;

  StopSignalScope stop_signals;
  // The video's size, rate and camera.
  FrameSourceOptions probe_options;
  StatusOr<std::unique_ptr<FrameSource>> probe = OpenFrameSource(input, probe_options);
  if (!probe.ok()) return Fail(kCommand, probe.status());
  const FrameSourceInfo info = (*probe)->info();
  probe->reset();
  StatusOr<CameraModel> camera = ChooseCamera(run_options, input, info.width, info.height);
  if (!camera.ok()) return Fail(kCommand, camera.status());

  StatusOr<Trajectory> trajectory = trajectory_path.empty()
                                        ? LoadOrComputeTrajectory(input, "", run_options)
                                        : ReadTrajectoryWithSummary(trajectory_path);
  if (!trajectory.ok()) return Fail(kCommand, trajectory.status());
  if (StopRequested()) return Fail(kCommand, CancelledError("stopped"));

  const bool histograms = options.method == FastForwardMethod::kEgoSampling &&
                          options.egosampling.appearance_weight > 0;
  StatusOr<std::vector<DecodedFrameInfo>> scanned = ScanVideo(input, histograms, show_progress);
  if (!scanned.ok()) return Fail(kCommand, scanned.status());
  const double source_fps = info.fps > 0.0 ? info.fps : run_options.source.fps;
  StatusOr<FastForwardInput> graph_input =
      MatchPosesToFrames(*trajectory, *scanned, source_fps, histograms);
  if (!graph_input.ok()) return Fail(kCommand, graph_input.status());
  const Eigen::VectorXd params = camera->params();
  graph_input->geometry = {info.width, info.height, params[0], params[1]};

  FastForwardSummary summary;
  StatusOr<std::vector<int64_t>> selected = SelectFrames(*graph_input, options, &summary);
  if (!selected.ok()) return Fail(kCommand, selected.status());
  EGO_LOG(kInfo) << summary.BriefReport();

  // Pass 2: decode again and encode the selected frames.
  ImageShakinessStats image_shakiness;
  int64_t frames_written = 0;
  std::string codec_name;
  double encode_s = 0.0;
  if (!output.empty()) {
    std::vector<SO3d> rotations;
    for (size_t k = 0, p = 0; k < graph_input->frame_indices.size() && p < selected->size(); ++k) {
      if (graph_input->frame_indices[k] == (*selected)[p]) {
        rotations.push_back(graph_input->world_from_cam[k].rotation());
        ++p;
      }
    }
    std::optional<RotationStabilizer> stabilizer;
    if (stabilize) {
      StatusOr<RotationStabilizer> created =
          RotationStabilizer::Create(*camera, rotations, stabilizer_options);
      if (!created.ok()) return Fail(kCommand, created.status());
      stabilizer = std::move(*created);
    }
    writer_options.width =
        stabilizer ? stabilizer->width() : (out_width > 0 ? out_width : info.width);
    writer_options.height =
        stabilizer ? stabilizer->height() : (out_height > 0 ? out_height : info.height);
    // 4:2:0 needs even sizes: drop a last odd row or column of the source.
    writer_options.width -= writer_options.width % 2;
    writer_options.height -= writer_options.height % 2;
    writer_options.fps = output_fps > 0.0 ? output_fps : (source_fps > 0.0 ? source_fps : 30.0);
    writer_options.bit_rate = static_cast<int64_t>(std::llround(bitrate_kbps * 1000.0));
    if (!writer_options.Check(&why)) return usage(why);
    StatusOr<std::unique_ptr<VideoWriter>> writer = VideoWriter::Open(output, writer_options);
    if (!writer.ok()) return Fail(kCommand, writer.status());

    const bool measure = !summary_path.empty();
    ImageShakinessMeter meter;
    const auto prepare = [&](size_t k, cv::Mat* image) {
      if (stabilizer) {
        *image = stabilizer->Warp(k, *image);
      } else if (image->cols != writer_options.width || image->rows != writer_options.height) {
        if (out_width > 0) {
          cv::resize(*image, *image, cv::Size(writer_options.width, writer_options.height), 0, 0,
                     cv::INTER_AREA);
        } else {
          *image = (*image)(cv::Rect(0, 0, writer_options.width, writer_options.height)).clone();
        }
      }
      if (measure) meter.Add(*image);
      return Status::Ok();
    };
    const Status encoded =
        EncodeSelectedFrames(input, *selected, prepare, show_progress, writer->get(), &encode_s);
    if (!encoded.ok()) return Fail(kCommand, encoded);
    frames_written = static_cast<int64_t>(selected->size());
    const Status closed = (*writer)->Close();
    if (!closed.ok()) return Fail(kCommand, closed);
    codec_name = (*writer)->codec_name();
    image_shakiness = meter.Stats();
  }

  if (!frames_path.empty()) {
    FastForwardResult result;
    result.speedup = options.speedup;
    result.method = FastForwardMethodName(options.method);
    result.selected_frames = *selected;
    const Status written = WriteFastForwardJson(frames_path, result);
    if (!written.ok()) return Fail(kCommand, written);
  }
  if (!summary_path.empty()) {
    nlohmann::json document = {{"format", "egotask.fastforward_summary/1"},
                               {"input", input},
                               {"requested_speedup", options.speedup},
                               {"selection", ToJson(summary)},
                               {"source_frames", scanned->size()},
                               {"frames_written", frames_written},
                               {"encode_time_s", encode_s}};
    if (!output.empty()) {
      document["output"] = output;
      document["codec"] = codec_name;
      document["stabilized"] = stabilize;
      document["image_shakiness"] = {{"pairs", image_shakiness.pairs},
                                     {"failed", image_shakiness.failed},
                                     {"mean", image_shakiness.mean},
                                     {"p95", image_shakiness.p95}};
    }
    const Status written = WriteFileAtomically(summary_path, document.dump(2) + "\n");
    if (!written.ok()) return Fail(kCommand, written);
  }
  if (!output.empty()) {
    EGO_LOG(kInfo) << "wrote " << frames_written << " frames (" << codec_name << ") to " << output;
  }
  return kExitOk;
}

}  // namespace ego::cli
