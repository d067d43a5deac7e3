#pragma once

#include <Eigen/Core>

#include <string>

#include "core/base/status.h"
#include "core/geometry/so3.h"
#include "core/image/image_pyramid.h"

namespace ego {

// Depth-free rotation between two consecutive frames by direct image
// alignment: a "visual gyroscope" that predicts the pose for the tracker
// when the head turns fast and the constant-velocity guess is off by
// degrees (a glance that starts or stops within a frame or two).
//
// Between frames 1/30 s apart the camera moves a few centimetres while the
// scene is metres away, so the image motion is almost all rotation: with
// R = current_from_previous, a previous-frame pixel x with unit ray
// q = K^-1 (u, v, 1)^T lands at x' = pi(K R q), independent of depth. The
// residual, with an additive brightness offset b (exposure changes slowly),
//
//   r = I_cur(pi(K R q)) - I_prev(x) - b,
//
// is minimised over the left perturbation R <- Exp(delta) R:
//
//   dr/d(delta) = g^T * dpi/dp * (-Hat(p)),   p = R q,   g = grad I_cur(x'),
//   dr/db = -1,
//
// by iteratively reweighted Gauss-Newton with Huber weights on a subset of
// textured previous-frame pixels, coarse to fine over the pyramid (stopping
// at a coarse level: the result is a prediction, which the SE(3) tracker
// refines). Parallax from the translation is the model's error; it is small
// at the levels used.
struct RotationAlignerOptions {
  int coarsest_level = 4;
  int finest_level = 2;
  int max_points_per_level = 1500;  // Pixels used at most, spread over the image.
  float min_gradient = 6.0f;        // [grey levels / pixel] at the level.
  int max_iterations = 12;          // Gauss-Newton steps per level at most.
  double huber_threshold = 10.0;    // [grey levels].
  // Fails when fewer pixels than this stay inside the current frame.
  int min_points = 60;
  // ... or when the final RMS residual is above this [grey levels].
  double max_residual_rms = 25.0;
  Status Validate() const;
};

struct RotationAlignment {
  bool ok = false;
  SO3d current_from_previous;
  double brightness_offset = 0.0;  // b [grey levels].
  double residual_rms = 0.0;       // At the finest level used [grey levels].
  int num_points = 0;              // Inside at the finest level used.
  std::string message;             // Why it failed.
};

// Aligns `current` to `previous` (pyramids of one camera) from the guess.
RotationAlignment AlignRotation(const ImagePyramid& previous, const ImagePyramid& current,
                                const SO3d& guess, const RotationAlignerOptions& options = {});

// The residual above and its 1x4 Jacobian (delta, b), for one previous-frame
// ray; false when the pixel falls outside `current_level`. Exposed for the
// numeric check of the Jacobian.
bool RotationWarpResidual(const ImageLevel& current_level, const Eigen::Vector3d& ray_in_previous,
                          double previous_intensity, const SO3d& current_from_previous,
                          double brightness_offset, double* residual,
                          Eigen::Matrix<double, 1, 4>* jacobian);

}  // namespace ego
