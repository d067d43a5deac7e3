#include "core/vo/depth_mapper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <vector>

#include "core/base/math.h"
#include "core/base/stats.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"

namespace ego {
namespace {

// ---------------------------------------------------------------------------
// A tiny ray caster: textured planes seen by a pinhole camera, so that the
// true depth of every pixel is known. World frame = the first keyframe's
// camera (x right, y down, z forward), metres.

uint64_t Hash(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double LatticeValue(int64_t i, int64_t j, uint64_t seed) {
  const uint64_t h = Hash(seed ^ Hash(static_cast<uint64_t>(i) * 0x632be59bd9b4e019ull ^
                                      static_cast<uint64_t>(j) * 0x8cb92ba72f3d8dd7ull));
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

// Value noise with C1 (smoothstep) interpolation: smooth, not periodic, so
// the epipolar search has a unique answer.
double ValueNoise(double x, double y, uint64_t seed) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const int64_t i = static_cast<int64_t>(fx);
  const int64_t j = static_cast<int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  const double sx = tx * tx * (3.0 - 2.0 * tx);
  const double sy = ty * ty * (3.0 - 2.0 * ty);
  const double v00 = LatticeValue(i, j, seed);
  const double v10 = LatticeValue(i + 1, j, seed);
  const double v01 = LatticeValue(i, j + 1, seed);
  const double v11 = LatticeValue(i + 1, j + 1, seed);
  return (1.0 - sy) * ((1.0 - sx) * v00 + sx * v10) + sy * ((1.0 - sx) * v01 + sx * v11);
}

constexpr double kContrast = 16.0;
constexpr double kAmplitudeDecay = 0.5;

struct TexturedPlane {
  Eigen::Vector3d normal;  // Unit; points X on the plane satisfy normal . X = offset.
  double offset;
  Eigen::Vector3d axis_u;  // In-plane texture axes.
  Eigen::Vector3d axis_v;
  uint64_t seed;

  // Multi-scale texture as a function of the 3D point (grey levels).
  double Intensity(const Eigen::Vector3d& point) const {
    const double s = point.dot(axis_u);
    const double t = point.dot(axis_v);
    double sum = 0.0;
    double total = 0.0;
    double scale = 0.64;
    double amplitude = 1.0;
    for (int octave = 0; octave < 5; ++octave) {
      sum += amplitude * ValueNoise(s / scale, t / scale, seed + static_cast<uint64_t>(octave));
      total += amplitude;
      scale *= 0.5;
      amplitude *= kAmplitudeDecay;
    }
    // Blobs with soft edges and flat insides, like man-made scenes: a
    // realistic share of pixels with gradient.
    return 30.0 + 195.0 * (0.5 + 0.5 * std::tanh(kContrast * (sum / total - 0.5)));
  }
};

class Scene {
 public:
  Scene() {
    // A wall 3.5 m ahead, turned 15 degrees about the vertical so its depth
    // spans about 3 to 4 m, and a floor 1 m below the camera.
    const double angle = DegToRad(15.0);
    const Eigen::Vector3d wall_normal(std::sin(angle), 0.0, std::cos(angle));
    planes_.push_back({wall_normal, 3.5, Eigen::Vector3d(std::cos(angle), 0.0, -std::sin(angle)),
                       Eigen::Vector3d::UnitY(), 11});
    planes_.push_back(
        {Eigen::Vector3d::UnitY(), 1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 97});
  }

  // Intensity (CV_32F, with uniform noise of sigma `noise` grey levels) and
  // depth z in the camera (CV_32F, 0 where nothing is hit).
  void Render(const PinholeCamera& camera, const SE3d& world_from_cam, double noise,
              uint64_t noise_seed, cv::Mat* image, cv::Mat* depth) const {
    *image = cv::Mat(camera.height(), camera.width(), CV_32F);
    *depth = cv::Mat(camera.height(), camera.width(), CV_32F);
    const Eigen::Matrix3d world_from_cam_rotation = world_from_cam.rotation().matrix();
    const Eigen::Vector3d center = world_from_cam.translation();
    for (int v = 0; v < camera.height(); ++v) {
      for (int u = 0; u < camera.width(); ++u) {
        const Eigen::Vector3d ray_in_cam((u - camera.cx()) / camera.fx(),
                                         (v - camera.cy()) / camera.fy(), 1.0);
        const Eigen::Vector3d ray_in_world = world_from_cam_rotation * ray_in_cam;
        double best_s = 1e9;
        const TexturedPlane* best = nullptr;
        for (const TexturedPlane& plane : planes_) {
          const double denominator = plane.normal.dot(ray_in_world);
          if (std::abs(denominator) < 1e-9) continue;
          const double s = (plane.offset - plane.normal.dot(center)) / denominator;
          if (s > 0.05 && s < best_s) {
            best_s = s;
            best = &plane;
          }
        }
        float value = 0.0f;
        float z = 0.0f;
        if (best != nullptr) {
          value = static_cast<float>(best->Intensity(center + best_s * ray_in_world));
          z = static_cast<float>(best_s);  // ray_in_cam has z = 1.
        }
        const uint64_t h = Hash(noise_seed * 1000003ull + static_cast<uint64_t>(v * 4096 + u));
        const double uniform = static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
        value += static_cast<float>(noise * std::sqrt(12.0) * (uniform - 0.5));
        image->at<float>(v, u) = value;
        depth->at<float>(v, u) = z;
      }
    }
  }

 private:
  std::vector<TexturedPlane> planes_;
};

// Map units: 1 = kUnit metres, so that the mean inverse depth is near 1 as
// the frontend keeps it.
constexpr double kUnit = 3.5;

PinholeCamera TestCamera() { return PinholeCamera(640, 480, 500.0, 500.0, 319.5, 239.5); }

SE3d Pose(double yaw_deg, double pitch_deg, const Eigen::Vector3d& position_m) {
  const Eigen::Vector3d rotation_vector(DegToRad(pitch_deg), DegToRad(yaw_deg), 0.0);
  return SE3d(SO3d::Exp(rotation_vector), position_m);
}

// A transform in metres expressed in map units.
SE3d ToMapUnits(const SE3d& transform_m) {
  return SE3d(transform_m.rotation(), transform_m.translation() / kUnit);
}

struct View {
  std::shared_ptr<const ImagePyramid> pyramid;
  cv::Mat depth_m;  // True z [m].
  SE3d world_from_cam;
};

View RenderView(const Scene& scene, const SE3d& world_from_cam, uint64_t noise_seed) {
  cv::Mat image;
  View view;
  scene.Render(TestCamera(), world_from_cam, /*noise=*/1.0, noise_seed, &image, &view.depth_m);
  view.pyramid = std::make_shared<ImagePyramid>(image, TestCamera());
  view.world_from_cam = world_from_cam;
  return view;
}

float TrueInverseDepth(const View& view, int x, int y) {
  const float z = view.depth_m.at<float>(y, x);
  return z > 0.0f ? static_cast<float>(kUnit) / z : 0.0f;
}

int CountGradientPixels(const Keyframe& keyframe, const DepthMapperOptions& options) {
  const cv::Mat& grad_sq = keyframe.pyramid->level(0).grad_sq;
  int count = 0;
  for (int y = 3; y < grad_sq.rows - 3; ++y) {
    for (int x = 3; x < grad_sq.cols - 3; ++x) {
      count += grad_sq.at<float>(y, x) >= options.min_gradient * options.min_gradient ? 1 : 0;
    }
  }
  return count;
}

struct ErrorSummary {
  int valid = 0;
  double median = 1e9;     // Median |d - d_true| / d_true of the smoothed inverse depth.
  double within_10 = 0.0;  // Fraction of valid pixels within 10 %.
};

// Over the valid hypotheses with variance below max_variance (all by default).
ErrorSummary CompareWithTruth(const Keyframe& keyframe, const View& view,
                              float max_variance = 1e30f) {
  ErrorSummary summary;
  std::vector<double> errors;
  int within = 0;
  for (int y = 0; y < keyframe.depth.height(); ++y) {
    for (int x = 0; x < keyframe.depth.width(); ++x) {
      const DepthHypothesis& h = keyframe.depth.at(x, y);
      if (!h.valid || h.variance >= max_variance) continue;
      const float truth = TrueInverseDepth(view, x, y);
      if (!(truth > 0.0f)) continue;
      const double error = std::abs(h.inverse_depth_smoothed - truth) / truth;
      errors.push_back(error);
      within += error < 0.1 ? 1 : 0;
    }
  }
  summary.valid = static_cast<int>(errors.size());
  // No valid pixel: a median no test accepts.
  summary.median = errors.empty() ? 1e9 : Median(errors);
  summary.within_10 = errors.empty() ? 0.0 : static_cast<double>(within) / errors.size();
  return summary;
}

// Sets every gradient pixel to its true inverse depth with variance
// (relative_sigma * d)^2.
void InitializeFromTruth(const View& view, const DepthMapperOptions& options, double relative_sigma,
                         Keyframe* keyframe) {
  keyframe->depth = DepthMap(640, 480);
  const cv::Mat& grad_sq = keyframe->pyramid->level(0).grad_sq;
  for (int y = 3; y < 477; ++y) {
    for (int x = 3; x < 637; ++x) {
      if (grad_sq.at<float>(y, x) < options.min_gradient * options.min_gradient) continue;
      const float truth = TrueInverseDepth(view, x, y);
      if (!(truth > 0.0f)) continue;
      DepthHypothesis& h = keyframe->depth.at(x, y);
      h.inverse_depth = h.inverse_depth_smoothed = truth;
      h.variance = h.variance_smoothed =
          static_cast<float>(relative_sigma * relative_sigma) * truth * truth;
      h.validity = 20;
      h.valid = true;
    }
  }
}

class DepthMapperTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene();
    keyframe_view_ = new View(RenderView(*scene_, SE3d(), 1));
  }
  static void TearDownTestSuite() {
    delete keyframe_view_;
    delete scene_;
  }

  Keyframe MakeKeyframe(const View& view) const {
    Keyframe keyframe;
    keyframe.id = 0;
    keyframe.pyramid = view.pyramid;
    keyframe.world_from_keyframe = ToMapUnits(view.world_from_cam);
    return keyframe;
  }

  static Scene* scene_;
  static View* keyframe_view_;
};

Scene* DepthMapperTest::scene_ = nullptr;
View* DepthMapperTest::keyframe_view_ = nullptr;

TEST(DepthMapperOptionsTest, DefaultsAreValidAndBadValuesAreRejected) {
  DepthMapperOptions options;
  EXPECT_TRUE(options.Validate().ok()) << options.Validate().message();
  options.max_variance = -1.0f;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(options.Validate().message().empty());
  options = DepthMapperOptions();
  options.num_threads = 0;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
  options = DepthMapperOptions();
  options.max_search_px = 1000.0f;
  EXPECT_EQ(options.Validate().code(), StatusCode::kInvalidArgument);
}

TEST_F(DepthMapperTest, RandomInitializationCoversGradientPixelsOnly) {
  const DepthMapper mapper;
  Keyframe keyframe = MakeKeyframe(*keyframe_view_);
  mapper.InitializeRandom(&keyframe, 5);
  const int gradient_pixels = CountGradientPixels(keyframe, mapper.options());
  EXPECT_EQ(keyframe.depth.CountValid(), gradient_pixels);
  const cv::Mat& grad_sq = keyframe.pyramid->level(0).grad_sq;
  double sum = 0.0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const DepthHypothesis& h = keyframe.depth.at(x, y);
      if (!h.valid) continue;
      EXPECT_GE(grad_sq.at<float>(y, x), 25.0f);
      EXPECT_GE(h.inverse_depth, 0.5f);
      EXPECT_LE(h.inverse_depth, 1.5f);
      EXPECT_FLOAT_EQ(h.variance, mapper.options().random_variance);
      sum += h.inverse_depth;
    }
  }
  EXPECT_NEAR(sum / gradient_pixels, 1.0, 0.01);
  // Deterministic in the seed, different across seeds.
  Keyframe again = MakeKeyframe(*keyframe_view_);
  mapper.InitializeRandom(&again, 5);
  Keyframe other = MakeKeyframe(*keyframe_view_);
  mapper.InitializeRandom(&other, 6);
  int same = 0;
  int differs = 0;
  for (size_t i = 0; i < keyframe.depth.pixels().size(); ++i) {
    if (!keyframe.depth.pixels()[i].valid) continue;
    same += keyframe.depth.pixels()[i].inverse_depth == again.depth.pixels()[i].inverse_depth;
    differs += keyframe.depth.pixels()[i].inverse_depth != other.depth.pixels()[i].inverse_depth;
  }
  EXPECT_EQ(same, gradient_pixels);
  EXPECT_GT(differs, gradient_pixels * 9 / 10);
}

// (1) From a random start, the filter converges to the rendered depth with
// a known camera moving sideways and forwards.
TEST_F(DepthMapperTest, ConvergesToRenderedDepthFromRandomStart) {
  const DepthMapper mapper;
  Keyframe keyframe = MakeKeyframe(*keyframe_view_);
  mapper.InitializeRandom(&keyframe, 42);
  const int gradient_pixels = CountGradientPixels(keyframe, mapper.options());

  const int kFrames = 16;
  double total_ms = 0.0;
  double max_ms = 0.0;
  int observed = 0;
  for (int k = 1; k <= kFrames; ++k) {
    const SE3d world_from_frame =
        Pose(0.25 * k, -0.1 * k, Eigen::Vector3d(0.02 * k, -0.004 * k, 0.0125 * k));
    const View frame = RenderView(*scene_, world_from_frame, 100 + k);
    // World = keyframe: frame_from_keyframe = frame_from_world.
    const SE3d frame_from_keyframe = ToMapUnits(world_from_frame.inverse());
    // CPU time rather than wall time: the test machine may be busy.
    const std::clock_t cpu_start = std::clock();
    const UpdateStats stats = mapper.Update(&keyframe, *frame.pyramid, frame_from_keyframe);
    const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    EXPECT_FALSE(stats.skipped_small_baseline);
    total_ms += cpu_ms;
    max_ms = std::max(max_ms, cpu_ms);
    observed += stats.observed;
    if (k == 1 || k == kFrames) std::printf("frame %2d: %s\n", k, stats.BriefReport().c_str());
  }
  const ErrorSummary summary = CompareWithTruth(keyframe, *keyframe_view_);
  std::printf(
      "gradient pixels %d, valid %d (%.0f %%), median relative error %.2f %%, within 10 %%: %.1f "
      "%%\nUpdate: %.2f ms mean, %.2f ms max CPU time, %.0f observed pixels per frame (640x480)\n",
      gradient_pixels, summary.valid, 100.0 * summary.valid / gradient_pixels,
      100.0 * summary.median, 100.0 * summary.within_10, total_ms / kFrames, max_ms,
      static_cast<double>(observed) / kFrames);
  // Hypotheses observed at least once (variance below the random start's);
  // the others never passed the epipolar gradient test (gradient across the
  // direction of motion) and keep their random start, as in LSD-SLAM.
  const ErrorSummary observed_summary =
      CompareWithTruth(keyframe, *keyframe_view_, 0.99f * mapper.options().random_variance);
  std::printf("observed hypotheses: %d, median relative error %.2f %%, within 10 %%: %.1f %%\n",
              observed_summary.valid, 100.0 * observed_summary.median,
              100.0 * observed_summary.within_10);
  EXPECT_GT(observed_summary.valid, 0.3 * gradient_pixels);
  EXPECT_LT(observed_summary.median, 0.02);
  EXPECT_GT(observed_summary.within_10, 0.95);
  EXPECT_GT(summary.valid, 0.3 * gradient_pixels);
  EXPECT_LT(summary.median, 0.05);
  EXPECT_GT(summary.within_10, 0.8);
  EXPECT_NEAR(keyframe.depth.MeanInverseDepth(), 1.0, 0.2);
}

// The result does not depend on the number of threads.
TEST_F(DepthMapperTest, UpdateIsDeterministicAcrossThreadCounts) {
  DepthMapperOptions two_threads;
  two_threads.num_threads = 2;
  const DepthMapper single;
  const DepthMapper parallel(two_threads);
  Keyframe a = MakeKeyframe(*keyframe_view_);
  Keyframe b = MakeKeyframe(*keyframe_view_);
  single.InitializeRandom(&a, 3);
  parallel.InitializeRandom(&b, 3);
  for (int k = 1; k <= 3; ++k) {
    const SE3d world_from_frame = Pose(0.0, 0.0, Eigen::Vector3d(0.03 * k, 0.0, 0.01 * k));
    const View frame = RenderView(*scene_, world_from_frame, 200 + k);
    const SE3d frame_from_keyframe = ToMapUnits(world_from_frame.inverse());
    const UpdateStats stats_a = single.Update(&a, *frame.pyramid, frame_from_keyframe);
    const UpdateStats stats_b = parallel.Update(&b, *frame.pyramid, frame_from_keyframe);
    EXPECT_EQ(stats_a.created, stats_b.created);
    EXPECT_EQ(stats_a.updated, stats_b.updated);
  }
  int mismatches = 0;
  for (size_t i = 0; i < a.depth.pixels().size(); ++i) {
    const DepthHypothesis& ha = a.depth.pixels()[i];
    const DepthHypothesis& hb = b.depth.pixels()[i];
    mismatches += ha.valid != hb.valid ||
                  (ha.valid && (ha.inverse_depth != hb.inverse_depth ||
                                ha.inverse_depth_smoothed != hb.inverse_depth_smoothed ||
                                ha.variance != hb.variance));
  }
  EXPECT_EQ(mismatches, 0);
}

// (2) Propagation to a new keyframe with a known pose agrees with the true
// depth of the new view and inflates the variances.
TEST_F(DepthMapperTest, PropagationMatchesTrueDepthOfNewView) {
  const DepthMapper mapper;
  Keyframe old_keyframe = MakeKeyframe(*keyframe_view_);
  InitializeFromTruth(*keyframe_view_, mapper.options(), 0.01, &old_keyframe);
  const int old_valid = old_keyframe.depth.CountValid();

  const SE3d world_from_new = Pose(2.0, -1.0, Eigen::Vector3d(0.1, -0.02, 0.25));
  const View new_view = RenderView(*scene_, world_from_new, 300);
  Keyframe new_keyframe = MakeKeyframe(new_view);
  new_keyframe.id = 1;
  const SE3d new_from_old = ToMapUnits(world_from_new.inverse());
  mapper.Propagate(old_keyframe, new_from_old, &new_keyframe);

  const ErrorSummary summary = CompareWithTruth(new_keyframe, new_view);
  std::vector<double> old_variances;
  std::vector<double> new_variances;
  for (const DepthHypothesis& h : old_keyframe.depth.pixels()) {
    if (h.valid) old_variances.push_back(h.variance);
  }
  for (const DepthHypothesis& h : new_keyframe.depth.pixels()) {
    if (h.valid) new_variances.push_back(h.variance);
  }
  std::printf(
      "propagated: %d of %d valid, median relative error %.2f %%, within 10 %%: %.1f %%, "
      "median variance %.2e -> %.2e\n",
      summary.valid, old_valid, 100.0 * summary.median, 100.0 * summary.within_10,
      Median(old_variances), Median(new_variances));
  EXPECT_GT(summary.valid, old_valid / 2);
  EXPECT_LT(summary.median, 0.01);
  EXPECT_GT(summary.within_10, 0.98);
  // Moving towards the scene: every inverse depth grows, so do the variances.
  ASSERT_FALSE(old_variances.empty());
  EXPECT_GT(Median(new_variances), 1.5 * Median(old_variances));
}

// (3) Regularisation removes injected outliers and keeps the smooth surface.
TEST_F(DepthMapperTest, RegularizationRemovesOutliersAndKeepsSurface) {
  const DepthMapper mapper;
  Keyframe keyframe = MakeKeyframe(*keyframe_view_);
  InitializeFromTruth(*keyframe_view_, mapper.options(), 0.02, &keyframe);
  // Outliers at gradient pixels on the wall and on the floor.
  std::vector<std::pair<int, int>> outliers;
  for (int y = 100; y < 470 && outliers.size() < 40; y += 37) {
    for (int x = 40; x < 600 && outliers.size() < 40; x += 53) {
      if (!keyframe.depth.at(x, y).valid) continue;
      DepthHypothesis& h = keyframe.depth.at(x, y);
      h.inverse_depth = h.inverse_depth_smoothed =
          h.inverse_depth * (outliers.size() % 2 ? 1.6f : 0.6f);
      outliers.emplace_back(x, y);
    }
  }
  ASSERT_GE(outliers.size(), 20u);
  const int valid_before = keyframe.depth.CountValid();
  mapper.Regularize(&keyframe);
  int outliers_left = 0;
  for (const auto& [x, y] : outliers) outliers_left += keyframe.depth.at(x, y).valid ? 1 : 0;
  const ErrorSummary summary = CompareWithTruth(keyframe, *keyframe_view_);
  std::printf("regularized: %d -> %d valid, %d of %zu outliers left, median error %.3f %%\n",
              valid_before, summary.valid, outliers_left, outliers.size(), 100.0 * summary.median);
  EXPECT_EQ(outliers_left, 0);
  EXPECT_GT(summary.valid, 0.97 * valid_before);
  EXPECT_LT(summary.median, 0.005);
  EXPECT_GT(summary.within_10, 0.999);
}

// (4) A frame without baseline (pure rotation) teaches nothing about depth
// and must leave the map alone.
TEST_F(DepthMapperTest, PureRotationDoesNotCorruptTheMap) {
  for (const float min_baseline : {1e-3f, 0.0f}) {
    DepthMapperOptions options;
    options.min_baseline = min_baseline;  // 0: only the per-pixel epipolar checks guard.
    const DepthMapper mapper(options);
    Keyframe keyframe = MakeKeyframe(*keyframe_view_);
    InitializeFromTruth(*keyframe_view_, options, 0.05, &keyframe);
    // Leave every third row empty so that creation could happen.
    for (int y = 0; y < 480; y += 3) {
      for (int x = 0; x < 640; ++x) keyframe.depth.at(x, y).valid = false;
    }
    mapper.Regularize(&keyframe);
    // Update regularises again, which may refill a few holes and move the
    // smoothed values next to them slightly: hence the 1 % below.
    const DepthMap before = keyframe.depth;

    const SE3d world_from_frame = Pose(3.0, -1.5, Eigen::Vector3d::Zero());
    const View frame = RenderView(*scene_, world_from_frame, 400);
    const UpdateStats stats =
        mapper.Update(&keyframe, *frame.pyramid, ToMapUnits(world_from_frame.inverse()));
    EXPECT_EQ(stats.created, 0);
    EXPECT_EQ(stats.updated, 0);
    EXPECT_EQ(stats.skipped_small_baseline, min_baseline > 0.0f);
    int changed = 0;
    int new_confident = 0;
    for (size_t i = 0; i < before.pixels().size(); ++i) {
      const DepthHypothesis& old_h = before.pixels()[i];
      const DepthHypothesis& new_h = keyframe.depth.pixels()[i];
      // Hole fillers (variance random_variance, no observation) follow their
      // neighbours and are left out.
      if (old_h.valid && new_h.valid && old_h.variance < options.random_variance) {
        changed += std::abs(new_h.inverse_depth_smoothed - old_h.inverse_depth_smoothed) >
                   1e-2f * old_h.inverse_depth_smoothed;
      }
      if (!old_h.valid && new_h.valid && new_h.variance < options.random_variance) ++new_confident;
    }
    EXPECT_EQ(changed, 0) << "min_baseline " << min_baseline;
    EXPECT_EQ(new_confident, 0) << "min_baseline " << min_baseline;
    EXPECT_GT(keyframe.depth.CountValid(), 0.95 * before.CountValid());
  }
}

// (5) Sparse two-view points spread to the gradient pixels around them.
TEST_F(DepthMapperTest, InitializeFromPointsSpreadsSparseDepths) {
  const DepthMapper mapper;
  Keyframe keyframe = MakeKeyframe(*keyframe_view_);
  std::vector<std::pair<Eigen::Vector2d, double>> points;
  for (int y = 12; y < 470; y += 12) {
    for (int x = 12; x < 630; x += 12) {
      points.emplace_back(Eigen::Vector2d(x + 0.3, y - 0.2),
                          TrueInverseDepth(*keyframe_view_, x, y));
    }
  }
  mapper.InitializeFromPoints(&keyframe, points);
  const ErrorSummary summary = CompareWithTruth(keyframe, *keyframe_view_);
  const int gradient_pixels = CountGradientPixels(keyframe, mapper.options());
  std::printf("from %zu points: %d valid of %d gradient pixels, median error %.2f %%\n",
              points.size(), summary.valid, gradient_pixels, 100.0 * summary.median);
  EXPECT_GT(summary.valid, 10 * static_cast<int>(points.size()));
  EXPECT_GT(summary.valid, 0.5 * gradient_pixels);
  EXPECT_LT(summary.median, 0.03);
  for (const DepthHypothesis& h : keyframe.depth.pixels()) {
    if (!h.valid) continue;
    // Large: a two-view start is only a rough guess (filled holes get the
    // random-start variance).
    EXPECT_GE(h.variance, std::min(0.08f * h.inverse_depth * h.inverse_depth,
                                   mapper.options().random_variance));
  }

  // Few points: nothing appears far from them.
  const std::vector<std::pair<Eigen::Vector2d, double>> few = {
      {Eigen::Vector2d(100.0, 100.0), 1.0},
      {Eigen::Vector2d(104.0, 102.0), 1.0},
      {Eigen::Vector2d(400.0, 300.0), 1.2},
      {Eigen::Vector2d(403.0, 297.0), 1.2}};
  mapper.InitializeFromPoints(&keyframe, few);
  EXPECT_GT(keyframe.depth.CountValid(), 20);
  const int reach = mapper.options().points_spread_radius_px + mapper.options().regularize_radius;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      if (!keyframe.depth.at(x, y).valid) continue;
      double nearest = 1e9;
      for (const auto& [pixel, d] : few)
        nearest = std::min(nearest, (pixel - Eigen::Vector2d(x, y)).norm());
      EXPECT_LE(nearest, reach + 0.5) << x << ", " << y;
    }
  }
}

// FillUnknown's priors: only where there is no hypothesis; searched for over
// the whole epipolar line and replaced by what stereo finds (a prior three
// times the true inverse depth, whose +-2 sigma range misses it, does not
// hold the pixel); never propagated to the next keyframe.
TEST_F(DepthMapperTest, FilledPriorsAreReplacedByMeasurementsAndNotPropagated) {
  const DepthMapper mapper;
  Keyframe keyframe = MakeKeyframe(*keyframe_view_);
  InitializeFromTruth(*keyframe_view_, mapper.options(), 0.01, &keyframe);
  // Forget the left half.
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 320; ++x) keyframe.depth.at(x, y) = DepthHypothesis();
  }
  const int kept = keyframe.depth.CountValid();
  const int gradient_pixels = mapper.CountGradientPixels(keyframe);
  EXPECT_EQ(gradient_pixels, CountGradientPixels(keyframe, mapper.options()));
  const int filled = mapper.FillUnknown(&keyframe, 3.0f);
  EXPECT_GT(filled, gradient_pixels / 4);
  EXPECT_EQ(keyframe.depth.CountValid(), kept + filled);
  int priors_left = 0;
  int priors_right = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const DepthHypothesis& h = keyframe.depth.at(x, y);
      if (!h.from_prior) continue;
      EXPECT_TRUE(h.valid);
      EXPECT_EQ(h.inverse_depth, 3.0f);
      EXPECT_EQ(h.variance, mapper.options().fill_variance);
      (x < 320 ? priors_left : priors_right) += 1;
    }
  }
  // The right half kept its (true) hypotheses; the gradient pixels there
  // without one (image border, no true depth) got the prior.
  EXPECT_EQ(priors_left + priors_right, filled);
  EXPECT_GT(priors_left, 10 * priors_right);

  for (int k = 1; k <= 8; ++k) {
    const SE3d world_from_frame =
        Pose(0.25 * k, -0.1 * k, Eigen::Vector3d(0.02 * k, -0.004 * k, 0.0125 * k));
    const View frame = RenderView(*scene_, world_from_frame, 100 + k);
    mapper.Update(&keyframe, *frame.pyramid, ToMapUnits(world_from_frame.inverse()));
  }
  int measured_left = 0;
  int priors_after = 0;
  std::vector<double> errors;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 320; ++x) {
      const DepthHypothesis& h = keyframe.depth.at(x, y);
      if (!h.valid) continue;
      if (h.from_prior) {
        ++priors_after;
        continue;
      }
      const float truth = TrueInverseDepth(*keyframe_view_, x, y);
      if (!(truth > 0.0f)) continue;
      ++measured_left;
      errors.push_back(std::abs(h.inverse_depth_smoothed - truth) / truth);
    }
  }
  std::printf(
      "left half: %d priors, after 8 frames %d measured (median error %.2f %%), %d priors\n",
      priors_left, measured_left, 100.0 * Median(errors), priors_after);
  EXPECT_GT(measured_left, priors_left / 3);
  ASSERT_FALSE(errors.empty());
  EXPECT_LT(Median(errors), 0.03);

  ASSERT_GT(priors_after, 0);
  const SE3d world_from_new = Pose(1.0, -0.5, Eigen::Vector3d(0.05, -0.01, 0.1));
  const View new_view = RenderView(*scene_, world_from_new, 400);
  Keyframe next = MakeKeyframe(new_view);
  next.id = 1;
  mapper.Propagate(keyframe, ToMapUnits(world_from_new.inverse()), &next);
  int propagated_priors = 0;
  for (const DepthHypothesis& h : next.depth.pixels()) propagated_priors += h.from_prior ? 1 : 0;
  EXPECT_EQ(propagated_priors, 0);
  EXPECT_GT(next.depth.CountValid(), 0);
}

}  // namespace
}  // namespace ego
