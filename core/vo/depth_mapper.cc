#include "core/vo/depth_mapper.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/base/check.h"
#include "core/base/parallel.h"
#include "core/base/random.h"

namespace ego {
namespace {

// Pixels this close to the border never carry a hypothesis: the central
// differences and the stereo descriptor need room around them.
constexpr int kBorder = 3;
// Longest epipolar walk in samples (Validate() keeps the options within it).
constexpr int kMaxSearchSamples = 240;
// A projected point must lie this far in front of the camera [map units of
// the homogeneous pixel, i.e. z times the inverse depth].
constexpr float kMinProjectedZ = 1e-3f;
constexpr float kDivisionEpsilon = 1e-10f;

float UniformFromHash(uint64_t hash) {
  return static_cast<float>(hash >> 40) * (1.0f / static_cast<float>(1ull << 24));
}

struct CameraF {
  explicit CameraF(const PinholeCamera& camera)
      : fx(static_cast<float>(camera.fx())),
        fy(static_cast<float>(camera.fy())),
        cx(static_cast<float>(camera.cx())),
        cy(static_cast<float>(camera.cy())) {}
  Eigen::Matrix3f K() const {
    Eigen::Matrix3f k;
    k << fx, 0.0f, cx, 0.0f, fy, cy, 0.0f, 0.0f, 1.0f;
    return k;
  }
  Eigen::Matrix3f KInverse() const {
    Eigen::Matrix3f k;
    k << 1.0f / fx, 0.0f, -cx / fx, 0.0f, 1.0f / fy, -cy / fy, 0.0f, 0.0f, 1.0f;
    return k;
  }
  float fx, fy, cx, cy;
};

int ValidityCap(const DepthMapperOptions& options, float grad_sq) {
  return options.validity_max +
         static_cast<int>(options.validity_max_per_gradient * std::sqrt(grad_sq));
}

// A fresh hypothesis N(inverse_depth, variance), not yet smoothed.
void SetHypothesis(float inverse_depth, float variance, int validity, DepthHypothesis* h) {
  h->inverse_depth = inverse_depth;
  h->variance = variance;
  h->inverse_depth_smoothed = inverse_depth;
  h->variance_smoothed = variance;
  h->validity = static_cast<int16_t>(validity);
  h->blacklist = 0;
  h->skip_updates = 0;
  h->valid = true;
  h->from_prior = false;
}

// Everything the epipolar search of one Update needs, in float.
struct StereoContext {
  const cv::Mat* keyframe_intensity = nullptr;
  const cv::Mat* keyframe_grad_x = nullptr;
  const cv::Mat* keyframe_grad_y = nullptr;
  const cv::Mat* frame_intensity = nullptr;
  Eigen::Matrix3f frame_K_R_keyframe_K_inverse;  // a = this * (u, v, 1).
  Eigen::Vector3f frame_K_t;                     // b = K t.
  Eigen::Vector3f frame_center_in_keyframe;      // c.
  float keyframe_fx = 0.0f, keyframe_fy = 0.0f, keyframe_cx = 0.0f, keyframe_cy = 0.0f;
  float max_inverse_depth = 20.0f;
  float reference_inverse_depth = 1.0f;  // For pixels without a hypothesis.
};

enum class StereoOutcome {
  kFound,
  kOutOfBounds,  // The search left the image or the depth range is empty: no information.
  kAmbiguous,    // No clear minimum, or a negative depth.
  kNotFound,     // The best match is too bad.
  kDegenerate,   // Numerical trouble (zero-length line, inf, nan).
};

struct StereoMatch {
  float inverse_depth = 0.0f;
  float variance = 0.0f;
  float search_length_px = 0.0f;  // Length of the searched segment before cropping.
};

// The epipolar search of the header comment for keyframe pixel (x, y);
// (step_x, step_y) is the keyframe epipolar direction scaled to
// sample_step_px.
StereoOutcome LineStereo(const StereoContext& context, const DepthMapperOptions& options, int x,
                         int y, float step_x, float step_y, float min_inverse_depth,
                         float prior_inverse_depth, float max_inverse_depth, StereoMatch* match) {
  const float u = static_cast<float>(x);
  const float v = static_cast<float>(y);
  const Eigen::Vector3f a = context.frame_K_R_keyframe_K_inverse * Eigen::Vector3f(u, v, 1.0f);
  const Eigen::Vector3f& b = context.frame_K_t;

  // z_frame / z_keyframe at the prior: the scale of the descriptor in the frame.
  const float rescale = a.z() + prior_inverse_depth * b.z();
  if (!(rescale > options.min_rescale && rescale < options.max_rescale)) {
    return StereoOutcome::kOutOfBounds;
  }

  // The keyframe descriptor: five samples along the epipolar line.
  const cv::Mat& keyframe = *context.keyframe_intensity;
  const float sx = step_x * rescale;
  const float sy = step_y * rescale;
  if (!InsideImage(keyframe, u - 2.0f * sx, v - 2.0f * sy, 0.0f) ||
      !InsideImage(keyframe, u + 2.0f * sx, v + 2.0f * sy, 0.0f)) {
    return StereoOutcome::kOutOfBounds;
  }
  std::array<float, 5> reference;
  for (int k = 0; k < 5; ++k) {
    const float offset = static_cast<float>(k - 2);
    reference[static_cast<size_t>(k)] =
        InterpolateBilinear(keyframe, u + offset * sx, v + offset * sy);
  }

  // The searched segment, from the far end (min inverse depth) to the near one.
  float close_inverse_depth = max_inverse_depth;
  Eigen::Vector3f close = a + close_inverse_depth * b;
  if (close.z() < kMinProjectedZ) {
    // The near end lies behind the frame's camera: stop where it crosses.
    close_inverse_depth = (kMinProjectedZ - a.z()) / b.z();
    close = a + close_inverse_depth * b;
  }
  const Eigen::Vector3f far = a + min_inverse_depth * b;
  if (far.z() < kMinProjectedZ || close_inverse_depth < min_inverse_depth) {
    return StereoOutcome::kOutOfBounds;
  }
  const float far_u = far.x() / far.z();
  const float far_v = far.y() / far.z();
  const float close_u = close.x() / close.z();
  const float close_v = close.y() / close.z();
  const float line_u = close_u - far_u;
  const float line_v = close_v - far_v;
  const float line_length = std::sqrt(line_u * line_u + line_v * line_v);
  if (!(line_length > 0.0f) || !std::isfinite(line_length)) return StereoOutcome::kDegenerate;
  const float dir_u = line_u / line_length;
  const float dir_v = line_v / line_length;
  const float step = options.sample_step_px;

  // Walk [start, start + walk_length] along dir: the segment cropped to
  // max_search_px, one step more at each end so that the end points can win
  // with a neighbour on both sides, padded to min_search_px.
  float walk_length = std::min(line_length, options.max_search_px);
  float pad = step;
  if (walk_length < options.min_search_px) pad += 0.5f * (options.min_search_px - walk_length);
  float start_u = far_u - pad * dir_u;
  float start_v = far_v - pad * dir_v;
  walk_length += 2.0f * pad;

  const cv::Mat& frame = *context.frame_intensity;
  const float margin = 2.0f * step + 1.0f;
  if (!InsideImage(frame, start_u, start_v, margin)) return StereoOutcome::kOutOfBounds;
  const float end_u = start_u + walk_length * dir_u;
  const float end_v = start_v + walk_length * dir_v;
  if (!InsideImage(frame, end_u, end_v, margin)) {
    // Shorten the walk to where it leaves the image; too short says nothing.
    const float low = margin;
    const float high_u = static_cast<float>(frame.cols) - 1.0f - margin - 1e-3f;
    const float high_v = static_cast<float>(frame.rows) - 1.0f - margin - 1e-3f;
    float t_max = walk_length;
    if (dir_u > 0.0f) t_max = std::min(t_max, (high_u - start_u) / dir_u);
    if (dir_u < 0.0f) t_max = std::min(t_max, (low - start_u) / dir_u);
    if (dir_v > 0.0f) t_max = std::min(t_max, (high_v - start_v) / dir_v);
    if (dir_v < 0.0f) t_max = std::min(t_max, (low - start_v) / dir_v);
    if (t_max < options.min_search_px + 2.0f * step) return StereoOutcome::kOutOfBounds;
    walk_length = t_max;
  }
  const int num_samples = std::min(kMaxSearchSamples, static_cast<int>(walk_length / step) + 1);

  // Frame intensities at positions -2 .. num_samples + 1 along the walk, then
  // the SSD of the descriptor centred at each position 0 .. num_samples - 1.
  std::array<float, kMaxSearchSamples + 4> values;
  const float increment_u = step * dir_u;
  const float increment_v = step * dir_v;
  for (int j = 0; j < num_samples + 4; ++j) {
    const float offset = static_cast<float>(j - 2);
    values[static_cast<size_t>(j)] =
        InterpolateBilinear(frame, start_u + offset * increment_u, start_v + offset * increment_v);
  }
  std::array<float, kMaxSearchSamples> errors;
  int best = 0;
  float best_error = std::numeric_limits<float>::infinity();  // Also with no sample.
  for (int i = 0; i < num_samples; ++i) {
    float ssd = 0.0f;
    for (int k = 0; k < 5; ++k) {
      const float r = values[static_cast<size_t>(i + k)] - reference[static_cast<size_t>(k)];
      ssd += r * r;
    }
    errors[static_cast<size_t>(i)] = ssd;
    if (ssd < best_error) {
      best_error = ssd;
      best = i;
    }
  }
  if (best_error > 4.0f * options.max_ssd) return StereoOutcome::kNotFound;

  // A clear winner: every position that is not a neighbour of the best one
  // must be clearly worse.
  float second_error = std::numeric_limits<float>::infinity();
  for (int i = 0; i < num_samples; ++i) {
    if (std::abs(i - best) > 1)
      second_error = std::min(second_error, errors[static_cast<size_t>(i)]);
  }
  if (options.second_best_ratio * best_error > second_error) return StereoOutcome::kAmbiguous;

  // Sub-pixel position: the vertex of the parabola through the best error
  // and its two neighbours.
  float best_position = static_cast<float>(best);
  bool sub_pixel = false;
  if (best > 0 && best + 1 < num_samples) {
    const float before = errors[static_cast<size_t>(best - 1)];
    const float after = errors[static_cast<size_t>(best + 1)];
    const float curvature = before - 2.0f * best_error + after;
    if (curvature > 0.0f) {
      const float offset = std::clamp(0.5f * (before - after) / curvature, -0.5f, 0.5f);
      best_position += offset;
      best_error -= 0.25f * (before - after) * offset;
      sub_pixel = true;
    }
  }

  // Squared gradient along the line in the keyframe, summed over the four
  // descriptor intervals [grey levels^2 / pixel^2].
  const float spacing = step * rescale;
  float gradient_along_line = 0.0f;
  for (int k = 0; k < 4; ++k) {
    const float difference =
        reference[static_cast<size_t>(k + 1)] - reference[static_cast<size_t>(k)];
    gradient_along_line += difference * difference;
  }
  gradient_along_line /= spacing * spacing;
  // Strong texture tolerates a larger SSD (small misalignments cost more there).
  if (best_error > options.max_ssd + options.ssd_per_gradient * std::sqrt(gradient_along_line)) {
    return StereoOutcome::kNotFound;
  }

  // Inverse depth of the match and its derivative per pixel along the line.
  const float match_u = start_u + best_position * increment_u;
  const float match_v = start_v + best_position * increment_v;
  float inverse_depth = 0.0f;
  float alpha = 0.0f;
  if (std::abs(dir_u) > std::abs(dir_v)) {
    const float denominator = match_u * b.z() - b.x();
    inverse_depth = (a.x() - match_u * a.z()) / denominator;
    alpha = dir_u * (a.z() * b.x() - a.x() * b.z()) / (denominator * denominator);
  } else {
    const float denominator = match_v * b.z() - b.y();
    inverse_depth = (a.y() - match_v * a.z()) / denominator;
    alpha = dir_v * (a.z() * b.y() - a.y() * b.z()) / (denominator * denominator);
  }
  if (!std::isfinite(inverse_depth) || !std::isfinite(alpha)) return StereoOutcome::kDegenerate;
  if (inverse_depth < 0.0f) return StereoOutcome::kAmbiguous;

  // Observation variance: discretisation + geometric + photometric disparity error.
  const float gx = context.keyframe_grad_x->ptr<float>(y)[x];
  const float gy = context.keyframe_grad_y->ptr<float>(y)[x];
  const float inverse_step_length = 1.0f / std::sqrt(step_x * step_x + step_y * step_y);
  const float gradient_dot_line = (gx * step_x + gy * step_y) * inverse_step_length;
  const float line_sigma = options.epipolar_line_sigma_px;
  const float geometric = line_sigma * line_sigma * (gx * gx + gy * gy) /
                          (gradient_dot_line * gradient_dot_line + kDivisionEpsilon);
  const float noise = options.image_noise_sigma;
  const float photometric = 2.0f * noise * noise / (0.25f * gradient_along_line + kDivisionEpsilon);
  const float discretisation = (sub_pixel ? 0.05f : 0.5f) * step * step;
  match->inverse_depth = inverse_depth;
  match->search_length_px = line_length;
  match->variance = alpha * alpha * (discretisation + geometric + photometric);
  if (!std::isfinite(match->variance)) return StereoOutcome::kDegenerate;
  return StereoOutcome::kFound;
}

// One keyframe pixel of Update (observeDepthCreate / observeDepthUpdate of LSD-SLAM).
void ObservePixel(const StereoContext& context, const DepthMapperOptions& options, int x, int y,
                  float gx, float gy, float grad_sq, DepthHypothesis* hypothesis,
                  UpdateStats* stats) {
  if (hypothesis->valid && hypothesis->skip_updates > 0) {
    --hypothesis->skip_updates;
    return;
  }
  // A prior from FillUnknown is searched for like a pixel without hypothesis.
  const bool measured = hypothesis->valid && !hypothesis->from_prior;
  if (!measured && hypothesis->blacklist < options.blacklist_threshold) return;
  const float reference_inverse_depth =
      measured ? hypothesis->inverse_depth_smoothed : context.reference_inverse_depth;

  // The epipolar line through the pixel and the gradient condition (makeAndCheckEPL).
  const Eigen::Vector3f& c = context.frame_center_in_keyframe;
  float line_x =
      c.z() * (static_cast<float>(x) - context.keyframe_cx) - context.keyframe_fx * c.x();
  float line_y =
      c.z() * (static_cast<float>(y) - context.keyframe_cy) - context.keyframe_fy * c.y();
  const float line_sq = line_x * line_x + line_y * line_y;
  const float min_length = options.min_epipolar_length_px;
  if (line_sq * reference_inverse_depth * reference_inverse_depth < min_length * min_length) return;
  const float gradient_dot_line = gx * line_x + gy * line_y;
  const float epipolar_grad_sq = gradient_dot_line * gradient_dot_line / line_sq;
  if (epipolar_grad_sq < options.min_epipolar_gradient * options.min_epipolar_gradient) return;
  if (epipolar_grad_sq < options.min_epipolar_cos * options.min_epipolar_cos * grad_sq) return;
  const float to_step = options.sample_step_px / std::sqrt(line_sq);
  line_x *= to_step;
  line_y *= to_step;
  ++stats->observed;

  StereoMatch match;
  if (!measured) {
    const StereoOutcome outcome =
        LineStereo(context, options, x, y, line_x, line_y, 0.0f, context.reference_inverse_depth,
                   context.max_inverse_depth, &match);
    if (outcome == StereoOutcome::kAmbiguous || outcome == StereoOutcome::kNotFound) {
      if (hypothesis->blacklist > std::numeric_limits<int8_t>::min()) --hypothesis->blacklist;
    }
    if (outcome != StereoOutcome::kFound || match.variance > options.max_variance) return;
    SetHypothesis(match.inverse_depth, match.variance, options.validity_initial_observe,
                  hypothesis);
    ++stats->created;
    return;
  }

  const float prior = hypothesis->inverse_depth_smoothed;
  const float prior_sigma = std::sqrt(hypothesis->variance_smoothed);
  const float min_inverse_depth = std::max(0.0f, prior - options.search_sigmas * prior_sigma);
  const float max_inverse_depth =
      std::min(context.max_inverse_depth, prior + options.search_sigmas * prior_sigma);
  const StereoOutcome outcome = LineStereo(context, options, x, y, line_x, line_y,
                                           min_inverse_depth, prior, max_inverse_depth, &match);
  auto penalise = [&](bool lower_validity) {
    ++stats->failed;
    if (lower_validity) {
      hypothesis->validity = static_cast<int16_t>(
          std::max(0, static_cast<int>(hypothesis->validity) - options.validity_decrement));
    }
    hypothesis->variance *= options.failure_variance_factor;
    if (hypothesis->variance > options.max_variance) {
      hypothesis->valid = false;
      if (hypothesis->blacklist > std::numeric_limits<int8_t>::min()) --hypothesis->blacklist;
    }
  };
  switch (outcome) {
    case StereoOutcome::kOutOfBounds:
    case StereoOutcome::kDegenerate:
      // Nothing learnt; the next frame may see the pixel.
      return;
    case StereoOutcome::kAmbiguous:
      penalise(/*lower_validity=*/true);
      return;
    case StereoOutcome::kNotFound:
      // Unlike LSD-SLAM, a bad best match inside the prior's range also
      // counts against the hypothesis: otherwise a wrong prior whose range
      // misses the true match would never be corrected.
      penalise(/*lower_validity=*/false);
      return;
    case StereoOutcome::kFound:
      break;
  }
  const float difference = match.inverse_depth - prior;
  const float k = options.consistency_sigmas;
  if (difference * difference > k * k * (match.variance + hypothesis->variance_smoothed)) {
    penalise(/*lower_validity=*/false);
    return;
  }
  // Product of the prior and observation Gaussians.
  const float predicted_variance = hypothesis->variance * options.success_variance_factor;
  const float w = match.variance / (match.variance + predicted_variance);
  hypothesis->inverse_depth = w * hypothesis->inverse_depth + (1.0f - w) * match.inverse_depth;
  hypothesis->variance = std::min(hypothesis->variance, w * predicted_variance);
  const int validity =
      std::min(ValidityCap(options, grad_sq),
               static_cast<int>(hypothesis->validity) + options.validity_increment);
  hypothesis->validity = static_cast<int16_t>(validity);
  if (match.search_length_px < options.converged_search_px) {
    const int skip = match.search_length_px < 0.5f * options.converged_search_px
                         ? 3 * options.converged_skip_updates
                         : options.converged_skip_updates;
    hypothesis->skip_updates = static_cast<uint8_t>(skip);
  }
  ++stats->updated;
}

// What the neighbourhood passes read: a compact snapshot of the map, so that
// every pixel is computed from the same input whatever the stripe order.
struct SnapshotPixel {
  float inverse_depth;
  float variance;
  int16_t validity;
  int8_t blacklist;
  bool valid;
};

std::vector<SnapshotPixel> Snapshot(const DepthMap& map) {
  std::vector<SnapshotPixel> snapshot(map.pixels().size());
  for (size_t i = 0; i < snapshot.size(); ++i) {
    const DepthHypothesis& h = map.pixels()[i];
    snapshot[i] = {h.inverse_depth, h.variance, h.validity, h.blacklist, h.valid && !h.from_prior};
  }
  return snapshot;
}

// Fills holes at gradient pixels surrounded by enough validity with the
// inverse-variance mean of their valid neighbours (regularizeDepthMapFillHoles).
void FillHoles(const DepthMapperOptions& options, const ImageLevel& level, DepthMap* map) {
  const int width = map->width();
  const int height = map->height();
  const int r = options.regularize_radius;
  const std::vector<SnapshotPixel> snapshot = Snapshot(*map);
  // Integral image of validity: sum over [0, x) x [0, y) at (x, y).
  const int stride = width + 1;
  std::vector<int> integral(static_cast<size_t>(stride) * (height + 1), 0);
  for (int y = 0; y < height; ++y) {
    int row_sum = 0;
    for (int x = 0; x < width; ++x) {
      const SnapshotPixel& p = snapshot[static_cast<size_t>(y) * width + x];
      if (p.valid) row_sum += p.validity;
      integral[static_cast<size_t>(y + 1) * stride + x + 1] =
          integral[static_cast<size_t>(y) * stride + x + 1] + row_sum;
    }
  }
  const float min_grad_sq = options.min_gradient * options.min_gradient;
  ForEachRowChunk(options.num_threads, kBorder, height - kBorder, [&](int y_begin, int y_end, int) {
    for (int y = y_begin; y < y_end; ++y) {
      const float* grad_sq = level.grad_sq.ptr<float>(y);
      const int y0 = std::max(0, y - r);
      const int y1 = std::min(height - 1, y + r);
      for (int x = kBorder; x < width - kBorder; ++x) {
        const SnapshotPixel& here = snapshot[static_cast<size_t>(y) * width + x];
        if (here.valid || grad_sq[x] < min_grad_sq) continue;
        const int x0 = std::max(0, x - r);
        const int x1 = std::min(width - 1, x + r);
        const int validity_sum = integral[static_cast<size_t>(y1 + 1) * stride + x1 + 1] -
                                 integral[static_cast<size_t>(y0) * stride + x1 + 1] -
                                 integral[static_cast<size_t>(y1 + 1) * stride + x0] +
                                 integral[static_cast<size_t>(y0) * stride + x0];
        const bool allowed = here.blacklist >= options.blacklist_threshold
                                 ? validity_sum > options.fill_validity_sum
                                 : validity_sum > options.unblacklist_validity_sum;
        if (!allowed) continue;
        float sum_inverse_depth = 0.0f;
        float sum_information = 0.0f;
        for (int yy = y0; yy <= y1; ++yy) {
          for (int xx = x0; xx <= x1; ++xx) {
            const SnapshotPixel& p = snapshot[static_cast<size_t>(yy) * width + xx];
            if (!p.valid) continue;
            sum_inverse_depth += p.inverse_depth / p.variance;
            sum_information += 1.0f / p.variance;
          }
        }
        if (!(sum_information > 0.0f)) continue;
        const float inverse_depth = std::max(0.0f, sum_inverse_depth / sum_information);
        SetHypothesis(inverse_depth, options.random_variance, 0, &map->at(x, y));
      }
    }
  });
}

// Structure-of-arrays copy of a map for Smooth, padded by kBorder invalid
// pixels on every side so that windows never need clipping. Invalid pixels
// have variance -1, which keeps the inner loop free of unpredictable branches.
struct PaddedSnapshot {
  explicit PaddedSnapshot(const DepthMap& map)
      : stride(map.width() + 2 * kBorder),
        inverse_depths(static_cast<size_t>(stride) * (map.height() + 2 * kBorder), 0.0f),
        variances(inverse_depths.size(), -1.0f),
        validities(inverse_depths.size(), 0.0f) {
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const DepthHypothesis& h = map.at(x, y);
        if (!h.valid || h.from_prior) continue;
        const size_t i = Index(x, y);
        inverse_depths[i] = h.inverse_depth;
        variances[i] = h.variance;
        validities[i] = static_cast<float>(h.validity);
      }
    }
  }
  size_t Index(int x, int y) const {
    return static_cast<size_t>(y + kBorder) * stride + static_cast<size_t>(x + kBorder);
  }
  int stride;
  std::vector<float> inverse_depths;
  std::vector<float> variances;
  std::vector<float> validities;
};

// Smooths each valid hypothesis over its consistent neighbours and removes
// the unsupported ones, and with remove_occlusions those that more
// neighbours occlude than agree with (regularizeDepthMap). The window radius
// R is a template parameter so that the window loops unroll.
template <int R>
void SmoothRows(const DepthMapperOptions& options, bool remove_occlusions,
                const PaddedSnapshot& snapshot, int y_begin, int y_end, DepthMap* map) {
  constexpr int kSide = 2 * R + 1;
  std::array<float, kSide * kSide> distance_variance;
  for (int dy = -R; dy <= R; ++dy) {
    for (int dx = -R; dx <= R; ++dx) {
      distance_variance[static_cast<size_t>((dy + R) * kSide + dx + R)] =
          static_cast<float>(dx * dx + dy * dy) * options.distance_variance;
    }
  }
  const float keep_validity_sum = static_cast<float>(options.keep_validity_sum);
  const float* inverse_depths = snapshot.inverse_depths.data();
  const float* variances = snapshot.variances.data();
  const float* validities = snapshot.validities.data();
  for (int y = y_begin; y < y_end; ++y) {
    for (int x = 0; x < map->width(); ++x) {
      const size_t index = snapshot.Index(x, y);
      const float here_variance = variances[index];
      if (here_variance < 0.0f) continue;
      const float here_inverse_depth = inverse_depths[index];
      float sum_inverse_depth = 0.0f;
      float sum_information = 0.0f;
      float validity_sum = 0.0f;
      int occluding = 0;
      int agreeing = 0;
      for (int dy = -R; dy <= R; ++dy) {
        const size_t row = index + static_cast<size_t>(dy * snapshot.stride);
        for (int dx = -R; dx <= R; ++dx) {
          const size_t i = row + static_cast<size_t>(dx);
          const float variance = variances[i];
          const float inverse_depth = inverse_depths[i];
          const float difference = inverse_depth - here_inverse_depth;
          // Masks as arithmetic, 0 or 1.
          const int valid = static_cast<int>(variance >= 0.0f);
          const int consistent =
              valid & static_cast<int>(difference * difference <= variance + here_variance);
          occluding += valid & (1 - consistent) & static_cast<int>(difference > 0.0f);
          agreeing += consistent;
          const float weight = static_cast<float>(consistent);
          validity_sum += weight * validities[i];
          const float information =
              weight / (std::max(variance, 1e-20f) +
                        distance_variance[static_cast<size_t>((dy + R) * kSide + dx + R)]);
          sum_inverse_depth += inverse_depth * information;
          sum_information += information;
        }
      }
      DepthHypothesis& h = map->at(x, y);
      if (validity_sum < keep_validity_sum) {
        h.valid = false;
        if (h.blacklist > std::numeric_limits<int8_t>::min()) --h.blacklist;
        continue;
      }
      if (remove_occlusions && occluding > agreeing) {
        h.valid = false;
        continue;
      }
      h.inverse_depth_smoothed = std::max(0.0f, sum_inverse_depth / sum_information);
      h.variance_smoothed = 1.0f / sum_information;
    }
  }
}

void Smooth(const DepthMapperOptions& options, bool remove_occlusions, DepthMap* map) {
  const PaddedSnapshot snapshot(*map);
  ForEachRowChunk(options.num_threads, 0, map->height(), [&](int y_begin, int y_end, int) {
    switch (options.regularize_radius) {
      case 1:
        SmoothRows<1>(options, remove_occlusions, snapshot, y_begin, y_end, map);
        break;
      case 2:
        SmoothRows<2>(options, remove_occlusions, snapshot, y_begin, y_end, map);
        break;
      default:
        static_assert(kBorder == 3, "regularize_radius is at most kBorder");
        SmoothRows<3>(options, remove_occlusions, snapshot, y_begin, y_end, map);
        break;
    }
  });
}

}  // namespace

Status DepthMapperOptions::Validate() const {
  const auto fail = [](const char* message) { return InvalidArgumentError(message); };
  if (!(min_gradient >= 0.0f)) return fail("min_gradient must be >= 0");
  if (!(min_epipolar_gradient >= 0.0f)) return fail("min_epipolar_gradient must be >= 0");
  if (!(min_epipolar_cos >= 0.0f && min_epipolar_cos <= 1.0f)) {
    return fail("min_epipolar_cos must be in [0, 1]");
  }
  if (!(min_epipolar_length_px >= 0.0f)) return fail("min_epipolar_length_px must be >= 0");
  if (!(sample_step_px >= 0.25f && sample_step_px <= 4.0f)) {
    return fail("sample_step_px must be in [0.25, 4]");
  }
  if (!(min_search_px > 0.0f)) return fail("min_search_px must be > 0");
  if (!(max_search_px >= min_search_px)) return fail("max_search_px must be >= min_search_px");
  if ((max_search_px + min_search_px) / sample_step_px + 4.0f >
      static_cast<float>(kMaxSearchSamples)) {
    return fail("max_search_px / sample_step_px is too large");
  }
  if (!(search_sigmas > 0.0f)) return fail("search_sigmas must be > 0");
  if (!(max_ssd > 0.0f)) return fail("max_ssd must be > 0");
  if (!(ssd_per_gradient >= 0.0f)) return fail("ssd_per_gradient must be >= 0");
  if (!(second_best_ratio >= 1.0f)) return fail("second_best_ratio must be >= 1");
  if (!(min_depth > 0.0f)) return fail("min_depth must be > 0");
  if (!(min_rescale > 0.0f)) return fail("min_rescale must be > 0");
  if (!(max_rescale > min_rescale)) return fail("max_rescale must be above min_rescale");
  if (!(image_noise_sigma > 0.0f)) return fail("image_noise_sigma must be > 0");
  if (!(epipolar_line_sigma_px >= 0.0f)) return fail("epipolar_line_sigma_px must be >= 0");
  if (!(max_variance > 0.0f)) return fail("max_variance must be > 0");
  if (!(consistency_sigmas > 0.0f)) return fail("consistency_sigmas must be > 0");
  if (!(success_variance_factor >= 1.0f)) return fail("success_variance_factor must be >= 1");
  if (!(failure_variance_factor >= 1.0f)) return fail("failure_variance_factor must be >= 1");
  if (validity_initial_observe < 0) return fail("validity_initial_observe must be >= 0");
  if (validity_increment < 0) return fail("validity_increment must be >= 0");
  if (validity_decrement < 0) return fail("validity_decrement must be >= 0");
  if (validity_max < 0) return fail("validity_max must be >= 0");
  if (validity_max_per_gradient < 0.0f) return fail("validity_max_per_gradient must be >= 0");
  if (random_validity < 0) return fail("random_validity must be >= 0");
  if (points_validity < 0) return fail("points_validity must be >= 0");
  if (validity_max + validity_max_per_gradient * 400.0f > 30000.0f) {
    return fail("validity_max + 400 validity_max_per_gradient overflows int16");
  }
  if (blacklist_threshold > 0 || blacklist_threshold < -100) {
    return fail("blacklist_threshold must be in [-100, 0]");
  }
  if (!(converged_search_px >= 0.0f)) return fail("converged_search_px must be >= 0");
  if (converged_skip_updates < 0 || converged_skip_updates > 80) {
    return fail("converged_skip_updates must be in [0, 80]");
  }
  if (regularize_radius < 1 || regularize_radius > kBorder) {
    return fail("regularize_radius must be in [1, 3]");
  }
  if (!(distance_variance >= 0.0f)) return fail("distance_variance must be >= 0");
  if (!(random_inverse_depth_spread >= 0.0f && random_inverse_depth_spread < 1.0f)) {
    return fail("random_inverse_depth_spread must be in [0, 1)");
  }
  if (!(random_variance > 0.0f && random_variance <= max_variance)) {
    return fail("random_variance must be in (0, max_variance]");
  }
  if (!(fill_variance > 0.0f) || !std::isfinite(fill_variance)) {
    return fail("fill_variance must be positive and finite");
  }
  if (points_spread_radius_px < 0 || points_spread_radius_px > 50) {
    return fail("points_spread_radius_px must be in [0, 50]");
  }
  if (!(points_relative_sigma > 0.0f)) return fail("points_relative_sigma must be > 0");
  if (!(min_baseline >= 0.0f)) return fail("min_baseline must be >= 0");
  if (!(propagation_relative_sigma >= 0.0f)) return fail("propagation_relative_sigma must be >= 0");
  if (!(propagation_max_intensity_diff >= 0.0f)) {
    return fail("propagation_max_intensity_diff must be >= 0");
  }
  if (!(propagation_diff_per_gradient >= 0.0f)) {
    return fail("propagation_diff_per_gradient must be >= 0");
  }
  if (num_threads < 1 || num_threads > 64) return fail("num_threads must be in [1, 64]");
  return Status::Ok();
}

std::string UpdateStats::BriefReport() const {
  char line[200];
  std::snprintf(line, sizeof(line),
                "depth update: %d observed, %d created, %d updated, %d failed, %d valid%s, %.2f ms",
                observed, created, updated, failed, valid_after,
                skipped_small_baseline ? " (skipped: small baseline)" : "", time_ms);
  return line;
}

DepthMapper::DepthMapper(const DepthMapperOptions& options) : options_(options) {
  EGO_CHECK(options_.Validate().ok() && "invalid DepthMapperOptions");
}

void DepthMapper::InitializeRandom(Keyframe* keyframe, uint64_t seed) const {
  EGO_CHECK(keyframe != nullptr && keyframe->pyramid != nullptr);
  const ImageLevel& level = keyframe->pyramid->level(0);
  const int width = level.intensity.cols;
  const int height = level.intensity.rows;
  keyframe->depth = DepthMap(width, height);
  const float min_grad_sq = options_.min_gradient * options_.min_gradient;
  const uint64_t stream = SplitMix64(seed);
  for (int y = kBorder; y < height - kBorder; ++y) {
    const float* grad_sq = level.grad_sq.ptr<float>(y);
    for (int x = kBorder; x < width - kBorder; ++x) {
      if (grad_sq[x] < min_grad_sq) continue;
      const uint64_t index = static_cast<uint64_t>(y) * static_cast<uint64_t>(width) + x;
      const float uniform = UniformFromHash(SplitMix64(stream ^ (index * 0xd1b54a32d192ed03ull)));
      const float inverse_depth =
          1.0f + options_.random_inverse_depth_spread * (2.0f * uniform - 1.0f);
      SetHypothesis(inverse_depth, options_.random_variance, options_.random_validity,
                    &keyframe->depth.at(x, y));
    }
  }
}

int DepthMapper::FillUnknown(Keyframe* keyframe, float inverse_depth) const {
  EGO_CHECK(keyframe != nullptr && keyframe->pyramid != nullptr && inverse_depth > 0.0f);
  const ImageLevel& level = keyframe->pyramid->level(0);
  const int width = level.intensity.cols;
  const int height = level.intensity.rows;
  EGO_CHECK(keyframe->depth.width() == width && keyframe->depth.height() == height);
  const float min_grad_sq = options_.min_gradient * options_.min_gradient;
  int filled = 0;
  for (int y = kBorder; y < height - kBorder; ++y) {
    const float* grad_sq = level.grad_sq.ptr<float>(y);
    for (int x = kBorder; x < width - kBorder; ++x) {
      DepthHypothesis& h = keyframe->depth.at(x, y);
      if (h.valid || grad_sq[x] < min_grad_sq) continue;
      SetHypothesis(inverse_depth, options_.fill_variance, options_.random_validity, &h);
      h.from_prior = true;
      ++filled;
    }
  }
  return filled;
}

int DepthMapper::CountGradientPixels(const Keyframe& keyframe) const {
  EGO_CHECK(keyframe.pyramid != nullptr);
  const ImageLevel& level = keyframe.pyramid->level(0);
  const float min_grad_sq = options_.min_gradient * options_.min_gradient;
  int count = 0;
  for (int y = kBorder; y < level.intensity.rows - kBorder; ++y) {
    const float* grad_sq = level.grad_sq.ptr<float>(y);
    for (int x = kBorder; x < level.intensity.cols - kBorder; ++x) {
      count += grad_sq[x] >= min_grad_sq ? 1 : 0;
    }
  }
  return count;
}

void DepthMapper::InitializeFromPoints(
    Keyframe* keyframe,
    const std::vector<std::pair<Eigen::Vector2d, double>>& pixel_and_inverse_depth) const {
  EGO_CHECK(keyframe != nullptr && keyframe->pyramid != nullptr);
  const ImageLevel& level = keyframe->pyramid->level(0);
  const int width = level.intensity.cols;
  const int height = level.intensity.rows;
  keyframe->depth = DepthMap(width, height);

  // Splat each point over its disc with weight 1 / (1 + distance^2), so that
  // a pixel between points takes mostly the nearest one's inverse depth.
  std::vector<float> sum_weight(static_cast<size_t>(width) * height, 0.0f);
  std::vector<float> sum_weighted(static_cast<size_t>(width) * height, 0.0f);
  const int radius = options_.points_spread_radius_px;
  for (const auto& [pixel, inverse_depth] : pixel_and_inverse_depth) {
    if (!(inverse_depth > 0.0) || !std::isfinite(inverse_depth) || !pixel.allFinite()) continue;
    const int px = static_cast<int>(std::lround(pixel.x()));
    const int py = static_cast<int>(std::lround(pixel.y()));
    for (int y = std::max(kBorder, py - radius); y <= std::min(height - kBorder - 1, py + radius);
         ++y) {
      for (int x = std::max(kBorder, px - radius); x <= std::min(width - kBorder - 1, px + radius);
           ++x) {
        const double dx = x - pixel.x();
        const double dy = y - pixel.y();
        const double distance_sq = dx * dx + dy * dy;
        if (distance_sq > static_cast<double>(radius * radius) + 0.5) continue;
        const float weight = static_cast<float>(1.0 / (1.0 + distance_sq));
        const size_t index = static_cast<size_t>(y) * width + x;
        sum_weight[index] += weight;
        sum_weighted[index] += weight * static_cast<float>(inverse_depth);
      }
    }
  }
  const float min_grad_sq = options_.min_gradient * options_.min_gradient;
  for (int y = kBorder; y < height - kBorder; ++y) {
    const float* grad_sq = level.grad_sq.ptr<float>(y);
    for (int x = kBorder; x < width - kBorder; ++x) {
      const size_t index = static_cast<size_t>(y) * width + x;
      if (grad_sq[x] < min_grad_sq || !(sum_weight[index] > 0.0f)) continue;
      const float inverse_depth = sum_weighted[index] / sum_weight[index];
      const float sigma = options_.points_relative_sigma * inverse_depth;
      SetHypothesis(inverse_depth, sigma * sigma, options_.points_validity,
                    &keyframe->depth.at(x, y));
    }
  }
  Regularize(keyframe);
}

UpdateStats DepthMapper::Update(Keyframe* keyframe, const ImagePyramid& frame,
                                const SE3d& frame_from_keyframe) const {
  const auto start_time = std::chrono::steady_clock::now();
  EGO_CHECK(keyframe != nullptr && keyframe->pyramid != nullptr);
  const ImageLevel& keyframe_level = keyframe->pyramid->level(0);
  const ImageLevel& frame_level = frame.level(0);
  DepthMap& map = keyframe->depth;
  const int width = keyframe_level.intensity.cols;
  const int height = keyframe_level.intensity.rows;
  if (map.width() != width || map.height() != height) map = DepthMap(width, height);

  UpdateStats stats;
  const double mean_inverse_depth = map.MeanInverseDepth();
  const double reference_inverse_depth = mean_inverse_depth > 0.0 ? mean_inverse_depth : 1.0;
  const Eigen::Vector3d frame_center_in_keyframe = frame_from_keyframe.inverse().translation();
  auto elapsed_ms = [&start_time] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time)
        .count();
  };
  if (frame_center_in_keyframe.norm() * reference_inverse_depth < options_.min_baseline) {
    stats.skipped_small_baseline = true;
    stats.valid_after = map.CountValid();
    stats.time_ms = elapsed_ms();
    return stats;
  }

  const CameraF keyframe_camera(keyframe_level.camera);
  const CameraF frame_camera(frame_level.camera);
  StereoContext context;
  context.keyframe_intensity = &keyframe_level.intensity;
  context.keyframe_grad_x = &keyframe_level.grad_x;
  context.keyframe_grad_y = &keyframe_level.grad_y;
  context.frame_intensity = &frame_level.intensity;
  const Eigen::Matrix3f rotation = frame_from_keyframe.rotation().matrix().cast<float>();
  context.frame_K_R_keyframe_K_inverse = frame_camera.K() * rotation * keyframe_camera.KInverse();
  context.frame_K_t = frame_camera.K() * frame_from_keyframe.translation().cast<float>();
  context.frame_center_in_keyframe = frame_center_in_keyframe.cast<float>();
  context.keyframe_fx = keyframe_camera.fx;
  context.keyframe_fy = keyframe_camera.fy;
  context.keyframe_cx = keyframe_camera.cx;
  context.keyframe_cy = keyframe_camera.cy;
  context.max_inverse_depth = 1.0f / options_.min_depth;
  context.reference_inverse_depth = static_cast<float>(reference_inverse_depth);

  const float min_grad_sq = options_.min_gradient * options_.min_gradient;
  std::vector<UpdateStats> worker_stats(static_cast<size_t>(std::max(1, options_.num_threads)));
  ForEachRowChunk(options_.num_threads, kBorder, height - kBorder,
                  [&](int y_begin, int y_end, int worker) {
                    UpdateStats& local = worker_stats[static_cast<size_t>(worker)];
                    for (int y = y_begin; y < y_end; ++y) {
                      const float* grad_x = keyframe_level.grad_x.ptr<float>(y);
                      const float* grad_y = keyframe_level.grad_y.ptr<float>(y);
                      const float* grad_sq = keyframe_level.grad_sq.ptr<float>(y);
                      DepthHypothesis* row = &map.at(0, y);
                      for (int x = kBorder; x < width - kBorder; ++x) {
                        if (grad_sq[x] < min_grad_sq) {
                          row[x].valid = false;
                          continue;
                        }
                        ObservePixel(context, options_, x, y, grad_x[x], grad_y[x], grad_sq[x],
                                     &row[x], &local);
                      }
                    }
                  });
  for (const UpdateStats& local : worker_stats) {
    stats.observed += local.observed;
    stats.created += local.created;
    stats.updated += local.updated;
    stats.failed += local.failed;
  }
  Regularize(keyframe);
  stats.valid_after = map.CountValid();
  stats.time_ms = elapsed_ms();
  return stats;
}

void DepthMapper::Propagate(const Keyframe& old_keyframe, const SE3d& new_from_old,
                            Keyframe* new_keyframe) const {
  EGO_CHECK(old_keyframe.pyramid != nullptr && new_keyframe != nullptr &&
            new_keyframe->pyramid != nullptr);
  const ImageLevel& old_level = old_keyframe.pyramid->level(0);
  const ImageLevel& new_level = new_keyframe->pyramid->level(0);
  const DepthMap& old_map = old_keyframe.depth;
  const int width = new_level.intensity.cols;
  const int height = new_level.intensity.rows;
  DepthMap new_map(width, height);

  const CameraF old_camera(old_level.camera);
  const CameraF new_camera(new_level.camera);
  const Eigen::Matrix3f rotation_over_old_K =
      new_from_old.rotation().matrix().cast<float>() * old_camera.KInverse();
  const Eigen::Vector3f translation = new_from_old.translation().cast<float>();
  const float min_grad_sq = options_.min_gradient * options_.min_gradient;
  const float max_diff_sq =
      options_.propagation_max_intensity_diff * options_.propagation_max_intensity_diff;
  const float diff_per_grad_sq =
      options_.propagation_diff_per_gradient * options_.propagation_diff_per_gradient;

  for (int y = 0; y < old_map.height(); ++y) {
    const float* old_intensity = old_level.intensity.ptr<float>(y);
    for (int x = 0; x < old_map.width(); ++x) {
      const DepthHypothesis& source = old_map.at(x, y);
      if (!source.valid || source.from_prior) continue;
      const float inverse_depth = source.inverse_depth_smoothed;
      // q = d p_in_new = R K^-1 (u, v, 1) + d t: finite even at d = 0.
      const Eigen::Vector3f q = rotation_over_old_K * Eigen::Vector3f(static_cast<float>(x),
                                                                      static_cast<float>(y), 1.0f) +
                                inverse_depth * translation;
      if (!(q.z() > kMinProjectedZ)) continue;
      const float depth_ratio = 1.0f / q.z();  // d' / d.
      const float new_inverse_depth = inverse_depth * depth_ratio;
      const float u = new_camera.fx * q.x() * depth_ratio + new_camera.cx;
      const float v = new_camera.fy * q.y() * depth_ratio + new_camera.cy;
      if (!InsideImage(new_level.intensity, u, v, static_cast<float>(kBorder))) continue;
      const int new_x = static_cast<int>(u + 0.5f);
      const int new_y = static_cast<int>(v + 0.5f);
      const float grad_sq = new_level.grad_sq.ptr<float>(new_y)[new_x];
      if (grad_sq < min_grad_sq) continue;
      // The surface must look the same from the new keyframe (else occluded
      // or a wrong depth).
      const float residual = InterpolateBilinear(new_level.intensity, u, v) - old_intensity[x];
      if (residual * residual > max_diff_sq + diff_per_grad_sq * grad_sq) continue;

      const float ratio_sq = depth_ratio * depth_ratio;
      const float prediction_sigma = options_.propagation_relative_sigma * new_inverse_depth;
      const float new_variance =
          ratio_sq * ratio_sq * source.variance + prediction_sigma * prediction_sigma;
      DepthHypothesis& target = new_map.at(new_x, new_y);
      if (target.valid) {
        const float difference = target.inverse_depth - new_inverse_depth;
        if (difference * difference > new_variance + target.variance) {
          // Occlusion: the closer surface wins.
          if (new_inverse_depth < target.inverse_depth) continue;
          target.valid = false;
        }
      }
      if (!target.valid) {
        target.inverse_depth = new_inverse_depth;
        target.variance = new_variance;
        target.validity = source.validity;
      } else {
        const float w = new_variance / (target.variance + new_variance);
        target.inverse_depth = w * target.inverse_depth + (1.0f - w) * new_inverse_depth;
        target.variance = 1.0f / (1.0f / target.variance + 1.0f / new_variance);
        target.validity = static_cast<int16_t>(
            std::min(ValidityCap(options_, grad_sq),
                     static_cast<int>(target.validity) + static_cast<int>(source.validity)));
      }
      target.inverse_depth_smoothed = target.inverse_depth;
      target.variance_smoothed = target.variance;
      target.blacklist = 0;
      target.skip_updates = 0;
      target.valid = true;
    }
  }
  new_keyframe->depth = std::move(new_map);
  // As LSD-SLAM's createKeyFrame: drop occluded and unsupported hypotheses
  // first, so that holes are filled only from surviving ones.
  Smooth(options_, /*remove_occlusions=*/true, &new_keyframe->depth);
  Regularize(new_keyframe);
}

void DepthMapper::Regularize(Keyframe* keyframe) const {
  EGO_CHECK(keyframe != nullptr && keyframe->pyramid != nullptr);
  FillHoles(options_, keyframe->pyramid->level(0), &keyframe->depth);
  Smooth(options_, /*remove_occlusions=*/false, &keyframe->depth);
}

}  // namespace ego
