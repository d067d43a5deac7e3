#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"

namespace ego {

// Semi-dense inverse-depth estimation for keyframes: the depth map of
// semi-dense VO (Engel, Sturm, Cremers, ICCV 2013) and LSD-SLAM (Engel,
// Schoeps, Cremers, ECCV 2014), i.e. section 3.2 of the egotask paper
// (Patra et al., WACV 2017). Every keyframe pixel with enough gradient keeps a
// Gaussian N(d, V) on its inverse depth d, refined by small-baseline stereo
// against the tracked frames, regularised over its neighbours and handed on
// to the next keyframe.
//
// The math, written once. K is the pinhole matrix of level 0; for a keyframe
// pixel x = (u, v) and T = frame_from_keyframe = (R, t):
//
//   A point at inverse depth d projects into the frame at
//     x'(d) = pi(a + d b),   a = K R K^-1 (u, v, 1)^T,   b = K t,
//   a segment from the point at infinity pi(a) (d = 0) towards the epipole
//   pi(b). Solving x'_u = (a_u + d b_u) / (a_z + d b_z) for d gives
//     d(x'_u) = (a_u - x'_u a_z) / (x'_u b_z - b_u),
//     dd/dx'_u = (a_z b_u - a_u b_z) / (x'_u b_z - b_u)^2
//   (and the same in v; the coordinate along which the line moves most is
//   used). alpha = |dd/dx'_u * l_u| for the unit search direction l is the
//   inverse depth per pixel of disparity.
//
//   Epipolar line in the keyframe (makeAndCheckEPL of LSD-SLAM): with
//   c = keyframe_from_frame.translation() the frame's centre,
//     e(x) = (c_z (u - cx) - fx c_x, c_z (v - cy) - fy c_y),
//   the direction in which x moves in the frame as d grows (exact for
//   R = I), |e| d roughly the disparity in pixels. A pixel is observed only
//   when the gradient g along it is informative:
//     |e| d_ref >= min_epipolar_length_px,
//     (g . e / |e|)^2 >= min_epipolar_gradient^2,
//     (g . e / |e|)^2 / |g|^2 >= min_epipolar_cos^2.
//
//   Stereo (doLineStereo): five keyframe intensities at x + k s e/|e|,
//   k = -2..2, spaced s = sample_step_px * r apart, r = z_frame / z_keyframe
//   at the prior depth, are compared by SSD with five samples along x'(d)
//   spaced sample_step_px apart, for d in [d_min, d_max] = prior +- 2 sigma
//   (or [0, 1/min_depth] for a new pixel), the walk cropped to
//   max_search_px pixels. The best position must be clearly better than the
//   second best one that is not its neighbour, below an SSD threshold, and is
//   refined to sub-pixel accuracy by a parabola through the neighbouring
//   errors.
//
//   Observation variance (Engel 2013, eqs. 6-8; LSD-SLAM):
//     V_obs = alpha^2 (sigma_disc^2 + sigma_geo^2 + sigma_photo^2)
//     sigma_geo^2   = sigma_l^2 |g|^2 / (g . e/|e|)^2   (epipolar line off by sigma_l px,
//                                                       from pose and calibration error)
//     sigma_photo^2 = 2 sigma_I^2 / gbar^2                (image noise sigma_I, gbar^2 the mean
//                                                       squared keyframe gradient along the
//                                                       descriptor)
//     sigma_disc^2  = 0.05 s^2 after sub-pixel refinement, 0.5 s^2 without.
//
//   Fusion (product of Gaussians, an EKF update) when consistent,
//   (d_obs - d_s)^2 <= k^2 (V_obs + V_s) with k = consistency_sigmas and
//   (d_s, V_s) the smoothed prior:
//     V' = V * success_variance_factor,   w = V_obs / (V_obs + V'),
//     d <- w d + (1 - w) d_obs,           V <- min(V, w V').
//   An inconsistent, ambiguous or not-found observation multiplies V by
//   failure_variance_factor; the hypothesis dies once V > max_variance and
//   is created anew from a full search later. (LSD-SLAM ignores not-found
//   matches; counting them lets a prior whose +-2 sigma range misses the
//   true match die instead of staying wrong forever.) Since the search is
//   already limited to +-search_sigmas, the consistency test only rejects
//   matches at the edge of the range when consistency_sigmas < search_sigmas.
//
//   Regularisation (regularizeDepthMap): over a (2r+1)^2 window, the
//   neighbours j consistent with pixel i ((d_j - d_i)^2 <= V_i + V_j) give
//     d_s = sum_j d_j / (V_j + |x_j - x_i|^2 q) / sum_j 1 / (V_j + |x_j - x_i|^2 q),
//     V_s = 1 / sum_j 1 / (V_j + |x_j - x_i|^2 q),   q = distance_variance,
//   and i is removed as an outlier when the validity of its consistent
//   neighbours (itself included) sums to less than keep_validity_sum.
//   Holes at gradient pixels surrounded by enough validity are filled with
//   the inverse-variance mean of their neighbours (regularizeDepthMapFillHoles).
//
//   Propagation to a new keyframe (Engel 2013, eq. 10), with
//   new_from_old = (R, t) and p = R K^-1 (u, v, 1)^T / d + t:
//     d' = 1 / p_z,   V' = (d' / d)^4 V + (propagation_relative_sigma d')^2,
//   forward-warped to the nearest pixel of the new keyframe, dropped when the
//   intensity there disagrees; two hypotheses meeting at one pixel are fused
//   when consistent, else the closer one (larger d') is kept (occlusion).
//
// Inverse depths are in the map's units: the frontend keeps the mean inverse
// depth near 1 (DepthMap::MeanInverseDepth / Rescale), which is what the
// absolute variances below assume.
struct DepthMapperOptions {
  // Keyframe pixels with |grad I| below this never carry a hypothesis
  // [grey levels / pixel, central differences as in ImagePyramid].
  float min_gradient = 5.0f;
  // Epipolar gradient condition (see the header comment).
  float min_epipolar_gradient = 1.0f;   // [grey levels / pixel]
  float min_epipolar_cos = 0.3f;        // [1], cos of the angle gradient-epipolar line.
  float min_epipolar_length_px = 1.0f;  // [pixels of disparity at the prior inverse depth]
  // Stereo search.
  float sample_step_px = 1.0f;     // Descriptor and search step along the line [pixels].
  float max_search_px = 30.0f;     // Longest walk along the line [pixels].
  float min_search_px = 3.0f;      // Shorter searches are padded to this [pixels].
  float search_sigmas = 2.0f;      // Search d_s +- search_sigmas * sqrt(V_s) [1].
  float max_ssd = 1300.0f;         // SSD of the 5 samples [grey levels^2] ...
  float ssd_per_gradient = 20.0f;  // ... plus this times the rms gradient along the line.
  float second_best_ratio = 1.5f;  // Best SSD times this must stay below the second best.
  float min_depth = 0.05f;         // Nearest depth searched for a new pixel [map units].
  float min_rescale = 0.7f;        // Allowed z_frame / z_keyframe range at the prior [1].
  float max_rescale = 1.4f;
  // Observation noise.
  float image_noise_sigma = 4.0f;       // sigma_I [grey levels].
  float epipolar_line_sigma_px = 0.5f;  // sigma_l, epipolar line position error [pixels].
  // Hypothesis life cycle.
  float max_variance = 0.25f;             // Larger V: the hypothesis is dropped [1 / unit^2].
  float consistency_sigmas = 2.0f;        // k of the consistency test [1].
  float success_variance_factor = 1.01f;  // Prediction noise before each fusion [1].
  float failure_variance_factor = 1.1f;   // Variance growth per failed observation [1].
  int validity_initial_observe = 5;       // Validity of a hypothesis created by stereo.
  int validity_increment = 5;             // Per successful observation.
  int validity_decrement = 5;             // Per ambiguous match.
  // Validity is capped at validity_max + validity_max_per_gradient * |grad I|.
  int validity_max = 5;
  float validity_max_per_gradient = 1.0f;
  int blacklist_threshold = -1;  // Pixels with blacklist below this are not created.
  // After a successful fusion whose search was shorter than
  // converged_search_px pixels, the pixel sits out converged_skip_updates
  // Updates (three times as many below half that length), as LSD-SLAM does:
  // frames of a similar baseline would add little, and converged pixels are
  // where most of the time goes.
  float converged_search_px = 3.0f;
  int converged_skip_updates = 2;
  // Regularisation.
  int regularize_radius = 2;                  // Window (2r+1)^2 [pixels].
  float distance_variance = 0.075f * 0.075f;  // q [1 / unit^2 / pixel^2].
  int keep_validity_sum = 24;                 // Minimum validity sum of consistent neighbours.
  int fill_validity_sum = 30;                 // A hole is filled above this validity sum ...
  int unblacklist_validity_sum = 100;         // ... or above this one if blacklisted.
  // Bootstrap.
  float random_inverse_depth_spread = 0.5f;  // Random init: d uniform in 1 +- this [1 / unit].
  float random_variance = 0.125f;            // V of random and filled hypotheses [1 / unit^2].
  int random_validity = 20;                  // Validity of random hypotheses.
  // V of the priors of FillUnknown [1 / unit^2] (sigma 0.35 at the mean
  // inverse depth of 1, as the random start): the tracker's depth-variance
  // weighting lets them speak mostly for the rotation. They are never fused,
  // only replaced by a measurement. Default 0.125; a larger variance lets
  // the priors speak less, and the rotation suffers where they are most of
  // the map (after a fast turn).
  float fill_variance = 0.125f;
  // Sparse points (InitializeFromPoints) reach gradient pixels within this
  // radius, with V = (points_relative_sigma * d)^2.
  int points_spread_radius_px = 6;
  float points_relative_sigma = 0.3f;
  int points_validity = 20;
  // Update skips a frame whose baseline |c| times the map's mean inverse
  // depth is below this (pure rotation gives no depth) [1].
  float min_baseline = 1e-3f;
  // Propagation.
  float propagation_relative_sigma = 0.02f;      // Prediction noise, relative to d' [1].
  float propagation_max_intensity_diff = 40.0f;  // Allowed intensity change [grey levels] ...
  float propagation_diff_per_gradient = 0.5f;    // ... plus this times |grad I| at the target.
  // Chunks of rows are processed by this many threads; the result does not
  // depend on it (each pixel is written by one chunk from read-only input).
  int num_threads = 1;

  Status Validate() const;
};

// What one Update did.
struct UpdateStats {
  int observed = 0;     // Pixels for which an epipolar search ran.
  int created = 0;      // New hypotheses.
  int updated = 0;      // Hypotheses fused with a consistent observation.
  int failed = 0;       // Existing hypotheses whose observation failed or disagreed.
  int valid_after = 0;  // Valid hypotheses after regularisation.
  bool skipped_small_baseline = false;  // Frame not used: baseline below min_baseline.
  double time_ms = 0.0;                 // Wall time of the whole Update.
  std::string BriefReport() const;
};

// The depth filter. Stateless apart from its options: every method works on
// the keyframe it is given, so one mapper may serve keyframes on any thread.
class DepthMapper {
 public:
  explicit DepthMapper(const DepthMapperOptions& options = {});

  const DepthMapperOptions& options() const { return options_; }

  // The bootstrap of the egotask paper (and LSD-SLAM): inverse depth uniform
  // in 1 +- random_inverse_depth_spread with variance random_variance at
  // every pixel with gradient, nothing elsewhere. Deterministic in `seed`.
  void InitializeRandom(Keyframe* keyframe, uint64_t seed) const;

  // Gives every gradient pixel without a hypothesis the prior N(inverse_depth,
  // fill_variance) with validity random_validity, as the bootstrap does;
  // the hypotheses it has are left alone. For a keyframe whose propagated
  // depth covers little of its view (a fast head turn brings new scenery in
  // while the walk adds too little baseline to triangulate it): the new
  // pixels then constrain the rotation, which barely depends on their depth,
  // and stereo refines them from the prior like any other hypothesis.
  // Returns the number of pixels given the prior.
  int FillUnknown(Keyframe* keyframe, float inverse_depth) const;

  // Gradient pixels of level 0 that can carry a hypothesis (inside the border).
  int CountGradientPixels(const Keyframe& keyframe) const;

  // A start from sparse two-view points (pixel, inverse depth): each point's
  // inverse depth reaches the gradient pixels within points_spread_radius_px
  // (inverse-distance weighted when several overlap) with a large variance,
  // then the map is regularised.
  void InitializeFromPoints(
      Keyframe* keyframe,
      const std::vector<std::pair<Eigen::Vector2d, double>>& pixel_and_inverse_depth) const;

  // One stereo observation of the keyframe from a tracked frame: creates,
  // fuses or penalises hypotheses along the epipolar lines, then regularises.
  UpdateStats Update(Keyframe* keyframe, const ImagePyramid& frame,
                     const SE3d& frame_from_keyframe) const;

  // Forward-warps old_keyframe's hypotheses into new_keyframe (whose pyramid
  // must be set), replacing its depth map; then removes occluded and
  // unsupported hypotheses, fills holes and regularises.
  void Propagate(const Keyframe& old_keyframe, const SE3d& new_from_old,
                 Keyframe* new_keyframe) const;

  // Fills holes, then smooths and removes outliers (see the header comment).
  void Regularize(Keyframe* keyframe) const;

 private:
  DepthMapperOptions options_;
};

}  // namespace ego
