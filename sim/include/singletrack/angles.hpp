// Angles: degrees in files, radians in code (docs/CONVENTIONS.md). The one conversion constant
// each way (and rad/s to rpm), and the wrap onto (-pi, pi].
#pragma once

#include <cmath>
#include <numbers>

namespace singletrack {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Turning rates: rad/s to revolutions per minute.
inline constexpr double kRadPerSToRpm = 60.0 / (2.0 * std::numbers::pi);

inline double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

}  // namespace singletrack
