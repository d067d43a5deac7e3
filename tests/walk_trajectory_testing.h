#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/base/math.h"

namespace ego::testing {

// Writes a TUM trajectory at 30 Hz, 20 s: walking along +x at 1.4 m/s with
// the head sweeping +-18 deg in yaw, and from 8 s to 11 s the optical axis
// held on `target` (a gaze fixation whose answer is known).
inline void WriteWalkWithFixation(const std::string& path, const Eigen::Vector3d& target) {
  std::ofstream out(path);
  out << "# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < 600; ++i) {
    const double t = i / 30.0;
    const Eigen::Vector3d centre(1.4 * t, 0.0, 1.6 + 0.015 * std::sin(4.0 * M_PI * t));
    const double yaw = DegToRad(18.0) * std::sin(2.0 * M_PI * 0.35 * t);
    Eigen::Vector3d z(std::cos(yaw) * std::cos(0.1), std::sin(yaw) * std::cos(0.1), -std::sin(0.1));
    if (t >= 8.0 && t <= 11.0) z = (target - centre).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Matrix3d rotation;
    rotation << x, z.cross(x), z;
    const Eigen::Quaterniond q(rotation);
    char line[256];
    std::snprintf(line, sizeof(line), "%.9f %.9f %.9f %.9f %.12f %.12f %.12f %.12f\n", t,
                  centre.x(), centre.y(), centre.z(), q.x(), q.y(), q.z(), q.w());
    out << line;
  }
}

}  // namespace ego::testing
