#include "tasks/fastforward/frame_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tasks/eval/task_metrics.h"

namespace ego {
namespace {

// A hand-made DAG of 6 nodes, skips up to 3, where the greedy choice (the
// cheapest edge out of each node) is not the shortest path.
EdgeCostTable HandMadeGraph() {
  EdgeCostTable edges(6, 3);
  for (double& c : edges.cost) c = 10.0;
  edges.at(0, 1) = 1.0;  // 0 -> 1 is cheap, but leads to expensive edges,
  edges.at(1, 1) = 9.0;
  edges.at(1, 2) = 9.0;
  edges.at(1, 3) = 9.0;
  edges.at(0, 2) = 2.0;  // while 0 -> 2 -> 5 costs 2 + 3.
  edges.at(2, 3) = 3.0;
  return edges;
}

TEST(ShortestPathFirstOrderTest, FindsTheCheapestPathNotTheGreedyOne) {
  double cost = 0.0;
  const std::vector<int> path = ShortestPathFirstOrder(HandMadeGraph(), 1, 1, &cost);
  EXPECT_EQ(path, (std::vector<int>{0, 2, 5}));
  EXPECT_DOUBLE_EQ(cost, 5.0);
}

TEST(ShortestPathFirstOrderTest, SourceAndSinkReachSeveralFrames) {
  EdgeCostTable edges = HandMadeGraph();
  edges.at(1, 3) = 0.5;  // Starting at 1 (reachable from the source) and ending at 4 is cheapest.
  double cost = 0.0;
  const std::vector<int> path = ShortestPathFirstOrder(edges, 2, 2, &cost);
  EXPECT_EQ(path, (std::vector<int>{1, 4}));
  EXPECT_DOUBLE_EQ(cost, 0.5);
}

TEST(ShortestPathFirstOrderTest, MissingEdgesAreAvoidedAndNoPathIsEmpty) {
  EdgeCostTable edges(4, 2);
  edges.at(0, 1) = 1.0;
  edges.at(1, 2) = 1.0;  // 0 -> 1 -> 3 only.
  EXPECT_EQ(ShortestPathFirstOrder(edges, 1, 1), (std::vector<int>{0, 1, 3}));
  EdgeCostTable none(4, 2);
  EXPECT_TRUE(ShortestPathFirstOrder(none, 1, 1).empty());
}

TEST(ShortestPathSecondOrderTest, ZeroPairCostGivesTheFirstOrderPath) {
  double first = 0.0;
  double second = 0.0;
  const EdgeCostTable edges = HandMadeGraph();
  const std::vector<int> a = ShortestPathFirstOrder(edges, 1, 1, &first);
  const std::vector<int> b = ShortestPathSecondOrder(
      edges, 1, 1, [](int, int, int) { return 0.0; }, &second);
  EXPECT_EQ(a, b);
  EXPECT_DOUBLE_EQ(first, second);
}

TEST(ShortestPathSecondOrderTest, PairCostChangesThePath) {
  // All edges cost 1; a pair whose steps differ costs 5. From 0 to 6 with
  // skips <= 3: 0 -> 3 -> 6 (equal steps, 2 edges) beats 0 -> 2 -> 4 -> 6 on
  // edge count alone, and a pair cost on (0, 3, 6) sends it to 0-2-4-6.
  EdgeCostTable edges(7, 3);
  for (double& c : edges.cost) c = 1.0;
  const auto unequal = [](int h, int i, int j) { return (j - i) != (i - h) ? 5.0 : 0.0; };
  double cost = 0.0;
  EXPECT_EQ(ShortestPathSecondOrder(edges, 1, 1, unequal, &cost), (std::vector<int>{0, 3, 6}));
  EXPECT_DOUBLE_EQ(cost, 2.0);
  const auto punish_three = [&](int h, int i, int j) {
    return unequal(h, i, j) + ((i - h) == 3 ? 10.0 : 0.0);
  };
  EXPECT_EQ(ShortestPathSecondOrder(edges, 1, 1, punish_three, &cost),
            (std::vector<int>{0, 2, 4, 6}));
  EXPECT_DOUBLE_EQ(cost, 3.0);
}

// A walk forward along z at a constant speed whose head sways in yaw (about
// 1 s a period) and bobs in pitch, with some jitter: the egomotion of a
// shaky head camera.
FastForwardInput ShakyWalk(int frames, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0.0, 0.01);
  FastForwardInput input;
  input.geometry = {640, 480, 320.0, 320.0};
  double phase = 0.0;
  for (int k = 0; k < frames; ++k) {
    phase += 2.0 * M_PI / (20.0 + 3.0 * std::sin(0.011 * k));  // A changing step period.
    const double yaw = 0.25 * std::sin(phase) + jitter(rng);
    const double pitch = 0.06 * std::sin(2.0 * phase) + jitter(rng);
    const Eigen::Quaterniond rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()));
    // Scale 7.3: the selection must not care about the trajectory's units.
    const Eigen::Vector3d position(0.02 * std::sin(phase), 0.01 * std::sin(2 * phase), 0.05 * k);
    input.frame_indices.push_back(k);
    input.world_from_cam.emplace_back(rotation, 7.3 * position);
  }
  return input;
}

FastForwardEvalResult Evaluate(const FastForwardInput& input, const FastForwardOptions& options) {
  StatusOr<std::vector<int64_t>> frames = SelectFrames(input, options);
  EXPECT_TRUE(frames.ok()) << frames.status().message();
  FastForwardResult result;
  result.speedup = options.speedup;
  result.method = FastForwardMethodName(options.method);
  result.selected_frames = frames.ok() ? *frames : std::vector<int64_t>{};
  StatusOr<FastForwardEvalResult> eval = EvaluateFastForward(input.world_from_cam, result);
  EXPECT_TRUE(eval.ok()) << eval.status().message();
  return eval.ok() ? *eval : FastForwardEvalResult();
}

TEST(SelectFramesTest, EgoSamplingIsSmootherThanUniformOnAShakyWalk) {
  const FastForwardInput input = ShakyWalk(1500, 3);
  for (bool second_order : {false, true}) {
    FastForwardOptions options;
    options.speedup = 10.0;
    options.egosampling.second_order = second_order;
    const FastForwardEvalResult eval = Evaluate(input, options);
    SCOPED_TRACE(second_order ? "second order" : "first order");
    EXPECT_LT(eval.speedup_deviation, 0.1);
    EXPECT_LT(eval.selected.rotation_mean_deg, 0.5 * eval.uniform.rotation_mean_deg);
    EXPECT_LT(eval.selected.axis_p95_deg, eval.uniform.axis_p95_deg);
  }
}

// A walk like the rendered ones (datasets/synth/motion.cc) at 30 fps: the
// head sweeps in yaw, slowly (0.2-0.4 Hz, a span of 20-40 degrees), with a
// pitch bob and roll sway a step (2 Hz), and every 7 s a quick glance of 60
// degrees to the side and back (1.3 s). Sweeps and glances last longer than
// 10 frames, so no sway phase recurs near every 10th frame.
FastForwardInput SweepingWalk(int frames) {
  FastForwardInput input;
  input.geometry = {640, 480, 325.0, 325.0};
  constexpr double kDeg = M_PI / 180.0;
  double sweep_phase = 0.0;
  for (int k = 0; k < frames; ++k) {
    const double t = k / 30.0;
    const double frequency = 0.3 + 0.1 * std::sin(0.05 * t);  // [Hz]
    const double span = (30.0 + 10.0 * std::sin(0.031 * t)) * kDeg;
    sweep_phase += 2.0 * M_PI * frequency / 30.0;
    double glance = 0.0;
    const double since = std::fmod(t, 7.0) - 3.0;  // A glance from 3 s to 4.3 s every 7 s.
    if (since > 0.0 && since < 1.3) glance = 60.0 * kDeg * std::sin(M_PI * since / 1.3);
    const double yaw = 0.5 * span * std::sin(sweep_phase) + glance;
    const double pitch = 0.6 * kDeg * std::cos(2.0 * M_PI * 2.0 * t);
    const double roll = 0.8 * kDeg * std::sin(2.0 * M_PI * 1.0 * t);
    const Eigen::Quaterniond rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d position(0.0, 0.015 * std::cos(2.0 * M_PI * 2.0 * t), 1.4 * t);
    input.frame_indices.push_back(k);
    input.world_from_cam.emplace_back(rotation, position);
  }
  return input;
}

TEST(SelectFramesTest, EgoSamplingHalvesTheRotationChangeOfAHeadSweep) {
  const FastForwardInput input = SweepingWalk(1800);
  FastForwardOptions options;
  options.speedup = 10.0;
  const FastForwardEvalResult eval = Evaluate(input, options);
  EXPECT_LT(eval.speedup_deviation, 0.1);
  EXPECT_LT(eval.selected.rotation_mean_deg, 0.5 * eval.uniform.rotation_mean_deg);
  // Without the rotation term the path does not see the sweep's roll and
  // pitch and skips much less of its turns.
  options.egosampling.rotation_weight = 0.0;
  const FastForwardEvalResult without = Evaluate(input, options);
  EXPECT_GT(without.selected.rotation_mean_deg, eval.selected.rotation_mean_deg);
}

TEST(SelectFramesTest, TheSpeedControlHoldsTheRequestedSpeedup) {
  const FastForwardInput input = SweepingWalk(1800);
  for (double speedup : {5.0, 10.0, 20.0}) {
    for (bool second_order : {false, true}) {
      FastForwardOptions options;
      options.speedup = speedup;
      options.egosampling.second_order = second_order;
      FastForwardSummary summary;
      ASSERT_TRUE(SelectFrames(input, options, &summary).ok());
      SCOPED_TRACE(summary.BriefReport());
      EXPECT_NEAR(summary.achieved_speedup, speedup, 0.03 * speedup);
      // Off, the path's own preference sets the speed: much faster here.
      options.egosampling.speed_tolerance = 0.0;
      FastForwardSummary free;
      ASSERT_TRUE(SelectFrames(input, options, &free).ok());
      EXPECT_EQ(free.solves, 1);
      EXPECT_GT(std::abs(free.achieved_speedup - speedup), 0.03 * speedup);
    }
  }
}

TEST(SelectFramesTest, UniformTakesEveryVthFrame) {
  const FastForwardInput input = ShakyWalk(101, 1);
  FastForwardOptions options;
  options.method = FastForwardMethod::kUniform;
  options.speedup = 10.0;
  StatusOr<std::vector<int64_t>> frames = SelectFrames(input, options);
  ASSERT_TRUE(frames.ok());
  ASSERT_EQ(frames->size(), 11u);
  for (size_t k = 0; k < frames->size(); ++k) EXPECT_EQ((*frames)[k], 10 * static_cast<int64_t>(k));
}

TEST(SelectFramesTest, HyperlapseKeepsTheSpeedAndAvoidsNonOverlappingFrames) {
  FastForwardInput input = ShakyWalk(600, 5);
  // A glance away of 90 degrees over frames 300-309: no overlap with its neighbours.
  for (int k = 300; k < 310; ++k) {
    input.world_from_cam[static_cast<size_t>(k)].rotation() =
        SO3d(Eigen::Quaterniond(Eigen::AngleAxisd(1.57, Eigen::Vector3d::UnitY()))) *
        input.world_from_cam[static_cast<size_t>(k)].rotation();
  }
  FastForwardOptions options;
  options.method = FastForwardMethod::kHyperlapse;
  options.speedup = 8.0;
  FastForwardSummary summary;
  StatusOr<std::vector<int64_t>> frames = SelectFrames(input, options, &summary);
  ASSERT_TRUE(frames.ok());
  EXPECT_NEAR(summary.achieved_speedup, 8.0, 0.8);
  for (int64_t f : *frames) {
    EXPECT_FALSE(f >= 300 && f < 310) << "frame " << f << " looks away";
  }
}

TEST(SelectFramesTest, LostPosesAndSparseIndicesAreHandled) {
  FastForwardInput input = ShakyWalk(400, 2);
  input.pose_valid.assign(input.frame_indices.size(), true);
  for (size_t k = 100; k < 140; ++k) input.pose_valid[k] = false;
  for (size_t k = 0; k < input.frame_indices.size(); ++k) {
    input.frame_indices[k] = 2 * static_cast<int64_t>(k);  // Every other source frame.
  }
  for (FastForwardMethod method : {FastForwardMethod::kEgoSampling, FastForwardMethod::kHyperlapse,
                                   FastForwardMethod::kUniform}) {
    FastForwardOptions options;
    options.method = method;
    options.speedup = 10.0;
    FastForwardSummary summary;
    StatusOr<std::vector<int64_t>> frames = SelectFrames(input, options, &summary);
    ASSERT_TRUE(frames.ok()) << FastForwardMethodName(method);
    EXPECT_NEAR(summary.achieved_speedup, 10.0, 1.5) << FastForwardMethodName(method);
    for (int64_t f : *frames) EXPECT_EQ(f % 2, 0);
  }
}

TEST(SelectFramesTest, RejectsBadInput) {
  FastForwardInput input = ShakyWalk(50, 1);
  FastForwardOptions options;
  options.speedup = 0.5;
  EXPECT_FALSE(SelectFrames(input, options).ok());
  options.speedup = 5.0;
  input.histograms.resize(3);
  EXPECT_FALSE(SelectFrames(input, options).ok());
  input.histograms.clear();
  input.geometry.fx = 0.0;
  EXPECT_FALSE(SelectFrames(input, options).ok());
  input = ShakyWalk(50, 1);
  std::swap(input.frame_indices[3], input.frame_indices[4]);
  EXPECT_FALSE(SelectFrames(input, options).ok());
}

// A long video: a complete path at the requested speed. (Its time, under a
// second, is measured by scripts/bench/fastforward.sh, not here.)
TEST(SelectFramesTest, TenThousandFramesAtTheRequestedSpeed) {
  const FastForwardInput input = ShakyWalk(10000, 7);
  for (FastForwardMethod method :
       {FastForwardMethod::kEgoSampling, FastForwardMethod::kHyperlapse}) {
    FastForwardOptions options;
    options.method = method;
    options.speedup = 10.0;
    FastForwardSummary summary;
    ASSERT_TRUE(SelectFrames(input, options, &summary).ok());
    EXPECT_EQ(summary.frames, 10000);
    EXPECT_NEAR(summary.achieved_speedup, 10.0, 0.5) << summary.BriefReport();
  }
}

TEST(ColorHistogramTest, DistanceIsZeroForEqualAndOneForDisjointImages) {
  const cv::Mat dark(40, 40, CV_8UC3, cv::Scalar(10, 10, 10));
  const cv::Mat bright(40, 40, CV_8UC3, cv::Scalar(250, 250, 250));
  EXPECT_DOUBLE_EQ(HistogramDistance(ComputeColorHistogram(dark), ComputeColorHistogram(dark)),
                   0.0);
  EXPECT_NEAR(HistogramDistance(ComputeColorHistogram(dark), ComputeColorHistogram(bright)), 1.0,
              1e-6);
  cv::Mat half = dark.clone();
  half(cv::Rect(0, 0, 40, 20)).setTo(cv::Scalar(250, 250, 250));
  EXPECT_NEAR(HistogramDistance(ComputeColorHistogram(dark), ComputeColorHistogram(half)), 0.5,
              1e-6);
}

TEST(FastForwardOptions, ValidateNamesTheFieldAtFault) {
  EXPECT_TRUE(FastForwardOptions().Validate().ok());
  FastForwardOptions options;
  options.hyperlapse.acceleration_cap = -1.0;
  Status invalid = options.Validate();
  EXPECT_EQ(invalid.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(invalid.message().find("hyperlapse.acceleration_cap"), std::string::npos)
      << invalid.message();
  options = FastForwardOptions();
  options.egosampling.rotation_weight = std::numeric_limits<double>::infinity();
  invalid = options.Validate();
  EXPECT_NE(invalid.message().find("egosampling.rotation_weight"), std::string::npos)
      << invalid.message();
  options = FastForwardOptions();
  options.speedup = 0.5;
  EXPECT_NE(options.Validate().message().find("speed-up"), std::string::npos);
}

TEST(ImageGeometry, ValidateRejectsEmptyImagesAndBadFocalLengths) {
  ImageGeometry geometry{640, 480, 500.0, 500.0};
  EXPECT_TRUE(geometry.Validate().ok());
  geometry.fy = 0.0;
  EXPECT_NE(geometry.Validate().message().find("focal"), std::string::npos);
  geometry = ImageGeometry{0, 480, 500.0, 500.0};
  EXPECT_NE(geometry.Validate().message().find("size"), std::string::npos);
}

}  // namespace
}  // namespace ego
