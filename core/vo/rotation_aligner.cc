#include "core/vo/rotation_aligner.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ego {
namespace {

struct Sample {
  Eigen::Vector3d ray;  // K^-1 (u, v, 1)^T at the level.
  double intensity;
};

// Textured pixels of a previous-frame level on a grid whose step keeps the
// count near the cap, so that the points cover the whole image.
std::vector<Sample> SelectPixels(const ImageLevel& level, const RotationAlignerOptions& options) {
  const cv::Mat& grad_sq = level.grad_sq;
  const float threshold = options.min_gradient * options.min_gradient;
  int candidates = 0;
  for (int v = 2; v < grad_sq.rows - 2; ++v) {
    const float* row = grad_sq.ptr<float>(v);
    for (int u = 2; u < grad_sq.cols - 2; ++u) candidates += row[u] > threshold ? 1 : 0;
  }
  const int step = std::max(
      1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(candidates) /
                                              std::max(1, options.max_points_per_level)))));
  const PinholeCamera& camera = level.camera;
  std::vector<Sample> samples;
  for (int v = 2; v < grad_sq.rows - 2; v += step) {
    const float* row = grad_sq.ptr<float>(v);
    const float* intensity = level.intensity.ptr<float>(v);
    for (int u = 2; u < grad_sq.cols - 2; u += step) {
      if (row[u] <= threshold) continue;
      samples.push_back(
          {Eigen::Vector3d((u - camera.cx()) / camera.fx(), (v - camera.cy()) / camera.fy(), 1.0),
           intensity[u]});
    }
  }
  return samples;
}

}  // namespace

Status RotationAlignerOptions::Validate() const {
  const auto fail = [](const char* message) {
    return InvalidArgumentError(std::string("rotation aligner: ") + message);
  };
  if (finest_level < 0) return fail("finest_level must be >= 0");
  if (coarsest_level < finest_level) return fail("coarsest_level must be >= finest_level");
  if (max_points_per_level < 10) return fail("max_points_per_level must be >= 10");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (min_points < 6) return fail("min_points must be >= 6");
  if (!(huber_threshold > 0.0)) return fail("huber_threshold must be > 0");
  if (!(max_residual_rms > 0.0)) return fail("max_residual_rms must be > 0");
  if (!(min_gradient >= 0.0f)) return fail("min_gradient must be >= 0");
  return Status::Ok();
}

bool RotationWarpResidual(const ImageLevel& current_level, const Eigen::Vector3d& ray_in_previous,
                          double previous_intensity, const SO3d& current_from_previous,
                          double brightness_offset, double* residual,
                          Eigen::Matrix<double, 1, 4>* jacobian) {
  const Eigen::Vector3d point = current_from_previous * ray_in_previous;
  Eigen::Vector2d pixel;
  Eigen::Matrix<double, 2, 3> d_pixel_d_point;
  if (!current_level.camera.Project(point, &pixel, &d_pixel_d_point)) return false;
  const auto u = static_cast<float>(pixel.x());
  const auto v = static_cast<float>(pixel.y());
  if (!InsideImage(current_level.intensity, u, v, 1.0f)) return false;
  *residual =
      InterpolateBilinear(current_level.intensity, u, v) - previous_intensity - brightness_offset;
  if (jacobian != nullptr) {
    const Eigen::RowVector2d gradient(InterpolateBilinear(current_level.grad_x, u, v),
                                      InterpolateBilinear(current_level.grad_y, u, v));
    jacobian->head<3>() = gradient * d_pixel_d_point * (-SO3d::Hat(point));
    (*jacobian)(3) = -1.0;
  }
  return true;
}

RotationAlignment AlignRotation(const ImagePyramid& previous, const ImagePyramid& current,
                                const SO3d& guess, const RotationAlignerOptions& options) {
  RotationAlignment result;
  result.current_from_previous = guess;
  const int coarsest =
      std::min({options.coarsest_level, previous.num_levels() - 1, current.num_levels() - 1});
  const int finest = std::min(options.finest_level, coarsest);
  SO3d rotation = guess;
  double offset = 0.0;
  for (int l = coarsest; l >= finest; --l) {
    const std::vector<Sample> samples = SelectPixels(previous.level(l), options);
    const ImageLevel& level = current.level(l);
    if (static_cast<int>(samples.size()) < options.min_points) {
      result.message = "level " + std::to_string(l) + ": too little texture";
      return result;
    }
    double last_cost = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
      Eigen::Matrix4d hessian = Eigen::Matrix4d::Zero();
      Eigen::Vector4d gradient = Eigen::Vector4d::Zero();
      double cost = 0.0;
      double squared = 0.0;
      int inside = 0;
      for (const Sample& sample : samples) {
        double r = 0.0;
        Eigen::Matrix<double, 1, 4> jacobian;
        if (!RotationWarpResidual(level, sample.ray, sample.intensity, rotation, offset, &r,
                                  &jacobian)) {
          continue;
        }
        const double k = options.huber_threshold;
        const double abs_r = std::abs(r);
        const double weight = abs_r <= k ? 1.0 : k / abs_r;
        hessian.noalias() += weight * jacobian.transpose() * jacobian;
        gradient.noalias() += weight * jacobian.transpose() * r;
        cost += abs_r <= k ? r * r : 2.0 * k * abs_r - k * k;
        squared += r * r;
        ++inside;
      }
      if (inside < options.min_points) {
        result.message = "level " + std::to_string(l) + ": only " + std::to_string(inside) +
                         " pixels stay in the frame";
        return result;
      }
      result.num_points = inside;
      result.residual_rms = std::sqrt(squared / inside);
      cost /= inside;
      hessian.diagonal() *= 1.0 + 1e-4;  // A touch of damping for flat textures.
      const Eigen::Vector4d step = hessian.ldlt().solve(-gradient);
      if (!step.allFinite()) {
        result.message = "level " + std::to_string(l) + ": degenerate normal equations";
        return result;
      }
      rotation = SO3d::Exp(step.head<3>()) * rotation;
      offset += step(3);
      const bool small = step.head<3>().norm() < 1e-5 || cost > last_cost * 0.9999;
      last_cost = cost;
      if (small) break;
    }
  }
  result.current_from_previous = rotation;
  result.brightness_offset = offset;
  if (result.residual_rms > options.max_residual_rms) {
    result.message = "residual " + std::to_string(result.residual_rms) + " too large";
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace ego
