#pragma once

#include <Eigen/Core>

#include "core/base/check.h"
#include "core/geometry/se3.h"
#include "core/geometry/so3.h"

namespace ego {

// Sim3d: a similarity target_from_source, p_target = s R p_source + t, with
// scale s > 0. Monocular trajectories are known up to such a transform;
// Umeyama alignment (umeyama.h) estimates it.
//
// Tangent ordering (as Sophus): zeta = [rho; phi; sigma] (7), rho the
// translation part, phi the rotation vector (radians), sigma = log(s).
// Perturbations are on the LEFT, `Exp(delta) * target_from_source`.
//
// The math, written once (theta = |phi|, Phi = Hat(phi), K = Phi / theta):
//
//   Exp(zeta) = ( e^sigma, Exp_SO3(phi), W(sigma, phi) rho ),
//     W = integral_0^1 e^(s sigma) Exp_SO3(s phi) ds
//       = A I + S K + (A - C) K^2, with
//     A = integral e^(s sigma)              = (e^sigma - 1) / sigma
//     C = integral e^(s sigma) cos(s theta) = (sigma (e^sigma cos(theta) - 1)
//                                              + theta e^sigma sin(theta)) / (sigma^2 + theta^2)
//     S = integral e^(s sigma) sin(s theta) = (sigma e^sigma sin(theta)
//                                              - theta (e^sigma cos(theta) - 1)) / (sigma^2 +
//                                              theta^2)
//     (the real and imaginary parts of (e^(sigma + i theta) - 1) / (sigma + i theta)).
//     For sigma = 0, W is SO3d::LeftJacobian(phi); for theta -> 0,
//     W = A I + M1 Phi + M2 / 2 Phi^2 with Mk = integral s^k e^(s sigma) ds.
//   Log(s, R, t) = [ W^-1 t; Log_SO3(R); log(s) ].
//
//   Adj(T) = [ s R  Hat(t) R  -t ]
//            [  0      R      0 ]   so that T Exp(zeta) T^-1 = Exp(Adj(T) zeta).
//            [  0      0      1 ]
//
//   Point action Jacobian, left perturbation, at delta = 0:
//     d(Exp(delta) T p)/d(delta) = [ I  -Hat(T p)  T p ]   (3x7).
class Sim3d {
 public:
  using Tangent = Eigen::Matrix<double, 7, 1>;
  using Adjoint = Eigen::Matrix<double, 7, 7>;
  static constexpr int kDoF = 7;

  // The identity.
  Sim3d() : translation_(Eigen::Vector3d::Zero()) {}
  Sim3d(double scale, const SO3d& rotation, const Eigen::Vector3d& translation)
      : scale_(scale), rotation_(rotation), translation_(translation) {
    EGO_CHECK(scale > 0.0 && "Sim3d needs a positive scale");
  }
  // The rigid transform as a similarity of scale 1.
  explicit Sim3d(const SE3d& rigid)
      : rotation_(rigid.rotation()), translation_(rigid.translation()) {}

  static Sim3d Exp(const Tangent& zeta);
  Tangent Log() const;

  // The matrix W(sigma, phi) above, exposed for tests and for Jacobians of
  // callers that optimize over sim(3).
  static Eigen::Matrix3d TranslationJacobianW(double sigma, const Eigen::Vector3d& phi);

  Adjoint Adj() const;

  Sim3d inverse() const {
    const SO3d rotation_inverse = rotation_.inverse();
    const double scale_inverse = 1.0 / scale_;
    return Sim3d(scale_inverse, rotation_inverse,
                 -scale_inverse * (rotation_inverse * translation_));
  }

  // a_from_c = a_from_b * b_from_c.
  Sim3d operator*(const Sim3d& other) const {
    return Sim3d(scale_ * other.scale_, rotation_ * other.rotation_,
                 scale_ * (rotation_ * other.translation_) + translation_);
  }
  Sim3d& operator*=(const Sim3d& other) {
    *this = *this * other;
    return *this;
  }

  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const {
    return scale_ * (rotation_ * point) + translation_;
  }

  // d(Exp(delta) * this * point) / d(delta) at delta = 0, delta = [rho; phi; sigma].
  Eigen::Matrix<double, 3, 7> DActionDLeftPerturbation(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d transformed = *this * point;
    Eigen::Matrix<double, 3, 7> jacobian;
    jacobian.leftCols<3>().setIdentity();
    jacobian.middleCols<3>(3) = -SO3d::Hat(transformed);
    jacobian.col(6) = transformed;
    return jacobian;
  }

  // [s R | t] as a homogeneous 4x4 matrix.
  Eigen::Matrix4d matrix() const;

  double scale() const { return scale_; }
  void set_scale(double scale) {
    EGO_CHECK(scale > 0.0 && "Sim3d needs a positive scale");
    scale_ = scale;
  }
  const SO3d& rotation() const { return rotation_; }
  SO3d& rotation() { return rotation_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  Eigen::Vector3d& translation() { return translation_; }

 private:
  double scale_ = 1.0;
  SO3d rotation_;
  Eigen::Vector3d translation_;
};

}  // namespace ego
