#include "probe/crash_rules.hpp"

#include <cmath>
#include <limits>

namespace singletrack {

Encounter classify_encounter(const CrashRules& rules, double rise, double angle_deg, double speed) {
  if (rise > rules.step_height_m) {
    if (angle_deg < rules.glancing_angle_deg) return Encounter::slowdown;
    if (speed < rules.bounce_max_speed_mps) return Encounter::bounce;
    return Encounter::over_the_bars;
  }
  if (rules.drop_rule && -rise > rules.drop_height_m) return Encounter::over_the_bars;
  return Encounter::none;
}

SafeSpeeds safe_speeds(double bank, double r, double mu, double g) {
  const double inf = std::numeric_limits<double>::infinity();
  const double t = std::tan(bank);
  SafeSpeeds s;
  if (t <= mu)
    s.v_min_mps = 0.0;
  else
    s.v_min_mps = std::isinf(r) ? inf : std::sqrt(r * g * (t - mu) / (1.0 + mu * t));
  if (mu * t >= 1.0)
    s.v_max_mps = inf;
  else if (t + mu <= 0.0)
    s.v_max_mps = 0.0;  // cambered away steeper than the friction holds: no speed keeps the turn
  else
    s.v_max_mps = std::isinf(r) ? inf : std::sqrt(r * g * (t + mu) / (1.0 - mu * t));
  return s;
}

double lean_danger_from_lean(double lean, double bank, double mu) {
  return mu > 0 ? std::fabs(std::tan(lean - bank)) / mu : std::numeric_limits<double>::infinity();
}

double lean_danger_from_bank(double v, double r, double bank, double mu, double g) {
  return lean_danger_from_lean(std::isinf(r) ? 0.0 : std::atan(v * v / (g * r)), bank, mu);
}

}  // namespace singletrack
