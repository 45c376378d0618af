#include "vehicle/wheelie_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace singletrack {

double wheelie_drive_cap_n(const VehicleParams& p, double slope_rad, double rider_lean,
                           double gravity_mps2) {
  constexpr double kNoCap = std::numeric_limits<double>::infinity();
  const double keep = p.rider.front_keep_share;
  const Vec2 com = p.com();
  const double lever = com.z - p.drive.thrust_point.z;  // h - h_t
  if (!(keep > 0) || !(lever > 0) || rider_lean <= -1.0) return kNoCap;
  const double weight = p.total_mass_kg() * gravity_mps2;
  const double held = com.x * std::cos(slope_rad) - com.z * std::sin(slope_rad) - keep * com.x;
  const double cap = std::max(0.0, weight * held / lever);
  return rider_lean < 0 ? cap / (1.0 + rider_lean) : cap;
}

}  // namespace singletrack
