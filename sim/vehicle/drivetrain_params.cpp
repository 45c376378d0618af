#include "vehicle/drivetrain_params.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

double PedallingParams::overall_ratio(int gear) const {
  const std::size_t g = std::size_t(std::clamp(gear, 1, int(hub_ratios.size()))) - 1;
  return chainring_teeth / sprocket_teeth * hub_ratios[g];
}

double EngineParams::overall_ratio(int gear) const {
  const std::size_t g = std::size_t(std::clamp(gear, 1, int(gear_ratios.size()))) - 1;
  return primary_ratio * gear_ratios[g] * final_drive_ratio;
}

double EngineParams::full_torque_nm(double rpm) const {
  if (rpm <= curve_rpm.front()) return curve_nm.front();
  if (rpm >= curve_rpm.back()) return curve_nm.back();
  const auto hi =
      std::size_t(std::upper_bound(curve_rpm.begin(), curve_rpm.end(), rpm) - curve_rpm.begin());
  const std::size_t lo = hi - 1;
  const double u = (rpm - curve_rpm[lo]) / (curve_rpm[hi] - curve_rpm[lo]);
  return curve_nm[lo] + u * (curve_nm[hi] - curve_nm[lo]);
}

double EngineParams::peak_power_w() const {
  double best = 0;
  for (double rpm = curve_rpm.front(); rpm <= std::min(curve_rpm.back(), rev_limit_rpm);
       rpm += 10.0)
    best = std::max(best, full_torque_nm(rpm) * rpm * 2 * std::numbers::pi / 60);
  return best;
}

}  // namespace singletrack
