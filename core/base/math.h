#pragma once

#include <cmath>

namespace ego {

// Angle conversions. The products are written as `x * 180.0 / M_PI` (not with
// a precomputed factor) so that every caller gets the same rounding as the
// expressions these replaced.
constexpr double RadToDeg(double radians) { return radians * 180.0 / M_PI; }
constexpr double DegToRad(double degrees) { return degrees * M_PI / 180.0; }

}  // namespace ego
