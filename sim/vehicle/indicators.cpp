#include "vehicle/indicators.hpp"

#include <algorithm>
#include <cmath>

namespace singletrack {

IndicatorColour indicator_colour(double value) {
  const double v = std::clamp(value, 0.0, 1.0);
  if (v < 0.5) return {2.0 * v, 1.0, 0.0};
  return {1.0, 2.0 * (1.0 - v), 0.0};
}

}  // namespace singletrack
