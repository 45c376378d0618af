#include "vehicle/stabiliser.hpp"

#include <algorithm>
#include <cmath>

namespace singletrack {

double stabiliser_torque(const StabiliserAxis& a, double target, double angle, double rate) {
  if (!a.enabled) return 0.0;
  const double t = a.spring_nm_per_rad * (target - angle) - a.damping_nm_s_per_rad * rate;
  return std::clamp(t, -a.max_torque_nm, a.max_torque_nm);
}

double roll_stabiliser_torque(const StabiliserAxis& roll, double error_rad, double rate_rad_s,
                              double pitch_rad) {
  return std::cos(pitch_rad) * stabiliser_torque(roll, error_rad, 0.0, rate_rad_s);
}

double RollWashout::update(double error, double speed, double dt) {
  const double k = std::min(1.0, dt * std::max(speed, 0.0) / length_m_);
  memory_rad_ += (error - memory_rad_) * k;
  return error - memory_rad_;
}

}  // namespace singletrack
