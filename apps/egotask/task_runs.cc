#include "apps/egotask/task_runs.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include "apps/egotask/progress.h"
#include "apps/egotask/trajectory_run.h"
#include "core/base/logging.h"
#include "core/base/stats.h"
#include "datasets/atomic_file.h"
#include "datasets/frame_source.h"

#ifndef EGOTASK_SOURCE_MODEL_DIR
#define EGOTASK_SOURCE_MODEL_DIR ""
#endif

namespace ego::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kHistogramWidth = 320;  // Decode width of the histogram pass [px].

// The folders that may hold the default models, in order: $EGOTASK_MODEL_DIR,
// the installed share folder beside the executable (bin/../share/egotask/
// models), and the source tree's models/ (compiled in, for a build tree).
std::vector<fs::path> ModelSearchPath() {
  std::vector<fs::path> folders;
  if (const char* env = std::getenv("EGOTASK_MODEL_DIR"); env != nullptr && *env != '\0') {
    folders.emplace_back(env);
  }
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) folders.push_back(executable.parent_path().parent_path() / "share/egotask/models");
  if (std::string(EGOTASK_SOURCE_MODEL_DIR).size() > 0)
    folders.emplace_back(EGOTASK_SOURCE_MODEL_DIR);
  return folders;
}

}  // namespace

StatusOr<std::string> DefaultModelPath(ActivityTask task) {
  const std::string name = std::string(ActivityTaskName(task)) + ".json";
  std::string looked;
  for (const fs::path& folder : ModelSearchPath()) {
    std::error_code ec;
    if (fs::is_regular_file(folder / name, ec)) return (folder / name).string();
    looked += (looked.empty() ? "" : ", ") + folder.string();
  }
  return NotFoundError("no default model " + name + " (looked in " + looked +
                       "); give --model FILE or set EGOTASK_MODEL_DIR");
}

std::vector<GazeFrame> ToGazeFrames(const Trajectory& trajectory, double fps) {
  if (!(fps > 0.0)) {
    std::vector<double> steps;
    for (size_t i = 1; i < trajectory.poses.size(); ++i) {
      steps.push_back(trajectory.poses[i].timestamp_s - trajectory.poses[i - 1].timestamp_s);
    }
    if (!steps.empty()) {
      fps = 1.0 / Median(steps);
    } else {
      fps = 30.0;
    }
  }
  std::vector<GazeFrame> frames;
  frames.reserve(trajectory.poses.size());
  for (const TrajectoryPose& pose : trajectory.poses) {
    GazeFrame frame;
    frame.index = std::llround(pose.timestamp_s * fps);
    frame.timestamp_s = pose.timestamp_s;
    frame.world_from_cam = pose.world_from_cam;
    frame.valid = pose.status != PoseStatus::kLost;
    frames.push_back(frame);
  }
  return frames;
}

void CollectFixations(const GazeResult& gaze, const std::vector<GazeFrame>& frames,
                      const std::function<std::string(size_t)>& thumbnail_path,
                      FixationResult* result, std::vector<ThumbnailRequest>* requests) {
  for (size_t k = 0; k < gaze.fixations.size(); ++k) {
    const GazeFixation& f = gaze.fixations[k];
    FixationResult::Fixation fixation;
    fixation.start_s = f.start_s;
    fixation.end_s = f.end_s;
    fixation.point_in_world = f.point_in_world;
    fixation.frames = f.frames;
    result->fixations.push_back(fixation);
    EGO_LOG(kDebug) << "gaze: fixation " << k << " " << f.start_s << "-" << f.end_s << " s, "
                    << FixationKindName(f.kind) << ", convergence " << f.fit.convergence_deg
                    << " deg, point max " << f.fit.point_max_deg << " deg, direction max "
                    << f.fit.direction_max_deg << " deg";
    // The thumbnail shows the middle frame of the fixation.
    std::vector<int> positions;
    for (int i = f.first; i <= f.last; ++i) {
      if (frames[i].valid) positions.push_back(i);
    }
    const size_t middle = positions.size() / 2;
    char caption[96];
    std::snprintf(caption, sizeof(caption), "fixation %zu (%s): %.1f-%.1f s", k,
                  FixationKindName(f.kind), f.start_s, f.end_s);
    ThumbnailRequest request{frames[positions[middle]].timestamp_s, std::nullopt, caption,
                             thumbnail_path(k)};
    if (middle < f.pixels.size()) request.pixel = f.pixels[middle];
    requests->push_back(request);
  }
}

Status WriteThumbnails(const std::string& video, std::vector<ThumbnailRequest> requests,
                       int width) {
  if (requests.empty()) return Status::Ok();
  FrameSourceOptions source_options;
  source_options.color = true;
  source_options.max_width = width;
  StatusOr<std::unique_ptr<FrameSource>> source = OpenFrameSource(video, source_options);
  if (!source.ok()) return source.status();
  const double fps = (*source)->info().fps > 0.0 ? (*source)->info().fps : 30.0;
  std::sort(requests.begin(), requests.end(),
            [](const ThumbnailRequest& a, const ThumbnailRequest& b) {
              return a.timestamp_s < b.timestamp_s;
            });
  size_t next = 0;
  Frame frame;
  while (next < requests.size()) {
    if (StopRequested()) return CancelledError("stopped");
    StatusOr<bool> more = (*source)->Next(&frame);
    if (!more.ok()) return more.status();
    if (!*more) break;
    while (next < requests.size() && frame.timestamp_s >= requests[next].timestamp_s - 0.5 / fps) {
      const ThumbnailRequest& request = requests[next++];
      cv::Mat image = frame.color.clone();
      const int thickness = std::max(1, image.cols / 320);
      if (request.pixel && std::isfinite(request.pixel->x())) {
        const cv::Point centre(static_cast<int>(std::lround(request.pixel->x())),
                               static_cast<int>(std::lround(request.pixel->y())));
        const int radius = std::max(6, image.cols / 40);
        cv::circle(image, centre, radius + thickness, cv::Scalar(0, 0, 0), thickness + 2,
                   cv::LINE_AA);
        cv::circle(image, centre, radius, cv::Scalar(0, 255, 255), thickness, cv::LINE_AA);
        cv::line(image, centre - cv::Point(2 * radius, 0), centre - cv::Point(radius, 0),
                 cv::Scalar(0, 255, 255), thickness, cv::LINE_AA);
        cv::line(image, centre + cv::Point(radius, 0), centre + cv::Point(2 * radius, 0),
                 cv::Scalar(0, 255, 255), thickness, cv::LINE_AA);
        cv::line(image, centre - cv::Point(0, 2 * radius), centre - cv::Point(0, radius),
                 cv::Scalar(0, 255, 255), thickness, cv::LINE_AA);
        cv::line(image, centre + cv::Point(0, radius), centre + cv::Point(0, 2 * radius),
                 cv::Scalar(0, 255, 255), thickness, cv::LINE_AA);
      }
      const double scale = 0.4 * image.cols / 320.0;
      cv::putText(image, request.caption, cv::Point(8, image.rows - 10), cv::FONT_HERSHEY_SIMPLEX,
                  scale, cv::Scalar(0, 0, 0), thickness + 2, cv::LINE_AA);
      cv::putText(image, request.caption, cv::Point(8, image.rows - 10), cv::FONT_HERSHEY_SIMPLEX,
                  scale, cv::Scalar(255, 255, 255), thickness, cv::LINE_AA);
      std::vector<unsigned char> bytes;
      const std::string extension = std::filesystem::path(request.path).extension().string();
      if (!cv::imencode(extension, image, bytes)) {
        return InternalError("cannot encode " + request.path);
      }
      const Status written =
          WriteFileAtomically(request.path, std::string(bytes.begin(), bytes.end()));
      if (!written.ok()) return written;
    }
  }
  if (next < requests.size()) {
    EGO_LOG(kWarning) << (requests.size() - next) << " thumbnails not written: the video ended";
  }
  return Status::Ok();
}

StatusOr<std::vector<DecodedFrameInfo>> ScanVideo(const std::string& input, bool histograms,
                                                  bool show_progress) {
  FrameSourceOptions source_options;
  source_options.color = histograms;
  source_options.max_width = kHistogramWidth;
  StatusOr<std::unique_ptr<FrameSource>> source = OpenFrameSource(input, source_options);
  if (!source.ok()) return source.status();
  Progress progress("scan", (*source)->info().frame_count, show_progress);
  std::vector<DecodedFrameInfo> frames;
  Frame frame;
  while (true) {
    if (StopRequested()) return CancelledError("stopped");
    StatusOr<bool> more = (*source)->Next(&frame);
    if (!more.ok()) return more.status();
    if (!*more) break;
    DecodedFrameInfo info;
    info.index = frame.index;
    info.timestamp_s = frame.timestamp_s;
    if (histograms) info.histogram = ComputeColorHistogram(frame.color);
    frames.push_back(info);
    progress.Update(static_cast<int64_t>(frames.size()));
  }
  progress.Finish();
  if (frames.empty()) return DataLossError(input + ": no frames");
  return frames;
}

StatusOr<FastForwardInput> MatchPosesToFrames(const Trajectory& trajectory,
                                              const std::vector<DecodedFrameInfo>& frames,
                                              double fps, bool histograms) {
  FastForwardInput input;
  const double tolerance = 0.5 / (fps > 0.0 ? fps : 30.0);
  size_t f = 0;
  for (const TrajectoryPose& pose : trajectory.poses) {
    while (f + 1 < frames.size() && std::abs(frames[f + 1].timestamp_s - pose.timestamp_s) <=
                                        std::abs(frames[f].timestamp_s - pose.timestamp_s)) {
      ++f;
    }
    if (std::abs(frames[f].timestamp_s - pose.timestamp_s) > tolerance) continue;
    if (!input.frame_indices.empty() && input.frame_indices.back() >= frames[f].index) continue;
    input.frame_indices.push_back(frames[f].index);
    input.world_from_cam.push_back(pose.world_from_cam);
    input.pose_valid.push_back(pose.status != PoseStatus::kLost);
    if (histograms) input.histograms.push_back(frames[f].histogram);
  }
  if (input.frame_indices.size() < 2 && frames.size() < 2) {
    return DataLossError("a fast-forward needs a video of at least 2 frames; this one has " +
                         std::to_string(frames.size()));
  }
  if (input.frame_indices.size() < 2) {
    return DataLossError("the trajectory matches " + std::to_string(input.frame_indices.size()) +
                         " of the " + std::to_string(frames.size()) +
                         " video frames by timestamp (is it the trajectory of this video?)");
  }
  if (input.frame_indices.size() < frames.size() / 2) {
    EGO_LOG(kWarning) << "the trajectory covers " << input.frame_indices.size() << " of "
                      << frames.size() << " frames; selecting among those";
  }
  return input;
}

Status EncodeSelectedFrames(const std::string& input, const std::vector<int64_t>& selected,
                            const std::function<Status(size_t k, cv::Mat* image)>& prepare,
                            bool show_progress, VideoWriter* writer, double* encode_s) {
  std::unordered_map<int64_t, size_t> position;
  for (size_t k = 0; k < selected.size(); ++k) position[selected[k]] = k;
  FrameSourceOptions source_options;
  source_options.color = true;
  StatusOr<std::unique_ptr<FrameSource>> source = OpenFrameSource(input, source_options);
  if (!source.ok()) return source.status();
  Progress progress("encode", static_cast<int64_t>(selected.size()), show_progress);
  int64_t frames_written = 0;
  Frame frame;
  while (frames_written < static_cast<int64_t>(selected.size())) {
    if (StopRequested()) return CancelledError("stopped; no video written");
    StatusOr<bool> more = (*source)->Next(&frame);
    if (!more.ok()) return more.status();
    if (!*more) break;
    const auto it = position.find(frame.index);
    if (it == position.end()) continue;
    cv::Mat image = frame.color.empty() ? frame.gray : frame.color;
    if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
    if (prepare) EGO_RETURN_IF_ERROR(prepare(it->second, &image));
    EGO_RETURN_IF_ERROR(writer->Write(image));
    ++frames_written;
    progress.Update(frames_written);
  }
  progress.Finish();
  if (encode_s != nullptr) *encode_s = progress.ElapsedSeconds();
  if (frames_written != static_cast<int64_t>(selected.size())) {
    return DataLossError(input + ": the second decode gave " + std::to_string(frames_written) +
                         " of the " + std::to_string(selected.size()) + " selected frames");
  }
  return Status::Ok();
}

}  // namespace ego::cli
