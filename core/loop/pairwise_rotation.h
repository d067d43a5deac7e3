#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/so3.h"

namespace ego {

// The relative rotation between two undistorted images of one pinhole camera
// from image correspondences alone, without depth: the pairwise edges of
// rotation averaging (loop closures seconds apart and consecutive keyframes),
// section 4 of the egotask paper.
//
// Features. ORB (FAST corners with oriented BRIEF descriptors over a small
// scale pyramid), matched by Hamming distance with Lowe's ratio test and a
// one-to-one check. Descriptor matching rather than KLT tracking because loop
// pairs are seconds apart and 10-30 deg of view change away, beyond what a
// tracker bridges; ORB is rotation invariant in the image plane and cheap.
//
// Two models, each fitted in RANSAC on the matches and refined on its
// inliers. With a, b the unit rays of a match (b_from_a = R, p_b = R p_a + t):
//
// * Rotation only (t negligible against the scene depth): b ~ R a, i.e. the
//   homography K R K^-1. Minimal sample two matches (the rotation aligning
//   two ray pairs, Kabsch); residual the pixel error in image b,
//     r = pi(K R a) - x_b,   dr/d(delta) = dpi/dp * (-Hat(R a))
//   for the left perturbation R <- Exp(delta) R (so3.h); refined by
//   Gauss-Newton on the inliers.
// * Essential: x_b^T E x_a = 0, E = Hat(t) R, on the normalised image
//   points x = (x, y, 1). Nister's five-point solver in RANSAC
//   (cv::findEssentialMat, USAC_DEFAULT), the pose by cv::recoverPose (cheirality), then
//   Gauss-Newton on the Sampson distances of the inliers,
//     s = x_b^T E x_a / sqrt((E x_a)_1^2 + (E x_a)_2^2 + (E^T x_b)_1^2 + (E^T x_b)_2^2),
//   over the left perturbation of R and two tangent directions of |t| = 1
//   (Jacobian derived in pairwise_rotation.cc, checked numerically in the test).
//
// Model choice: the rotation-only model when its inliers are at least
// min_rotation_inlier_ratio (0.9) of the essential model's, else the
// essential. Under pure rotation both explain the same matches (the
// essential is then degenerate, t undefined, and may pick up a few chance
// matches along its epipolar lines), while parallax from a baseline turns
// the rotation model's near matches into outliers and biases its rotation.
// The essential is not fitted at all when the rotation model's inliers are
// already that fraction of all matches (essential_inliers is then 0).
// (A GRIC-style model selection keeps the rotation model too long: until the
// rotation is biased by a baseline's parallax.)
//
// Uncertainty: sigma_deg = sqrt(trace(Sigma_R)) in degrees, the RMS angle
// error, from the Gauss-Newton covariance Sigma = s^2 (J^T J)^-1 of the chosen
// model (the rotation block, marginalised over t for the essential), with s^2
// the residual variance of the inliers.
struct PairwiseRotationOptions {
  int max_features = 600;            // ORB keypoints per image at most.
  int pyramid_levels = 4;            // ORB scale levels.
  double pyramid_scale = 1.3;        // ORB scale factor between levels.
  int fast_threshold = 20;           // FAST corner threshold [grey levels].
  double max_ratio = 0.8;            // Lowe's ratio: best / second best distance.
  int max_descriptor_distance = 80;  // Hamming distance of a match at most [bits of 256].
  double ransac_threshold_px = 2.0;  // Inlier threshold of both models [pixels].
  double ransac_confidence = 0.999;
  int max_ransac_iterations = 1000;  // Essential model (five-point samples).
  // Rotation model (two-point samples): 200 find an all-inlier pair with
  // 99.9% probability down to 19% inliers.
  int max_rotation_ransac_iterations = 200;
  // The rotation-only model wins with at least this fraction of the
  // essential model's inliers [1].
  double min_rotation_inlier_ratio = 0.9;
  int refine_iterations = 8;  // Gauss-Newton steps on the inliers at most.
  int min_matches = 25;       // Fewer matches than this: an error.
  int min_inliers = 20;       // Fewer inliers of the chosen model: an error.
  Status Validate() const;
};

struct PairwiseRotation {
  enum class Model { kEssential, kHomography };  // kHomography: the rotation-only K R K^-1.
  SO3d b_from_a;                                 // cam_b_from_cam_a.
  int matches = 0;
  int inliers = 0;         // Of the chosen model.
  double sigma_deg = 0.0;  // RMS angle error of b_from_a [deg].
  Model model = Model::kHomography;
  // The direction of t (in b, unit) for kEssential; zero for kHomography.
  Eigen::Vector3d translation_direction = Eigen::Vector3d::Zero();
  int rotation_inliers = 0;
  int essential_inliers = 0;
};

// ORB keypoints and descriptors of one image; compute them once per keyframe
// and reuse them for every pair it is in.
struct PairwiseFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_8U, 32 bytes a row.
};

// `gray` is CV_8UC1. Blank or tiny images give few or no features (not an
// error: the estimate reports it).
PairwiseFeatures ExtractPairwiseFeatures(const cv::Mat& gray,
                                         const PairwiseRotationOptions& options);

// Errors: kInvalidArgument for invalid options; kFailedPrecondition for too
// few matches or inliers (the message says how many).
StatusOr<PairwiseRotation> EstimatePairwiseRotation(const PairwiseFeatures& a,
                                                    const PairwiseFeatures& b,
                                                    const PinholeCamera& camera,
                                                    const PairwiseRotationOptions& options);

// Both steps; also kInvalidArgument when an image is not CV_8UC1 of the
// camera's size.
StatusOr<PairwiseRotation> EstimatePairwiseRotation(const cv::Mat& gray_a, const cv::Mat& gray_b,
                                                    const PinholeCamera& camera,
                                                    const PairwiseRotationOptions& options);

const char* PairwiseModelName(PairwiseRotation::Model model);

// A check of a rotation measured by other means (the direct tracker's, from
// a depth map) against the 2D rotation of the same pair of images. Tracking
// is locally consistent but can settle on a bent world (in forward motion a
// pitch rate traded for a tilt of the floor's depth; walking along a wall
// with the head turned to it, a yaw for the sideways step) and then turn by
// degrees between keyframes; the 2D rotation, from the images alone, does
// not follow it. Only a well-determined 2D estimate overrides: its gross
// errors (10-20 deg on blurred frames) come with few inliers or a large sigma.
struct RotationCheckOptions {
  double max_disagreement_deg = 2.0;  // Above it the 2D rotation replaces the other [deg].
  // The 2D estimate, to replace: at least this many inliers, a sigma of at
  // most max_sigma_deg, and a disagreement of more than
  // min_disagreement_sigmas of its sigma. Defaults 40, 0.6 deg and 4: on
  // blurred plain walls an essential matrix with few inliers and a sigma
  // of half a degree is still closer to the truth than a tracker on a bent
  // world. Raise them to replace less often.
  int min_inliers = 40;
  double max_sigma_deg = 0.6;  // [deg]
  double min_disagreement_sigmas = 4.0;
  // No replacement when the checked rotation, with its best translation
  // direction, explains at least this fraction of the essential model's
  // inliers: the matches do not contradict it (a fast yaw trades against a
  // sideways step, and the essential matrix may settle on the other
  // solution). Default 0.93: above the ratios of the right replacements,
  // below those of most wrong ones (the engine's edges veto the others,
  // EgomotionOptions::rotation_check.edges_veto_deg). Lower it to veto more
  // replacements; 0 turns the test off [1].
  double max_checked_inlier_ratio = 0.93;
  // First, given the checked pose's translation (CheckRotation's
  // translation_hint) and a 2D estimate of at least min_posed_inliers
  // inliers: the essential inliers of the checked pose itself, rotation and
  // translation. Fewer than this fraction of the 2D model's contradict it,
  // and the test above is not made: a tracker on a bent world trades a pitch
  // for a step up or down, and its rotation fits the matches only with
  // another translation. With fewer than min_posed_inliers the matches are
  // too few to judge a pose by. Defaults 0.9 and 100; 0 turns it off [1].
  double max_posed_inlier_ratio = 0.9;
  int min_posed_inliers = 100;
  // The features of the check: as PairwiseRotationOptions but with the
  // FAST threshold 10 instead of 20, for more corners on smeared and plain
  // walls, where the check is most needed.
  PairwiseRotationOptions pairwise = [] {
    PairwiseRotationOptions options;
    options.fast_threshold = 10;
    return options;
  }();
  Status Validate() const;
};

struct RotationCheck {
  bool measured = false;          // A 2D rotation was estimated.
  PairwiseRotation rotation;      // It, when measured.
  double disagreement_deg = 0.0;  // Between it and the checked rotation.
  bool replace = false;           // The 2D rotation should replace the checked one.
  // Essential inliers of the checked rotation with its best translation,
  // and of the checked pose (rotation and translation_hint); each -1 when
  // not computed (only when the 2D rotation would replace it).
  int checked_inliers = -1;
  int posed_inliers = -1;
};

// Checks `b_from_a` (cam_b_from_cam_a) against the 2D rotation of the
// features' images. The options must pass Check.
// `translation_hint` (optional): the checked pose's translation (in b,
// x_b = R x_a + t): the matches are tested at the checked pose itself
// (RotationCheckOptions::max_posed_inlier_ratio), and it is a start for the
// fit of the checked rotation's best translation.
RotationCheck CheckRotation(const PairwiseFeatures& a, const PairwiseFeatures& b,
                            const PinholeCamera& camera, const SO3d& b_from_a,
                            const RotationCheckOptions& options,
                            const Eigen::Vector3d* translation_hint = nullptr);

namespace internal {

// r = pi(K R a) - x_b and dr/d(delta) (2x3); false when R a is not in front.
bool RotationReprojectionResidual(const PinholeCamera& camera, const Eigen::Vector3d& ray_a,
                                  const Eigen::Vector2d& pixel_b, const SO3d& b_from_a,
                                  Eigen::Vector2d* residual,
                                  Eigen::Matrix<double, 2, 3>* d_residual_d_rotation);

// The Sampson distance of normalised points x_a, x_b (third coordinate 1)
// for E = Hat(t) R, and its derivative with respect to (delta, beta): the
// left rotation perturbation and t <- t + t_basis beta (t_basis 3x2).
double SampsonResidual(const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b, const SO3d& b_from_a,
                       const Eigen::Vector3d& translation,
                       const Eigen::Matrix<double, 3, 2>& t_basis,
                       Eigen::Matrix<double, 1, 5>* d_residual_d_params);

}  // namespace internal
}  // namespace ego
