// Fuzzes the trajectory readers (TUM, KITTI, EuRoC csv, told apart by the
// contents) and the summary JSON reader; the first byte picks which.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/trajectory.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ego::fuzz::Quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int which = data[0] % 3;
  if (which == 2) {
    const std::string path = ego::fuzz::WriteInput(data + 1, size - 1, ".summary.json");
    (void)ego::ReadTrajectorySummaryJson(path);
    return 0;
  }
  const std::string path = ego::fuzz::WriteInput(data + 1, size - 1, which == 0 ? ".txt" : ".csv");
  ego::StatusOr<ego::Trajectory> trajectory = ego::ReadTrajectoryAnyFormat(path);
  if (!trajectory.ok()) return 0;
  // The documented result: poses by strictly increasing, finite timestamp,
  // finite unit-quaternion poses; and it writes back.
  const std::vector<ego::TrajectoryPose>& poses = trajectory->poses;
  if (poses.empty()) __builtin_trap();
  for (size_t i = 0; i < poses.size(); ++i) {
    if (!std::isfinite(poses[i].timestamp_s)) __builtin_trap();
    if (i > 0 && !(poses[i].timestamp_s > poses[i - 1].timestamp_s)) __builtin_trap();
    if (!poses[i].world_from_cam.translation().allFinite()) __builtin_trap();
    const double norm = poses[i].world_from_cam.rotation().quaternion().norm();
    if (!(std::abs(norm - 1.0) < 1e-9)) __builtin_trap();
  }
  (void)ego::SummarizeTrajectory(*trajectory);
  return 0;
}
