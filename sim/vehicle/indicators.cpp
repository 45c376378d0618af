#include "vehicle/indicators.hpp"

#include <algorithm>
#include <cmath>

namespace singletrack {

IndicatorColour indicator_colour(double value) {
  const double v = std::clamp(value, 0.0, 1.0);
  if (v < 0.5) return {2.0 * v, 1.0, 0.0};
  return {1.0, 2.0 * (1.0 - v), 0.0};
}

double lean_danger(const btVector3& lateral_accel, const btVector3& n, double g, double mu) {
  const btVector3 push = lateral_accel + btVector3(0, 0, btScalar(g));
  const double along = double(push.dot(n));
  if (along <= 0 || mu <= 0) return 10.0;  // the ground cannot hold it at all
  const double across = double((push - n * btScalar(along)).length());
  return std::min(10.0, across / along / mu);
}

}  // namespace singletrack
