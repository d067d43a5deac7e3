#include "core/vo/tracker.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/base/check.h"
#include "core/base/logging.h"
#include "core/base/math.h"

namespace ego {
namespace {

constexpr float kMinDepthInFrame = 1e-3f;  // Points closer than this to the frame's plane are out.

// Bilinear weights and the offset of the top-left neighbour, shared by the
// three images sampled at one warped pixel.
struct BilinearTap {
  size_t offset;
  float w00, w01, w10, w11;
};

inline BilinearTap MakeTap(float u, float v, size_t step) {
  const int x = static_cast<int>(u);
  const int y = static_cast<int>(v);
  const float dx = u - static_cast<float>(x);
  const float dy = v - static_cast<float>(y);
  return {static_cast<size_t>(y) * step + static_cast<size_t>(x), (1.0f - dx) * (1.0f - dy),
          dx * (1.0f - dy), (1.0f - dx) * dy, dx * dy};
}

// Channel c of an interleaved image (kChannels floats a pixel, `step` pixels a row).
constexpr size_t kChannels = 4;  // Intensity, grad_x, grad_y, padding to 16 bytes.

inline float Sample(const float* interleaved, size_t step, const BilinearTap& tap, size_t c) {
  const float* p = interleaved + kChannels * tap.offset + c;
  const size_t below = kChannels * step;
  return tap.w00 * p[0] + tap.w01 * p[kChannels] + tap.w10 * p[below] +
         tap.w11 * p[below + kChannels];
}

// Intensity and gradients of a frame level side by side, so that the 2x2
// neighbourhood of a warped pixel touches two cache lines instead of six (the
// layout of DSO's dI; at level 0 the three separate images exceed the cache).
void Interleave(const ImageLevel& level, std::vector<float>* interleaved) {
  const int w = level.intensity.cols, h = level.intensity.rows;
  interleaved->resize(kChannels * static_cast<size_t>(w) * h);
  float* out = interleaved->data();
  for (int y = 0; y < h; ++y) {
    const float* intensity = level.intensity.ptr<float>(y);
    const float* grad_x = level.grad_x.ptr<float>(y);
    const float* grad_y = level.grad_y.ptr<float>(y);
    for (int x = 0; x < w; ++x, out += kChannels) {
      out[0] = intensity[x];
      out[1] = grad_x[x];
      out[2] = grad_y[x];
      out[3] = 0.0f;
    }
  }
}

// Spatially uniform, deterministic subsampling: keep a pixel when its hash
// falls below the keep ratio. Unlike a raster stride it has no aliasing with
// the image rows.
inline uint32_t PixelHash(uint32_t x, uint32_t y, uint32_t level) {
  uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ level * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

constexpr int kMaxParams = 8;  // (delta[6], da, db).

// One evaluation of a level at one pose. Each point inside the frame leaves
// a row [sqrt(w) J, sqrt(w) r]; the normal equations H = A^T A, g = A^T r
// are formed only for the evaluations whose step is accepted, by one float
// matrix product (vectorised by Eigen) instead of a per-point rank-one update.
struct Evaluation {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic> rows;  // num_points x (num_params + 1).
  double cost_sum = 0.0;                                      // Sum of rho(r_eff) inside.
  int num_inside = 0;
  int num_good = 0;
  double MeanCost() const { return num_inside > 0 ? cost_sum / num_inside : 0.0; }
};

struct LevelContext {
  const DirectTracker::LevelPoints* points;
  const ImageLevel* frame;
  const float* interleaved;  // Interleave(*frame).
  float two_sigma_sq;        // 2 sigma_I^2.
  float huber;
  int num_params;  // 6 or 8.
  float depth_variance_weight;
  // t_0 of dr/dd in the variance normalisation: the translation at which the
  // level started (see the header).
  Eigen::Vector3f weighting_translation;
};

// The per-level constants of Evaluate.
LevelContext MakeLevelContext(const DirectTracker::LevelPoints& points, const ImageLevel& frame,
                              const float* interleaved, const TrackerOptions& options,
                              int num_params, const SE3d& frame_from_keyframe) {
  return {
      &points,
      &frame,
      interleaved,
      static_cast<float>(2.0 * options.photometric_noise_sigma * options.photometric_noise_sigma),
      static_cast<float>(options.huber_threshold),
      num_params,
      static_cast<float>(options.depth_variance_weight),
      frame_from_keyframe.translation().cast<float>()};
}

// The tracker's inner loop: residuals, weights and weighted Jacobian rows of
// all points of a level at one pose (the float version of
// ComputePhotometricResidual).
void Evaluate(const LevelContext& context, const SE3d& frame_from_keyframe,
              const AffineBrightness& brightness, Evaluation* evaluation) {
  const DirectTracker::LevelPoints& points = *context.points;
  const ImageLevel& frame = *context.frame;
  const Eigen::Matrix3f rotation = frame_from_keyframe.rotation().matrix().cast<float>();
  const Eigen::Vector3f translation = frame_from_keyframe.translation().cast<float>();
  const float r00 = rotation(0, 0), r01 = rotation(0, 1), r02 = rotation(0, 2);
  const float r10 = rotation(1, 0), r11 = rotation(1, 1), r12 = rotation(1, 2);
  const float r20 = rotation(2, 0), r21 = rotation(2, 1), r22 = rotation(2, 2);
  const float tx = translation.x(), ty = translation.y(), tz = translation.z();
  const float fx = static_cast<float>(frame.camera.fx());
  const float fy = static_cast<float>(frame.camera.fy());
  const float cx = static_cast<float>(frame.camera.cx());
  const float cy = static_cast<float>(frame.camera.cy());
  const float a = static_cast<float>(brightness.a);
  const float b = static_cast<float>(brightness.b);
  // The same margin as InsideImage(.., 1): gradients are zero on the border row.
  const float u_max = static_cast<float>(frame.intensity.cols) - 2.0f;
  const float v_max = static_cast<float>(frame.intensity.rows) - 2.0f;
  const size_t step = static_cast<size_t>(frame.intensity.cols);
  const float* samples = context.interleaved;
  const float two_sigma_sq = context.two_sigma_sq;
  const float huber = context.huber;
  const int num_params = context.num_params;
  const float variance_weight = context.depth_variance_weight;
  const float t0x = context.weighting_translation.x();
  const float t0y = context.weighting_translation.y();
  const float t0z = context.weighting_translation.z();

  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  if (evaluation->rows.rows() < n || evaluation->rows.cols() != num_params + 1) {
    evaluation->rows.resize(n, num_params + 1);
  }
  const Eigen::Index stride = evaluation->rows.rows();  // Column-major: column c at c * stride.
  float* out = evaluation->rows.data();
  double cost_sum = 0.0;
  Eigen::Index num_inside = 0;
  int num_good = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const float px = points.x[i], py = points.y[i], pz = points.z[i];
    const float x = r00 * px + r01 * py + r02 * pz + tx;
    const float y = r10 * px + r11 * py + r12 * pz + ty;
    const float z = r20 * px + r21 * py + r22 * pz + tz;
    if (!(z > kMinDepthInFrame)) continue;
    const float inv_z = 1.0f / z;
    const float u = fx * x * inv_z + cx;
    const float v = fy * y * inv_z + cy;
    if (!(u >= 1.0f && v >= 1.0f && u < u_max && v < v_max)) continue;

    const BilinearTap tap = MakeTap(u, v, step);
    const float warped = Sample(samples, step, tap, 0);
    const float gx = fx * Sample(samples, step, tap, 1);
    const float gy = fy * Sample(samples, step, tap, 2);
    const float keyframe_intensity = points.intensity[i];
    const float residual = warped - (a * keyframe_intensity + b);

    // Variance normalisation: sigma_i^2 = 2 sigma_I^2 + (dr/dd)^2 c V, with
    // dr/dd at the level's starting translation t_0; the keyframe depth pz
    // is 1 / d_i.
    const float d_residual_d_inverse_depth =
        (gx * (t0x * z - t0z * x) + gy * (t0y * z - t0z * y)) * inv_z * inv_z * pz;
    const float normaliser =
        two_sigma_sq / (two_sigma_sq + d_residual_d_inverse_depth * d_residual_d_inverse_depth *
                                           variance_weight * points.variance[i]);
    const float sqrt_normaliser = std::sqrt(normaliser);
    const float residual_eff = residual * sqrt_normaliser;
    const float abs_eff = std::fabs(residual_eff);
    float sqrt_weight;  // sqrt(huber weight * normaliser).
    if (abs_eff <= huber) {
      sqrt_weight = sqrt_normaliser;
      cost_sum += residual_eff * residual_eff;
      ++num_good;
    } else {
      sqrt_weight = std::sqrt(huber / abs_eff) * sqrt_normaliser;
      cost_sum += 2.0f * huber * abs_eff - huber * huber;
    }

    // J = g^T dpi/dp' [I, -Hat(p')] = [J_p, p' x J_p], then (-I_kf, -1).
    const float jpx = gx * inv_z;
    const float jpy = gy * inv_z;
    const float jpz = -(gx * x + gy * y) * inv_z * inv_z;
    float* row = out + num_inside;
    row[0] = sqrt_weight * jpx;
    row[stride] = sqrt_weight * jpy;
    row[2 * stride] = sqrt_weight * jpz;
    row[3 * stride] = sqrt_weight * (y * jpz - z * jpy);
    row[4 * stride] = sqrt_weight * (z * jpx - x * jpz);
    row[5 * stride] = sqrt_weight * (x * jpy - y * jpx);
    if (num_params == 8) {
      row[6 * stride] = -sqrt_weight * keyframe_intensity;
      row[7 * stride] = -sqrt_weight;
    }
    row[num_params * stride] = sqrt_weight * residual;
    ++num_inside;
  }
  evaluation->cost_sum = cost_sum;
  evaluation->num_inside = static_cast<int>(num_inside);
  evaluation->num_good = num_good;
}

// H and g of the weighted rows of an evaluation: [H g; g^T r^T r] = A^T A.
void NormalEquations(const Evaluation& evaluation, int num_params, Eigen::MatrixXd* h,
                     Eigen::VectorXd* g) {
  const auto used = evaluation.rows.topRows(evaluation.num_inside);
  Eigen::MatrixXf product(num_params + 1, num_params + 1);
  product.setZero();
  product.selfadjointView<Eigen::Lower>().rankUpdate(used.transpose());
  const Eigen::MatrixXd full =
      product.selfadjointView<Eigen::Lower>().toDenseMatrix().cast<double>();
  *h = full.topLeftCorner(num_params, num_params);
  *g = full.block(num_params, 0, 1, num_params).transpose();
}

// Solves (H + lambda diag(H)) step = -g; false when H is singular.
bool SolveDamped(const Eigen::MatrixXd& h, const Eigen::VectorXd& g, double lambda,
                 Eigen::Matrix<double, kMaxParams, 1>* step) {
  const int num_params = static_cast<int>(g.size());
  Eigen::MatrixXd damped = h;
  for (int r = 0; r < num_params; ++r) damped(r, r) *= 1.0 + lambda;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(damped);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  const Eigen::VectorXd solution = ldlt.solve(-g);
  if (!solution.allFinite()) return false;
  step->setZero();
  step->head(num_params) = solution;
  return true;
}

// Level 0 of BuildPoints' grid: each valid pixel's smoothed inverse depth
// and variance (the raw variance before smoothing); 0 marks an empty cell.
void FinestDepthGrid(const DepthMap& depth, std::vector<float>* grid_d,
                     std::vector<float>* grid_v) {
  const std::vector<DepthHypothesis>& pixels = depth.pixels();
  grid_d->assign(pixels.size(), 0.0f);
  grid_v->assign(pixels.size(), 0.0f);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const DepthHypothesis& h = pixels[i];
    if (!h.valid) continue;
    const float d = h.inverse_depth_smoothed;
    const float variance = h.variance_smoothed > 0.0f ? h.variance_smoothed : h.variance;
    if (!(d > 0.0f) || !std::isfinite(d) || !(variance > 0.0f) || !std::isfinite(variance)) {
      continue;
    }
    (*grid_d)[i] = d;
    (*grid_v)[i] = variance;
  }
}

// The next coarser grid (size `coarse`) from a finer one (size `fine`):
// inverse-variance weighted 2x2 blocks (see the header); 0 marks an empty cell.
void CoarserDepthGrid(cv::Size fine, cv::Size coarse, const std::vector<float>& fine_d,
                      const std::vector<float>& fine_v, std::vector<float>* grid_d,
                      std::vector<float>* grid_v) {
  const int fine_w = fine.width, fine_h = fine.height;
  const int w = coarse.width, h = coarse.height;
  grid_d->assign(static_cast<size_t>(w) * h, 0.0f);
  grid_v->assign(static_cast<size_t>(w) * h, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float sum_inverse_variance = 0.0f;
      float sum_weighted_d = 0.0f;
      int count = 0;
      for (int dy = 0; dy < 2; ++dy) {
        const int fy = 2 * y + dy;
        if (fy >= fine_h) continue;
        for (int dx = 0; dx < 2; ++dx) {
          const int fx = 2 * x + dx;
          if (fx >= fine_w) continue;
          const size_t j = static_cast<size_t>(fy) * fine_w + fx;
          if (fine_d[j] <= 0.0f) continue;
          const float inverse_variance = 1.0f / fine_v[j];
          sum_inverse_variance += inverse_variance;
          sum_weighted_d += fine_d[j] * inverse_variance;
          ++count;
        }
      }
      if (count == 0) continue;
      const size_t i = static_cast<size_t>(y) * w + x;
      (*grid_d)[i] = sum_weighted_d / sum_inverse_variance;
      (*grid_v)[i] = static_cast<float>(count) / sum_inverse_variance;
    }
  }
}

// The point set of pyramid level `l` (appended to the cleared `points`): the
// inner cells with depth and a keyframe gradient of at least min_grad_sq,
// subsampled by a pixel hash to about max_points.
void SelectPoints(const ImageLevel& level, int l, const std::vector<float>& grid_d,
                  const std::vector<float>& grid_v, float min_grad_sq, int max_points,
                  DirectTracker::LevelPoints* points) {
  const int w = level.intensity.cols, h = level.intensity.rows;
  int candidates = 0;
  for (int y = 1; y + 1 < h; ++y) {
    const float* grad_sq = level.grad_sq.ptr<float>(y);
    for (int x = 1; x + 1 < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      candidates += (grid_d[i] > 0.0f && grad_sq[x] >= min_grad_sq) ? 1 : 0;
    }
  }
  // Keep a pixel when its 32-bit hash is below keep_ratio * 2^32.
  const double keep_ratio =
      candidates > max_points ? static_cast<double>(max_points) / candidates : 1.0;
  const uint64_t hash_limit = static_cast<uint64_t>(keep_ratio * 4294967296.0);
  const size_t expected = static_cast<size_t>(std::min(candidates, max_points));
  for (std::vector<float>* array : {&points->x, &points->y, &points->z, &points->inverse_depth,
                                    &points->variance, &points->intensity}) {
    array->reserve(expected + expected / 8 + 16);
  }
  const double fx_inverse = 1.0 / level.camera.fx(), fy_inverse = 1.0 / level.camera.fy();
  const double cx = level.camera.cx(), cy = level.camera.cy();
  for (int y = 1; y + 1 < h; ++y) {
    const float* grad_sq = level.grad_sq.ptr<float>(y);
    const float* intensity = level.intensity.ptr<float>(y);
    for (int x = 1; x + 1 < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const float d = grid_d[i];
      if (!(d > 0.0f) || grad_sq[x] < min_grad_sq) continue;
      if (keep_ratio < 1.0 && PixelHash(static_cast<uint32_t>(x), static_cast<uint32_t>(y),
                                        static_cast<uint32_t>(l)) >= hash_limit) {
        continue;
      }
      const float depth = 1.0f / d;
      points->x.push_back(static_cast<float>((x - cx) * fx_inverse) * depth);
      points->y.push_back(static_cast<float>((y - cy) * fy_inverse) * depth);
      points->z.push_back(depth);
      points->inverse_depth.push_back(d);
      points->variance.push_back(grid_v[i]);
      points->intensity.push_back(intensity[x]);
    }
  }
}

bool IsFinite(const SE3d& pose) {
  return pose.translation().allFinite() && pose.rotation().matrix().allFinite();
}

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Status TrackerOptions::Validate() const {
  const auto fail = [](const char* message) {
    return InvalidArgumentError(std::string("tracker ") + message);
  };
  if (finest_level < 0) return fail("finest_level must be >= 0");
  if (coarsest_level < finest_level) return fail("coarsest_level must be >= finest_level");
  if (max_iterations_per_level < 1) return fail("max_iterations_per_level must be >= 1");
  if (!(lambda_initial > 0.0)) return fail("lambda_initial must be > 0");
  if (!(lambda_max >= lambda_initial)) return fail("lambda_max must be >= lambda_initial");
  if (!(lambda_success_factor > 0.0 && lambda_success_factor <= 1.0)) {
    return fail("lambda_success_factor must be in (0, 1]");
  }
  if (!(lambda_failure_factor > 1.0)) return fail("lambda_failure_factor must be > 1");
  if (!(min_relative_decrease >= 0.0)) return fail("min_relative_decrease must be >= 0");
  if (!(min_step_norm >= 0.0)) return fail("min_step_norm must be >= 0");
  if (!(huber_threshold > 0.0)) return fail("huber_threshold must be > 0");
  if (!(photometric_noise_sigma > 0.0)) return fail("photometric_noise_sigma must be > 0");
  if (!(depth_variance_weight >= 0.0)) return fail("depth_variance_weight must be >= 0");
  if (!(min_gradient >= 0.0)) return fail("min_gradient must be >= 0");
  if (max_points_per_level < 1) return fail("max_points_per_level must be >= 1");
  if (min_points_per_level < 1) return fail("min_points_per_level must be >= 1");
  if (min_points_per_level > max_points_per_level) {
    return fail("min_points_per_level must not exceed max_points_per_level");
  }
  if (!(min_good_fraction >= 0.0 && min_good_fraction <= 1.0)) {
    return fail("min_good_fraction must be in [0, 1]");
  }
  if (!(min_point_usage >= 0.0 && min_point_usage <= 1.0)) {
    return fail("min_point_usage must be in [0, 1]");
  }
  if (!(max_residual_rms > 0.0)) return fail("max_residual_rms must be > 0");
  if (!(max_brightness_gain >= 1.0)) return fail("max_brightness_gain must be >= 1");
  return Status::Ok();
}

std::string TrackingResult::BriefReport() const {
  const Eigen::Vector3d& t = frame_from_keyframe.translation();
  const double angle_deg = RadToDeg(frame_from_keyframe.rotation().Log().norm());
  char buffer[320];
  std::snprintf(buffer, sizeof(buffer),
                "%s: t=(%.4f %.4f %.4f) rot=%.3f deg a=%.3f b=%.2f rms=%.2f good=%.2f "
                "usage=%.2f points=%d iterations=%d %.2f ms%s%s",
                ok ? "ok" : "FAILED", t.x(), t.y(), t.z(), angle_deg, brightness_a, brightness_b,
                residual_rms, good_fraction, point_usage, num_points, iterations, time_ms,
                message.empty() ? "" : ": ", message.c_str());
  return buffer;
}

bool ComputePhotometricResidual(const ImageLevel& frame_level,
                                const Eigen::Vector2d& pixel_in_keyframe, double inverse_depth,
                                double keyframe_intensity, const SE3d& frame_from_keyframe,
                                const AffineBrightness& brightness, double* residual,
                                Eigen::Matrix<double, 1, 6>* d_residual_d_xi,
                                double* d_residual_d_inverse_depth) {
  assert(inverse_depth > 0.0);
  const PinholeCamera& camera = frame_level.camera;
  const Eigen::Vector3d point_in_keyframe((pixel_in_keyframe.x() - camera.cx()) / camera.fx(),
                                          (pixel_in_keyframe.y() - camera.cy()) / camera.fy(), 1.0);
  const Eigen::Vector3d point_in_frame = frame_from_keyframe * (point_in_keyframe / inverse_depth);
  Eigen::Vector2d pixel_in_frame;
  Eigen::Matrix<double, 2, 3> d_pixel_d_point;
  if (!camera.Project(point_in_frame, &pixel_in_frame, &d_pixel_d_point)) return false;
  const float u = static_cast<float>(pixel_in_frame.x());
  const float v = static_cast<float>(pixel_in_frame.y());
  if (!InsideImage(frame_level.intensity, u, v, 1.0f)) return false;
  *residual = InterpolateBilinear(frame_level.intensity, u, v) -
              (brightness.a * keyframe_intensity + brightness.b);
  if (d_residual_d_xi == nullptr && d_residual_d_inverse_depth == nullptr) return true;
  const Eigen::RowVector2d gradient(InterpolateBilinear(frame_level.grad_x, u, v),
                                    InterpolateBilinear(frame_level.grad_y, u, v));
  const Eigen::RowVector3d d_residual_d_point = gradient * d_pixel_d_point;
  if (d_residual_d_xi != nullptr) {
    *d_residual_d_xi = d_residual_d_point * frame_from_keyframe.DActionDLeftPerturbation(
                                                point_in_keyframe / inverse_depth);
  }
  if (d_residual_d_inverse_depth != nullptr) {
    *d_residual_d_inverse_depth =
        -d_residual_d_point.dot(point_in_frame - frame_from_keyframe.translation()) / inverse_depth;
  }
  return true;
}

DirectTracker::DirectTracker(const TrackerOptions& options) : options_(options) {
  EGO_CHECK(options_.Validate().ok());
}

int DirectTracker::NumPoints(int level) const {
  if (level < 0 || level >= static_cast<int>(cached_.levels.size())) return 0;
  return static_cast<int>(cached_.levels[static_cast<size_t>(level)].size());
}

void DirectTracker::BuildPoints(const Keyframe& keyframe, PointScratch* scratch,
                                KeyframePoints* out) const {
  EGO_CHECK(scratch != nullptr && out != nullptr);
  out->keyframe_id = keyframe.id;
  const int num_levels =
      keyframe.pyramid ? std::min(keyframe.pyramid->num_levels(), options_.coarsest_level + 1) : 0;
  out->levels.resize(static_cast<size_t>(std::max(num_levels, 0)));
  for (LevelPoints& points : out->levels) {
    points.x.clear();
    points.y.clear();
    points.z.clear();
    points.inverse_depth.clear();
    points.variance.clear();
    points.intensity.clear();
  }
  if (num_levels == 0 || keyframe.depth.empty()) return;
  const ImagePyramid& pyramid = *keyframe.pyramid;
  EGO_CHECK(keyframe.depth.width() == pyramid.level(0).intensity.cols &&
            keyframe.depth.height() == pyramid.level(0).intensity.rows);
  scratch->inverse_depth.resize(static_cast<size_t>(num_levels));
  scratch->variance.resize(static_cast<size_t>(num_levels));
  FinestDepthGrid(keyframe.depth, &scratch->inverse_depth[0], &scratch->variance[0]);
  for (int l = 1; l < num_levels; ++l) {
    const size_t k = static_cast<size_t>(l);
    CoarserDepthGrid(pyramid.level(l - 1).intensity.size(), pyramid.level(l).intensity.size(),
                     scratch->inverse_depth[k - 1], scratch->variance[k - 1],
                     &scratch->inverse_depth[k], &scratch->variance[k]);
  }
  const float min_grad_sq = static_cast<float>(options_.min_gradient * options_.min_gradient);
  for (int l = 0; l < num_levels; ++l) {
    const size_t k = static_cast<size_t>(l);
    SelectPoints(pyramid.level(l), l, scratch->inverse_depth[k], scratch->variance[k], min_grad_sq,
                 options_.max_points_per_level, &out->levels[k]);
  }
}

void DirectTracker::SetKeyframe(const Keyframe& keyframe) {
  BuildPoints(keyframe, &scratch_, &cached_);
}

void DirectTracker::SwapKeyframePoints(KeyframePoints* points) {
  EGO_CHECK(points != nullptr);
  std::swap(cached_, *points);
}

Eigen::Vector3d CenterPriorResidual(const CenterPrior& prior, const SE3d& frame_from_keyframe,
                                    Eigen::Matrix<double, 3, 6>* d_residual_d_xi) {
  const Eigen::Matrix3d keyframe_from_frame_rotation =
      frame_from_keyframe.rotation().matrix().transpose();
  const Eigen::Vector3d centre = -keyframe_from_frame_rotation * frame_from_keyframe.translation();
  if (d_residual_d_xi != nullptr) {
    d_residual_d_xi->setZero();
    d_residual_d_xi->leftCols<3>() = -keyframe_from_frame_rotation / prior.sigma;
  }
  return (centre - prior.centre) / prior.sigma;
}

namespace {

// Levenberg-Marquardt on one level from *frame_from_keyframe and
// *brightness, *evaluation their evaluation (the first one done by the
// caller), *trial scratch; returns the iterations. The prior enters as
// weight * n times its squared residual, n the points inside, so that it
// compares with the mean cost E.
int MinimizeAtLevel(const LevelContext& context, const TrackerOptions& options,
                    const CenterPrior& prior, SE3d* frame_from_keyframe,
                    AffineBrightness* brightness, Evaluation* evaluation, Evaluation* trial) {
  const int num_params = context.num_params;
  const bool use_prior = prior.weight > 0.0;
  auto total_cost = [&](const Evaluation& e, const SE3d& pose) {
    double cost = e.MeanCost();
    if (use_prior) cost += prior.weight * CenterPriorResidual(prior, pose).squaredNorm();
    return cost;
  };
  auto normal_equations = [&](Eigen::MatrixXd* h, Eigen::VectorXd* g) {
    NormalEquations(*evaluation, num_params, h, g);
    if (!use_prior) return;
    Eigen::Matrix<double, 3, 6> jacobian;
    const Eigen::Vector3d r = CenterPriorResidual(prior, *frame_from_keyframe, &jacobian);
    const double scale = prior.weight * evaluation->num_inside;
    h->topLeftCorner<6, 6>() += scale * jacobian.transpose() * jacobian;
    g->head<6>() += scale * jacobian.transpose() * r;
  };
  int iterations = 0;
  double lambda = options.lambda_initial;
  Eigen::MatrixXd h;
  Eigen::VectorXd g;
  normal_equations(&h, &g);
  for (int iteration = 0; iteration < options.max_iterations_per_level; ++iteration) {
    Eigen::Matrix<double, kMaxParams, 1> step;
    ++iterations;
    if (!SolveDamped(h, g, lambda, &step)) {
      lambda *= options.lambda_failure_factor;
      if (lambda > options.lambda_max) break;
      continue;
    }
    const SE3d trial_pose = SE3d::Exp(step.head<6>()) * *frame_from_keyframe;
    AffineBrightness trial_brightness = *brightness;
    if (num_params == 8) {
      trial_brightness.a += step[6];
      trial_brightness.b += step[7];
    }
    Evaluate(context, trial_pose, trial_brightness, trial);
    const double cost = total_cost(*evaluation, *frame_from_keyframe);
    const double trial_cost = total_cost(*trial, trial_pose);
    if (trial->num_inside >= options.min_points_per_level && trial_cost < cost) {
      *frame_from_keyframe = trial_pose;
      *brightness = trial_brightness;
      std::swap(*evaluation, *trial);
      lambda *= options.lambda_success_factor;
      if ((cost - trial_cost) < options.min_relative_decrease * cost ||
          step.head<6>().norm() < options.min_step_norm) {
        break;
      }
      normal_equations(&h, &g);
    } else {
      // A rejected step that raises the cost by less than the convergence
      // threshold means the minimum is reached to within what the linearised
      // model resolves (its gradients are interpolated central differences,
      // not the exact slope of the bilinear cost, which differ most at coarse
      // levels): more damping would only shrink the step towards zero.
      if (trial->num_inside >= options.min_points_per_level &&
          trial_cost - cost < options.min_relative_decrease * cost) {
        break;
      }
      lambda *= options.lambda_failure_factor;
      if (lambda > options.lambda_max) break;
    }
  }
  return iterations;
}

// The first success criterion of TrackerOptions that `result` (at the finest
// level used) fails, as a message; empty when it passes them all.
std::string FailedCriterion(const TrackingResult& result, const TrackerOptions& options) {
  char reason[160] = "";
  if (result.good_fraction < options.min_good_fraction) {
    std::snprintf(reason, sizeof(reason), "good fraction %.2f < %.2f", result.good_fraction,
                  options.min_good_fraction);
  } else if (result.point_usage < options.min_point_usage) {
    std::snprintf(reason, sizeof(reason), "point usage %.2f < %.2f", result.point_usage,
                  options.min_point_usage);
  } else if (result.residual_rms > options.max_residual_rms) {
    std::snprintf(reason, sizeof(reason), "residual %.2f > %.2f", result.residual_rms,
                  options.max_residual_rms);
  } else if (!(result.brightness_a >= 1.0 / options.max_brightness_gain &&
               result.brightness_a <= options.max_brightness_gain)) {
    std::snprintf(reason, sizeof(reason), "brightness gain %.3f out of range", result.brightness_a);
  }
  return reason;
}

}  // namespace

TrackingResult DirectTracker::Track(const Keyframe& keyframe, const ImagePyramid& frame,
                                    const SE3d& frame_from_keyframe_guess,
                                    const AffineBrightness& brightness_guess,
                                    bool skip_sparse_levels, const CenterPrior& prior) {
  const auto start = std::chrono::steady_clock::now();
  TrackingResult result;
  result.frame_from_keyframe = frame_from_keyframe_guess;
  result.brightness_a = brightness_guess.a;
  result.brightness_b = brightness_guess.b;
  auto fail = [&](std::string message) {
    result.ok = false;
    result.message = std::move(message);
    result.time_ms = MillisecondsSince(start);
    return result;
  };
  if (!keyframe.pyramid) return fail("keyframe has no image");
  if (keyframe.id != cached_.keyframe_id || cached_.levels.empty()) SetKeyframe(keyframe);
  EGO_CHECK(frame.level(0).intensity.size() == keyframe.pyramid->level(0).intensity.size());

  const int coarsest = std::min({options_.coarsest_level, frame.num_levels() - 1,
                                 static_cast<int>(cached_.levels.size()) - 1});
  const int num_params = options_.estimate_affine_brightness ? 8 : 6;
  SE3d frame_from_keyframe = frame_from_keyframe_guess;
  AffineBrightness brightness = brightness_guess;
  Evaluation evaluation;
  Evaluation trial;
  bool any_level = false;

  for (int l = coarsest; l >= options_.finest_level; --l) {
    const LevelPoints& points = cached_.levels[static_cast<size_t>(l)];
    if (static_cast<int>(points.size()) < options_.min_points_per_level) continue;
    const auto level_start = std::chrono::steady_clock::now();
    Interleave(frame.level(l), &frame_samples_);
    const LevelContext context = MakeLevelContext(points, frame.level(l), frame_samples_.data(),
                                                  options_, num_params, frame_from_keyframe);
    TrackingLevelInfo info;
    info.level = l;
    info.num_points = static_cast<int>(points.size());

    Evaluate(context, frame_from_keyframe, brightness, &evaluation);
    if (skip_sparse_levels && evaluation.num_inside < options_.min_points_per_level && !any_level &&
        l > options_.finest_level) {
      continue;
    }
    if (evaluation.num_inside < options_.min_points_per_level) {
      return fail("level " + std::to_string(l) + ": only " + std::to_string(evaluation.num_inside) +
                  " points project into the frame");
    }
    info.iterations = MinimizeAtLevel(context, options_, prior, &frame_from_keyframe, &brightness,
                                      &evaluation, &trial);
    if (!IsFinite(frame_from_keyframe) || !std::isfinite(brightness.a) ||
        !std::isfinite(brightness.b)) {
      result.frame_from_keyframe = frame_from_keyframe_guess;
      return fail("diverged at level " + std::to_string(l));
    }
    any_level = true;
    info.num_inside = evaluation.num_inside;
    info.residual_rms = std::sqrt(evaluation.MeanCost());
    info.good_fraction = static_cast<double>(evaluation.num_good) / evaluation.num_inside;
    info.time_ms = MillisecondsSince(level_start);
    result.iterations += info.iterations;
    result.levels.push_back(info);

    result.frame_from_keyframe = frame_from_keyframe;
    result.brightness_a = brightness.a;
    result.brightness_b = brightness.b;
    result.residual_rms = info.residual_rms;
    result.good_fraction = info.good_fraction;
    result.point_usage = static_cast<double>(info.num_inside) / info.num_points;
    result.num_points = info.num_inside;
  }
  if (!any_level) return fail("no pyramid level has enough points with depth");
  const std::string reason = FailedCriterion(result, options_);
  if (!reason.empty()) {
    EGO_LOG(kDebug) << "tracking failed: " << reason;
    return fail(reason);
  }
  result.ok = true;
  result.time_ms = MillisecondsSince(start);
  return result;
}
TrackingResult DirectTracker::RefineTranslation(const Keyframe& keyframe, const ImagePyramid& frame,
                                                const SE3d& frame_from_keyframe,
                                                const AffineBrightness& brightness, int level) {
  const auto start = std::chrono::steady_clock::now();
  TrackingResult result;
  result.frame_from_keyframe = frame_from_keyframe;
  result.brightness_a = brightness.a;
  result.brightness_b = brightness.b;
  auto fail = [&](std::string message) {
    result.ok = false;
    result.message = std::move(message);
    result.time_ms = MillisecondsSince(start);
    return result;
  };
  if (!keyframe.pyramid) return fail("keyframe has no image");
  if (keyframe.id != cached_.keyframe_id || cached_.levels.empty()) SetKeyframe(keyframe);
  if (level < 0 || level >= frame.num_levels() ||
      level >= static_cast<int>(cached_.levels.size())) {
    return fail("no pyramid level " + std::to_string(level));
  }
  const LevelPoints& points = cached_.levels[static_cast<size_t>(level)];
  const int num_params = options_.estimate_affine_brightness ? 8 : 6;
  Interleave(frame.level(level), &frame_samples_);
  const LevelContext context = MakeLevelContext(points, frame.level(level), frame_samples_.data(),
                                                options_, num_params, frame_from_keyframe);
  Evaluation evaluation;
  Evaluate(context, frame_from_keyframe, brightness, &evaluation);
  if (evaluation.num_inside < options_.min_points_per_level) {
    return fail("only " + std::to_string(evaluation.num_inside) + " points project into the frame");
  }
  Eigen::MatrixXd h;
  Eigen::VectorXd g;
  NormalEquations(evaluation, num_params, &h, &g);
  // The free parameters: translation (rho, the first three of the left
  // perturbation) and, when estimated, the brightness; the rotation's rows
  // and columns are left out.
  std::vector<int> free = {0, 1, 2};
  if (num_params == 8) free.insert(free.end(), {6, 7});
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd h_free(n, n);
  Eigen::VectorXd g_free(n);
  for (int r = 0; r < n; ++r) {
    g_free[r] = g[free[static_cast<size_t>(r)]];
    for (int c = 0; c < n; ++c)
      h_free(r, c) = h(free[static_cast<size_t>(r)], free[static_cast<size_t>(c)]);
  }
  Eigen::Matrix<double, kMaxParams, 1> reduced;
  if (!SolveDamped(h_free, g_free, 0.0, &reduced)) return fail("singular normal equations");
  Eigen::Matrix<double, kMaxParams, 1> step = Eigen::Matrix<double, kMaxParams, 1>::Zero();
  for (int r = 0; r < n; ++r) step[free[static_cast<size_t>(r)]] = reduced[r];
  const SE3d trial_pose(frame_from_keyframe.rotation(),
                        frame_from_keyframe.translation() + step.head<3>());
  AffineBrightness trial_brightness = brightness;
  if (num_params == 8) {
    trial_brightness.a += step[6];
    trial_brightness.b += step[7];
  }
  Evaluation trial;
  Evaluate(context, trial_pose, trial_brightness, &trial);
  const bool better = trial.num_inside >= options_.min_points_per_level &&
                      trial.MeanCost() < evaluation.MeanCost() && IsFinite(trial_pose);
  const Evaluation& used = better ? trial : evaluation;
  if (better) {
    result.frame_from_keyframe = trial_pose;
    result.brightness_a = trial_brightness.a;
    result.brightness_b = trial_brightness.b;
  }
  result.iterations = 1;
  result.residual_rms = std::sqrt(used.MeanCost());
  result.good_fraction = static_cast<double>(used.num_good) / used.num_inside;
  result.point_usage = static_cast<double>(used.num_inside) / static_cast<double>(points.size());
  result.num_points = used.num_inside;
  result.time_ms = MillisecondsSince(start);
  if (!better) return fail("the step did not lower the cost");
  result.ok = true;
  return result;
}

}  // namespace ego
