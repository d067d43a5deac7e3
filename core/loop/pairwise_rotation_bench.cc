// Time and accuracy of EstimatePairwiseRotation at 640x480 on rendered pairs
// with known poses (core/loop/synthetic_views_testing.h): a pure rotation, a
// loop-like pair (25 deg, 5 cm) and a pair with a large baseline. Prints a
// markdown table (scripts/bench/pairwise_rotation.sh, docs/benchmarks.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "core/base/math.h"
#include "core/base/stats.h"
#include "core/loop/pairwise_rotation.h"
#include "core/loop/synthetic_views_testing.h"

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double CpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

ego::SO3d AxisAngle(double angle_deg, const Eigen::Vector3d& axis) {
  return ego::SO3d::Exp(ego::DegToRad(angle_deg) * axis.normalized());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Time and accuracy of the depth-free pairwise rotation at 640x480");
  int repeats = 30;
  int threads = 1;
  app.add_option("--repeats", repeats, "Timed runs per pair")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "OpenCV threads (0: OpenCV's default)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  if (threads > 0) cv::setNumThreads(threads);

  const ego::PinholeCamera camera(640, 480, 480.0, 480.0, 319.5, 239.5);
  struct Pair {
    const char* name;
    ego::SE3d world_from_a, world_from_b;
    bool room;
  };
  const ego::SO3d start = AxisAngle(20.0, {0.0, 1.0, 0.1});
  const std::vector<Pair> pairs = {
      {"pure rotation 15 deg (sky)", ego::SE3d(start, Eigen::Vector3d::Zero()),
       ego::SE3d(start * AxisAngle(15.0, {0.4, 1.0, 0.3}), Eigen::Vector3d::Zero()), false},
      {"pure rotation 30 deg (sky)", ego::SE3d(start, Eigen::Vector3d::Zero()),
       ego::SE3d(start * AxisAngle(30.0, {0.2, 1.0, -0.3}), Eigen::Vector3d::Zero()), false},
      {"loop pair 25 deg, 5 cm (room)", ego::SE3d(start, Eigen::Vector3d::Zero()),
       ego::SE3d(start * AxisAngle(25.0, {0.1, 1.0, -0.2}), Eigen::Vector3d(0.05, 0.0, 0.02)),
       true},
      {"12 deg, 40 cm baseline (room)", ego::SE3d(start, Eigen::Vector3d(0.2, 0.0, -0.5)),
       ego::SE3d(start * AxisAngle(12.0, {0.2, 1.0, 0.0}), Eigen::Vector3d(0.55, 0.05, -0.3)),
       true},
  };
  const ego::PairwiseRotationOptions options;
  std::printf(
      "| pair | model | matches | inliers | error deg | sigma deg | features ms / image | "
      "estimate ms | total ms / pair (median, min) | CPU ms / pair |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Pair& pair : pairs) {
    const cv::Mat a = pair.room
                          ? ego::testing_internal::RenderRoom(camera, pair.world_from_a)
                          : ego::testing_internal::RenderSky(camera, pair.world_from_a.rotation());
    const cv::Mat b = pair.room
                          ? ego::testing_internal::RenderRoom(camera, pair.world_from_b)
                          : ego::testing_internal::RenderSky(camera, pair.world_from_b.rotation());
    std::vector<double> feature_ms, estimate_ms, total_ms, cpu_ms;
    ego::StatusOr<ego::PairwiseRotation> result =
        ego::Status(ego::StatusCode::kInternal, "not run");
    for (int r = 0; r < repeats; ++r) {
      const double cpu0 = CpuMs();
      const Clock::time_point t0 = Clock::now();
      const ego::PairwiseFeatures features_a = ego::ExtractPairwiseFeatures(a, options);
      const ego::PairwiseFeatures features_b = ego::ExtractPairwiseFeatures(b, options);
      const double features = Ms(t0);
      const Clock::time_point t1 = Clock::now();
      result = ego::EstimatePairwiseRotation(features_a, features_b, camera, options);
      estimate_ms.push_back(Ms(t1));
      feature_ms.push_back(0.5 * features);
      total_ms.push_back(Ms(t0));
      cpu_ms.push_back(CpuMs() - cpu0);
    }
    if (!result.ok()) {
      std::printf("| %s | failed: %s |\n", pair.name, result.status().message().c_str());
      continue;
    }
    const ego::SO3d truth = pair.world_from_b.rotation().inverse() * pair.world_from_a.rotation();
    std::printf("| %s | %s | %d | %d | %.3f | %.3f | %.2f | %.2f | %.2f, %.2f | %.2f |\n",
                pair.name, ego::PairwiseModelName(result->model), result->matches, result->inliers,
                ego::AngularDistance(result->b_from_a, truth) * 180.0 / M_PI, result->sigma_deg,
                ego::Median(feature_ms), ego::Median(estimate_ms), ego::Median(total_ms),
                *std::min_element(total_ms.begin(), total_ms.end()), ego::Median(cpu_ms));
  }
  return 0;
}
