#include "core/geometry/so3.h"

#include <Eigen/SVD>
#include <cmath>

#include "core/base/check.h"

namespace ego {
namespace {

// Below this angle the Jacobian coefficients use their Taylor series: the
// closed forms lose relative precision to cancellation (theta - sin(theta),
// 1/theta^2 - cot(theta/2)/(2 theta)), and the series, carried to theta^6,
// are exact to double precision up to here (next term < 1e-23).
constexpr double kJacobianSeriesAngle = 1e-2;

// Below this angle Exp uses the series of sin(theta/2)/theta to theta^4
// (next term theta^6/322560 < 1e-17 relative), avoiding 0/0 at theta = 0.
constexpr double kExpSeriesAngle = 1e-2;

// Below this |v| Log uses the series of theta/|v|; its error term
// 2 |v|^4 / (5 w^5) is below 1e-20 here.
constexpr double kLogSeriesNorm = 1e-5;

// (1 - cos(theta)) / theta^2, written as 2 sin^2(theta/2) / theta^2 to avoid
// cancellation.
double JlCoefficientA(double theta) {
  const double theta2 = theta * theta;
  if (theta < kJacobianSeriesAngle) {
    return 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0 - theta2 * theta2 * theta2 / 40320.0;
  }
  const double s = std::sin(0.5 * theta);
  return 2.0 * s * s / theta2;
}

// (theta - sin(theta)) / theta^3.
double JlCoefficientB(double theta) {
  const double theta2 = theta * theta;
  if (theta < kJacobianSeriesAngle) {
    return 1.0 / 6.0 - theta2 / 120.0 + theta2 * theta2 / 5040.0 -
           theta2 * theta2 * theta2 / 362880.0;
  }
  return (theta - std::sin(theta)) / (theta2 * theta);
}

// 1/theta^2 - cot(theta/2) / (2 theta), the Phi^2 coefficient of Jl^-1.
double JlInverseCoefficient(double theta) {
  const double theta2 = theta * theta;
  if (theta < kJacobianSeriesAngle) {
    return 1.0 / 12.0 + theta2 / 720.0 + theta2 * theta2 / 30240.0 +
           theta2 * theta2 * theta2 / 1209600.0;
  }
  const double half = 0.5 * theta;
  return 1.0 / theta2 - std::cos(half) / (2.0 * theta * std::sin(half));
}

}  // namespace

SO3d::SO3d(const Eigen::Quaterniond& quaternion) : quaternion_(quaternion) {
  const double norm = quaternion_.norm();
  EGO_CHECK(norm > 1e-12 && "SO3d needs a non-zero quaternion");
  quaternion_.coeffs() /= norm;
}

SO3d SO3d::FromMatrix(const Eigen::Matrix3d& matrix) {
  EGO_CHECK(matrix.determinant() > 0.0 && "SO3d::FromMatrix needs a positive determinant");
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d sign = Eigen::Matrix3d::Identity();
  sign(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d rotation = svd.matrixU() * sign * svd.matrixV().transpose();
  return SO3d(Eigen::Quaterniond(rotation));
}

SO3d SO3d::Exp(const Tangent& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  double real;
  double imag_factor;  // sin(theta/2) / theta
  if (theta < kExpSeriesAngle) {
    const double theta4 = theta2 * theta2;
    real = 1.0 - theta2 / 8.0 + theta4 / 384.0;
    imag_factor = 0.5 - theta2 / 48.0 + theta4 / 3840.0;
  } else {
    real = std::cos(0.5 * theta);
    imag_factor = std::sin(0.5 * theta) / theta;
  }
  return SO3d(Eigen::Quaterniond(real, imag_factor * phi.x(), imag_factor * phi.y(),
                                 imag_factor * phi.z()));
}

SO3d::Tangent SO3d::Log() const {
  // q and -q are the same rotation; w >= 0 picks the angle in [0, pi].
  const double sign = quaternion_.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * quaternion_.w();
  const Eigen::Vector3d v = sign * quaternion_.vec();
  const double squared_n = v.squaredNorm();
  const double n = std::sqrt(squared_n);
  double theta_over_n;
  if (n < kLogSeriesNorm) {
    // Here w = sqrt(1 - n^2) is close to 1, so the divisions are safe.
    theta_over_n = 2.0 / w - 2.0 * squared_n / (3.0 * w * w * w);
  } else {
    theta_over_n = 2.0 * std::atan2(n, w) / n;
  }
  return theta_over_n * v;
}

Eigen::Matrix3d SO3d::Hat(const Tangent& phi) {
  Eigen::Matrix3d omega;
  omega << 0.0, -phi.z(), phi.y(),  //
      phi.z(), 0.0, -phi.x(),       //
      -phi.y(), phi.x(), 0.0;
  return omega;
}

SO3d::Tangent SO3d::Vee(const Eigen::Matrix3d& omega) {
  return 0.5 *
         Tangent(omega(2, 1) - omega(1, 2), omega(0, 2) - omega(2, 0), omega(1, 0) - omega(0, 1));
}

Eigen::Matrix3d SO3d::LeftJacobian(const Tangent& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d omega = Hat(phi);
  return Eigen::Matrix3d::Identity() + JlCoefficientA(theta) * omega +
         JlCoefficientB(theta) * omega * omega;
}

Eigen::Matrix3d SO3d::LeftJacobianInverse(const Tangent& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d omega = Hat(phi);
  return Eigen::Matrix3d::Identity() - 0.5 * omega + JlInverseCoefficient(theta) * omega * omega;
}

Eigen::Matrix3d SO3d::RightJacobian(const Tangent& phi) { return LeftJacobian(-phi); }

Eigen::Matrix3d SO3d::RightJacobianInverse(const Tangent& phi) { return LeftJacobianInverse(-phi); }

double SO3d::angle() const {
  return 2.0 * std::atan2(quaternion_.vec().norm(), std::abs(quaternion_.w()));
}

double AngularDistance(const SO3d& a, const SO3d& b) {
  // The quaternion of a^-1 b, without the renormalization of operator*.
  const Eigen::Quaterniond relative = a.quaternion().conjugate() * b.quaternion();
  return 2.0 * std::atan2(relative.vec().norm(), std::abs(relative.w()));
}

}  // namespace ego
