#include "core/loop/local_loop_closer.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/math.h"

namespace ego {
namespace {

constexpr double kDegree = DegToRad(1.0);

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
  int max_keyframes = 0;        // In the loop closer's window at once.
  double max_loop_gap_s = 0.0;  // Between the keyframes of a loop candidate (exact_loops).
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
        sweep.max_loop_gap_s =
            std::max(sweep.max_loop_gap_s, 0.5 * static_cast<double>(static_cast<int>(k) - old_id));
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
  EXPECT_TRUE(LoopClosureOptions().Validate().ok()) << LoopClosureOptions().Validate().message();
  LoopClosureOptions options;
  options.window_s = 1.0;
  options.min_loop_gap_s = 2.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(options.Validate().message().empty());
  options = LoopClosureOptions();
  options.max_view_angle_deg = 0.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  options = LoopClosureOptions();
  options.prior_offset_sigma_deg = 0.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("prior_offset_sigma_deg must be > 0"),
            std::string::npos)
      << options.Validate().message();
  options = LoopClosureOptions();
  options.averaging_window_s = options.window_s - 1.0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("averaging_window_s must be >= window_s"),
            std::string::npos)
      << options.Validate().message();
  options = LoopClosureOptions();
  options.gauge_sigma_deg = -0.1;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(options.Validate().message().find("gauge_sigma_deg"), std::string::npos);
}

TEST(LocalLoopCloser, ASweepBackClosesLoopsAndRemovesTheDrift) {
  // The test's odometry drifts by 0.5 deg a keyframe: so says its sigma.
  LoopClosureOptions options = LoopsOn();
  options.odometry_sigma_deg = 0.5;
  options.odometry_sigma_per_deg = 0.0;
  const SweepResult sweep = RunSweep(options);
  EXPECT_GT(sweep.stats.candidates, 0);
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
  options.odometry_sigma_per_deg = 0.0;
  const SweepResult sweep = RunSweep(options, /*exact_loops=*/true);
  EXPECT_GT(sweep.stats.candidates, 0);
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

TEST(LocalLoopCloser, KeyframesLeaveTheWindows) {
  LoopClosureOptions options = LoopsOn();
  options.window_s = 2.0;
  options.averaging_window_s = 2.0;
  options.min_loop_gap_s = 1.0;
  const SweepResult sweep = RunSweep(options, true);
  // Keyframes 0.5 s apart: at most five in a 2 s window.
  EXPECT_EQ(sweep.max_keyframes, 5);
  EXPECT_GT(sweep.stats.candidates, 0);
  EXPECT_LE(sweep.max_loop_gap_s, 2.0);
  // A longer averaging window keeps all nine keyframes, but loops are still
  // searched within the loop window only.
  options.averaging_window_s = 4.0;
  const SweepResult longer = RunSweep(options, true);
  EXPECT_EQ(longer.max_keyframes, 9);
  EXPECT_GT(longer.stats.candidates, 0);
  EXPECT_LE(longer.max_loop_gap_s, 2.0);
  // With both at 4 s the sweep's return closes on its start, 4 s back.
  options.window_s = 4.0;
  EXPECT_GT(RunSweep(options, true).max_loop_gap_s, 3.9);
  EXPECT_EQ(RunSweep(LoopsOn()).max_keyframes, 9);
}

// Keyframes half a second apart, all with the same image (so only the view
// angle picks loop candidates), whose odometry turns by `odometry_yaw_deg`
// while the truth turns by `truth_yaw_deg`; loops are measured exactly with
// the engine's sigma. Returns the final (corrected) rotations. Absolute
// references measure the rotation as given (a correction's result), or with
// `references_measure_truth` the truth turned by the reference's own
// world_from_keyframe (its bias).
struct ChainResult {
  std::vector<SO3d> corrected;
  LoopClosureStats stats;
};
ChainResult RunChain(
    const LoopClosureOptions& options, const std::vector<double>& truth_yaw_deg,
    const std::vector<double>& odometry_yaw_deg,
    const std::vector<std::vector<LocalLoopCloser::AbsoluteReference>>& absolute = {},
    bool references_measure_truth = false) {
  const cv::Mat image = View(Panorama(), SO3d());
  const IntensityHistogram histogram = ComputeHistogram(image);
  LocalLoopCloser closer(options, TestCamera());
  ChainResult result;
  std::vector<SO3d> odometry;
  for (size_t k = 0; k < truth_yaw_deg.size(); ++k) {
    odometry.push_back(Yaw(odometry_yaw_deg[k]));
    const SO3d input =
        k == 0 ? odometry[0] : result.corrected[k - 1] * odometry[k - 1].inverse() * odometry[k];
    result.corrected.push_back(input);
    const LocalLoopCloser::LoopMeasurer measurer = [&truth_yaw_deg, k](int old_id) {
      return std::optional<LocalLoopCloser::Measurement>(
          {Yaw(truth_yaw_deg[k]).inverse() * Yaw(truth_yaw_deg[static_cast<size_t>(old_id)]), 0.4});
    };
    std::vector<LocalLoopCloser::AbsoluteReference> references =
        k < absolute.size() ? absolute[k] : std::vector<LocalLoopCloser::AbsoluteReference>{};
    for (LocalLoopCloser::AbsoluteReference& reference : references) {
      reference.world_from_keyframe =
          references_measure_truth ? reference.world_from_keyframe * Yaw(truth_yaw_deg[k]) : input;
    }
    const std::optional<LocalLoopCloser::Correction> correction = closer.AddKeyframe(
        static_cast<int>(k), 0.5 * static_cast<double>(k), image, histogram, input,
        k == 0 ? std::nullopt : std::optional<int>(static_cast<int>(k) - 1), measurer,
        !references.empty(), references);
    if (!correction) continue;
    for (const auto& [id, rotation] : correction->world_from_keyframe) {
      result.corrected[static_cast<size_t>(id)] = rotation;
    }
  }
  result.stats = closer.stats();
  return result;
}

double YawErrorDeg(const SO3d& rotation, double truth_yaw_deg) {
  return AngularDistance(rotation, Yaw(truth_yaw_deg)) / kDegree;
}

// A glance of 80 deg in half a second and back, over-rotated by 1 deg by the
// odometry: the loop back to the start outweighs the fast turns' edges.
const std::vector<double> kGlanceTruth = {0, 0, 80, 0, 0};
const std::vector<double> kGlanceOdometry = {0, 0, 81, 1, 1};

TEST(LocalLoopCloser, ALoopOverAFastTurnCorrectsIt) {
  const ChainResult result = RunChain(LoopsOn(), kGlanceTruth, kGlanceOdometry);
  EXPECT_GT(result.stats.loops, 0);
  EXPECT_GT(result.stats.averagings, 0);
  EXPECT_LT(YawErrorDeg(result.corrected.back(), 0.0), 0.15);
  // The correction went to the fast edges: the keyframe before the glance
  // keeps its rotation.
  EXPECT_LT(YawErrorDeg(result.corrected[1], 0.0), 0.01);
}

TEST(LocalLoopCloser, ALoopOverASlowChainLeavesIt) {
  // The same 1 deg of disagreement over a slow sweep: the odometry's chain
  // (0.005 deg a deg of turn) is better than the loop (0.4 deg), so with
  // min_chain_to_loop_variance 1 the loop joins the graph without
  // triggering averaging; with 0 (the default) averaging runs and keeps
  // most of the chain.
  LoopClosureOptions options = LoopsOn();
  options.min_chain_to_loop_variance = 1.0;
  const ChainResult result = RunChain(options, {0, 5, 10, 5, 0}, {0, 5.25, 10.5, 5.75, 1.0});
  EXPECT_GT(result.stats.loops, 0);
  EXPECT_EQ(result.stats.averagings, 0);
  EXPECT_NEAR(YawErrorDeg(result.corrected.back(), 0.0), 1.0, 1e-9);
  options.min_chain_to_loop_variance = 0.0;
  const ChainResult averaged = RunChain(options, {0, 5, 10, 5, 0}, {0, 5.25, 10.5, 5.75, 1.0});
  EXPECT_GT(averaged.stats.averagings, 0);
  const double averaged_deg = YawErrorDeg(averaged.corrected.back(), 0.0);
  EXPECT_LT(averaged_deg, 1.0 - 1e-3);
  EXPECT_GT(averaged_deg, 0.9);
}

TEST(LocalLoopCloser, ALoopFarOutsideBothSigmasIsRefused) {
  // 2.5 deg of disagreement over a slow chain: more than 3 sigmas of the
  // chain and the loop together (0.41 deg), a wrong loop.
  // (Keyframe 3's loop to keyframe 0 agrees and is used.)
  const ChainResult result = RunChain(LoopsOn(), {0, 5, 10, 5, 0}, {0, 5, 10, 5, 2.5});
  EXPECT_EQ(result.stats.loops, 1);
  EXPECT_GT(result.stats.rejected, 0);
  // The refused loop moves nothing (the agreeing one may run the averaging).
  EXPECT_NEAR(YawErrorDeg(result.corrected.back(), 0.0), 2.5, 1e-6);
}

// Keyframe 3 of the glance corrected by an absolute reference on `axes`.
std::vector<std::vector<LocalLoopCloser::AbsoluteReference>> CorrectedAt3(
    const Eigen::Matrix3d& axes) {
  std::vector<std::vector<LocalLoopCloser::AbsoluteReference>> absolute(5);
  absolute[3].push_back({SO3d(), axes, 0.5});
  return absolute;
}

// Across gravity (the yaw axis, y): what a floor fixes.
Eigen::Matrix3d FloorAxes() {
  return Eigen::Matrix3d::Identity() -
         Eigen::Vector3d::UnitY() * Eigen::Vector3d::UnitY().transpose();
}

TEST(LocalLoopCloser, LoopsOverAnAbsoluteCorrectionAreNotUsedWithoutPriors) {
  // The glance again, with the floor or the edges correcting keyframe 3:
  // the chain is no longer odometry alone, and a loop would undo that
  // correction.
  LoopClosureOptions options = LoopsOn();
  options.absolute_priors = false;
  const ChainResult kept =
      RunChain(options, kGlanceTruth, kGlanceOdometry, CorrectedAt3(Eigen::Matrix3d::Identity()));
  EXPECT_EQ(kept.stats.loops, 0);
  EXPECT_EQ(kept.stats.averagings, 0);
  options.keep_absolute_corrections = false;
  const ChainResult overridden =
      RunChain(options, kGlanceTruth, kGlanceOdometry, CorrectedAt3(Eigen::Matrix3d::Identity()));
  EXPECT_GT(overridden.stats.averagings, 0);
}

TEST(LocalLoopCloser, AbsolutePriorsHoldTheirAxesAndLetLoopsCorrectTheRest) {
  // A floor at keyframe 3 fixes the tilt only: the loops correct the yaw
  // the glance over-rotated, as they do with no correction.
  const ChainResult floor =
      RunChain(LoopsOn(), kGlanceTruth, kGlanceOdometry, CorrectedAt3(FloorAxes()));
  EXPECT_GT(floor.stats.loops, 0);
  EXPECT_GT(floor.stats.averagings, 0);
  EXPECT_LT(YawErrorDeg(floor.corrected.back(), 0.0), 0.15);
  // A Manhattan frame at keyframe 3 fixes its yaw too, at the odometry's
  // 1 deg (sigma 0.5 deg, against two loops of 0.4 deg there and more
  // later): it holds keyframe 3 back, several times as far off as the loops
  // alone leave it, and the loops still correct most of the degree.
  const ChainResult edges =
      RunChain(LoopsOn(), kGlanceTruth, kGlanceOdometry, CorrectedAt3(Eigen::Matrix3d::Identity()));
  EXPECT_GT(edges.stats.averagings, 0);
  const double free_deg = YawErrorDeg(floor.corrected[3], 0.0);
  const double held_deg = YawErrorDeg(edges.corrected[3], 0.0);
  EXPECT_GT(held_deg, 3.0 * free_deg + 0.05) << "free " << free_deg;
  EXPECT_LT(held_deg, 0.5);
}

TEST(LocalLoopCloser, ABiasAllEdgeReferencesShareMovesNoKeyframe) {
  // The glance with a Manhattan frame on every keyframe that reads the truth
  // 0.6 deg off in yaw. With the references' shared offset the loops and
  // the references' differences correct the glance, and the bias stays out;
  // without it the averaging bends the weak fast edges to meet the bias.
  std::vector<std::vector<LocalLoopCloser::AbsoluteReference>> biased(kGlanceTruth.size());
  for (auto& references : biased) {
    references.push_back({Yaw(0.6), Eigen::Matrix3d::Identity(), 0.3, /*group=*/1});
  }
  LoopClosureOptions options = LoopsOn();
  options.prior_offsets = true;
  const ChainResult shared = RunChain(options, kGlanceTruth, kGlanceOdometry, biased, true);
  EXPECT_GT(shared.stats.averagings, 0);
  EXPECT_LT(YawErrorDeg(shared.corrected.back(), 0.0), 0.15);
  EXPECT_LT(YawErrorDeg(shared.corrected[1], 0.0), 0.05);
  LoopClosureOptions no_offsets = options;
  no_offsets.prior_offsets = false;
  const ChainResult bent = RunChain(no_offsets, kGlanceTruth, kGlanceOdometry, biased, true);
  EXPECT_GT(YawErrorDeg(bent.corrected.back(), 0.0), 0.3);
}

TEST(LocalLoopCloser, ASoftGaugeLetsAgreeingReferencesTurnTheWholeWindow) {
  // A steady view whose tracking is right from keyframe to keyframe but
  // started 1 deg off in yaw; a Manhattan frame on every keyframe reads the
  // truth. With the oldest keyframe fixed the window keeps the degree
  // (their agreement goes into the references' shared offset); with a soft
  // gauge the window turns towards them, the oldest keyframe too.
  const std::vector<double> truth(12, 0.0);
  const std::vector<double> odometry(12, 1.0);
  std::vector<std::vector<LocalLoopCloser::AbsoluteReference>> references(truth.size());
  for (auto& reference : references) {
    reference.push_back({SO3d(), Eigen::Matrix3d::Identity(), 0.3, /*group=*/1});
  }
  LoopClosureOptions fixed_options = LoopsOn();
  fixed_options.prior_offsets = true;
  const ChainResult fixed = RunChain(fixed_options, truth, odometry, references, true);
  ASSERT_GT(fixed.stats.averagings, 3);
  LoopClosureOptions soft_options = fixed_options;
  soft_options.gauge_sigma_deg = 0.2;
  const ChainResult soft = RunChain(soft_options, truth, odometry, references, true);
  ASSERT_EQ(soft.stats.averagings, fixed.stats.averagings);
  EXPECT_GT(YawErrorDeg(fixed.corrected.front(), 0.0), 0.99);
  EXPECT_GT(YawErrorDeg(fixed.corrected.back(), 0.0), 0.9);
  EXPECT_LT(YawErrorDeg(soft.corrected.front(), 0.0), 0.5);
  EXPECT_LT(YawErrorDeg(soft.corrected.back(), 0.0), 0.5);
  // The tracking was right: the window turns as a whole, unbent.
  for (size_t k = 1; k < soft.corrected.size(); ++k) {
    EXPECT_LT(AngularDistance(soft.corrected[k - 1], soft.corrected[k]) / kDegree, 0.05) << k;
  }
}

}  // namespace
}  // namespace ego
