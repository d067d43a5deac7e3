// Time of DirectTracker::SetKeyframe and Track on a full semi-dense map at
// 640x480 (30k to 60k points, as LSD-SLAM keeps), with the tracker's finest
// level 0 and 1: wall time (mean and best of 20 calls), this thread's CPU
// time, points per level and the pose error against the rendered truth.
// Built with the project, not a test: run build/bin/tracker_bench.

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <limits>

#include "core/base/timing.h"
#include "core/vo/tracker.h"
#include "core/vo/tracker_testing.h"

namespace {

using namespace ego;                   // NOLINT(google-build-using-namespace)
using namespace ego::tracker_testing;  // NOLINT(google-build-using-namespace)

// CPU time of this thread: the machine may be shared while it runs.
double ThreadCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

// Times one tracker configuration; false when tracking failed.
bool TimeTracker(const Keyframe& keyframe, const ImagePyramid& frame, int finest) {
  TrackerOptions options;
  options.finest_level = finest;
  DirectTracker tracker(options);
  // The first build allocates; the frontend rebuilds into the same memory.
  tracker.SetKeyframe(keyframe);
  constexpr int kBuilds = 5;
  const auto build_start = SteadyClock::now();
  for (int build = 0; build < kBuilds; ++build) tracker.SetKeyframe(keyframe);
  const double build_ms = 1e3 * SecondsSince(build_start) / kBuilds;
  constexpr int kRuns = 20;
  double total_ms = 0.0;
  double best_ms = std::numeric_limits<double>::infinity();
  TrackingResult result;
  const double cpu_start_ms = ThreadCpuMs();
  for (int run = 0; run < kRuns; ++run) {
    result = tracker.Track(keyframe, frame, SE3d());
    total_ms += result.time_ms;
    best_ms = std::min(best_ms, result.time_ms);
  }
  const double cpu_ms = (ThreadCpuMs() - cpu_start_ms) / kRuns;
  const PoseError error = ErrorOf(result.frame_from_keyframe, TestMotions()[0].inverse());
  std::printf(
      "levels 4..%d: SetKeyframe %.2f ms, Track %.2f ms wall (best %.2f) %.2f ms thread CPU "
      "(mean of %d), points per level %d/%d/%d/%d/%d, error %.3f mm %.4f deg\n",
      finest, build_ms, total_ms / kRuns, best_ms, cpu_ms, kRuns, tracker.NumPoints(0),
      tracker.NumPoints(1), tracker.NumPoints(2), tracker.NumPoints(3), tracker.NumPoints(4),
      1e3 * error.translation_m, error.rotation_deg);
  for (const TrackingLevelInfo& info : result.levels) {
    std::printf("  level %d: %d points, %d inside, %d iterations, rms %.2f, good %.3f, %.2f ms\n",
                info.level, info.num_points, info.num_inside, info.iterations, info.residual_rms,
                info.good_fraction, info.time_ms);
  }
  if (!result.ok) std::fprintf(stderr, "tracking failed: %s\n", result.BriefReport().c_str());
  return result.ok;
}

}  // namespace

int main() {
  const SolidTexture texture(1);
  const Render keyframe_render = RenderBox(texture, SE3d());
  const Keyframe keyframe = MakeKeyframe(keyframe_render, 11.0);
  const int valid = keyframe.depth.CountValid();
  if (valid <= 30000 || valid >= 60000) {
    std::fprintf(stderr, "the map has %d points, not 30k to 60k\n", valid);
    return 1;
  }
  const Render frame_render = RenderBox(texture, TestMotions()[0]);
  const ImagePyramid frame(frame_render.intensity, TestCamera());
  std::printf("semi-dense map: %d points with depth at level 0\n", valid);
  bool ok = true;
  for (int finest : {0, 1}) ok = TimeTracker(keyframe, frame, finest) && ok;
  return ok ? 0 : 1;
}
