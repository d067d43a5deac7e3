// Accuracy of EstimatePairwiseRotation on real walking video: the GoPro MAX
// clip of ../shared/data/gopro/max-heromode, whose per-frame image
// orientation (orientation_image.csv, world_from_cam) matches the images to
// about 0.1 deg. Frames are undistorted to the 640-wide working camera as the
// engine does; pairs every `step` frames up to `max_separation` apart with a
// reference rotation of 3-35 deg. Prints one markdown row per separation
// (scripts/bench/pairwise_rotation.sh, docs/benchmarks.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "core/base/stats.h"
#include "core/camera/undistorter.h"
#include "core/loop/pairwise_rotation.h"
#include "datasets/calibration_io.h"
#include "datasets/frame_source.h"

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "pairwise_rotation_real_bench: %s\n", message.c_str());
  return 1;
}

double CpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Pairwise rotation accuracy on the real GoPro walking clip");
  std::string folder = "../shared/data/gopro/max-heromode";
  int step = 5;
  std::vector<int> separations = {15, 30, 60};
  app.add_option("--data", folder, "The max-heromode folder")->check(CLI::ExistingDirectory);
  app.add_option("--step", step, "Frames between pair starts")->check(CLI::PositiveNumber);
  app.add_option("--max-separation", separations, "Largest frame separations of a pair")
      ->check(CLI::PositiveNumber);
  int threads = 1;
  app.add_option("--threads", threads, "OpenCV threads (0: OpenCV's default)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  if (threads > 0) cv::setNumThreads(threads);

  ego::StatusOr<ego::CameraCalibration> calibration =
      ego::ReadCalibrationFile(folder + "/calib.json");
  if (!calibration.ok()) return Fail(calibration.status().ToString());
  ego::StatusOr<ego::CameraModel> model = ego::MakeCameraModel(*calibration);
  if (!model.ok()) return Fail(model.status().ToString());
  ego::StatusOr<ego::Undistorter> undistorter =
      ego::Undistorter::Create(*model, ego::UndistortOptions());
  if (!undistorter.ok()) return Fail(undistorter.status().ToString());
  const ego::PinholeCamera& camera = undistorter->working_camera();

  std::vector<ego::SO3d> world_from_cam;
  std::ifstream reference(folder + "/orientation_image.csv");
  std::string line;
  std::getline(reference, line);  // Header.
  while (std::getline(reference, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double frame, t, qw, qx, qy, qz;
    if (!(fields >> frame >> t >> qw >> qx >> qy >> qz)) return Fail("bad line: " + line);
    world_from_cam.push_back(ego::SO3d(Eigen::Quaterniond(qw, qx, qy, qz)));
  }

  ego::StatusOr<std::unique_ptr<ego::FrameSource>> source =
      ego::OpenFrameSource(folder + "/video.mp4", ego::FrameSourceOptions());
  if (!source.ok()) return Fail(source.status().ToString());
  const ego::PairwiseRotationOptions options;
  std::vector<ego::PairwiseFeatures> features;
  ego::Frame frame;
  while (true) {
    ego::StatusOr<bool> more = (*source)->Next(&frame);
    if (!more.ok()) return Fail(more.status().ToString());
    if (!*more) break;
    cv::Mat working;
    undistorter->Apply(frame.gray, &working);
    features.push_back(ego::ExtractPairwiseFeatures(working, options));
  }
  const size_t frames = std::min(features.size(), world_from_cam.size());

  std::printf(
      "| pairs up to | pairs | failed | essential | median error deg | p90 deg | max deg | "
      "median sigma deg | estimate ms / pair (wall, CPU) |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (int separation : separations) {
    std::vector<double> errors, sigmas, times_ms, cpu_ms;
    int pairs = 0, failed = 0, essential = 0;
    for (size_t a = 0; a < frames; a += step) {
      for (size_t b = a + step; b < frames && b - a <= static_cast<size_t>(separation); b += step) {
        const ego::SO3d truth = world_from_cam[b].inverse() * world_from_cam[a];
        const double angle_deg = truth.angle() * 180.0 / M_PI;
        if (angle_deg < 3.0 || angle_deg > 35.0) continue;
        ++pairs;
        const double cpu_start = CpuMs();
        const auto start = std::chrono::steady_clock::now();
        ego::StatusOr<ego::PairwiseRotation> result =
            ego::EstimatePairwiseRotation(features[a], features[b], camera, options);
        times_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        cpu_ms.push_back(CpuMs() - cpu_start);
        if (!result.ok()) {
          ++failed;
          continue;
        }
        essential += result->model == ego::PairwiseRotation::Model::kEssential ? 1 : 0;
        errors.push_back(ego::AngularDistance(result->b_from_a, truth) * 180.0 / M_PI);
        sigmas.push_back(result->sigma_deg);
      }
    }
    if (errors.empty()) {
      std::printf("| %d frames | %d | %d | - | - | - | - | - | - |\n", separation, pairs, failed);
      continue;
    }
    std::printf("| %d frames (%.1f s) | %d | %d | %d | %.3f | %.3f | %.3f | %.3f | %.2f, %.2f |\n",
                separation, separation / 29.97, pairs, failed, essential,
                ego::Percentile(errors, 0.5), ego::Percentile(errors, 0.9),
                ego::Percentile(errors, 1.0), ego::Percentile(sigmas, 0.5),
                ego::Percentile(times_ms, 0.5), ego::Percentile(cpu_ms, 0.5));
  }
  return 0;
}
