#include "vehicle/steering_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

double handlebar_angle(const SteeringParams& p, double roll, double target_roll, double yaw_slip,
                       double speed, double grip_limit) {
  const double v = std::max(speed, p.min_speed_mps);
  const double rh = (p.cs * (roll - target_roll) + p.cn * roll + p.cy * yaw_slip) / v;
  const double lock = std::min(p.steer_lock_deg * std::numbers::pi / 180.0, grip_limit);
  return std::clamp(rh, -lock, lock);
}

double grip_steer_limit(const SteeringParams& p, const TyreParams& tyre, double mu,
                        double gravity_mps2, double caster_rad, double speed) {
  const double v = std::max(speed, p.min_speed_mps);
  const double ground =
      p.wheelbase_m * mu * gravity_mps2 / (v * v) + mu / tyre.cornering_stiffness_per_rad;
  return ground / std::cos(caster_rad);
}

double ground_steer_angle(double handlebar, double caster) {
  return handlebar * std::cos(caster);
}

}  // namespace singletrack
