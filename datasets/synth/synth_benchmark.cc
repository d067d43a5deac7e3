// Render speed of the synthetic generator:
//   synth_benchmark [scenario] [frames] [width] [height] [threads] [--blur] [--ss N]
// Prints one line per configuration: frames per second over the frames rendered.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>

#include "core/base/timing.h"
#include "datasets/synth/renderer.h"
#include "datasets/synth/scenario.h"

int main(int argc, char** argv) {
  using namespace ego::synth;
  ScenarioOptions scenario_options;
  int frames = 120, width = 640, height = 480;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool blur = false;
  int supersampling = 1;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--blur") == 0) {
      blur = true;
    } else if (std::strcmp(argv[i], "--ss") == 0 && i + 1 < argc) {
      supersampling = std::atoi(argv[++i]);
    } else {
      switch (positional++) {
        case 0:
          scenario_options.name = argv[i];
          break;
        case 1:
          frames = std::atoi(argv[i]);
          break;
        case 2:
          width = std::atoi(argv[i]);
          break;
        case 3:
          height = std::atoi(argv[i]);
          break;
        case 4:
          threads = std::atoi(argv[i]);
          break;
        default:
          std::fprintf(stderr, "synth_benchmark: unexpected argument %s\n", argv[i]);
          return 2;
      }
    }
  }
  scenario_options.num_frames = frames;
  const auto t_build = ego::SteadyClock::now();
  ego::StatusOr<Scenario> scenario = BuildScenario(scenario_options);
  if (!scenario.ok()) {
    std::fprintf(stderr, "synth_benchmark: %s\n", scenario.status().ToString().c_str());
    return 1;
  }
  const double build_s = ego::SecondsSince(t_build);
  RenderOptions render_options;
  render_options.num_threads = threads;
  render_options.motion_blur = blur;
  render_options.supersampling = supersampling;
  render_options.sensor_noise = true;
  render_options.exposure_drift = true;
  const SynthCamera camera = DefaultHeadCamera(width, height, true);
  Renderer renderer(scenario->world->scene, camera, render_options);
  const HeadTrajectory& trajectory = scenario->trajectory;
  const auto pose_at = [&](double t) { return trajectory.WorldFromCamAt(t); };
  uint64_t checksum = 0;
  const auto t0 = ego::SteadyClock::now();
  const std::clock_t cpu0 = std::clock();
  for (int i = 0; i < frames; ++i) {
    const RenderedFrame frame = renderer.RenderFrame(pose_at, trajectory.FrameTime(i), i);
    checksum += static_cast<uint64_t>(cv::sum(frame.image)[0]);
  }
  const double seconds = ego::SecondsSince(t0);
  // CPU time is robust to other processes on the machine: frames per second
  // of all threads' CPU time, i.e. what an idle machine reaches per core.
  const double cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf(
      "%s %dx%d threads=%d blur=%d ss=%d: %d frames in %.2f s = %.1f fps; %.1f ms CPU a frame "
      "(world built in %.2f s, %d primitives, checksum %llu)\n",
      scenario_options.name.c_str(), width, height, threads, blur ? 1 : 0, supersampling, frames,
      seconds, frames / seconds, 1000.0 * cpu_seconds / frames, build_s,
      scenario->world->scene.num_primitives(), static_cast<unsigned long long>(checksum));
  return 0;
}
