#include "core/vo/ground_plane.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/base/math.h"

namespace ego {

Status GroundPlaneOptions::Validate() const {
  if (!(min_ray_below_deg >= 0.0 && min_ray_below_deg < 90.0)) {
    return InvalidArgumentError("ground min_ray_below_deg must be in [0, 90)");
  }
  if (!(max_relative_sigma > 0.0))
    return InvalidArgumentError("ground max_relative_sigma must be > 0");
  if (!(max_normal_angle_deg > 0.0 && max_normal_angle_deg < 90.0)) {
    return InvalidArgumentError("ground max_normal_angle_deg must be in (0, 90)");
  }
  if (!(inlier_relative > 0.0 && inlier_relative < 1.0)) {
    return InvalidArgumentError("ground inlier_relative must be in (0, 1)");
  }
  if (!(below_penalty >= 0.0)) return InvalidArgumentError("ground below_penalty must be >= 0");
  if (ransac_iterations < 1) return InvalidArgumentError("ground ransac_iterations must be >= 1");
  if (min_inliers < 3) return InvalidArgumentError("ground min_inliers must be >= 3");
  if (!(min_inlier_fraction >= 0.0 && min_inlier_fraction <= 1.0)) {
    return InvalidArgumentError("ground min_inlier_fraction must be in [0, 1]");
  }
  if (max_points < 3) return InvalidArgumentError("ground max_points must be >= 3");
  return Status::Ok();
}

namespace {

struct PlaneScore {
  int inliers = 0;
  int below = 0;
  double score = -1e300;
};

PlaneScore ScorePlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal,
                      double height, double inlier_relative, double below_penalty) {
  PlaneScore score;
  const double tolerance = inlier_relative * height;
  for (const Eigen::Vector3d& p : points) {
    const double distance = normal.dot(p) - height;
    if (std::abs(distance) <= tolerance) {
      ++score.inliers;
    } else if (distance > tolerance) {
      ++score.below;
    }
  }
  score.score = score.inliers - below_penalty * score.below;
  return score;
}

}  // namespace

std::optional<GroundPlane> FitGroundPlane(const DepthMap& depth, const PinholeCamera& camera,
                                          const Eigen::Vector3d& down_in_cam,
                                          const GroundPlaneOptions& options, uint64_t seed) {
  if (depth.empty() || down_in_cam.norm() <= 0.0) return std::nullopt;
  const Eigen::Vector3d down = down_in_cam.normalized();
  const double min_sin_below = std::sin(DegToRad(options.min_ray_below_deg));
  const double max_relative_variance = options.max_relative_sigma * options.max_relative_sigma;
  std::vector<Eigen::Vector3d> points;
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      const DepthHypothesis& h = depth.at(x, y);
      if (!h.valid || h.from_prior) continue;
      const double d = h.inverse_depth_smoothed;
      if (!(d > 0.0) || h.variance_smoothed > max_relative_variance * d * d) continue;
      const Eigen::Vector3d ray((x - camera.cx()) / camera.fx(), (y - camera.cy()) / camera.fy(),
                                1.0);
      if (down.dot(ray.normalized()) < min_sin_below) continue;
      points.push_back(ray / d);
    }
  }
  const int candidates = static_cast<int>(points.size());
  if (candidates < options.min_inliers) return std::nullopt;
  std::mt19937_64 random(seed);
  if (candidates > options.max_points) {
    std::shuffle(points.begin(), points.end(), random);
    points.resize(static_cast<size_t>(options.max_points));
  }
  const double min_normal_cos = std::cos(DegToRad(options.max_normal_angle_deg));
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  Eigen::Vector3d best_normal = down;
  double best_height = 0.0;
  PlaneScore best;
  for (int iteration = 0; iteration < options.ransac_iterations; ++iteration) {
    const Eigen::Vector3d& a = points[pick(random)];
    const Eigen::Vector3d& b = points[pick(random)];
    const Eigen::Vector3d& c = points[pick(random)];
    Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-12) continue;
    normal.normalize();
    if (normal.dot(down) < 0.0) normal = -normal;
    if (normal.dot(down) < min_normal_cos) continue;
    const double height = normal.dot(a);
    if (!(height > 0.0)) continue;
    const PlaneScore score =
        ScorePlane(points, normal, height, options.inlier_relative, options.below_penalty);
    if (score.score > best.score) {
      best = score;
      best_normal = normal;
      best_height = height;
    }
  }
  if (best.inliers < options.min_inliers) return std::nullopt;
  // Least squares over the inliers: the plane through their centroid normal
  // to the direction of least scatter; twice, the inliers taken anew.
  for (int round = 0; round < 2; ++round) {
    const double tolerance = options.inlier_relative * best_height;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    int count = 0;
    for (const Eigen::Vector3d& p : points) {
      if (std::abs(best_normal.dot(p) - best_height) <= tolerance) {
        centroid += p;
        ++count;
      }
    }
    if (count < options.min_inliers) return std::nullopt;
    centroid /= count;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) {
      if (std::abs(best_normal.dot(p) - best_height) <= tolerance) {
        scatter += (p - centroid) * (p - centroid).transpose();
      }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    Eigen::Vector3d normal = solver.eigenvectors().col(0);
    if (normal.dot(down) < 0.0) normal = -normal;
    if (normal.dot(down) < min_normal_cos) return std::nullopt;
    const double height = normal.dot(centroid);
    if (!(height > 0.0)) return std::nullopt;
    best_normal = normal;
    best_height = height;
  }
  const PlaneScore final_score =
      ScorePlane(points, best_normal, best_height, options.inlier_relative, options.below_penalty);
  if (final_score.inliers < options.min_inliers ||
      final_score.inliers < options.min_inlier_fraction * static_cast<double>(points.size())) {
    return std::nullopt;
  }
  GroundPlane plane;
  plane.normal_in_cam = best_normal;
  plane.height = best_height;
  plane.inliers = final_score.inliers;
  plane.candidates = candidates;
  return plane;
}

SO3d FloorTiltCorrection(const Eigen::Vector3d& measured_down,
                         const Eigen::Vector3d& reference_down, double gain, double deadband_rad,
                         double max_angle_rad) {
  const Eigen::Vector3d measured = measured_down.normalized();
  const Eigen::Vector3d reference = reference_down.normalized();
  const Eigen::Vector3d axis = measured.cross(reference);
  const double angle = std::atan2(axis.norm(), measured.dot(reference));
  if (!(angle <= max_angle_rad) || !(angle > deadband_rad) || axis.norm() < 1e-12) return SO3d();
  return SO3d::Exp(gain * (angle - deadband_rad) * axis.normalized());
}

Status FloorTiltOptions::Validate() const {
  if (reference_floors < 1)
    return InvalidArgumentError("ground tilt: reference_floors must be >= 1");
  if (confirm_floors < 1) return InvalidArgumentError("ground tilt: confirm_floors must be >= 1");
  if (confirm_small < 1) return InvalidArgumentError("ground tilt: confirm_small must be >= 1");
  if (!(gain > 0.0 && gain <= 1.0))
    return InvalidArgumentError("ground tilt: gain must be in (0, 1]");
  if (!(deadband_deg >= 0.0)) return InvalidArgumentError("ground tilt: deadband_deg must be >= 0");
  if (!(max_deg > deadband_deg)) {
    return InvalidArgumentError("ground tilt: max_deg must be above deadband_deg");
  }
  if (!(agree_deg > 0.0)) return InvalidArgumentError("ground tilt: agree_deg must be > 0");
  if (!(confirmed_max_deg >= 0.0 && confirmed_max_deg < 90.0)) {
    return InvalidArgumentError("ground tilt: confirmed_max_deg must be in [0, 90)");
  }
  return Status::Ok();
}

namespace {
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}
}  // namespace

SO3d FloorTiltTracker::Update(const Eigen::Vector3d& floor_down) {
  constexpr double kRad = DegToRad(1.0);
  last_measured_turn_.reset();
  if (reference_count_ < options_.reference_floors) {
    reference_ += floor_down.normalized();
    ++reference_count_;
    return SO3d();
  }
  const double angle = AngleBetween(floor_down, reference_);
  last_angle_deg_ = angle / kRad;
  const double max_angle =
      gate_.Update(angle, AngleBetween(floor_down, last_off_) <= options_.agree_deg * kRad);
  if (gate_.run() > 0) last_off_ = floor_down;
  if (angle <= max_angle) {
    last_measured_turn_ = FloorTiltCorrection(floor_down, reference_, 1.0, 0.0, max_angle);
  }
  const bool beyond = angle > options_.deadband_deg * kRad;
  const bool agrees = AngleBetween(floor_down, last_beyond_) <= options_.agree_deg * kRad;
  beyond_run_ = !beyond ? 0 : (beyond_run_ > 0 && agrees ? beyond_run_ + 1 : 1);
  if (beyond) last_beyond_ = floor_down;
  const SO3d correction = beyond_run_ < options_.confirm_small
                              ? SO3d()
                              : FloorTiltCorrection(floor_down, reference_, options_.gain,
                                                    options_.deadband_deg * kRad, max_angle);
  // The next floor is measured in the corrected world.
  last_off_ = correction.matrix() * last_off_;
  last_beyond_ = correction.matrix() * last_beyond_;
  return correction;
}

}  // namespace ego
