#include "core/loop/pairwise_rotation.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "core/base/check.h"
#include "core/base/math.h"

namespace ego {
namespace {

constexpr double kDegPerRad = RadToDeg(1.0);

Status FailedPrecondition(const std::string& message) {
  return {StatusCode::kFailedPrecondition, message};
}

struct Match {
  Eigen::Vector2d pixel_a, pixel_b;
  Eigen::Vector3d ray_a, ray_b;  // Unit rays.
  Eigen::Vector3d x_a, x_b;      // Normalised image points (z = 1).
};

// The rotation R minimising sum |b - R a|^2 (Kabsch).
SO3d AlignRays(const Eigen::Matrix3d& b_times_a_transposed) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(b_times_a_transposed,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return SO3d(Eigen::Quaterniond(svd.matrixU() * fix * svd.matrixV().transpose()));
}

// The pixel error of a match under the rotation-only model in image b
// (infinite when the ray falls behind the camera).
double TransferErrorSq(const PinholeCamera& camera, const Eigen::Vector3d& ray,
                       const Eigen::Vector2d& pixel, const SO3d& to_from_from) {
  Eigen::Vector2d projected;
  if (!camera.Project(to_from_from * ray, &projected))
    return std::numeric_limits<double>::infinity();
  return (projected - pixel).squaredNorm();
}

// Two unit vectors orthogonal to unit t.
Eigen::Matrix<double, 3, 2> TangentBasis(const Eigen::Vector3d& t) {
  const Eigen::Vector3d helper =
      std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = t.cross(helper).normalized();
  basis.col(1) = t.cross(basis.col(0));
  return basis;
}

double RmsAngleDeg(const Eigen::Matrix3d& rotation_covariance) {
  return kDegPerRad * std::sqrt(std::max(0.0, rotation_covariance.trace()));
}

struct ModelFit {
  SO3d b_from_a;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::vector<int> inliers;
  double sigma_deg = 0.0;
  bool ok = false;
};

// --- Rotation-only model -------------------------------------------------

std::vector<int> RotationInliers(const std::vector<Match>& matches, const PinholeCamera& camera,
                                 const SO3d& b_from_a, double threshold_sq) {
  std::vector<int> inliers;
  for (size_t m = 0; m < matches.size(); ++m) {
    if (TransferErrorSq(camera, matches[m].ray_a, matches[m].pixel_b, b_from_a) < threshold_sq) {
      inliers.push_back(static_cast<int>(m));
    }
  }
  return inliers;
}

// Gauss-Newton on the pixel residuals of the inliers; returns the covariance
// of the rotation (left perturbation) at the end.
SO3d RefineRotation(const std::vector<Match>& matches, const std::vector<int>& inliers,
                    const PinholeCamera& camera, SO3d b_from_a, int iterations,
                    Eigen::Matrix3d* covariance) {
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Identity();
  double cost = 0.0;
  int used = 0;
  for (int it = 0; it <= iterations; ++it) {
    jtj.setZero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    cost = 0.0;
    used = 0;
    for (int m : inliers) {
      Eigen::Vector2d r;
      Eigen::Matrix<double, 2, 3> j;
      if (!internal::RotationReprojectionResidual(camera, matches[m].ray_a, matches[m].pixel_b,
                                                  b_from_a, &r, &j)) {
        continue;
      }
      jtj += j.transpose() * j;
      jtr += j.transpose() * r;
      cost += r.squaredNorm();
      ++used;
    }
    if (it == iterations || used < 2) break;
    const Eigen::Vector3d step = -jtj.ldlt().solve(jtr);
    if (!step.allFinite()) break;
    b_from_a = SO3d::Exp(step) * b_from_a;
    if (step.norm() < 1e-10) {
      iterations = it + 1;  // One more pass for the final J^T J and cost.
    }
  }
  const double variance = used > 2 ? cost / (2.0 * used - 3.0) : 0.0;
  *covariance = variance * jtj.inverse();
  return b_from_a;
}

ModelFit FitRotation(const std::vector<Match>& matches, const PinholeCamera& camera,
                     const PairwiseRotationOptions& options, std::mt19937* rng) {
  ModelFit fit;
  const int n = static_cast<int>(matches.size());
  const double threshold_sq = options.ransac_threshold_px * options.ransac_threshold_px;
  std::uniform_int_distribution<int> pick(0, n - 1);
  size_t best_count = 0;
  SO3d best;
  int needed = options.max_rotation_ransac_iterations;
  for (int it = 0; it < std::min(needed, options.max_rotation_ransac_iterations); ++it) {
    const int first = pick(*rng);
    const int second = pick(*rng);
    if (first == second) continue;
    const Match& p = matches[first];
    const Match& q = matches[second];
    // Nearly parallel rays fix no rotation about them.
    if (p.ray_a.cross(q.ray_a).norm() < 0.02 || p.ray_b.cross(q.ray_b).norm() < 0.02) continue;
    const SO3d candidate = AlignRays(p.ray_b * p.ray_a.transpose() + q.ray_b * q.ray_a.transpose());
    size_t count = 0;
    for (const Match& m : matches) {
      count += TransferErrorSq(camera, m.ray_a, m.pixel_b, candidate) < threshold_sq ? 1 : 0;
    }
    if (count > best_count) {
      best_count = count;
      best = candidate;
      const double inlier_ratio = static_cast<double>(count) / n;
      const double miss = 1.0 - inlier_ratio * inlier_ratio;
      needed = miss <= 0.0 ? 0
                           : static_cast<int>(std::ceil(std::log(1.0 - options.ransac_confidence) /
                                                        std::log(std::max(miss, 1e-12))));
    }
  }
  if (best_count < 2) return fit;
  // Refine on the inliers, re-select, refine again.
  Eigen::Matrix3d covariance;
  fit.b_from_a = best;
  for (int round = 0; round < 2; ++round) {
    fit.inliers = RotationInliers(matches, camera, fit.b_from_a, threshold_sq);
    if (fit.inliers.size() < 3) return fit;
    fit.b_from_a = RefineRotation(matches, fit.inliers, camera, fit.b_from_a,
                                  options.refine_iterations, &covariance);
  }
  fit.inliers = RotationInliers(matches, camera, fit.b_from_a, threshold_sq);
  fit.sigma_deg = RmsAngleDeg(covariance);
  fit.ok = true;
  return fit;
}

// --- Essential model -----------------------------------------------------

double MeanFocal(const PinholeCamera& camera) { return 0.5 * (camera.fx() + camera.fy()); }

std::vector<int> EssentialInliers(const std::vector<Match>& matches, const SO3d& b_from_a,
                                  const Eigen::Vector3d& translation, double threshold) {
  std::vector<int> inliers;
  const Eigen::Matrix<double, 3, 2> basis = TangentBasis(translation);
  for (size_t m = 0; m < matches.size(); ++m) {
    const double s = internal::SampsonResidual(matches[m].x_a, matches[m].x_b, b_from_a,
                                               translation, basis, nullptr);
    if (std::abs(s) < threshold) inliers.push_back(static_cast<int>(m));
  }
  return inliers;
}

ModelFit FitEssential(const std::vector<Match>& matches, const PinholeCamera& camera,
                      const PairwiseRotationOptions& options) {
  ModelFit fit;
  const int n = static_cast<int>(matches.size());
  const double focal = MeanFocal(camera);
  std::vector<cv::Point2d> points_a(n), points_b(n);
  for (int m = 0; m < n; ++m) {
    points_a[m] = cv::Point2d(matches[m].x_a.x(), matches[m].x_a.y());
    points_b[m] = cv::Point2d(matches[m].x_b.x(), matches[m].x_b.y());
  }
  const cv::Mat identity = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat mask;
  // USAC (OpenCV's universal RANSAC with local optimisation) finds the same
  // model about three times faster than cv::RANSAC here.
  const cv::Mat essentials = cv::findEssentialMat(
      points_a, points_b, identity, cv::USAC_DEFAULT, options.ransac_confidence,
      options.ransac_threshold_px / focal, options.max_ransac_iterations, mask);
  if (essentials.empty() || essentials.rows < 3) return fit;
  cv::Mat rotation_cv, translation_cv;
  const cv::Mat essential = essentials.rowRange(0, 3).clone();
  // Depths are in units of the baseline: with a few centimetres of it the
  // scene lies hundreds of units away, beyond recoverPose's default limit of
  // 50 for counting a point, hence the large one.
  constexpr double kMaxDepthInBaselines = 1e6;
  if (cv::recoverPose(essential, points_a, points_b, identity, rotation_cv, translation_cv,
                      kMaxDepthInBaselines, mask) < 3) {
    return fit;
  }
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(rotation_cv, rotation);
  cv::cv2eigen(translation_cv, translation);
  fit.b_from_a = SO3d::FromMatrix(rotation);
  fit.translation = translation.normalized();

  // Gauss-Newton on the Sampson distances of the inliers, twice re-selected.
  const double threshold = options.ransac_threshold_px / focal;
  Eigen::Matrix<double, 5, 5> jtj = Eigen::Matrix<double, 5, 5>::Identity();
  double cost = 0.0;
  int used = 0;
  for (int round = 0; round < 2; ++round) {
    fit.inliers = EssentialInliers(matches, fit.b_from_a, fit.translation, threshold);
    if (fit.inliers.size() < 6) return fit;
    for (int it = 0; it <= options.refine_iterations; ++it) {
      const Eigen::Matrix<double, 3, 2> basis = TangentBasis(fit.translation);
      jtj.setZero();
      Eigen::Matrix<double, 5, 1> jtr = Eigen::Matrix<double, 5, 1>::Zero();
      cost = 0.0;
      used = 0;
      for (int m : fit.inliers) {
        Eigen::Matrix<double, 1, 5> j;
        const double r = internal::SampsonResidual(matches[m].x_a, matches[m].x_b, fit.b_from_a,
                                                   fit.translation, basis, &j);
        jtj += j.transpose() * j;
        jtr += j.transpose() * r;
        cost += r * r;
        ++used;
      }
      if (it == options.refine_iterations) break;
      // A little damping: t is unobservable when the baseline is tiny.
      Eigen::Matrix<double, 5, 5> damped = jtj;
      damped.diagonal() *= 1.0 + 1e-6;
      damped.diagonal().array() += 1e-12;
      const Eigen::Matrix<double, 5, 1> step = -damped.ldlt().solve(jtr);
      if (!step.allFinite()) break;
      fit.b_from_a = SO3d::Exp(step.head<3>()) * fit.b_from_a;
      fit.translation = (fit.translation + basis * step.tail<2>()).normalized();
      if (step.norm() < 1e-10) it = options.refine_iterations - 1;
    }
  }
  fit.inliers = EssentialInliers(matches, fit.b_from_a, fit.translation, threshold);
  const double variance = used > 5 ? cost / (used - 5.0) : 0.0;
  Eigen::Matrix<double, 5, 5> damped = jtj;
  damped.diagonal().array() += 1e-12;
  const Eigen::Matrix<double, 5, 5> covariance = variance * damped.inverse();
  fit.sigma_deg = RmsAngleDeg(covariance.topLeftCorner<3, 3>());
  fit.ok = true;
  return fit;
}

std::vector<Match> MatchFeatures(const PairwiseFeatures& a, const PairwiseFeatures& b,
                                 const PinholeCamera& camera,
                                 const PairwiseRotationOptions& options) {
  std::vector<Match> matches;
  if (a.descriptors.rows < 2 || b.descriptors.rows < 2) return matches;
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(a.descriptors, b.descriptors, knn, 2);
  // One-to-one: the best query for each train keypoint.
  std::vector<int> best_query(b.descriptors.rows, -1);
  std::vector<float> best_distance(b.descriptors.rows, std::numeric_limits<float>::infinity());
  for (const std::vector<cv::DMatch>& pair : knn) {
    if (pair.size() < 2) continue;
    const cv::DMatch& best = pair[0];
    if (best.distance > options.max_descriptor_distance ||
        best.distance > options.max_ratio * pair[1].distance) {
      continue;
    }
    if (best.distance < best_distance[best.trainIdx]) {
      best_distance[best.trainIdx] = best.distance;
      best_query[best.trainIdx] = best.queryIdx;
    }
  }
  for (int train = 0; train < b.descriptors.rows; ++train) {
    if (best_query[train] < 0) continue;
    Match match;
    const cv::Point2f& pa = a.keypoints[best_query[train]].pt;
    const cv::Point2f& pb = b.keypoints[train].pt;
    match.pixel_a = Eigen::Vector2d(pa.x, pa.y);
    match.pixel_b = Eigen::Vector2d(pb.x, pb.y);
    camera.Unproject(match.pixel_a, &match.ray_a);
    camera.Unproject(match.pixel_b, &match.ray_b);
    match.x_a = match.ray_a / match.ray_a.z();
    match.x_b = match.ray_b / match.ray_b.z();
    matches.push_back(match);
  }
  return matches;
}

}  // namespace

Status PairwiseRotationOptions::Validate() const {
  if (max_features < 10) return InvalidArgumentError("max_features must be >= 10");
  if (pyramid_levels < 1) return InvalidArgumentError("pyramid_levels must be >= 1");
  if (!(pyramid_scale > 1.0)) return InvalidArgumentError("pyramid_scale must be > 1");
  if (fast_threshold < 1) return InvalidArgumentError("fast_threshold must be >= 1");
  if (!(max_ratio > 0.0 && max_ratio <= 1.0))
    return InvalidArgumentError("max_ratio must be in (0, 1]");
  if (max_descriptor_distance < 1)
    return InvalidArgumentError("max_descriptor_distance must be >= 1");
  if (!(ransac_threshold_px > 0.0))
    return InvalidArgumentError("ransac_threshold_px must be positive");
  if (!(ransac_confidence > 0.0 && ransac_confidence < 1.0)) {
    return InvalidArgumentError("ransac_confidence must be in (0, 1)");
  }
  if (max_ransac_iterations < 1) return InvalidArgumentError("max_ransac_iterations must be >= 1");
  if (max_rotation_ransac_iterations < 1) {
    return InvalidArgumentError("max_rotation_ransac_iterations must be >= 1");
  }
  if (!(min_rotation_inlier_ratio > 0.0 && min_rotation_inlier_ratio <= 1.0)) {
    return InvalidArgumentError("min_rotation_inlier_ratio must be in (0, 1]");
  }
  if (refine_iterations < 0) return InvalidArgumentError("refine_iterations must be >= 0");
  if (min_inliers < 6)
    return InvalidArgumentError("min_inliers must be >= 6 (the five-point model needs them)");
  if (min_matches < min_inliers) return InvalidArgumentError("min_matches must be >= min_inliers");
  return Status::Ok();
}

Status RotationCheckOptions::Validate() const {
  const auto fail = [](const char* message) {
    return InvalidArgumentError(std::string("rotation check: ") + message);
  };
  if (!(max_disagreement_deg > 0.0)) return fail("max_disagreement_deg must be > 0");
  if (min_inliers < 5) return fail("min_inliers must be >= 5");
  if (!(max_sigma_deg > 0.0)) return fail("max_sigma_deg must be > 0");
  if (!(min_disagreement_sigmas >= 0.0)) return fail("min_disagreement_sigmas must be >= 0");
  if (!(max_checked_inlier_ratio >= 0.0)) return fail("max_checked_inlier_ratio must be >= 0");
  if (!(max_posed_inlier_ratio >= 0.0)) return fail("max_posed_inlier_ratio must be >= 0");
  if (min_posed_inliers < 0) return fail("min_posed_inliers must be >= 0");
  return pairwise.Validate();
}

namespace {

// The essential inliers of the matches with the rotation held at `b_from_a`
// and the translation direction fitted (Gauss-Newton on the Sampson
// distances of the inliers, re-selected), from the best of a few starts.
int InliersAtRotation(const std::vector<Match>& matches, const PinholeCamera& camera,
                      const SO3d& b_from_a, const std::vector<Eigen::Vector3d>& starts,
                      const PairwiseRotationOptions& options) {
  const double threshold = options.ransac_threshold_px / MeanFocal(camera);
  int best = 0;
  for (const Eigen::Vector3d& start : starts) {
    Eigen::Vector3d translation = start.normalized();
    for (int round = 0; round < 3; ++round) {
      const std::vector<int> inliers = EssentialInliers(matches, b_from_a, translation, threshold);
      if (inliers.size() < 6) break;
      for (int it = 0; it < options.refine_iterations; ++it) {
        const Eigen::Matrix<double, 3, 2> basis = TangentBasis(translation);
        Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
        Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
        for (int m : inliers) {
          Eigen::Matrix<double, 1, 5> j;
          const double r = internal::SampsonResidual(matches[m].x_a, matches[m].x_b, b_from_a,
                                                     translation, basis, &j);
          jtj += j.tail<2>().transpose() * j.tail<2>();
          jtr += j.tail<2>().transpose() * r;
        }
        jtj.diagonal().array() += 1e-12;
        const Eigen::Vector2d step = -jtj.ldlt().solve(jtr);
        if (!step.allFinite()) break;
        translation = (translation + basis * step).normalized();
        if (step.norm() < 1e-10) break;
      }
    }
    best = std::max(
        best, static_cast<int>(EssentialInliers(matches, b_from_a, translation, threshold).size()));
  }
  return best;
}

}  // namespace

RotationCheck CheckRotation(const PairwiseFeatures& a, const PairwiseFeatures& b,
                            const PinholeCamera& camera, const SO3d& b_from_a,
                            const RotationCheckOptions& options,
                            const Eigen::Vector3d* translation_hint) {
  RotationCheck check;
  const StatusOr<PairwiseRotation> measured =
      EstimatePairwiseRotation(a, b, camera, options.pairwise);
  if (!measured.ok()) return check;
  check.measured = true;
  check.rotation = *measured;
  check.disagreement_deg = AngularDistance(measured->b_from_a, b_from_a) * 180.0 / M_PI;
  check.replace = check.disagreement_deg > options.max_disagreement_deg &&
                  check.disagreement_deg > options.min_disagreement_sigmas * measured->sigma_deg &&
                  measured->inliers >= options.min_inliers &&
                  measured->sigma_deg <= options.max_sigma_deg;
  if (check.replace && measured->model == PairwiseRotation::Model::kEssential) {
    const std::vector<Match> matches = MatchFeatures(a, b, camera, options.pairwise);
    // Does the checked pose, its rotation with its own translation, explain
    // the matches? A tracker that settled on a bent world traded a rotation
    // for a translation (a pitch for a step up or down): the matches fit the
    // checked rotation only with another translation, which the test below
    // would find. When they contradict the pose, the 2D rotation replaces it.
    bool posed_contradicted = false;
    if (translation_hint != nullptr && translation_hint->norm() > 0.0 &&
        options.max_posed_inlier_ratio > 0.0 && measured->inliers >= options.min_posed_inliers) {
      const double threshold = options.pairwise.ransac_threshold_px / MeanFocal(camera);
      check.posed_inliers = static_cast<int>(
          EssentialInliers(matches, b_from_a, translation_hint->normalized(), threshold).size());
      posed_contradicted = check.posed_inliers < options.max_posed_inlier_ratio * measured->inliers;
    }
    if (!posed_contradicted && options.max_checked_inlier_ratio > 0.0) {
      // Do the matches contradict the checked rotation, or does it explain
      // them as well with another translation (the rotation-translation
      // ambiguity of a narrow view)?
      std::vector<Eigen::Vector3d> starts = {measured->translation_direction};
      if (translation_hint != nullptr && translation_hint->norm() > 0.0) {
        starts.push_back(*translation_hint);
      }
      for (int axis = 0; axis < 3; ++axis) {
        starts.push_back(Eigen::Vector3d::Unit(axis));
        starts.push_back(-Eigen::Vector3d::Unit(axis));
      }
      check.checked_inliers =
          InliersAtRotation(matches, camera, b_from_a, starts, options.pairwise);
      if (check.checked_inliers >= options.max_checked_inlier_ratio * measured->inliers) {
        check.replace = false;
      }
    }
  }
  return check;
}

const char* PairwiseModelName(PairwiseRotation::Model model) {
  return model == PairwiseRotation::Model::kEssential ? "essential" : "rotation";
}

PairwiseFeatures ExtractPairwiseFeatures(const cv::Mat& gray,
                                         const PairwiseRotationOptions& options) {
  EGO_CHECK(gray.type() == CV_8UC1);
  PairwiseFeatures features;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(
      options.max_features, static_cast<float>(options.pyramid_scale), options.pyramid_levels, 31,
      0, 2, cv::ORB::HARRIS_SCORE, 31, options.fast_threshold);
  orb->detectAndCompute(gray, cv::noArray(), features.keypoints, features.descriptors);
  return features;
}

StatusOr<PairwiseRotation> EstimatePairwiseRotation(const PairwiseFeatures& a,
                                                    const PairwiseFeatures& b,
                                                    const PinholeCamera& camera,
                                                    const PairwiseRotationOptions& options) {
  if (const Status invalid = options.Validate(); !invalid.ok()) {
    return InvalidArgumentError("pairwise rotation options: " + invalid.message());
  }
  const std::vector<Match> matches = MatchFeatures(a, b, camera, options);
  const int n = static_cast<int>(matches.size());
  if (n < options.min_matches) {
    std::ostringstream message;
    message << "pairwise rotation: " << n << " matches (" << a.keypoints.size() << " and "
            << b.keypoints.size() << " features), need " << options.min_matches;
    return FailedPrecondition(message.str());
  }
  std::mt19937 rng(12345);  // Deterministic: the same pair gives the same answer.
  const ModelFit rotation = FitRotation(matches, camera, options, &rng);
  // The essential cannot win when the rotation-only model already explains
  // the ratio of all matches: skip it (the common case of a small baseline).
  const bool essential_needed =
      !rotation.ok || static_cast<double>(rotation.inliers.size()) <
                          options.min_rotation_inlier_ratio * static_cast<double>(n);
  const ModelFit essential = essential_needed ? FitEssential(matches, camera, options) : ModelFit();
  if (!rotation.ok && !essential.ok) {
    return FailedPrecondition("pairwise rotation: neither model fits the " + std::to_string(n) +
                              " matches");
  }
  // The rotation-only model unless the essential explains clearly more
  // matches (the header).
  const bool use_essential =
      essential.ok && (!rotation.ok || static_cast<double>(rotation.inliers.size()) <
                                           options.min_rotation_inlier_ratio *
                                               static_cast<double>(essential.inliers.size()));
  const ModelFit& chosen = use_essential ? essential : rotation;
  PairwiseRotation result;
  result.b_from_a = chosen.b_from_a;
  result.matches = n;
  result.inliers = static_cast<int>(chosen.inliers.size());
  result.sigma_deg = chosen.sigma_deg;
  result.model =
      use_essential ? PairwiseRotation::Model::kEssential : PairwiseRotation::Model::kHomography;
  if (use_essential) result.translation_direction = essential.translation;
  result.rotation_inliers = static_cast<int>(rotation.inliers.size());
  result.essential_inliers = static_cast<int>(essential.inliers.size());
  if (result.inliers < options.min_inliers) {
    std::ostringstream message;
    message << "pairwise rotation: " << result.inliers << " inliers of " << n << " matches ("
            << PairwiseModelName(result.model) << " model), need " << options.min_inliers;
    return FailedPrecondition(message.str());
  }
  return result;
}

StatusOr<PairwiseRotation> EstimatePairwiseRotation(const cv::Mat& gray_a, const cv::Mat& gray_b,
                                                    const PinholeCamera& camera,
                                                    const PairwiseRotationOptions& options) {
  if (const Status invalid = options.Validate(); !invalid.ok()) {
    return InvalidArgumentError("pairwise rotation options: " + invalid.message());
  }
  for (const cv::Mat* image : {&gray_a, &gray_b}) {
    if (image->type() != CV_8UC1 || image->cols != camera.width() ||
        image->rows != camera.height()) {
      std::ostringstream message;
      message << "pairwise rotation: images must be 8-bit gray of the camera's size "
              << camera.width() << "x" << camera.height() << ", got " << image->cols << "x"
              << image->rows << " with " << image->channels() << " channel(s)";
      return InvalidArgumentError(message.str());
    }
  }
  return EstimatePairwiseRotation(ExtractPairwiseFeatures(gray_a, options),
                                  ExtractPairwiseFeatures(gray_b, options), camera, options);
}

namespace internal {

bool RotationReprojectionResidual(const PinholeCamera& camera, const Eigen::Vector3d& ray_a,
                                  const Eigen::Vector2d& pixel_b, const SO3d& b_from_a,
                                  Eigen::Vector2d* residual,
                                  Eigen::Matrix<double, 2, 3>* d_residual_d_rotation) {
  const Eigen::Vector3d point = b_from_a * ray_a;
  Eigen::Vector2d projected;
  Eigen::Matrix<double, 2, 3> d_pixel_d_point;
  if (!camera.Project(point, &projected, &d_pixel_d_point)) return false;
  *residual = projected - pixel_b;
  if (d_residual_d_rotation) *d_residual_d_rotation = d_pixel_d_point * -SO3d::Hat(point);
  return true;
}

// The derivation (R <- Exp(delta) R, t <- t + B beta; Ra = R x_a, w = x_b x t):
//   e = x_b . (t x Ra),  de/d(delta) = -w^T Hat(Ra),  de/dt = (Ra x x_b)^T
//   u = E x_a = t x Ra,  du/d(delta) = -Hat(t) Hat(Ra),  du/dt = -Hat(Ra)
//   v = E^T x_b = R^T w, dv/d(delta) = R^T Hat(w),      dv/dt = R^T Hat(x_b)
//   s = e / sqrt(q),  q = u1^2 + u2^2 + v1^2 + v2^2,
//   ds = de / sqrt(q) - e dq / (2 q^1.5),  dq = 2 (u1 du1 + u2 du2 + v1 dv1 + v2 dv2).
double SampsonResidual(const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b, const SO3d& b_from_a,
                       const Eigen::Vector3d& translation,
                       const Eigen::Matrix<double, 3, 2>& t_basis,
                       Eigen::Matrix<double, 1, 5>* d_residual_d_params) {
  const Eigen::Matrix3d rotation = b_from_a.matrix();
  const Eigen::Vector3d ra = rotation * x_a;
  const Eigen::Vector3d w = x_b.cross(translation);
  const double e = w.dot(ra);
  const Eigen::Vector3d u = translation.cross(ra);
  const Eigen::Vector3d v = rotation.transpose() * w;
  const double q = u.x() * u.x() + u.y() * u.y() + v.x() * v.x() + v.y() * v.y();
  if (q < 1e-30) {
    if (d_residual_d_params) d_residual_d_params->setZero();
    return 0.0;
  }
  const double root = std::sqrt(q);
  if (d_residual_d_params) {
    Eigen::Matrix<double, 1, 5> de;
    de.head<3>() = -w.transpose() * SO3d::Hat(ra);
    de.tail<2>() = ra.cross(x_b).transpose() * t_basis;
    Eigen::Matrix<double, 3, 5> du, dv;
    du.leftCols<3>() = -SO3d::Hat(translation) * SO3d::Hat(ra);
    du.rightCols<2>() = -SO3d::Hat(ra) * t_basis;
    dv.leftCols<3>() = rotation.transpose() * SO3d::Hat(w);
    dv.rightCols<2>() = rotation.transpose() * SO3d::Hat(x_b) * t_basis;
    const Eigen::Matrix<double, 1, 5> dq =
        2.0 * (u.x() * du.row(0) + u.y() * du.row(1) + v.x() * dv.row(0) + v.y() * dv.row(1));
    *d_residual_d_params = de / root - e * dq / (2.0 * q * root);
  }
  return e / root;
}

}  // namespace internal
}  // namespace ego
