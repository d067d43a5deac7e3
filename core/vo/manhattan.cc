#include "core/vo/manhattan.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/base/math.h"

namespace ego {
namespace {

constexpr double kRad = DegToRad(1.0);

// The 24 proper rotations that permute and flip the coordinate axes.
const std::vector<Eigen::Matrix3d>& AxisSymmetries() {
  static const std::vector<Eigen::Matrix3d> symmetries = [] {
    std::vector<Eigen::Matrix3d> all;
    const int permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                    {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : permutations) {
      for (int signs = 0; signs < 8; ++signs) {
        Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
        for (int c = 0; c < 3; ++c) m(p[c], c) = (signs >> c) & 1 ? -1.0 : 1.0;
        if (m.determinant() > 0.0) all.push_back(m);
      }
    }
    return all;
  }();
  return symmetries;
}

// The rotation nearest to `m` (chordal mean of rotations summed into m).
Eigen::Matrix3d ProjectToRotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() > 0.0 ? 1.0 : -1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

// The axis of `frame` nearest to the edge's plane, within `gate` (sine).
int NearestAxis(const Eigen::Matrix3d& frame, const Eigen::Vector3d& normal, double gate,
                double* residual) {
  int best = -1;
  double best_abs = gate;
  for (int k = 0; k < 3; ++k) {
    const double r = normal.dot(frame.col(k));
    if (std::abs(r) < best_abs) {
      best_abs = std::abs(r);
      best = k;
      *residual = r;
    }
  }
  return best;
}

}  // namespace

Status ManhattanOptions::Validate() const {
  const auto fail = [](const char* message) {
    return InvalidArgumentError(std::string("manhattan: ") + message);
  };
  if (!(detect_scale > 0.0 && detect_scale <= 1.0)) return fail("detect_scale must be in (0, 1]");
  if (!(min_length_px > 0.0)) return fail("min_length_px must be > 0");
  if (max_lines < 3) return fail("max_lines must be >= 3");
  if (ransac_iterations < 1) return fail("ransac_iterations must be >= 1");
  if (!(ransac_inlier_deg > 0.0)) return fail("ransac_inlier_deg must be > 0");
  if (!(inlier_deg > 0.0)) return fail("inlier_deg must be > 0");
  if (min_lines_per_axis < 2) return fail("min_lines_per_axis must be >= 2");
  if (!(max_sigma_deg > 0.0)) return fail("max_sigma_deg must be > 0");
  return Status::Ok();
}

Status ManhattanCorrectionOptions::Validate() const {
  const auto fail = [](const char* message) {
    return InvalidArgumentError(std::string("manhattan correction: ") + message);
  };
  if (reference_keyframes < 1) return fail("reference_keyframes must be >= 1");
  if (!(gain > 0.0 && gain <= 1.0)) return fail("gain must be in (0, 1]");
  if (!(deadband_deg >= 0.0)) return fail("deadband_deg must be >= 0");
  if (!(max_deg > 0.0)) return fail("max_deg must be > 0");
  if (confirm_keyframes < 1) return fail("confirm_keyframes must be >= 1");
  if (!(agree_deg > 0.0)) return fail("agree_deg must be > 0");
  if (!(confirmed_max_deg >= 0.0)) return fail("confirmed_max_deg must be >= 0");
  return Status::Ok();
}

std::vector<LineObservation> DetectLines(const cv::Mat& gray, const PinholeCamera& camera,
                                         const ManhattanOptions& options) {
  std::vector<LineObservation> lines;
  if (gray.empty() || gray.type() != CV_8UC1) return lines;
  cv::Mat small;
  if (options.detect_scale < 1.0) {
    cv::resize(gray, small, cv::Size(), options.detect_scale, options.detect_scale, cv::INTER_AREA);
  } else {
    small = gray;
  }
  const cv::Ptr<cv::LineSegmentDetector> detector =
      cv::createLineSegmentDetector(cv::LSD_REFINE_NONE);
  std::vector<cv::Vec4f> segments;
  detector->detect(small, segments);
  // Pixel centres: x_full + 0.5 = (x_small + 0.5) / scale.
  const double scale = static_cast<double>(gray.cols) / small.cols;
  const auto ray = [&](double x, double y) {
    const double u = (x + 0.5) * scale - 0.5, v = (y + 0.5) * scale - 0.5;
    return Eigen::Vector3d((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy(), 1.0);
  };
  for (const cv::Vec4f& s : segments) {
    const double length = std::hypot(s[2] - s[0], s[3] - s[1]) * scale;
    if (length < options.min_length_px) continue;
    const Eigen::Vector3d n = ray(s[0], s[1]).cross(ray(s[2], s[3]));
    if (n.norm() < 1e-9) continue;
    lines.push_back({n.normalized(), length});
  }
  if (static_cast<int>(lines.size()) > options.max_lines) {
    std::nth_element(lines.begin(), lines.begin() + options.max_lines, lines.end(),
                     [](const LineObservation& a, const LineObservation& b) {
                       return a.length_px > b.length_px;
                     });
    lines.resize(static_cast<size_t>(options.max_lines));
  }
  return lines;
}

double ManhattanResidual(const Eigen::Vector3d& normal, const Eigen::Vector3d& axis,
                         Eigen::RowVector3d* d_residual_d_delta) {
  // axis' = Exp(delta) axis ~ axis + delta x axis, so
  // normal . axis' = normal . axis + delta . (axis x normal).
  if (d_residual_d_delta != nullptr) *d_residual_d_delta = axis.cross(normal).transpose();
  return normal.dot(axis);
}

std::optional<ManhattanFit> RefineManhattanFrame(const std::vector<LineObservation>& lines,
                                                 const SO3d& guess,
                                                 const ManhattanOptions& options) {
  SO3d frame = guess;
  // Wider gates first, so that a guess a few degrees off finds its edges.
  const double gates_deg[] = {4.0 * options.inlier_deg, 2.0 * options.inlier_deg,
                              options.inlier_deg, options.inlier_deg, options.inlier_deg};
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  double weighted_squares = 0.0;
  ManhattanFit fit;
  fit.lines = static_cast<int>(lines.size());
  for (const double gate_deg : gates_deg) {
    const double gate = std::sin(gate_deg * kRad);
    const Eigen::Matrix3d axes = frame.matrix();
    hessian.setZero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    weighted_squares = 0.0;
    double weights = 0.0;
    fit.lines_per_axis = {0, 0, 0};
    for (const LineObservation& line : lines) {
      double r = 0.0;
      const int k = NearestAxis(axes, line.normal, gate, &r);
      if (k < 0) continue;
      Eigen::RowVector3d j;
      ManhattanResidual(line.normal, axes.col(k), &j);
      const double w = line.length_px;
      hessian += w * j.transpose() * j;
      gradient += w * j.transpose() * r;
      weighted_squares += w * r * r;
      weights += w;
      ++fit.lines_per_axis[static_cast<size_t>(k)];
    }
    int axes_seen = 0;
    for (const int n : fit.lines_per_axis) axes_seen += n >= options.min_lines_per_axis ? 1 : 0;
    if (axes_seen < 2 || weights <= 0.0) return std::nullopt;
    // Edges of two axes fix all three angles.
    const Eigen::Vector3d delta = hessian.ldlt().solve(-gradient);
    if (!delta.allFinite()) return std::nullopt;
    frame = SO3d::Exp(delta) * frame;
    fit.residual_deg = std::asin(std::min(1.0, std::sqrt(weighted_squares / weights))) / kRad;
  }
  // Covariance of weighted least squares: the variance per unit weight
  // (sum w r^2 over the degrees of freedom) over the information.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(hessian);
  const double smallest = eigen.eigenvalues()(0);
  const int used = fit.lines_per_axis[0] + fit.lines_per_axis[1] + fit.lines_per_axis[2];
  if (!(smallest > 0.0) || used <= 3) return std::nullopt;
  const double unit_variance = weighted_squares / (used - 3);
  fit.sigma_deg = std::sqrt(unit_variance / smallest) / kRad;
  fit.cam_from_manhattan = frame;
  if (fit.sigma_deg > options.max_sigma_deg) return std::nullopt;
  return fit;
}

std::optional<ManhattanFit> FitManhattanFrame(const std::vector<LineObservation>& lines,
                                              const ManhattanOptions& options, uint64_t seed) {
  const int n = static_cast<int>(lines.size());
  if (n < 2 * options.min_lines_per_axis) return std::nullopt;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  const double gate = std::sin(options.ransac_inlier_deg * kRad);
  double best_score = 0.0;
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  for (int it = 0; it < options.ransac_iterations; ++it) {
    const int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || a == c || b == c) continue;
    // Two edges through one vanishing point: the axis is in both planes.
    Eigen::Vector3d v1 = lines[a].normal.cross(lines[b].normal);
    if (v1.norm() < 0.1) continue;
    v1.normalize();
    // A third through another: perpendicular to the first, in its plane.
    Eigen::Vector3d v2 = v1.cross(lines[c].normal);
    if (v2.norm() < 0.1) continue;
    v2.normalize();
    Eigen::Matrix3d frame;
    frame << v1, v2, v1.cross(v2);
    double score = 0.0;
    std::array<int, 3> per_axis{0, 0, 0};
    for (const LineObservation& line : lines) {
      double r = 0.0;
      const int k = NearestAxis(frame, line.normal, gate, &r);
      if (k < 0) continue;
      score += line.length_px;
      ++per_axis[static_cast<size_t>(k)];
    }
    int axes_seen = 0;
    for (const int count : per_axis) axes_seen += count >= options.min_lines_per_axis ? 1 : 0;
    if (axes_seen >= 2 && score > best_score) {
      best_score = score;
      best = frame;
    }
  }
  if (best_score <= 0.0) return std::nullopt;
  return RefineManhattanFrame(lines, SO3d::FromMatrix(best), options);
}

SO3d NearestManhattanSymmetry(const SO3d& cam_from_manhattan, const SO3d& world_from_cam,
                              const SO3d& world_from_manhattan) {
  const Eigen::Matrix3d measured = world_from_cam.matrix() * cam_from_manhattan.matrix();
  const Eigen::Matrix3d target = world_from_manhattan.matrix();
  double best_trace = -10.0;
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  for (const Eigen::Matrix3d& s : AxisSymmetries()) {
    // trace(target^T measured s) = 1 + 2 cos(angle).
    const double trace = (target.transpose() * measured * s).trace();
    if (trace > best_trace) {
      best_trace = trace;
      best = s;
    }
  }
  return SO3d::FromMatrix(ProjectToRotation(cam_from_manhattan.matrix() * best));
}

std::optional<double> ManhattanTracker::AngleOffDeg(const SO3d& world_from_cam,
                                                    const SO3d& cam_from_manhattan) const {
  if (!has_reference()) return std::nullopt;
  const SO3d aligned = NearestManhattanSymmetry(cam_from_manhattan, world_from_cam, reference_);
  return AngularDistance(reference_ * aligned.inverse(), world_from_cam) / kRad;
}

SO3d ManhattanTracker::Update(const SO3d& world_from_cam, const SO3d& cam_from_manhattan) {
  last_measured_.reset();
  if (reference_count_ < options_.reference_keyframes) {
    const SO3d world_from_manhattan = world_from_cam * cam_from_manhattan;
    if (reference_count_ == 0) first_ = world_from_manhattan;
    const SO3d aligned = NearestManhattanSymmetry(cam_from_manhattan, world_from_cam, first_);
    reference_sum_ += (world_from_cam * aligned).matrix();
    ++reference_count_;
    if (reference_count_ == options_.reference_keyframes) {
      reference_ = SO3d::FromMatrix(ProjectToRotation(reference_sum_));
    }
    return SO3d();
  }
  const SO3d aligned = NearestManhattanSymmetry(cam_from_manhattan, world_from_cam, reference_);
  // The camera's world rotation the edges say, and the turn to it: the
  // estimate's error, which unlike the rotation itself changes only slowly
  // from keyframe to keyframe.
  const SO3d measured = reference_ * aligned.inverse();
  const SO3d error = measured * world_from_cam.inverse();
  const Eigen::Vector3d log = error.Log();
  const double angle = log.norm();
  last_angle_deg_ = angle / kRad;
  const double max_angle =
      gate_.Update(angle, (error * last_off_.inverse()).Log().norm() <= options_.agree_deg * kRad);
  if (gate_.run() > 0) last_off_ = error;
  if (angle <= max_angle) last_measured_ = measured;
  const double deadband = options_.deadband_deg * kRad;
  SO3d correction;
  if (angle > deadband && angle <= max_angle) {
    correction = SO3d::Exp(options_.gain * (angle - deadband) / angle * log);
  }
  // The next keyframe is measured against the corrected estimate.
  last_off_ = last_off_ * correction.inverse();
  return correction;
}

}  // namespace ego
