#include "core/loop/local_loop_closer.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ego {
namespace {

constexpr double kDegree = M_PI / 180.0;

PinholeCamera TestCamera() { return PinholeCamera(640, 480, 420.0, 420.0, 319.5, 239.5); }

// A wide textured panorama: blobs of every size, so that corners are found
// at any view of it.
cv::Mat Panorama() {
  cv::Mat noise(960, 1600, CV_32FC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat sum = cv::Mat::zeros(noise.size(), CV_32FC1);
  for (double sigma : {1.5, 4.0, 12.0}) {
    cv::Mat blurred;
    cv::GaussianBlur(noise, blurred, cv::Size(), sigma);
    cv::normalize(blurred, blurred, 0.0, 1.0, cv::NORM_MINMAX);
    sum += blurred;
  }
  cv::Mat image;
  cv::normalize(sum, sum, 0.0, 255.0, cv::NORM_MINMAX);
  sum.convertTo(image, CV_8UC1);
  return image;
}

// The view of a camera at the panorama's centre of projection, rotated by
// world_from_cam: a pure-rotation homography of the panorama (itself the
// view of a camera with focal length 420 at identity, centred in it).
cv::Mat View(const cv::Mat& panorama, const SO3d& world_from_cam) {
  const PinholeCamera camera = TestCamera();
  const Eigen::Matrix3d k =
      (Eigen::Matrix3d() << camera.fx(), 0, camera.cx(), 0, camera.fy(), camera.cy(), 0, 0, 1)
          .finished();
  Eigen::Matrix3d k_panorama = k;
  k_panorama(0, 2) = (panorama.cols - 1) / 2.0;
  k_panorama(1, 2) = (panorama.rows - 1) / 2.0;
  // Pixel of the view -> ray in the world -> pixel of the panorama.
  const Eigen::Matrix3d h = k_panorama * world_from_cam.matrix() * k.inverse();
  cv::Mat map(3, 3, CV_64FC1);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) map.at<double>(r, c) = h(r, c);
  }
  cv::Mat view;
  cv::warpPerspective(panorama, view, map, cv::Size(camera.width(), camera.height()),
                      cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
  return view;
}

// The loop closer with loop detection on (off by default).
LoopClosureOptions LoopsOn() {
  LoopClosureOptions options;
  options.detect_loops = true;
  return options;
}

SO3d Yaw(double degrees) { return SO3d::Exp(Eigen::Vector3d(0.0, degrees * kDegree, 0.0)); }

struct SweepResult {
  std::vector<SO3d> truth;
  std::vector<SO3d> odometry;  // Drifting by 0.5 deg of yaw per keyframe.
  std::vector<SO3d> corrected;
  LoopClosureStats stats;
  int max_keyframes = 0;  // In the loop closer's window at once.
};

// A head sweep to the right and back, one keyframe every half second.
// With `exact_loops`, loops are measured by a callback that returns the true
// relative rotation; otherwise by the 2D rotations.
SweepResult RunSweep(LoopClosureOptions options, bool exact_loops = false) {
  if (!exact_loops) options.loop_2d = options.consecutive_edges = true;
  const cv::Mat panorama = Panorama();
  const std::vector<double> yaw_deg = {0, 6, 12, 18, 24, 18, 12, 6, 0};
  LocalLoopCloser closer(options, TestCamera());
  SweepResult sweep;
  for (size_t k = 0; k < yaw_deg.size(); ++k) {
    const SO3d truth = Yaw(yaw_deg[k]);
    const SO3d odometry = Yaw(0.5 * static_cast<double>(k)) * truth;
    // As the engine does: the new keyframe's pose from its parent's
    // (corrected) pose and the odometry's relative rotation.
    const SO3d input =
        k == 0 ? odometry : sweep.corrected[k - 1] * sweep.odometry[k - 1].inverse() * odometry;
    sweep.truth.push_back(truth);
    sweep.odometry.push_back(odometry);
    sweep.corrected.push_back(input);
    const cv::Mat image = View(panorama, truth);
    LocalLoopCloser::LoopMeasurer measurer;
    if (exact_loops) {
      measurer = [&sweep, k](int old_id) {
        return std::optional<LocalLoopCloser::Measurement>(
            {sweep.truth[k].inverse() * sweep.truth[static_cast<size_t>(old_id)], 0.05});
      };
    }
    const std::optional<LocalLoopCloser::Correction> correction = closer.AddKeyframe(
        static_cast<int>(k), 0.5 * static_cast<double>(k), image, ComputeHistogram(image), input,
        k == 0 ? std::nullopt : std::optional<int>(static_cast<int>(k) - 1), measurer);
    sweep.max_keyframes = std::max(sweep.max_keyframes, closer.num_keyframes());
    if (!correction) continue;
    for (const auto& [id, rotation] : correction->world_from_keyframe) {
      sweep.corrected[static_cast<size_t>(id)] = rotation;
    }
  }
  sweep.stats = closer.stats();
  return sweep;
}

TEST(LocalLoopCloser, OptionsCheck) {
  std::string why;
  EXPECT_TRUE(LoopClosureOptions().Check(&why)) << why;
  LoopClosureOptions options;
  options.window_s = 1.0;
  options.min_loop_gap_s = 2.0;
  EXPECT_FALSE(options.Check(&why));
  EXPECT_FALSE(why.empty());
  options = LoopClosureOptions();
  options.max_view_angle_deg = 0.0;
  EXPECT_FALSE(options.Check(&why));
}

TEST(LocalLoopCloser, ASweepBackClosesLoopsAndRemovesTheDrift) {
  // The test's odometry drifts by 0.5 deg a keyframe: so says its sigma.
  LoopClosureOptions options = LoopsOn();
  options.odometry_sigma_deg = 0.5;
  options.min_drift_sigmas = 2.0;
  const SweepResult sweep = RunSweep(options);
  EXPECT_GT(sweep.stats.loops, 0);
  EXPECT_GT(sweep.stats.averagings, 0);
  const size_t last = sweep.truth.size() - 1;
  const double drifted_deg = AngularDistance(sweep.odometry[last], sweep.truth[last]) / kDegree;
  const double corrected_deg = AngularDistance(sweep.corrected[last], sweep.truth[last]) / kDegree;
  std::printf("last keyframe: %.3f deg drifted, %.3f deg corrected; %d loops, %d edges\n",
              drifted_deg, corrected_deg, sweep.stats.loops, sweep.stats.edges_used);
  EXPECT_NEAR(drifted_deg, 4.0, 1e-6);
  EXPECT_LT(corrected_deg, 0.25 * drifted_deg);
  // The oldest keyframe holds the gauge.
  EXPECT_LT(AngularDistance(sweep.corrected[0], sweep.odometry[0]), 1e-9);
}

TEST(LocalLoopCloser, LoopsMeasuredByTheEngineAreUsed) {
  // Every loop measured exactly (as the engine's tracker nearly does), no 2D rotations.
  LoopClosureOptions options = LoopsOn();
  options.odometry_sigma_deg = 0.5;  // As the test's odometry drifts.
  options.min_drift_sigmas = 2.0;
  const SweepResult sweep = RunSweep(options, /*exact_loops=*/true);
  EXPECT_GT(sweep.stats.loops, 0);
  EXPECT_EQ(sweep.stats.consecutive_edges, 0);
  const size_t last = sweep.truth.size() - 1;
  const double corrected_deg = AngularDistance(sweep.corrected[last], sweep.truth[last]) / kDegree;
  std::printf("last keyframe with exact loops: %.3f deg corrected of 4 deg\n", corrected_deg);
  EXPECT_LT(corrected_deg, 0.2 * 4.0);
}

TEST(LocalLoopCloser, AblationsLeaveTheOdometryAlone) {
  LoopClosureOptions no_loops;
  no_loops.detect_loops = false;
  const SweepResult without_loops = RunSweep(no_loops);
  EXPECT_EQ(without_loops.stats.loops, 0);
  EXPECT_EQ(without_loops.stats.averagings, 0);
  LoopClosureOptions no_averaging = LoopsOn();
  no_averaging.average_rotations = false;
  const SweepResult without_averaging = RunSweep(no_averaging);
  EXPECT_EQ(without_averaging.stats.loops, 0);
  EXPECT_EQ(without_averaging.stats.averagings, 0);
  for (size_t k = 0; k < without_averaging.truth.size(); ++k) {
    EXPECT_LT(AngularDistance(without_averaging.corrected[k], without_averaging.odometry[k]),
              1e-12);
  }
}

TEST(LocalLoopCloser, KeyframesLeaveTheWindow) {
  LoopClosureOptions options = LoopsOn();
  options.window_s = 2.0;
  options.min_loop_gap_s = 1.0;
  const SweepResult sweep = RunSweep(options);
  // Keyframes 0.5 s apart: at most five in a 2 s window.
  EXPECT_EQ(sweep.max_keyframes, 5);
  EXPECT_EQ(RunSweep(LoopsOn()).max_keyframes, 9);
}

}  // namespace
}  // namespace ego
