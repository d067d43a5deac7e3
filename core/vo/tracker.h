#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/geometry/se3.h"
#include "core/image/image_pyramid.h"
#include "core/vo/keyframe.h"

namespace ego {

// Direct SE(3) tracking of a frame against a keyframe's semi-dense inverse
// depth: the tracker of LSD-SLAM (Engel et al., ECCV 2014, section 3.3;
// Engel et al., ICCV 2013), i.e. the pose estimation of section 3.1 of the
// egotask paper (Patra et al., WACV 2017), with DVO's robust weighting
// (Kerl et al., ICRA 2013) and an affine brightness model as in DSO.
//
// The math, written once. For a keyframe pixel x_i with inverse depth d_i
// (variance V_i), keyframe intensity I_kf(x_i), and T = frame_from_keyframe:
//
//   point_in_keyframe  p_i  = pi^-1(x_i, 1/d_i) = ((u - cx)/fx, (v - cy)/fy, 1) / d_i
//   point_in_frame     p'_i = T p_i
//   warped pixel       x'_i = pi(p'_i) = (fx p'_x / p'_z + cx, fy p'_y / p'_z + cy)
//   residual           r_i  = I_frame(x'_i) - (a I_kf(x_i) + b)
//
// (a, b) is the affine brightness change from keyframe to frame (exposure).
// Jacobians, with g = grad I_frame(x'_i) (central differences, bilinearly
// interpolated) and the LEFT perturbation T <- Exp(delta) T of se3.h:
//
//   dr/d(delta) = g^T * dpi/dp' * [I, -Hat(p')]                       (1x6)
//     dpi/dp'   = [fx/p'_z, 0, -fx p'_x/p'_z^2; 0, fy/p'_z, -fy p'_y/p'_z^2]
//   dr/da = -I_kf(x_i),   dr/db = -1
//   dr/dd_i = g^T dpi/dp' dp'/dd_i,   dp'/dd_i = -(p' - t)/d_i, which gives
//     dr/dd_i = (g_x fx (t_x p'_z - t_z p'_x) + g_y fy (t_y p'_z - t_z p'_y)) / (d_i p'_z^2)
//
// Variance normalisation (LSD-SLAM, eq. 14): the residual's variance is
//
//   sigma_i^2 = 2 sigma_I^2 + (dr/dd_i)^2 c V_i
//
// (image noise sigma_I in both images plus the depth uncertainty carried
// through the warp, c = depth_variance_weight, LSD-SLAM's var_weight). The
// mapper's V_i come from fusing strongly correlated observations (the same
// keyframe image, consecutive poses with correlated errors), so they
// understate the real error several times over; c > 1 makes the points whose
// residual depends on depth yield to those whose gradient is orthogonal to
// their depth-induced flow. Without that, in forward motion a pitch rate and
// a tilt of the floor and ceiling inverse depths explain each other and the
// error feeds on itself (rotation drift in a corridor). dr/dd_i is
// evaluated with the translation t_0 at which a pyramid level starts and held
// over the level's iterations: evaluated at the iterate, a larger |t| would
// lower E merely by inflating every sigma_i. egotask measures each residual at the noise floor,
// r_eff,i = r_i * sqrt(2 sigma_I^2 / sigma_i^2), so that it and the Huber
// threshold k are in grey levels, and minimises the mean robust cost
//
//   E(T, a, b) = 1/n sum_i rho_k(r_eff,i),  rho_k(r) = r^2 (|r| <= k), 2k|r| - k^2 (else)
//
// over the n points that project into the frame, by iteratively reweighted
// Levenberg-Marquardt: weights w_i = huber_k(r_eff,i) * 2 sigma_I^2 / sigma_i^2
// (held fixed within a step, as in LSD-SLAM and DVO), normal equations
// (sum w J^T J + lambda diag) delta = -sum w J^T r on (delta, da, db) (8x8;
// 6x6 when brightness is not estimated), coarse to fine over the pyramid.
//
// Coarser levels: each pixel combines the valid inverse depths of its 2x2
// block by inverse-variance weighting, d = sum(d_j / V_j) / sum(1 / V_j),
// with the harmonic mean variance V = n / sum(1 / V_j) (LSD-SLAM's keyframe
// pyramid): the four estimates come from the same stereo observations and
// regularisation, so averaging them must not shrink the uncertainty.

// Brightness change from keyframe to frame: I_frame ~ a * I_kf + b.
struct AffineBrightness {
  double a = 1.0;  // Gain [1].
  double b = 0.0;  // Offset [grey levels].
};

struct TrackerOptions {
  // Pyramid levels, coarse to fine; 0 is full resolution. The coarsest is
  // clamped to the pyramid. finest_level = 1 roughly halves the time per
  // frame at some loss of accuracy; 0 is the default because the cap on
  // points (max_points_per_level) already bounds the cost of level 0.
  int coarsest_level = 4;
  int finest_level = 0;
  // Levenberg-Marquardt steps tried per level (accepted or not).
  int max_iterations_per_level = 20;
  // Marquardt damping: (H + lambda diag(H)) delta = -g.
  double lambda_initial = 1e-2;        // [1]
  double lambda_success_factor = 0.5;  // lambda *= this after an accepted step.
  double lambda_failure_factor = 4.0;  // lambda *= this after a rejected step.
  double lambda_max = 1e4;             // A level stops when lambda exceeds this.
  // A level has converged when a step changes the mean cost by less than
  // this fraction (lowering it or, rejected, raising it), or an accepted
  // step is shorter than min_step_norm.
  double min_relative_decrease = 1e-3;  // [1]
  double min_step_norm = 1e-7;          // |delta| of the pose [map units and radians].
  // Huber threshold on the noise-normalised residual r_eff [grey levels].
  double huber_threshold = 9.0;
  // Image noise sigma_I of one image [grey levels]; sets the relative weight
  // of the depth-variance term in sigma_i^2.
  double photometric_noise_sigma = 4.0;
  // c, multiplies the keyframe's inverse-depth variance V_i in sigma_i^2 [1].
  double depth_variance_weight = 100.0;
  // Minimum keyframe gradient |grad I_kf| of a point at its level [grey levels / pixel].
  double min_gradient = 4.0;
  // Estimate (a, b) jointly with the pose; otherwise they stay at the guess.
  bool estimate_affine_brightness = true;
  // Points per level after deterministic, spatially uniform subsampling.
  // Bounds the time of a fine level; 8000 keeps level 0 at a few ms.
  int max_points_per_level = 8000;
  // Levels with fewer points than this are skipped [points].
  int min_points_per_level = 50;

  // Success criteria, checked at the finest level used.
  // Fraction of the points that project into the frame with |r_eff| <= huber_threshold.
  double min_good_fraction = 0.45;
  // Fraction of the level's points that project into the frame.
  double min_point_usage = 0.2;
  // Root of the mean robust cost E [grey levels].
  double max_residual_rms = 20.0;
  // Gain a must lie in [1 / max_brightness_gain, max_brightness_gain].
  double max_brightness_gain = 3.0;

  Status Validate() const;
};

// What one pyramid level of a Track call did.
struct TrackingLevelInfo {
  int level = 0;
  int num_points = 0;       // Points of the level (after subsampling).
  int num_inside = 0;       // Of those, projected into the frame at the end.
  int iterations = 0;       // LM steps tried.
  double residual_rms = 0;  // sqrt(E) at the end [grey levels].
  double good_fraction = 0;
  double time_ms = 0;  // Wall time spent on the level.
};

struct TrackingResult {
  SE3d frame_from_keyframe;
  double brightness_a = 1.0;
  double brightness_b = 0.0;
  double residual_rms = 0.0;              // sqrt(E) at the finest level [grey levels].
  double good_fraction = 0.0;             // At the finest level, of the points inside.
  double point_usage = 0.0;               // At the finest level, inside / points.
  int num_points = 0;                     // Points inside the frame at the finest level.
  int iterations = 0;                     // LM steps over all levels.
  double time_ms = 0.0;                   // Wall time of Track.
  bool ok = false;                        // All success criteria of TrackerOptions met.
  std::string message;                    // Why tracking failed; empty when ok.
  std::vector<TrackingLevelInfo> levels;  // Coarse to fine, levels actually used.

  std::string BriefReport() const;
};

// The residual r = I_frame(x') - (a I_kf + b) of one keyframe point at one
// pyramid level, and optionally its derivatives (see the math above). Returns
// false when the point is behind the frame or its warped pixel cannot be
// interpolated. The reference implementation of what the tracker's inner
// loop computes in float; tests check its Jacobians numerically.
bool ComputePhotometricResidual(const ImageLevel& frame_level,
                                const Eigen::Vector2d& pixel_in_keyframe, double inverse_depth,
                                double keyframe_intensity, const SE3d& frame_from_keyframe,
                                const AffineBrightness& brightness, double* residual,
                                Eigen::Matrix<double, 1, 6>* d_residual_d_xi = nullptr,
                                double* d_residual_d_inverse_depth = nullptr);

// A Gaussian prior on where the camera is: its centre c = -R^T t in the
// keyframe's frame (the keyframe's unit), predicted by the caller from the
// walk so far (the head turns, the body keeps walking the same way at the same
// pace). It matters only where the photometric cost has a valley: a head
// turned towards a wall while walking on sees a sideways translation, which a
// yaw explains as well while the wall's depth is not yet known; tracking
// without it settles on the yaw and the depth estimated from those poses
// keeps it (docs/egomotion.md, "Motion prior").
//
// The cost becomes E + weight * |c - centre|^2 / sigma^2, E the mean robust
// photometric cost: weight is the rise of E in grey levels^2 that one sigma
// of disagreement is worth.
struct CenterPrior {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // Predicted c [keyframe units].
  double sigma = 1.0;                                // [keyframe units], > 0.
  double weight = 0.0;                               // [grey levels^2]; 0: no prior.
};

// The prior's residual (c - centre) / sigma of a pose and its derivative with
// respect to the left increment (rho, omega) of frame_from_keyframe (the
// tracker's update Exp(delta) * T), d/d(rho, omega) = [-R^T, 0] / sigma.
Eigen::Vector3d CenterPriorResidual(const CenterPrior& prior, const SE3d& frame_from_keyframe,
                                    Eigen::Matrix<double, 3, 6>* d_residual_d_xi = nullptr);

// Tracks frames against one keyframe at a time. Holds the keyframe's point
// sets per level, so one tracker serves one thread; the frontend calls
// SetKeyframe whenever the keyframe's depth map changed.
class DirectTracker {
 public:
  // The options must pass Check (asserted).
  explicit DirectTracker(const TrackerOptions& options);

  // Keyframe points at one level, structure of arrays for the inner loop.
  struct LevelPoints {
    std::vector<float> x, y, z;        // point_in_keyframe.
    std::vector<float> inverse_depth;  // d_i.
    std::vector<float> variance;       // V_i of d_i.
    std::vector<float> intensity;      // I_kf(x_i).
    size_t size() const { return x.size(); }
  };
  // A keyframe's point sets, indexed by level.
  struct KeyframePoints {
    int keyframe_id = -1;
    std::vector<LevelPoints> levels;
  };
  // Per-level grids of combined inverse depth and variance: BuildPoints'
  // working memory, kept between calls.
  struct PointScratch {
    std::vector<std::vector<float>> inverse_depth;
    std::vector<std::vector<float>> variance;
  };

  // Builds the per-level point sets from the keyframe's depth map. Track
  // calls it itself when the keyframe id differs from the cached one; an
  // update of the same keyframe's depth needs an explicit call.
  void SetKeyframe(const Keyframe& keyframe);

  // SetKeyframe in two halves: BuildPoints reads only the options, so it may
  // run on another thread beside Track (the depth mapper's, after its
  // update); SwapKeyframePoints then installs the points and hands back the
  // previous ones, whose memory the next BuildPoints reuses.
  void BuildPoints(const Keyframe& keyframe, PointScratch* scratch, KeyframePoints* out) const;
  void SwapKeyframePoints(KeyframePoints* points);

  // The pose of `frame` relative to `keyframe`, starting from the guesses.
  // `frame` must have the keyframe pyramid's size. Never throws; a failure
  // is result.ok == false with a message.
  //
  // With `skip_sparse_levels`, coarse levels where fewer than
  // min_points_per_level points project into the frame are skipped instead
  // of failing, and tracking starts at the first finer level that has them:
  // for a head turned away from the keyframe, whose depth covers only part
  // of the view. The guess must then be good to within that level's
  // convergence basin, so the caller uses it only for a measured guess, after
  // the full pyramid failed.
  TrackingResult Track(const Keyframe& keyframe, const ImagePyramid& frame,
                       const SE3d& frame_from_keyframe_guess,
                       const AffineBrightness& brightness_guess = {},
                       bool skip_sparse_levels = false, const CenterPrior& prior = {});

  // One Gauss-Newton step on the translation (and the affine brightness) at
  // pyramid `level`, the rotation held fixed: the paper's re-initialisation
  // after rotation averaging (section 4), where the averaged rotation is
  // kept and the translation re-estimated from the photometric residual.
  // The step is taken only when it lowers the cost; result.ok then, with
  // residual and point statistics at that level. Never throws.
  TrackingResult RefineTranslation(const Keyframe& keyframe, const ImagePyramid& frame,
                                   const SE3d& frame_from_keyframe,
                                   const AffineBrightness& brightness = {}, int level = 0);

  const TrackerOptions& options() const { return options_; }
  // Points per level of the cached keyframe (after subsampling).
  int NumPoints(int level) const;

 private:
  TrackerOptions options_;
  KeyframePoints cached_;
  PointScratch scratch_;
  // The frame level being tracked, intensity and gradients interleaved.
  std::vector<float> frame_samples_;
};

}  // namespace ego
