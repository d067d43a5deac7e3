#include "core/types/trajectory.h"

#include <cmath>
#include <set>

namespace ego {
namespace {

// Timestamps of a summary's per-frame records and the TUM file agree to the
// 9 decimals written, far below this.
constexpr double kTimestampMatchTolerance = 1e-6;

}  // namespace

const char* PoseStatusName(PoseStatus status) {
  switch (status) {
    case PoseStatus::kTracked:
      return "tracked";
    case PoseStatus::kInterpolated:
      return "interpolated";
    case PoseStatus::kLost:
      return "lost";
  }
  return "unknown";
}

std::optional<PoseStatus> ParsePoseStatus(std::string_view name) {
  for (PoseStatus status : {PoseStatus::kTracked, PoseStatus::kInterpolated, PoseStatus::kLost}) {
    if (name == PoseStatusName(status)) return status;
  }
  return std::nullopt;
}

TrajectorySummary SummarizeTrajectory(const Trajectory& trajectory) {
  TrajectorySummary summary;
  summary.frames = static_cast<int64_t>(trajectory.poses.size());
  std::set<int> keyframes;
  const TrajectoryPose* previous_known = nullptr;
  for (const TrajectoryPose& pose : trajectory.poses) {
    switch (pose.status) {
      case PoseStatus::kTracked:
        ++summary.tracked;
        break;
      case PoseStatus::kInterpolated:
        ++summary.interpolated;
        break;
      case PoseStatus::kLost:
        ++summary.lost;
        break;
    }
    if (pose.keyframe_id >= 0) keyframes.insert(pose.keyframe_id);
    if (pose.status != PoseStatus::kLost) {
      if (previous_known != nullptr) {
        summary.path_length +=
            (pose.world_from_cam.translation() - previous_known->world_from_cam.translation())
                .norm();
      }
      previous_known = &pose;
    }
    summary.per_frame.push_back({pose.timestamp_s, pose.status, pose.keyframe_id, pose.quality});
  }
  summary.keyframes = static_cast<int64_t>(keyframes.size());
  if (!trajectory.poses.empty()) {
    summary.duration_s = trajectory.poses.back().timestamp_s - trajectory.poses.front().timestamp_s;
  }
  return summary;
}

Status MergeFrameRecords(const TrajectorySummary& summary, Trajectory* trajectory) {
  if (summary.per_frame.size() != trajectory->poses.size()) {
    return InvalidArgumentError("the summary has " + std::to_string(summary.per_frame.size()) +
                                " per-frame records but the trajectory " +
                                std::to_string(trajectory->poses.size()) + " poses");
  }
  for (size_t i = 0; i < summary.per_frame.size(); ++i) {
    const double difference =
        std::abs(summary.per_frame[i].timestamp_s - trajectory->poses[i].timestamp_s);
    if (!(difference <= kTimestampMatchTolerance)) {
      return InvalidArgumentError("frame " + std::to_string(i) +
                                  ": the summary and the trajectory disagree on the timestamp");
    }
  }
  for (size_t i = 0; i < summary.per_frame.size(); ++i) {
    TrajectoryPose& pose = trajectory->poses[i];
    pose.status = summary.per_frame[i].status;
    pose.keyframe_id = summary.per_frame[i].keyframe_id;
    pose.quality = summary.per_frame[i].quality;
  }
  return Status::Ok();
}

}  // namespace ego
