#include "vehicle/steering_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

double handlebar_angle(const SteeringParams& p, double roll, double target_roll, double yaw_slip,
                       double speed) {
  const double v = std::max(speed, p.min_speed_mps);
  const double rh = (p.cs * (roll - target_roll) + p.cn * roll + p.cy * yaw_slip) / v;
  const double lock = p.steer_lock_deg * std::numbers::pi / 180.0;
  return std::clamp(rh, -lock, lock);
}

double ground_steer_angle(double handlebar, double caster) {
  return handlebar * std::cos(caster);
}

}  // namespace singletrack
