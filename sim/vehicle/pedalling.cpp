#include "vehicle/pedalling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

namespace {
constexpr double kRadPerSToRpm = 60.0 / (2.0 * std::numbers::pi);
}

double max_available_power_w(const PedallingParams& p, double f) {
  f = std::clamp(f, 0.0, 1.0);
  if (f < 0.5) return 2.0 * f * (p.p_med_w - p.p_max_w) + p.p_max_w;
  return 2.0 * (f - 0.5) * (p.p_min_w - p.p_med_w) + p.p_med_w;
}

double cadence_factor(const PedallingParams& p, double cadence_rpm) {
  const double c = std::fabs(cadence_rpm);
  const double peak = p.cadence_peak_rpm;
  if (c < peak) return 0.5 + 0.25 * (1.0 - std::cos(std::numbers::pi * c / peak));
  if (c <= 2.0 * peak) return 0.5 * (1.0 - std::cos(std::numbers::pi * c / peak));
  return 0.0;
}

Pedalling::Pedalling(const PedallingParams& params)
    : p_(params), gear_(int(params.hub_ratios.size())) {}

Pedalling::Step Pedalling::update(double rear_spin, double throttle, bool power_override,
                                  double power_w, int requested_gear, double dt) {
  const int gears = int(p_.hub_ratios.size());
  const double wheel_rpm = rear_spin * kRadPerSToRpm;
  since_shift_s_ += dt;
  if (requested_gear >= 1) {
    gear_ = std::min(requested_gear, gears);
  } else if (since_shift_s_ >= p_.min_shift_interval_s) {
    // Automatic: the gear whose cadence is nearest the best one, if clearly nearer.
    int best = gear_;
    double best_gap =
        std::fabs(std::fabs(wheel_rpm / p_.overall_ratio(gear_)) - p_.cadence_peak_rpm);
    for (int g = 1; g <= gears; ++g) {
      const double gap =
          std::fabs(std::fabs(wheel_rpm / p_.overall_ratio(g)) - p_.cadence_peak_rpm);
      if (gap + p_.auto_shift_band_rpm < best_gap) best = g, best_gap = gap;
    }
    if (best != gear_) gear_ = best, since_shift_s_ = 0.0;
  }
  cadence_rpm_ = wheel_rpm / p_.overall_ratio(gear_);
  crank_angle_rad_ =
      std::remainder(crank_angle_rad_ + cadence_rpm_ / kRadPerSToRpm * dt, 2.0 * std::numbers::pi);

  Step s;
  s.max_available_power_w = max_available_power_w(p_, fatigue_);
  s.available_power_w = s.max_available_power_w * cadence_factor(p_, cadence_rpm_);
  s.power_w = power_override ? power_w : std::clamp(throttle, 0.0, 1.0) * s.available_power_w;

  // Fatigue (seed 001 sec. 2.7): rises while more than easy_fraction of the available power is
  // used -- at fatigue_rise_per_s at full effort, in proportion to the excess below that -- and
  // recovers at fatigue_recovery_per_s otherwise.
  const double share =
      s.available_power_w > 0 ? s.power_w / s.available_power_w : (s.power_w > 0 ? 1.0 : 0.0);
  if (share > p_.easy_fraction)
    fatigue_ += p_.fatigue_rise_per_s *
                std::min(1.0, (share - p_.easy_fraction) / (1.0 - p_.easy_fraction)) * dt;
  else
    fatigue_ -= p_.fatigue_recovery_per_s * dt;
  fatigue_ = std::clamp(fatigue_, 0.0, 1.0);
  max_fatigue_ = std::max(max_fatigue_, fatigue_);
  return s;
}

}  // namespace singletrack
